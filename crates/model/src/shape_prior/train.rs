//! Training of the KA-VAE (`kinediff train vae`): cross-articulation batches and the loss of
//! [`crate::shape_prior::loss`] in the shared loop of [`crate::training::train_loop`] (Adam, a
//! JSONL loss log of every term, a loss-curve PNG, periodic atomic checkpoints, exact resume).
//!
//! A run folder holds `config.toml` (the resolved config), `loss.jsonl` (one line per logged
//! step), `loss.png` and `checkpoints/step_NNNNNNNN/` (see [`crate::training::checkpoint`]). Every random
//! draw (initialisation, batches, reparameterisation noise) is a function of the config's seed
//! and the step, and the optimiser state is saved, so a resumed run continues exactly as an
//! uninterrupted one would (same machine and backend).

use crate::error::{ModelError, Result};
use crate::shape_prior::data::{Selection, VaeDataset};
use crate::shape_prior::ka_vae::KaVae;
use crate::shape_prior::loss::{LossSettings, VaeTerms, ka_vae_loss};
use crate::training::checkpoint::{CheckpointHeader, RunIdentity};
use crate::training::device::training_device;
use crate::training::model_kind::KA_VAE_KIND;
use crate::training::run_config::RunConfig;
use crate::training::run_folder::prepare_run_folder;
use crate::training::train_loop::{LogLine, LoopSpec, run_loop};
use burn::prelude::*;
use kinediff_data::dataset::derive_seed;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::path::PathBuf;

/// What `kinediff train vae` asks for.
#[derive(Clone, Debug)]
pub struct TrainOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// Run folder (created; must be empty unless resuming).
    pub out: PathBuf,
    /// The run config.
    pub config: RunConfig,
    /// Continue from the run folder's last checkpoint.
    pub resume: bool,
    /// Draw a progress bar on stderr (a line per checkpoint where stderr is not a terminal).
    pub progress: bool,
    /// Stop after this many steps in total (as if killed right after that step's checkpoint
    /// point; for tests and time-boxed runs). `None`: run `train.steps`.
    pub stop_after: Option<usize>,
}

/// One line of a KA-VAE run's `loss.jsonl`.
pub type VaeLogLine = LogLine<VaeTerms>;

/// What a training call did.
#[derive(Clone, Debug)]
pub struct TrainSummary {
    /// Step the session started from (0, or the resumed checkpoint's).
    pub start_step: usize,
    /// Steps done at the end.
    pub end_step: usize,
    /// Loss terms of the last step run (default when no step ran).
    pub last: VaeTerms,
    /// Median step time of this session (seconds; 0 when no step ran).
    pub median_step_s: f64,
    /// The last checkpoint written (or resumed from).
    pub checkpoint: Option<PathBuf>,
    /// Pairs and instances used.
    pub n_instances: usize,
    /// (instance, state) pairs used.
    pub n_states: usize,
}

/// The identity a run's checkpoints must carry.
pub fn run_identity(data: &VaeDataset, config: &RunConfig) -> RunIdentity {
    RunIdentity {
        category: data.category.clone(),
        n_parts: data.kinematics.n_parts,
        n_joints: data.kinematics.n_joints(),
        scale: data.scale,
        config_hash: Some(config.identity_hash()),
    }
}

/// Reparameterisation noise of step `step`, `[batch, latent]`, from the run seed.
pub fn step_noise(seed: u64, step: usize, batch: usize, latent: usize, device: &Device) -> Tensor<2> {
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0xE95, step as u64]));
    let v: Vec<f32> = (0..batch * latent).map(|_| StandardNormal.sample(&mut rng)).collect();
    Tensor::from_data(TensorData::new(v, [batch, latent]), device)
}

/// Trains (or resumes) a KA-VAE. Inputs, the output folder and any checkpoint are checked
/// before anything is written.
pub fn train_vae(opts: &TrainOptions) -> Result<TrainSummary> {
    opts.config.validate().map_err(|what| ModelError::config("<config>", what))?;
    let mut data = VaeDataset::load(&opts.data, Selection::Training)?;
    let cfg = &opts.config.for_category(&data.category)?;
    data.scale_augmentation = cfg.train.scale_augmentation;
    let identity = run_identity(&data, cfg);
    let device = training_device(cfg.train.device)?;
    let resume_from = prepare_run_folder(&opts.out, opts.resume, &identity, KA_VAE_KIND)?;
    let t = &cfg.train;
    let spec = LoopSpec {
        out: &opts.out,
        config: cfg,
        kind: KA_VAE_KIND,
        label: "vae",
        header: CheckpointHeader::for_run(
            KA_VAE_KIND,
            &data.category,
            &data.part_names,
            &data.kinematics,
            data.scale,
            cfg,
        ),
        steps: t.steps,
        stop_after: opts.stop_after,
        lr: (t.lr, t.lr_decay, t.lr_decay_every),
        checkpoint_every: t.checkpoint_every,
        log_every: t.log_every,
        title: format!("KA-VAE {} ({} instances, {} states)", data.category, data.n_instances(), data.n_states()),
        progress: opts.progress,
        extra: Vec::new(),
    };
    let settings = LossSettings::from(t);
    let fresh = KaVae::new(&cfg.model, &data.kinematics, t.seed, &device);
    let s = run_loop(spec, resume_from, fresh, |model: &KaVae, step| {
        let batch =
            data.batch(t.seed, step as u64, t.batch_size, t.points_per_cloud, t.queries_per_shape).to_tensors(&device);
        let eps = step_noise(t.seed, step, t.batch_size, cfg.model.latent_dim, &device);
        let out = model.forward(
            batch.cloud.clone(),
            batch.state_norm.clone(),
            batch.query.clone(),
            &batch.params,
            Some(eps),
            Some(batch.size.clone()),
        );
        ka_vae_loss(&out, &batch, &settings, step)
    })?;
    Ok(TrainSummary {
        start_step: s.start_step,
        end_step: s.end_step,
        last: s.last,
        median_step_s: s.median_step_s,
        checkpoint: s.checkpoint,
        n_instances: data.n_instances(),
        n_states: data.n_states(),
    })
}
