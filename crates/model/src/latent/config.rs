//! Typed configuration of the latent diffusion module: the `[latent.model]`, `[latent.train]`
//! and `[latent.sample]` sections of a run config.

use crate::latent::denoiser::DenoiserConfig;
use crate::nn::pointnet2::SetAbstractionConfig;
use crate::training::device::DeviceChoice;
use crate::training::fingerprint::fnv1a;
use serde::{Deserialize, Serialize};

/// Network sizes: Gamma's set-abstraction layers and the denoiser.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatentModelConfig {
    /// Points of the canonicalised partial cloud fed to Gamma.
    pub points: usize,
    /// Gamma's set-abstraction layers, first to last.
    pub sa: Vec<SetAbstractionConfig>,
    /// The denoiser.
    pub denoiser: DenoiserConfig,
}

/// Training settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatentTrainConfig {
    /// Optimiser steps.
    pub steps: usize,
    /// Views per step.
    pub batch_size: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// The learning rate is multiplied by `lr_decay` every `lr_decay_every` steps (0: never).
    pub lr_decay_every: usize,
    /// Step decay factor.
    pub lr_decay: f64,
    /// Diffusion steps T.
    pub diffusion_steps: usize,
    /// Beta schedule: "cosine" (Nichol & Dhariwal) or "linear" (Ho et al., 1e-4 to 0.02).
    pub schedule: String,
    /// Standard deviation of the rotation noise of the canonicalising pose (degrees), so that
    /// the model tolerates an estimated pose.
    pub pose_noise_deg: f32,
    /// Standard deviation of the translation noise of the canonicalising pose (metres).
    pub pose_noise_m: f32,
    /// Scale each view by one of [`SCALE_LEVELS`] factors log-evenly spaced in `[lo, hi]`, its
    /// target the KA-VAE's Z of the complete cloud scaled alike (`None`: no scaling). For a
    /// size-normalised KA-VAE trained with `train.scale_augmentation`, so that the latent model
    /// sees the sizes the decoder covers, not only the training instances' own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale_augmentation: Option<[f32; 2]>,
    /// Views with fewer points are left out.
    pub min_points: usize,
    /// A checkpoint every this many steps (and at the end).
    pub checkpoint_every: usize,
    /// A loss line every this many steps.
    pub log_every: usize,
    /// Seed of initialisation, batches and noise.
    pub seed: u64,
    /// Compute device.
    pub device: DeviceChoice,
}

/// The scales of `latent.train.scale_augmentation`: each (instance, state) is encoded once per
/// level, so the targets are exact and the KA-VAE runs only while the data loads.
pub const SCALE_LEVELS: usize = 7;

/// The [`SCALE_LEVELS`] factors log-evenly spaced from `lo` to `hi`.
pub fn scale_levels([lo, hi]: [f32; 2]) -> Vec<f32> {
    (0..SCALE_LEVELS).map(|i| (lo.ln() + (hi.ln() - lo.ln()) * i as f32 / (SCALE_LEVELS - 1) as f32).exp()).collect()
}

/// Sampling settings (not part of the identity hash).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LatentSampleConfig {
    /// Samples drawn per view in one batch (their mean latent is decoded).
    pub samples: usize,
    /// Steps of the strided (DDIM) sampler.
    pub strided_steps: usize,
}

impl Default for LatentSampleConfig {
    fn default() -> Self {
        Self { samples: 4, strided_steps: 20 }
    }
}

/// The `[latent]` section of a run config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatentConfig {
    /// Network sizes.
    pub model: LatentModelConfig,
    /// Training settings.
    pub train: LatentTrainConfig,
    /// Sampling settings.
    #[serde(default)]
    pub sample: LatentSampleConfig,
}

impl LatentConfig {
    /// Checks every range; the message names the field at fault.
    pub fn validate(&self) -> Result<(), String> {
        let (m, t, s) = (&self.model, &self.train, &self.sample);
        if m.sa.is_empty() {
            return Err("latent.model.sa must list at least one set-abstraction layer".into());
        }
        for (i, l) in m.sa.iter().enumerate() {
            if l.centres == 0 || l.group == 0 || l.widths.is_empty() || l.widths.contains(&0) {
                return Err(format!("latent.model.sa[{i}]: centres, group and widths must be positive"));
            }
            if !(l.radius > 0.0 && l.radius.is_finite()) {
                return Err(format!("latent.model.sa[{i}].radius = {} must be positive", l.radius));
            }
        }
        let d = &m.denoiser;
        if d.width == 0 || d.heads == 0 || d.width % d.heads != 0 {
            return Err(format!("latent.model.denoiser: width {} must be a positive multiple of heads {}", d.width, d.heads));
        }
        if d.time_features < 2 || d.time_features % 2 != 0 {
            return Err(format!("latent.model.denoiser.time_features = {} must be even and at least 2", d.time_features));
        }
        for (name, v) in [
            ("latent.model.points", m.points),
            ("latent.model.denoiser.blocks", d.blocks),
            ("latent.train.steps", t.steps),
            ("latent.train.batch_size", t.batch_size),
            ("latent.train.diffusion_steps", t.diffusion_steps),
            ("latent.train.checkpoint_every", t.checkpoint_every),
            ("latent.train.log_every", t.log_every),
            ("latent.sample.samples", s.samples),
            ("latent.sample.strided_steps", s.strided_steps),
        ] {
            if v == 0 {
                return Err(format!("{name} must be at least 1"));
            }
        }
        if !["cosine", "linear"].contains(&t.schedule.as_str()) {
            return Err(format!("latent.train.schedule = '{}' must be \"cosine\" or \"linear\"", t.schedule));
        }
        for (name, v) in [("latent.train.lr", t.lr), ("latent.train.lr_decay", t.lr_decay)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a positive number"));
            }
        }
        for (name, v) in [("latent.train.pose_noise_deg", t.pose_noise_deg), ("latent.train.pose_noise_m", t.pose_noise_m)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a non-negative number"));
            }
        }
        if let Some([lo, hi]) = t.scale_augmentation
            && !(lo > 0.0 && lo <= hi && hi.is_finite())
        {
            return Err(format!("latent.train.scale_augmentation = [{lo}, {hi}] must be 0 < lo <= hi"));
        }
        Ok(())
    }

    /// The DDPM schedule of the config.
    pub fn schedule(&self) -> crate::latent::ddpm::Ddpm {
        let t = self.train.diffusion_steps;
        if self.train.schedule == "linear" { crate::latent::ddpm::Ddpm::linear(t, 1e-4, 0.02) } else { crate::latent::ddpm::Ddpm::cosine(t) }
    }

    /// FNV-1a fingerprint of the model and train sections (less steps, periods and device).
    pub fn identity_hash(&self) -> String {
        let mut t = self.train.clone();
        t.steps = 0;
        t.checkpoint_every = 0;
        t.log_every = 0;
        t.device = DeviceChoice::Cpu;
        let text = serde_json::to_string(&(&self.model, &t)).unwrap_or_default();
        format!("{:016x}", fnv1a(text.as_bytes()))
    }
}
