//! DeepSDF / A-SDF style SDF samples in the normalised canonical frame (canonical / s_cat), with
//! the object's SDF and label and every part's own SDF at each point.

use crate::error::{DataError, Result};
use crate::object::ObjectState;
use crate::surface::SurfaceSamples;
use glam::Vec3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// How SDF samples are drawn (distances in unit-sphere units).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SdfSampleConfig {
    /// Number of samples per (instance, joint state).
    pub count: usize,
    /// Fraction of samples drawn near the surface; the rest are uniform in the unit sphere.
    pub near_fraction: f32,
    /// Variances of the Gaussian offsets of near-surface samples (DeepSDF: 0.0025, 0.00025),
    /// used for equal shares of the near samples.
    pub variances: [f32; 2],
}

impl Default for SdfSampleConfig {
    fn default() -> Self {
        Self { count: 100_000, near_fraction: 0.95, variances: [0.0025, 0.00025] }
    }
}

impl SdfSampleConfig {
    /// Checks the numbers.
    pub fn validate(&self) -> Result<()> {
        if self.count == 0 || !(0.0..=1.0).contains(&self.near_fraction) || self.variances.iter().any(|v| !(*v > 0.0)) {
            return Err(DataError::Invalid(format!("bad SDF sampling settings {self:?}")));
        }
        Ok(())
    }
}

/// SDF samples of one object state, normalised coordinates and distances.
#[derive(Clone, Debug, Default)]
pub struct SdfSamples {
    /// Query points (canonical / s_cat).
    pub points: Vec<Vec3>,
    /// Object SDF (min over parts), unit-sphere units.
    pub sdf: Vec<f32>,
    /// Part label: the part with the smallest SDF.
    pub labels: Vec<u32>,
    /// Every part's own SDF, row-major `[point][part]`.
    pub part_sdf: Vec<f32>,
    /// Number of parts (row length of `part_sdf`).
    pub n_parts: usize,
}

/// Draws SDF samples around `surface` (canonical metres) for `state`, normalised by `scale`.
pub fn sample_sdf(
    state: &ObjectState<'_>,
    surface: &SurfaceSamples,
    scale: f32,
    cfg: &SdfSampleConfig,
    rng: &mut impl Rng,
) -> Result<SdfSamples> {
    cfg.validate()?;
    if surface.points.is_empty() {
        return Err(DataError::Invalid("no surface samples to perturb".into()));
    }
    let k = state.object.n_parts();
    let n_near = (cfg.count as f32 * cfg.near_fraction).round() as usize;
    let sigmas = cfg.variances.map(f32::sqrt);
    let mut out = SdfSamples { n_parts: k, ..Default::default() };
    out.points.reserve(cfg.count);
    for i in 0..cfg.count {
        let p = if i < n_near {
            let s = surface.points[rng.random_range(0..surface.points.len())] / scale;
            let sigma = sigmas[i % 2];
            let offset = Vec3::new(StandardNormal.sample(rng), StandardNormal.sample(rng), StandardNormal.sample(rng));
            s + offset * sigma
        } else {
            uniform_in_ball(rng)
        };
        out.points.push(p);
    }
    out.sdf.reserve(cfg.count);
    out.labels.reserve(cfg.count);
    out.part_sdf.resize(cfg.count * k, 0.0);
    let inv = 1.0 / scale;
    for (p, row) in out.points.iter().zip(out.part_sdf.chunks_mut(k)) {
        let (d, label) = state.sdf_all(*p * scale, row);
        for v in row.iter_mut() {
            *v *= inv;
        }
        out.sdf.push(d * inv);
        out.labels.push(label);
    }
    Ok(out)
}

fn uniform_in_ball(rng: &mut impl Rng) -> Vec3 {
    loop {
        let p = Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        if p.length_squared() <= 1.0 {
            return p;
        }
    }
}
