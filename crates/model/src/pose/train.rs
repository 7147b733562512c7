//! Training of the pose and joint module: the score network by denoising score matching on the
//! VE SDE (GenPose), or the direct-regression baseline, with the run conventions of the KA-VAE
//! trainer (progress bar, JSONL loss log, loss-curve PNG, atomic checkpoints, exact resume).
//!
//! Score matching, per cloud and noise draw: `t ~ U(eps, 1)`, `z ~ N(0, I)`,
//! `x(t) = x(0) + sigma(t) z`, loss `|| sigma(t) s(x(t), t | O) + z ||^2` (the sigma^2-weighted
//! DSM objective), or EDM's `|| F - (x0 - c_skip x(t)) / c_out ||^2` (the same objective under
//! EDM's weighting); several draws share one condition feature. The baseline regresses x(0) with
//! a squared error. Every random draw is a function of (seed, step).

use crate::training::checkpoint::{
    CheckpointHeader, POSE_REGRESSION_KIND, POSE_SCORE_KIND, RunIdentity, config_hash_for,
};
use crate::shape_prior::config::RunConfig;
use crate::training::device::training_device;
use crate::error::{ModelError, Result};
use crate::pose::config::{PoseConfig, Preconditioning};
use crate::pose::data::{PoseBatch, PoseDataset, PoseSelection};
use crate::pose::score_net::{RegressionNet, SIGMA_DATA, ScoreNet};
use crate::pose::state::{ROT_DIM, TRANS_DIM};
use crate::training::run_folder::prepare_run_folder;
use crate::training::train_loop::{LogLine, LoopSpec, LossTerms, run_loop};
use crate::pose::ve_sde::VeSde;
use burn::prelude::*;
use kinediff_data::dataset::derive_seed;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Which estimator a pose run trains.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PoseMethod {
    /// The VE-SDE score network sampled by the probability-flow ODE.
    Score,
    /// The direct-regression baseline (same encoder, no diffusion).
    Regression,
}

impl PoseMethod {
    /// The model kind written in checkpoint headers.
    pub fn kind(self) -> &'static str {
        match self {
            PoseMethod::Score => POSE_SCORE_KIND,
            PoseMethod::Regression => POSE_REGRESSION_KIND,
        }
    }

    /// The method of a checkpoint's model kind.
    pub fn from_kind(kind: &str) -> Option<Self> {
        match kind {
            POSE_SCORE_KIND => Some(PoseMethod::Score),
            POSE_REGRESSION_KIND => Some(PoseMethod::Regression),
            _ => None,
        }
    }
}

/// What `kinediff train pose` asks for.
#[derive(Clone, Debug)]
pub struct PoseTrainOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// Run folder (created; must be empty unless resuming).
    pub out: PathBuf,
    /// The run config (its `[pose]` section is used).
    pub config: RunConfig,
    /// Score model or baseline.
    pub method: PoseMethod,
    /// Continue from the run folder's last checkpoint.
    pub resume: bool,
    /// Draw a progress bar on stderr (a line per checkpoint where stderr is not a terminal).
    pub progress: bool,
    /// Stop after this many steps in total (`None`: `pose.train.steps`).
    pub stop_after: Option<usize>,
}

/// Loss of one step, per block of x.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseTerms {
    /// Mean over every value of x.
    pub total: f32,
    /// Mean over the rotation block.
    pub rotation: f32,
    /// Mean over the translation block.
    pub translation: f32,
    /// Mean over the joint block.
    pub joints: f32,
}

impl LossTerms for PoseTerms {
    fn total(&self) -> f32 {
        self.total
    }
    fn series() -> Vec<(&'static str, fn(&Self) -> f32)> {
        vec![("total", |t| t.total), ("rotation", |t| t.rotation), ("translation", |t| t.translation), ("joints", |t| t.joints)]
    }
    fn message(&self) -> String {
        format!("loss {:.4} rot {:.4} trans {:.4} joints {:.4}", self.total, self.rotation, self.translation, self.joints)
    }
}

