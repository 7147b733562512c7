//! Probability-flow ODE sampling of a VE SDE (Song et al. 2021): `dx/dt = -sigma sigma' s(x, t)`
//! integrated from t = 1 (`x ~ N(0, sigma_max^2 I)`) down to a small `t_end` by the adaptive
//! Dormand–Prince RK45 of the `differential-equations` crate (DOPRI5, as scipy's RK45 that
//! GenPose calls). Every hypothesis of a batch is one block of the ODE state, so one score call
//! serves them all; the count of score calls (NFE) is returned.

use crate::error::{ModelError, Result};
use crate::pose::ve_sde::VeSde;
use differential_equations::prelude::*;
use std::cell::Cell;

/// Tolerances and limits of one probability-flow solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PfOdeOptions {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Final time (the ODE runs from 1 down to it).
    pub t_end: f64,
    /// Most solver steps.
    pub max_steps: usize,
}

/// The samples and the cost of a solve.
#[derive(Clone, Debug, PartialEq)]
pub struct PfOdeSamples {
    /// The states at `t_end`, `[batch * dim]` row-major.
    pub x: Vec<f32>,
    /// Score evaluations (one per batch call).
    pub nfe: usize,
    /// Accepted solver steps.
    pub steps: usize,
}

/// The ODE right-hand side around a batched score function.
struct PfOde<'a, F: Fn(f64, &[f32]) -> Vec<f32>> {
    sde: VeSde,
    score: &'a F,
    buf: Cell<Vec<f32>>,
    calls: Cell<usize>,
}

impl<F: Fn(f64, &[f32]) -> Vec<f32>> ODE<f64, Vec<f64>> for PfOde<'_, F> {
    fn diff(&self, t: f64, y: &Vec<f64>, dydt: &mut Vec<f64>) {
        let mut x = self.buf.take();
        x.clear();
        x.extend(y.iter().map(|v| *v as f32));
        let s = (self.score)(t, &x);
        self.buf.set(x);
        self.calls.set(self.calls.get() + 1);
        let k = self.sde.drift_scale(t);
        for (d, s) in dydt.iter_mut().zip(&s) {
            *d = k * *s as f64;
        }
    }
}

/// Integrates the probability-flow ODE from `x1` (states at t = 1) down to `opts.t_end`;
/// `score(t, x)` returns the score of every row of `x` (same layout).
pub fn sample_pf_ode<F: Fn(f64, &[f32]) -> Vec<f32>>(
    sde: VeSde,
    x1: &[f32],
    score: &F,
    opts: &PfOdeOptions,
) -> Result<PfOdeSamples> {
    let ode = PfOde { sde, score, buf: Cell::new(Vec::with_capacity(x1.len())), calls: Cell::new(0) };
    let y0: Vec<f64> = x1.iter().map(|v| *v as f64).collect();
    let method = ExplicitRungeKutta::dopri5().rtol(opts.rtol).atol(opts.atol).max_steps(opts.max_steps);
    let solution = IVP::ode(&ode, 1.0, opts.t_end, y0)
        .method(method)
        .solve()
        .map_err(|e| ModelError::Invalid(format!("probability-flow ODE solve failed: {e:?}")))?;
    let (_, y) = solution
        .last()
        .map_err(|e| ModelError::Invalid(format!("probability-flow ODE returned no state: {e}")))?;
    Ok(PfOdeSamples {
        x: y.iter().map(|v| *v as f32).collect(),
        nfe: ode.calls.get(),
        steps: solution.steps.accepted,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Data N(mu, s0^2) per dimension: p_t = N(mu, s0^2 + sigma(t)^2) and the flow keeps
    /// `(x - mu) / sqrt(s0^2 + sigma^2)` constant, so the end state is known in closed form.
    #[test]
    fn gaussian_score_matches_the_analytic_flow() {
        let sde = VeSde::new(0.01, 50.0);
        let mu = [0.3f64, -1.2, 2.0];
        let s0 = 0.2f64;
        let score = |t: f64, x: &[f32]| -> Vec<f32> {
            let var = s0 * s0 + sde.sigma(t).powi(2);
            x.iter().enumerate().map(|(i, v)| (-(*v as f64 - mu[i % 3]) / var) as f32).collect()
        };
        let x1: Vec<f32> = vec![40.0, -25.0, 10.0, -60.0, 5.0, 80.0];
        let opts = PfOdeOptions { rtol: 1e-6, atol: 1e-6, t_end: 1e-3, max_steps: 10_000 };
        let out = sample_pf_ode(sde, &x1, &score, &opts).unwrap();
        let ratio = (s0 * s0 + sde.sigma(opts.t_end).powi(2)).sqrt() / (s0 * s0 + sde.sigma(1.0).powi(2)).sqrt();
        for (i, (got, start)) in out.x.iter().zip(&x1).enumerate() {
            let want = mu[i % 3] + (*start as f64 - mu[i % 3]) * ratio;
            assert!((*got as f64 - want).abs() < 1e-3, "dim {i}: {got} vs {want}");
        }
        assert!(out.nfe > 6 && out.nfe < 2000, "nfe {}", out.nfe);
    }
}
