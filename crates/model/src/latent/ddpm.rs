//! The discrete diffusion of the latent module (Ho et al. 2020), with a denoiser that predicts
//! Z0 (as unCLIP and the paper): the beta schedule, the closed-form forward process, the full
//! ancestral sampler and a strided deterministic (DDIM, Song et al. 2021) sampler.
//!
//! The paper writes the reverse step as `Z_{t-1} = eps_theta(Z_t, t, C) + sigma_t xi`; with a Z0
//! prediction the ancestral step that keeps the forward marginals is the posterior
//! `q(Z_{t-1} | Z_t, Z0_hat)`, which is what [`Ddpm::sample_ancestral`] draws.

use rand::Rng;
use rand_distr::StandardNormal;

/// A beta schedule over `T` steps and its derived products.
#[derive(Clone, Debug, PartialEq)]
pub struct Ddpm {
    /// beta_t for t = 1..=T (index t - 1).
    pub betas: Vec<f64>,
    /// alpha_bar_t = prod_{s <= t} (1 - beta_s) (index t - 1).
    pub alpha_bars: Vec<f64>,
}

impl Ddpm {
    /// The linear schedule of Ho et al. from `beta_1` to `beta_T` over `steps` steps.
    pub fn linear(steps: usize, beta_1: f64, beta_t: f64) -> Self {
        let betas: Vec<f64> = (0..steps)
            .map(|i| if steps == 1 { beta_1 } else { beta_1 + (beta_t - beta_1) * i as f64 / (steps - 1) as f64 })
            .collect();
        Self::from_betas(betas)
    }

    /// The cosine schedule of Nichol & Dhariwal (2021), betas clipped at 0.999.
    pub fn cosine(steps: usize) -> Self {
        let f = |t: f64| ((t / steps as f64 + 0.008) / 1.008 * std::f64::consts::FRAC_PI_2).cos().powi(2);
        let betas = (1..=steps).map(|t| (1.0 - f(t as f64) / f(t as f64 - 1.0)).clamp(0.0, 0.999)).collect();
        Self::from_betas(betas)
    }

    /// A schedule from explicit betas (each in (0, 1)).
    pub fn from_betas(betas: Vec<f64>) -> Self {
        let mut acc = 1.0;
        let alpha_bars = betas
            .iter()
            .map(|b| {
                acc *= 1.0 - b;
                acc
            })
            .collect();
        Self { betas, alpha_bars }
    }

    /// Number of steps T.
    pub fn steps(&self) -> usize {
        self.betas.len()
    }

    /// alpha_bar_t, with alpha_bar_0 = 1.
    pub fn alpha_bar(&self, t: usize) -> f64 {
        if t == 0 { 1.0 } else { self.alpha_bars[t - 1] }
    }

    /// `Z_t = sqrt(alpha_bar_t) Z0 + sqrt(1 - alpha_bar_t) xi` (the closed-form forward process).
    pub fn noisy(&self, z0: &[f32], t: usize, xi: &[f32]) -> Vec<f32> {
        let a = self.alpha_bar(t);
        let (s, n) = (a.sqrt() as f32, (1.0 - a).sqrt() as f32);
        z0.iter().zip(xi).map(|(z, e)| s * z + n * e).collect()
    }

    /// One step of the forward chain `q(Z_t | Z_{t-1}) = N(sqrt(1 - beta_t) Z_{t-1}, beta_t I)`.
    pub fn forward_step(&self, z_prev: &[f32], t: usize, xi: &[f32]) -> Vec<f32> {
        let b = self.betas[t - 1];
        let (s, n) = ((1.0 - b).sqrt() as f32, b.sqrt() as f32);
        z_prev.iter().zip(xi).map(|(z, e)| s * z + n * e).collect()
    }

    /// Mean coefficients and variance of the posterior `q(Z_{t-1} | Z_t, Z0)`:
    /// `mean = c0 Z0 + ct Z_t`, returns `(c0, ct, variance)`.
    pub fn posterior(&self, t: usize) -> (f64, f64, f64) {
        let (ab, ab_prev, b) = (self.alpha_bar(t), self.alpha_bar(t - 1), self.betas[t - 1]);
        let c0 = ab_prev.sqrt() * b / (1.0 - ab);
        let ct = (1.0 - b).sqrt() * (1.0 - ab_prev) / (1.0 - ab);
        (c0, ct, b * (1.0 - ab_prev) / (1.0 - ab))
    }