/// One line of a pose run's `loss.jsonl`.
pub type PoseLogLine = LogLine<PoseTerms>;

/// What a pose training call did.
#[derive(Clone, Debug)]
pub struct PoseTrainSummary {
    /// Step the session started from.
    pub start_step: usize,
    /// Steps done at the end.
    pub end_step: usize,
    /// Loss of the last step run.
    pub last: PoseTerms,
    /// Median step time (seconds).
    pub median_step_s: f64,
    /// The last checkpoint written (or resumed from).
    pub checkpoint: Option<PathBuf>,
    /// Training views.
    pub n_views: usize,
    /// Training instances.
    pub n_instances: usize,
}

/// The `[pose]` section of a config, or a message naming what is missing.
pub fn pose_section(config: &RunConfig) -> Result<&PoseConfig> {
    config.pose.as_ref().ok_or_else(|| {
        ModelError::config("<config>", "has no [pose.model] / [pose.train] section (see configs/cpu.toml)")
    })
}

/// The identity a pose run's checkpoints must carry.
pub fn pose_identity(data: &PoseDataset, config: &RunConfig, method: PoseMethod) -> RunIdentity {
    RunIdentity {
        category: data.category.clone(),
        n_parts: data.kinematics.n_parts,
        n_joints: data.kinematics.n_joints(),
        scale: data.scale,
        config_hash: Some(config_hash_for(method.kind(), config)),
    }
}

/// Trains (or resumes) a pose score model or baseline. Inputs, the output folder and any
/// checkpoint are checked before anything is written.
pub fn train_pose(opts: &PoseTrainOptions) -> Result<PoseTrainSummary> {
    let cfg = &opts.config;
    cfg.validate().map_err(|what| ModelError::config("<config>", what))?;
    let p = pose_section(cfg)?;
    let data = PoseDataset::load(&opts.data, PoseSelection::Training, p.train.min_points)?;
    let identity = pose_identity(&data, cfg, opts.method);
    let device = training_device(p.train.device)?;
    let resume_from = prepare_run_folder(&opts.out, opts.resume, &identity, opts.method.kind())?;
    let joint_dim = data.layout().joint_dim();
    let t = &p.train;
    let name = match opts.method {
        PoseMethod::Score => "pose score",
        PoseMethod::Regression => "pose regression",
    };
    let spec = LoopSpec {
        out: &opts.out,
        config: cfg,
        kind: opts.method.kind(),
        header: CheckpointHeader::for_run(opts.method.kind(), &data.category, &data.part_names, &data.kinematics, data.scale, cfg),
        steps: t.steps,
        stop_after: opts.stop_after,
        lr: (t.lr, t.lr_decay, t.lr_decay_every),
        checkpoint_every: t.checkpoint_every,
        log_every: t.log_every,
        title: format!("{name} {} ({} views, {} instances)", data.category, data.samples.len(), data.n_instances()),
        progress: opts.progress,
        extra: Vec::new(),
    };
    let batch = |step: usize| data.batch(t.seed, step as u64, t.batch_size, p.model.points);
    let s = match opts.method {
        PoseMethod::Score => {
            let fresh = ScoreNet::new(&p.model, joint_dim, t.seed, &device);
            let sde = VeSde::new(t.sigma_min as f64, t.sigma_max as f64);
            run_loop(spec, resume_from, fresh, |net, step| score_loss(net, &batch(step), p, sde, step, &device))?
        }
        PoseMethod::Regression => {
            let fresh = RegressionNet::new(&p.model, joint_dim, t.seed, &device);
            run_loop(spec, resume_from, fresh, |net, step| regression_loss(net, &batch(step), &device))?
        }
    };
    Ok(PoseTrainSummary {
        start_step: s.start_step,
        end_step: s.end_step,
        last: s.last,
        median_step_s: s.median_step_s,
        checkpoint: s.checkpoint,
        n_views: data.samples.len(),
        n_instances: data.n_instances(),
    })
}


