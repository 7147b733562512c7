//! Training of the latent module (`kinediff train latent`): the Z0-predicting denoiser on DDPM
//! noised KA-VAE latents ([`crate::latent::loss`]), or the one-shot regression baseline
//! ([`crate::baselines::latent_regression`]). Conditions are single views canonicalised with the
//! ground-truth pose plus small pose noise. Run conventions as the other trainers; every
//! checkpoint carries `z_stats.json` (the standardisation) and `vae.json` (which KA-VAE).

use crate::baselines::latent_regression::{LatentRegressionNet, regression_loss};
use crate::error::{ModelError, Result};
use crate::latent::config::{LatentConfig, scale_levels};
use crate::latent::data::{LatentDataset, ZStats};
use crate::latent::loss::{LatentTerms, diffusion_loss};
use crate::latent::model::LatentDiffusionNet;
use crate::pose::data::PoseSelection;
use crate::shape_prior::inference::TrainedVae;
use crate::training::checkpoint::{CheckpointHeader, RunIdentity};
use crate::training::device::training_device;
use crate::training::model_kind::{LATENT_DIFFUSION_KIND, LATENT_REGRESSION_KIND};
use crate::training::run_config::RunConfig;
use crate::training::run_config::config_hash_for;
use crate::training::run_folder::prepare_run_folder;
use crate::training::train_loop::{LogLine, LoopSpec, run_loop};
use kinediff_data::dataset::derive_seed;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Which latent estimator a run trains.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LatentMethod {
    /// The DDPM denoiser (the paper's).
    Diffusion,
    /// The one-shot regression baseline.
    Regression,
}

impl LatentMethod {
    /// The model kind of checkpoint headers.
    pub fn kind(self) -> &'static str {
        match self {
            LatentMethod::Diffusion => LATENT_DIFFUSION_KIND,
            LatentMethod::Regression => LATENT_REGRESSION_KIND,
        }
    }
}

/// The KA-VAE a latent run was trained against (`vae.json` of every checkpoint).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VaeReference {
    /// The KA-VAE checkpoint folder used in training.
    pub checkpoint: PathBuf,
    /// Its config hash.
    pub config_hash: String,
    /// Its training steps.
    pub step: usize,
}

/// What `kinediff train latent` asks for.
#[derive(Clone, Debug)]
pub struct LatentTrainOptions {
    /// The KA-VAE run (or checkpoint) giving the targets.
    pub vae: PathBuf,
    /// Dataset folder.
    pub data: PathBuf,
    /// Run folder.
    pub out: PathBuf,
    /// The run config (its `[latent]` section is used).
    pub config: RunConfig,
    /// Diffusion or baseline.
    pub method: LatentMethod,
    /// Continue from the last checkpoint.
    pub resume: bool,
    /// Draw a progress bar on stderr (a line per checkpoint where stderr is not a terminal).
    pub progress: bool,
    /// Stop after this many steps (`None`: `latent.train.steps`).
    pub stop_after: Option<usize>,
}

/// One line of a latent run's `loss.jsonl`.
pub type LatentLogLine = LogLine<LatentTerms>;

/// What a latent training call did.
#[derive(Clone, Debug)]
pub struct LatentTrainSummary {
    /// Step the session started from.
    pub start_step: usize,
    /// Steps done.
    pub end_step: usize,
    /// Last loss.
    pub last: LatentTerms,
    /// Median step time (seconds).
    pub median_step_s: f64,
    /// Last checkpoint.
    pub checkpoint: Option<PathBuf>,
    /// Training views.
    pub n_views: usize,
    /// Training (instance, state) targets.
    pub n_targets: usize,
}

/// The `[latent]` section of a config, or a message naming what is missing.
pub fn latent_section(config: &RunConfig) -> Result<&LatentConfig> {
    config.latent.as_ref().ok_or_else(|| {
        ModelError::config("<config>", "has no [latent.model] / [latent.train] section (see configs/cpu.toml)")
    })
}

