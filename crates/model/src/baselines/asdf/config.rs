//! Typed configuration of the A-SDF-style baseline (Mu et al. 2021): the `[asdf.model]`,
//! `[asdf.train]` and `[asdf.fit]` sections of a run config.

use crate::training::device::DeviceChoice;
use crate::training::fingerprint::fnv1a;
use serde::{Deserialize, Serialize};

/// Network sizes of the auto-decoder.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AsdfModelConfig {
    /// Length of every instance's shape code.
    pub code_dim: usize,
    /// Width of the SDF MLP's hidden layers.
    pub hidden: usize,
    /// Hidden layers of the SDF MLP.
    pub layers: usize,
}

/// Training settings (the auto-decoder learns one code per training instance).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AsdfTrainConfig {
    /// Optimiser steps.
    pub steps: usize,
    /// Shapes (instance, state) per step.
    pub batch_size: usize,
    /// SDF samples per shape (half outside, half inside).
    pub queries_per_shape: usize,
    /// Adam learning rate (network and codes).
    pub lr: f64,
    /// The learning rate is multiplied by `lr_decay` every `lr_decay_every` steps (0: never).
    pub lr_decay_every: usize,
    /// Step decay factor.
    pub lr_decay: f64,
    /// SDF values are clamped to `[-sdf_clamp, sdf_clamp]` before the L1 loss (DeepSDF's delta).
    pub sdf_clamp: f32,
    /// Weight of the codes' squared norm (DeepSDF's prior, `1 / sigma^2` folded in).
    pub code_reg: f32,
    /// A checkpoint every this many steps (and at the end).
    pub checkpoint_every: usize,
    /// A loss line every this many steps.
    pub log_every: usize,
    /// Seed of initialisation and batches.
    pub seed: u64,
    /// Compute device.
    pub device: DeviceChoice,
}

/// Test-time fitting of a code and joint state to one observation (not part of the identity).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AsdfFitConfig {
    /// Adam iterations.
    pub iterations: usize,
    /// Adam learning rate of the code and the normalised joint state.
    pub lr: f64,
    /// Observed points used (SDF target 0).
    pub surface_points: usize,
    /// Free-space samples: observed points moved toward the camera (SDF target = the offset).
    pub free_points: usize,
    /// Largest free-space offset (normalised units).
    pub free_max: f32,
    /// Weight of the code's squared norm.
    pub code_reg: f32,
}

impl Default for AsdfFitConfig {
    fn default() -> Self {
        Self { iterations: 200, lr: 0.01, surface_points: 512, free_points: 512, free_max: 0.05, code_reg: 1e-4 }
    }
}

/// The `[asdf]` section of a run config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AsdfConfig {
    /// Network sizes.
    pub model: AsdfModelConfig,
    /// Training settings.
    pub train: AsdfTrainConfig,
    /// Test-time fitting.
    #[serde(default)]
    pub fit: AsdfFitConfig,
}

impl AsdfConfig {
    /// Checks every range; the message names the field at fault.
    pub fn validate(&self) -> Result<(), String> {
        let (m, t, f) = (&self.model, &self.train, &self.fit);
        for (name, v) in [
            ("asdf.model.code_dim", m.code_dim),
            ("asdf.model.hidden", m.hidden),
            ("asdf.model.layers", m.layers),
            ("asdf.train.steps", t.steps),
            ("asdf.train.batch_size", t.batch_size),
            ("asdf.train.checkpoint_every", t.checkpoint_every),
            ("asdf.train.log_every", t.log_every),
            ("asdf.fit.iterations", f.iterations),
            ("asdf.fit.surface_points", f.surface_points),
        ] {
            if v == 0 {
                return Err(format!("{name} must be at least 1"));
            }
        }
        if t.queries_per_shape < 2 {
            return Err("asdf.train.queries_per_shape must be at least 2 (half outside, half inside)".into());
        }
        for (name, v) in [
            ("asdf.train.lr", t.lr),
            ("asdf.train.lr_decay", t.lr_decay),
            ("asdf.train.sdf_clamp", t.sdf_clamp as f64),
            ("asdf.fit.lr", f.lr),
            ("asdf.fit.free_max", f.free_max as f64),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a positive number"));
            }
        }
        for (name, v) in [("asdf.train.code_reg", t.code_reg), ("asdf.fit.code_reg", f.code_reg)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a non-negative number"));
            }
        }
        Ok(())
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
