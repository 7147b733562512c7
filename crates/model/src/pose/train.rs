//! Training of the pose and joint module: the score network by denoising score matching on the
//! VE SDE ([`crate::pose::loss`]), or the direct-regression baseline
//! ([`crate::baselines::pose_regression`]), in the shared loop of
//! [`crate::training::train_loop`] (progress bar, JSONL loss log, loss-curve PNG, atomic
//! checkpoints, exact resume).

use crate::baselines::pose_regression::{RegressionNet, regression_loss};
use crate::error::{ModelError, Result};
use crate::pose::config::PoseConfig;
use crate::pose::data::{PoseDataset, PoseSelection};
use crate::pose::loss::{PoseTerms, score_loss};
use crate::pose::score_net::ScoreNet;
use crate::pose::ve_sde::VeSde;
use crate::training::checkpoint::{CheckpointHeader, RunIdentity};
use crate::training::device::training_device;
use crate::training::model_kind::{POSE_REGRESSION_KIND, POSE_SCORE_KIND};
use crate::training::run_config::RunConfig;
use crate::training::run_config::config_hash_for;
use crate::training::run_folder::prepare_run_folder;
use crate::training::train_loop::{LogLine, LoopSpec, run_loop};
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
        label: opts.method.kind(),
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