/// Trains (or resumes) a latent model. Inputs, output folder and checkpoint are checked first.
pub fn train_latent(opts: &LatentTrainOptions) -> Result<LatentTrainSummary> {
    opts.config.validate().map_err(|what| ModelError::config("<config>", what))?;
    let vae = TrainedVae::load(&opts.vae)?;
    // The category's `[category.C.latent_train]` applied, as the KA-VAE's own tables are.
    let cfg = &opts.config.for_category(vae.category())?;
    let l = latent_section(cfg)?;
    let data = LatentDataset::load(&opts.data, PoseSelection::Training, l.train.min_points, &vae)?;
    let data = match l.train.scale_augmentation {
        Some(range) => data.with_scales(&opts.data, scale_levels(range), &vae)?,
        None => data,
    };
    let stats = data.stats();
    let kind = opts.method.kind();
    let identity = RunIdentity {
        category: data.views.category.clone(),
        n_parts: data.views.kinematics.n_parts,
        n_joints: data.views.kinematics.n_joints(),
        scale: data.views.scale,
        config_hash: Some(config_hash_for(kind, cfg)),
    };
    let device = training_device(l.train.device)?;
    let resume_from = prepare_run_folder(&opts.out, opts.resume, &identity, kind)?;
    let vae_ref = VaeReference {
        checkpoint: vae.info.dir.clone(),
        config_hash: vae.info.header.config_hash.clone(),
        step: vae.info.header.step,
    };
    let t = &l.train;
    let spec = LoopSpec {
        out: &opts.out,
        config: cfg,
        kind,
        label: kind,
        header: CheckpointHeader::for_run(kind, &data.views.category, &data.views.part_names, &data.views.kinematics, data.views.scale, cfg),
        steps: t.steps,
        stop_after: opts.stop_after,
        lr: (t.lr, t.lr_decay, t.lr_decay_every),
        checkpoint_every: t.checkpoint_every,
        log_every: t.log_every,
        title: format!("latent {} {} ({} views, {} targets)", opts.method.kind(), data.views.category, data.views.samples.len(), data.targets.len()),
        progress: opts.progress,
        extra: vec![("z_stats.json", json_bytes(&stats)?), ("vae.json", json_bytes(&vae_ref)?)],
    };
    let d = vae.latent_dim();
    let batch = |step: usize| data.batch(t.seed, step as u64, t.batch_size, l.model.points, (t.pose_noise_deg, t.pose_noise_m), &stats);
    let s = match opts.method {
        LatentMethod::Diffusion => {
            let fresh = LatentDiffusionNet::new(&l.model, d, t.seed, &device);
            let ddpm = l.schedule();
            run_loop(spec, resume_from, fresh, |net, step| {
                diffusion_loss(net, &batch(step), &ddpm, d, derive_seed(t.seed, &[0x1A8, step as u64]), &device)
            })?
        }
        LatentMethod::Regression => {
            let fresh = LatentRegressionNet::new(&l.model, d, t.seed, &device);
            run_loop(spec, resume_from, fresh, |net, step| regression_loss(net, &batch(step), d, &device))?
        }
    };
    Ok(LatentTrainSummary {
        start_step: s.start_step,
        end_step: s.end_step,
        last: s.last,
        median_step_s: s.median_step_s,
        checkpoint: s.checkpoint,
        n_views: data.views.samples.len(),
        n_targets: data.targets.len(),
    })
}

/// JSON bytes of a serialisable value.
fn json_bytes<T: Serialize>(v: &T) -> Result<Vec<u8>> {
    serde_json::to_vec_pretty(v).map_err(|e| ModelError::Invalid(e.to_string()))
}

/// Reads a checkpoint's `z_stats.json`, refusing a mean and a deviation of other lengths, an
/// empty one, or a value that is not finite (a deviation must be positive).
pub fn read_stats(dir: &std::path::Path) -> Result<ZStats> {
    let path = dir.join("z_stats.json");
    let s: ZStats = kinediff_data::files::read_json(&path)?;
    if s.mean.is_empty() || s.mean.len() != s.std.len() {
        return Err(ModelError::inconsistent(&path, "std", format!("has {} values, 'mean' {}", s.std.len(), s.mean.len())));
    }
    if let Some(i) = s.mean.iter().position(|v| !v.is_finite()) {
        return Err(ModelError::inconsistent(&path, "mean", format!("value {i} is {}", s.mean[i])));
    }
    if let Some(i) = s.std.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(ModelError::inconsistent(&path, "std", format!("value {i} is {}, not a positive deviation", s.std[i])));
    }
    Ok(s)
}

/// Reads a checkpoint's `vae.json`.
pub fn read_vae_reference(dir: &std::path::Path) -> Result<VaeReference> {
    kinediff_data::files::read_json(&dir.join("vae.json")).map_err(ModelError::from)
}