    /// The full ancestral sampler: `Z_T ~ N(0, I)`, then T posterior steps with
    /// `Z0_hat = denoise(Z_t, t)`; rows of `dim` values, `n` samples in one batch.
    pub fn sample_ancestral(
        &self,
        n: usize,
        dim: usize,
        denoise: &mut dyn FnMut(&[f32], usize) -> Vec<f32>,
        rng: &mut impl Rng,
    ) -> Vec<f32> {
        let mut z: Vec<f32> = (0..n * dim).map(|_| rng.sample(StandardNormal)).collect();
        for t in (1..=self.steps()).rev() {
            let z0 = denoise(&z, t);
            let (c0, ct, var) = self.posterior(t);
            let sd = var.sqrt() as f32;
            for (zi, z0i) in z.iter_mut().zip(&z0) {
                let noise: f32 = if t > 1 { rng.sample(StandardNormal) } else { 0.0 };
                *zi = c0 as f32 * z0i + ct as f32 * *zi + sd * noise;
            }
        }
        z
    }

    /// The strided deterministic sampler (DDIM with eta = 0) over `k` evenly spaced steps of
    /// T..1 (k = T visits every step).
    pub fn sample_strided(
        &self,
        n: usize,
        dim: usize,
        k: usize,
        denoise: &mut dyn FnMut(&[f32], usize) -> Vec<f32>,
        rng: &mut impl Rng,
    ) -> Vec<f32> {
        let mut z: Vec<f32> = (0..n * dim).map(|_| rng.sample(StandardNormal)).collect();
        let times = self.stride(k);
        for (i, &t) in times.iter().enumerate() {
            let t_prev = times.get(i + 1).copied().unwrap_or(0);
            let z0 = denoise(&z, t);
            let (ab, ab_prev) = (self.alpha_bar(t), self.alpha_bar(t_prev));
            let (sa, sn) = (ab.sqrt(), (1.0 - ab).sqrt().max(1e-12));
            for (zi, z0i) in z.iter_mut().zip(&z0) {
                let eps = (*zi as f64 - sa * *z0i as f64) / sn;
                *zi = (ab_prev.sqrt() * *z0i as f64 + (1.0 - ab_prev).sqrt() * eps) as f32;
            }
        }
        z
    }

    /// `k` timesteps from T down to 1, evenly spaced (always T first and 1 last).
    pub fn stride(&self, k: usize) -> Vec<usize> {
        let t = self.steps();
        let k = k.clamp(1, t);
        if k == 1 {
            return vec![t];
        }
        let mut v: Vec<usize> =
            (0..k).map(|i| t - ((i as f64 * (t - 1) as f64 / (k - 1) as f64).round() as usize)).collect();
        v.dedup();
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn closed_form_matches_iterating_the_forward_chain() {
        let d = Ddpm::linear(200, 1e-4, 0.02);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let n = 40_000;
        let z0: Vec<f32> = (0..n).map(|i| if i % 2 == 0 { 1.5 } else { -0.5 }).collect();
        let t = 120;
        let mut z = z0.clone();
        for s in 1..=t {
            let xi: Vec<f32> = (0..n).map(|_| rng.sample(StandardNormal)).collect();
            z = d.forward_step(&z, s, &xi);
        }
        let xi: Vec<f32> = (0..n).map(|_| rng.sample(StandardNormal)).collect();
        let closed = d.noisy(&z0, t, &xi);
        let ab = d.alpha_bar(t);
        for parity in 0..2 {
            let stats = |v: &[f32]| {
                let x: Vec<f64> = v.iter().skip(parity).step_by(2).map(|x| *x as f64).collect();
                let m = x.iter().sum::<f64>() / x.len() as f64;
                (m, x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64)
            };
            let (mi, vi) = stats(&z);
            let (mc, vc) = stats(&closed);
            let want_m = ab.sqrt() * z0[parity] as f64;
            assert!((mi - want_m).abs() < 0.02 && (mc - want_m).abs() < 0.02, "means {mi} {mc} vs {want_m}");
            assert!((vi - (1.0 - ab)).abs() < 0.02 && (vc - (1.0 - ab)).abs() < 0.02, "variances {vi} {vc} vs {}", 1.0 - ab);
        }
    }

    #[test]
    fn samplers_with_the_true_z0_land_on_it() {
        let d = Ddpm::cosine(100);
        let target: Vec<f32> = (0..3 * 8).map(|i| (i as f32 * 0.37).sin()).collect();
        let mut oracle = |_z: &[f32], _t: usize| target.clone();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let full = d.sample_ancestral(3, 8, &mut oracle, &mut rng);
        let fast = d.sample_strided(3, 8, 10, &mut oracle, &mut rng);
        for (a, b) in full.iter().chain(&fast).zip(target.iter().chain(&target)) {
            assert!((a - b).abs() < 1e-4, "{a} vs {b}");
        }
        assert_eq!(d.stride(5), vec![100, 75, 50, 26, 1]);
        assert_eq!(d.stride(1000).len(), 100);
    }
}
