//! Typed configuration of the pose and joint module: the `[pose.model]`, `[pose.train]` and
//! `[pose.sample]` sections of a run config (`configs/*.toml`).
//!
//! [`PoseConfig::identity_hash`] fingerprints what shapes the weights (model and training
//! sections, less the step count, checkpoint and log periods and the device); sampling settings
//! change no weight and are left out, so they can be tuned on a trained model.

use crate::training::device::DeviceChoice;
use crate::training::fingerprint::fnv1a;
use serde::{Deserialize, Serialize};

/// Network sizes of the score model (and of the regression baseline, which shares the encoder).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseModelConfig {
    /// Widths of the PointNet condition encoder's shared MLP (the last is the feature size).
    pub pointnet_widths: Vec<usize>,
    /// Points of the observed cloud fed to the encoder (subsampled, or repeated when fewer).
    pub points: usize,
    /// Width of the MLP that embeds the noisy state x(t).
    pub state_hidden: usize,
    /// Gaussian Fourier features of the time t (half sines, half cosines).
    pub time_features: usize,
    /// Standard deviation of the Fourier frequencies of t (GenPose: 30).
    pub time_scale: f32,
    /// Hidden width of the output heads (rotation, translation, joints).
    pub head_hidden: usize,
    /// Hidden layers of each head (at least 1).
    pub head_layers: usize,
    /// How the network's output becomes the score (see [`Preconditioning`]).
    #[serde(default, skip_serializing_if = "Preconditioning::is_epsilon")]
    pub preconditioning: Preconditioning,
}

/// How the score network's output is turned into the score.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Preconditioning {
    /// GenPose: the heads predict `sigma * score` (minus the unit noise); input `x / sqrt(1 + sigma^2)`.
    #[default]
    Epsilon,
    /// Karras et al. 2022 (EDM): the heads predict `F` of the denoiser
    /// `D = c_skip x + c_out F(c_in x)` with `sigma_data = 0.5`, and `score = (D - x) / sigma^2`;
    /// the loss `|| F - (x0 - c_skip x) / c_out ||^2` has unit scale at every noise level.
    Edm,
}

impl Preconditioning {
    /// True for the default (left out of written configs, so older runs keep their hash).
    pub fn is_epsilon(&self) -> bool {
        *self == Preconditioning::Epsilon
    }
}

/// Training settings of the score model and the baseline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseTrainConfig {
    /// Optimiser steps.
    pub steps: usize,
    /// Observed clouds per step.
    pub batch_size: usize,
    /// Noise draws (t, z) per cloud and step; the condition feature is computed once per cloud.
    pub noise_draws: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// The learning rate is multiplied by `lr_decay` every `lr_decay_every` steps (0: never).
    pub lr_decay_every: usize,
    /// Step decay factor of the learning rate.
    pub lr_decay: f64,
    /// VE SDE: smallest noise level (GenPose 0.01).
    pub sigma_min: f32,
    /// VE SDE: largest noise level (GenPose 50).
    pub sigma_max: f32,
    /// Smallest training time t (GenPose 1e-5).
    pub eps: f32,
    /// Views with fewer observed points are left out of training.
    pub min_points: usize,
    /// A checkpoint is written every this many steps (and at the end).
    pub checkpoint_every: usize,
    /// A loss line is logged every this many steps.
    pub log_every: usize,
    /// Seed of initialisation, batches and noise.
    pub seed: u64,
    /// Compute device.
    pub device: DeviceChoice,
}

/// Probability-flow sampling and the aggregation of hypotheses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PoseSampleConfig {
    /// Hypotheses sampled per cloud (one batch).
    pub hypotheses: usize,
    /// Relative tolerance of the Dormand–Prince RK45 solver (GenPose 1e-5).
    pub rtol: f64,
    /// Absolute tolerance of the solver (GenPose 1e-5).
    pub atol: f64,
    /// The ODE is integrated from t = 1 down to this time.
    pub t_end: f64,
    /// Hypotheses whose rotation is within this angle (degrees) of one another are one mode.
    pub mode_angle_deg: f32,
    /// Most solver steps before the sampler gives up.
    pub max_steps: usize,
}

impl Default for PoseSampleConfig {
    fn default() -> Self {
        Self { hypotheses: 32, rtol: 1e-5, atol: 1e-5, t_end: 1e-3, mode_angle_deg: 15.0, max_steps: 2000 }
    }
}

/// The `[pose]` section of a run config.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseConfig {
    /// Network sizes.
    pub model: PoseModelConfig,
    /// Training settings.
    pub train: PoseTrainConfig,
    /// Sampling settings (optional; not part of the identity hash).
    #[serde(default)]
    pub sample: PoseSampleConfig,
}

impl PoseConfig {
    /// Checks every range; the message names the field at fault.
    pub fn validate(&self) -> Result<(), String> {
        let (m, t, s) = (&self.model, &self.train, &self.sample);
        if m.pointnet_widths.is_empty() || m.pointnet_widths.contains(&0) {
            return Err("pose.model.pointnet_widths must list positive widths".into());
        }
        for (name, v) in [
            ("pose.model.points", m.points),
            ("pose.model.state_hidden", m.state_hidden),
            ("pose.model.head_hidden", m.head_hidden),
            ("pose.model.head_layers", m.head_layers),
            ("pose.train.steps", t.steps),
            ("pose.train.batch_size", t.batch_size),
            ("pose.train.noise_draws", t.noise_draws),
            ("pose.train.checkpoint_every", t.checkpoint_every),
            ("pose.train.log_every", t.log_every),
            ("pose.sample.hypotheses", s.hypotheses),
            ("pose.sample.max_steps", s.max_steps),
        ] {
            if v == 0 {
                return Err(format!("{name} must be at least 1"));
            }
        }
        if m.time_features < 2 || m.time_features % 2 != 0 {
            return Err(format!("pose.model.time_features = {} must be even and at least 2", m.time_features));
        }
        for (name, v) in [
            ("pose.model.time_scale", m.time_scale as f64),
            ("pose.train.lr", t.lr),
            ("pose.train.lr_decay", t.lr_decay),
            ("pose.train.sigma_min", t.sigma_min as f64),
            ("pose.train.eps", t.eps as f64),
            ("pose.sample.rtol", s.rtol),
            ("pose.sample.atol", s.atol),
            ("pose.sample.t_end", s.t_end),
            ("pose.sample.mode_angle_deg", s.mode_angle_deg as f64),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a positive number"));
            }
        }
        if !(t.sigma_max.is_finite() && t.sigma_max > t.sigma_min) {
            return Err(format!(
                "pose.train.sigma_max = {} must be larger than sigma_min = {}",
                t.sigma_max, t.sigma_min
            ));
        }
        if t.eps >= 1.0 || s.t_end >= 1.0 {
            return Err("pose.train.eps and pose.sample.t_end must be below 1".into());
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