fn upload(b: &PoseBatch, device: &Device) -> (Tensor<3>, Tensor<2>) {
    let cloud = Tensor::<3>::from_data(TensorData::new(b.cloud.clone(), [b.batch, b.points, 3]), device);
    let target = Tensor::<2>::from_data(TensorData::new(b.target.clone(), [b.batch, b.dim]), device);
    (cloud, target)
}

/// Per-block means of a squared-error tensor `[M, dim]`, and the total as the loss.
fn block_terms(err: Tensor<2>, dim: usize) -> (Tensor<1>, PoseTerms) {
    let total = err.clone().mean();
    let parts = Tensor::cat(
        vec![
            total.clone(),
            err.clone().narrow(1, 0, ROT_DIM).mean(),
            err.clone().narrow(1, ROT_DIM, TRANS_DIM).mean(),
            err.narrow(1, ROT_DIM + TRANS_DIM, dim - ROT_DIM - TRANS_DIM).mean(),
        ],
        0,
    )
    .detach();
    let v: Vec<f32> = parts.try_into_vec_as().unwrap_or_else(|_| vec![f32::NAN; 4]);
    let at = |i: usize| v.get(i).copied().unwrap_or(f32::NAN);
    (total, PoseTerms { total: at(0), rotation: at(1), translation: at(2), joints: at(3) })
}

/// Denoising score matching with `noise_draws` draws of (t, z) per cloud.
pub fn score_loss(
    net: &ScoreNet,
    b: &PoseBatch,
    p: &PoseConfig,
    sde: VeSde,
    step: usize,
    device: &Device,
) -> (Tensor<1>, PoseTerms) {
    let (m, d) = (p.train.noise_draws, b.dim);
    let n = b.batch * m;
    let (cloud, x0) = upload(b, device);
    let cond = net.condition(cloud);
    let c = cond.dims()[1];
    let cond = cond.unsqueeze_dim::<3>(1).expand([b.batch, m, c]).reshape([n, c]);
    let x0 = x0.unsqueeze_dim::<3>(1).expand([b.batch, m, d]).reshape([n, d]);
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(p.train.seed, &[0x9055, step as u64]));
    let eps = p.train.eps as f64;
    let t: Vec<f32> = (0..n).map(|_| rng.random_range(eps..1.0) as f32).collect();
    let sigma: Vec<f32> = t.iter().map(|&t| sde.sigma(t as f64) as f32).collect();
    let z: Vec<f32> = (0..n * d).map(|_| rng.sample::<f32, _>(StandardNormal)).collect();
    let t = Tensor::<2>::from_data(TensorData::new(t, [n, 1]), device);
    let sigma = Tensor::<2>::from_data(TensorData::new(sigma, [n, 1]), device);
    let z = Tensor::<2>::from_data(TensorData::new(z, [n, d]), device);
    let xt = x0.clone() + z.clone() * sigma.clone();
    let out = net.raw(cond, xt.clone(), t, sigma.clone());
    let err = match net.preconditioning() {
        Preconditioning::Epsilon => out + z,
        Preconditioning::Edm => {
            let d2 = SIGMA_DATA * SIGMA_DATA;
            let s2 = sigma.clone().powf_scalar(2.0);
            let c_skip = (s2.clone() + d2).recip().mul_scalar(d2);
            let c_out = sigma.mul_scalar(SIGMA_DATA) / (s2 + d2).sqrt();
            out - (x0 - xt * c_skip) / c_out
        }
    };
    block_terms(err.powi_scalar(2), d)
}

/// Squared error of the baseline's direct estimate.
pub fn regression_loss(net: &RegressionNet, b: &PoseBatch, device: &Device) -> (Tensor<1>, PoseTerms) {
    let (cloud, x0) = upload(b, device);
    block_terms((net.forward(cloud) - x0).powi_scalar(2), b.dim)
}
