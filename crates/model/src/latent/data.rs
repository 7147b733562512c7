//! Latent diffusion data: single views canonicalised with their (slightly perturbed) ground-truth
//! pose, paired with the KA-VAE's Z0 of the same (instance, joint state).
//!
//! Z0 is the KA-VAE's posterior mean of that state's complete surface cloud. The diffusion runs
//! on Z0 standardised per dimension by the training targets' mean and spread ([`ZStats`]): the
//! KA-VAE's means spread far less than the unit noise a DDPM assumes.

use crate::error::{ModelError, Result};
use crate::eval::metrics::read_truth;
use crate::latent::preprocess::canonicalise;
use crate::pose::data::{PoseDataset, PoseSelection};
use crate::pose::preprocess::subsample;
use crate::shape_prior::inference::TrainedVae;
use kinediff_data::dataset::{Manifest, derive_seed};
use kinediff_geom::{Mat3, Pose, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// Per-dimension mean and standard deviation of the training Z0.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ZStats {
    /// Mean.
    pub mean: Vec<f32>,
    /// Standard deviation (at least 1e-4).
    pub std: Vec<f32>,
}

impl ZStats {
    /// The statistics of a set of latents.
    pub fn of(zs: &[&Vec<f32>]) -> Self {
        let d = zs.first().map_or(0, |z| z.len());
        let n = zs.len().max(1) as f32;
        let mean: Vec<f32> = (0..d).map(|i| zs.iter().map(|z| z[i]).sum::<f32>() / n).collect();
        let std = (0..d)
            .map(|i| (zs.iter().map(|z| (z[i] - mean[i]).powi(2)).sum::<f32>() / n).sqrt().max(1e-4))
            .collect();
        Self { mean, std }
    }

    /// `(z - mean) / std`.
    pub fn normalise(&self, z: &[f32]) -> Vec<f32> {
        z.iter().zip(&self.mean).zip(&self.std).map(|((v, m), s)| (v - m) / s).collect()
    }

    /// `z * std + mean`.
    pub fn denormalise(&self, z: &[f32]) -> Vec<f32> {
        z.iter().zip(&self.mean).zip(&self.std).map(|((v, m), s)| v * s + m).collect()
    }
}

/// `pose` moved by a random rotation of `deg` degrees' standard deviation per axis and a random
/// translation of `m` metres' standard deviation per axis.
pub fn perturb_pose(pose: &Pose, deg: f32, m: f32, rng: &mut impl Rng) -> Pose {
    let mut g = || -> f32 { rng.sample(StandardNormal) };
    let w = Vec3::new(g(), g(), g()) * deg.to_radians();
    let dt = Vec3::new(g(), g(), g()) * m;
    let r = if w.length() > 0.0 { Mat3::from_axis_angle(w.normalize(), w.length()) } else { Mat3::IDENTITY };
    Pose::new(pose.rot * r, pose.trans + dt)
}

/// Views and their Z0 targets.
#[derive(Clone, Debug)]
pub struct LatentDataset {
    /// The views with their ground-truth poses.
    pub views: PoseDataset,
    /// The KA-VAE's Z0 per (instance, state), raw (not standardised).
    pub targets: BTreeMap<(usize, usize), Vec<f32>>,
    /// The scales a training view is drawn at (`latent.train.scale_augmentation`; empty: none).
    pub scales: Vec<f32>,
    /// Z0 of each (instance, state)'s complete cloud scaled by each of `scales`, in that order.
    pub scaled_targets: BTreeMap<(usize, usize), Vec<Vec<f32>>>,
}

/// A batch on the host.
#[derive(Clone, Debug)]
pub struct LatentBatch {
    /// Canonicalised clouds (normalised canonical), each of the model's point count.
    pub clouds: Vec<Vec<Vec3>>,
    /// Standardised Z0 targets, `[B, D]` row-major.
    pub target: Vec<f32>,
}

impl LatentDataset {
    /// Reads the views of `selection` and encodes every (instance, state) they show with `vae`.
    pub fn load(dir: &Path, selection: PoseSelection, min_points: usize, vae: &TrainedVae) -> Result<Self> {
        let views = PoseDataset::load(dir, selection, min_points)?;
        if views.category != vae.category() {
            return Err(ModelError::Invalid(format!(
                "{}: the dataset is of category '{}' but the KA-VAE {} was trained on '{}'",
                dir.display(),
                views.category,
                vae.info.dir.display(),
                vae.category()
            )));
        }
        if (views.scale - vae.scale()).abs() > 1e-6 * views.scale.max(1.0) {
            return Err(ModelError::Invalid(format!(
                "{}: the dataset's scale {} differs from the KA-VAE's {}",
                dir.display(),
                views.scale,
                vae.scale()
            )));
        }
        let mut targets = BTreeMap::new();
        for_each_truth(dir, &views, |key, points| {
            targets.insert(key, vae.encode(points, target_seed(key))?);
            Ok(())
        })?;
        Ok(Self { views, targets, scales: Vec::new(), scaled_targets: BTreeMap::new() })
    }

    /// The dataset with every view drawn at one of `scales`: each (instance, state)'s complete
    /// cloud is scaled about the canonical origin and encoded once per scale (exact targets, as
    /// the KA-VAE's own scale augmentation keeps its SDF targets exact).
    pub fn with_scales(mut self, dir: &Path, scales: Vec<f32>, vae: &TrainedVae) -> Result<Self> {
        let mut scaled = BTreeMap::new();
        for_each_truth(dir, &self.views, |key, points| {
            let zs = scales
                .iter()
                .map(|&f| vae.encode(&points.iter().map(|p| *p * f).collect::<Vec<_>>(), target_seed(key)))
                .collect::<Result<Vec<_>>>()?;
            scaled.insert(key, zs);
            Ok(())
        })?;
        self.scales = scales;
        self.scaled_targets = scaled;
        Ok(self)
    }

    /// The standardisation of this dataset's targets (the scaled ones included).
    pub fn stats(&self) -> ZStats {
        let all: Vec<&Vec<f32>> = self.targets.values().chain(self.scaled_targets.values().flatten()).collect();
        ZStats::of(&all)
    }

    /// Batch `step`: `batch` views drawn with replacement, canonicalised with a perturbed pose.
    pub fn batch(&self, seed: u64, step: u64, batch: usize, points: usize, noise: (f32, f32), stats: &ZStats) -> LatentBatch {
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x1A7, step]));
        let mut srng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x5CA, step]));
        let mut clouds = Vec::with_capacity(batch);
        let mut target = Vec::new();
        for _ in 0..batch {
            let s = &self.views.samples[rng.random_range(0..self.views.samples.len())];
            let pose = perturb_pose(&s.truth.base, noise.0, noise.1, &mut rng);
            let mut c = canonicalise(&s.points, &pose, self.views.scale);
            let mut z = &self.targets[&(s.instance, s.state)];
            if !self.scales.is_empty() {
                // Its own stream, so that the views and poses are those of an unscaled run.
                let k = srng.random_range(0..self.scales.len());
                c.iter_mut().for_each(|p| *p *= self.scales[k]);
                z = &self.scaled_targets[&(s.instance, s.state)][k];
            }
            clouds.push(subsample(&c, points, &mut rng));
            target.extend(stats.normalise(z));
        }
        LatentBatch { clouds, target }
    }
}

/// The encoder's seed of the target of `(instance, state)`.
fn target_seed((instance, state): (usize, usize)) -> u64 {
    derive_seed(0x2E0, &[instance as u64, state as u64])
}

/// Calls `f` once per (instance, state) that `views` show, with its complete surface cloud
/// (canonical metres).
fn for_each_truth(dir: &Path, views: &PoseDataset, mut f: impl FnMut((usize, usize), &[Vec3]) -> Result<()>) -> Result<()> {
    let manifest = Manifest::load(dir)?;
    let mut seen = std::collections::BTreeSet::new();
    for s in &views.samples {
        if !seen.insert((s.instance, s.state)) {
            continue;
        }
        let st = manifest
            .state(s.instance, s.state)
            .ok_or_else(|| ModelError::Invalid(format!("{}: view {} has no state entry", dir.display(), s.id)))?;
        f((s.instance, s.state), &read_truth(dir, st)?.points)?;
    }
    Ok(())
}
