//! The KA-VAE training loop: cross-articulation batches, Adam, a JSONL loss log of every term,
//! a loss-curve PNG, periodic atomic checkpoints and exact resumption.
//!
//! A run folder holds `config.toml` (the resolved config), `loss.jsonl` (one line per logged
//! step), `loss.png` and `checkpoints/step_NNNNNNNN/` (see [`crate::training::checkpoint`]). Every random
//! draw (initialisation, batches, reparameterisation noise) is a function of the config's seed
//! and the step, and the optimiser state is saved, so a resumed run continues exactly as an
//! uninterrupted one would (same machine and backend).

use crate::training::checkpoint::{
    CHECKPOINT_FORMAT, CheckpointHeader, KA_VAE_KIND, RunIdentity, load_model, load_optimizer, write_checkpoint,
};
use crate::shape_prior::config::RunConfig;
use crate::training::device::training_device;
use crate::error::{ModelError, Result};
use crate::shape_prior::ka_vae::KaVae;
use crate::shape_prior::loss::{LossSettings, LossTerms, ka_vae_loss};
use crate::training::loss_curve::plot_loss_curve;
use crate::training::run_folder::{LogStep, median, prepare_run_folder, read_log, rewrite_log, write_text};
use crate::training::train_loop::report_checkpoint;
use crate::shape_prior::data::{Selection, VaeDataset};
use burn::optim::{AdamConfig, GradientsParams};
use burn::prelude::*;
use indicatif::{ProgressBar, ProgressStyle};
use kinediff_data::dataset::derive_seed;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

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

/// One line of `loss.jsonl`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LogLine {
    /// Steps done.
    pub step: usize,
    /// Learning rate of the step.
    pub lr: f64,
    /// Wall time of the step (seconds, batch building included).
    pub step_s: f64,
    /// The loss terms.
    #[serde(flatten)]
    pub terms: LossTerms,
}

impl LogStep for LogLine {
    fn step(&self) -> usize {
        self.step
    }
}

/// Metrics written beside each checkpoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CheckpointMetrics {
    /// Steps done.
    pub step: usize,
    /// Loss terms of the last step.
    pub last: LossTerms,
    /// Mean of the logged total loss over the last (up to) 10 log lines.
    pub recent_total: f32,
    /// Median step time of this session (seconds).
    pub median_step_s: f64,
}

/// What a training call did.
#[derive(Clone, Debug)]
pub struct TrainSummary {
    /// Step the session started from (0, or the resumed checkpoint's).
    pub start_step: usize,
    /// Steps done at the end.
    pub end_step: usize,
    /// Loss terms of the last step run (default when no step ran).
    pub last: LossTerms,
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

/// The learning rate at step `step` (0-based): `lr * lr_decay^(step / lr_decay_every)`.
pub fn lr_at(config: &RunConfig, step: usize) -> f64 {
    let t = &config.train;
    match step.checked_div(t.lr_decay_every) {
        Some(k) => t.lr * t.lr_decay.powi(k.min(i32::MAX as usize) as i32),
        None => t.lr,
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
    let data = VaeDataset::load(&opts.data, Selection::Training)?;
    let cfg = &opts.config.for_category(&data.category)?;
    let identity = run_identity(&data, cfg);
    let device = training_device(cfg.train.device)?;
    let resume_from = prepare_run_folder(&opts.out, opts.resume, &identity, KA_VAE_KIND)?;

    let mut optim = AdamConfig::new().init();
    let (mut model, start_step, mut checkpoint) = match &resume_from {
        Some(dir) => {
            let (model, info) = load_model(dir, Some(&identity), &device)?;
            optim = load_optimizer(dir, optim)?;
            (model, info.header.step, Some(dir.clone()))
        }
        None => (KaVae::new(&cfg.model, &data.kinematics, cfg.train.seed, &device), 0, None),
    };
    let end_step = opts.stop_after.map_or(cfg.train.steps, |s| s.min(cfg.train.steps)).max(start_step);
    write_text(&opts.out.join("config.toml"), &cfg.to_toml()?)?;
    let log_path = opts.out.join("loss.jsonl");
    let mut log: Vec<LogLine> = read_log(&log_path, start_step)?;
    rewrite_log(&log_path, &log)?;

    let header = |step: usize| CheckpointHeader {
        format_version: CHECKPOINT_FORMAT,
        model: KA_VAE_KIND.into(),
        generator: format!("kinediff-model {}", env!("CARGO_PKG_VERSION")),
        category: data.category.clone(),
        part_names: data.part_names.clone(),
        n_parts: data.kinematics.n_parts,
        n_joints: data.kinematics.n_joints(),
        scale: data.scale,
        kinematics: data.kinematics.clone(),
        config_hash: cfg.identity_hash(),
        step,
    };
    let settings = LossSettings::from(&cfg.train);
    let t = &cfg.train;
    let bar = if opts.progress { ProgressBar::new(t.steps as u64) } else { ProgressBar::hidden() };
    bar.set_style(
        ProgressStyle::with_template("train vae [{bar:30.cyan/blue}] {pos}/{len} {msg} ({per_sec}, eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_position(start_step as u64);
    let title = format!("KA-VAE {} ({} instances, {} states)", data.category, data.n_instances(), data.n_states());
    let mut times = Vec::new();
    let mut last = LossTerms::default();
    let mut log_file = std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(&log_path)
        .map_err(|e| ModelError::io(&log_path, e))?;
    for step in start_step..end_step {
        let t0 = Instant::now();
        let batch =
            data.batch(t.seed, step as u64, t.batch_size, t.points_per_cloud, t.queries_per_shape).to_tensors(&device);
        let eps = step_noise(t.seed, step, t.batch_size, cfg.model.latent_dim, &device);
        let out =
            model.forward(batch.cloud.clone(), batch.state_norm.clone(), batch.query.clone(), &batch.params, Some(eps));
        let (loss, terms) = ka_vae_loss(&out, &batch, &settings, step);
        if !terms.total.is_finite() {
            return Err(ModelError::Invalid(format!(
                "the loss became non-finite at step {step} ({terms:?}); lower train.lr (the last checkpoint is kept)"
            )));
        }
        let grads = GradientsParams::from_grads(loss.backward(), &model);
        let lr = lr_at(cfg, step);
        model = optim.step(lr, model, grads);
        let done = step + 1;
        let dt = t0.elapsed().as_secs_f64();
        times.push(dt);
        last = terms;
        if done % t.log_every == 0 || done == end_step {
            let line = LogLine { step: done, lr, step_s: dt, terms };
            let text = serde_json::to_string(&line).map_err(|e| ModelError::Invalid(e.to_string()))?;
            writeln!(log_file, "{text}").and_then(|_| log_file.flush()).map_err(|e| ModelError::io(&log_path, e))?;
            log.push(line);
        }
        let msg = format!("loss {:.4} sdf {:.4} kl {:.2}", terms.total, terms.sdf, terms.kl);
        bar.set_message(msg.clone());
        bar.set_position(done as u64);
        if done % t.checkpoint_every == 0 || done == end_step {
            let recent: Vec<f32> = log.iter().rev().take(10).map(|l| l.terms.total).collect();
            let metrics = CheckpointMetrics {
                step: done,
                last: terms,
                recent_total: recent.iter().sum::<f32>() / recent.len().max(1) as f32,
                median_step_s: median(&times),
            };
            checkpoint = Some(write_checkpoint(&opts.out, &header(done), cfg, &metrics, &model, Some(&optim))?);
            let curve: Vec<(usize, LossTerms)> = log.iter().map(|l| (l.step, l.terms)).collect();
            plot_loss_curve(&opts.out.join("loss.png"), &title, &curve)?;
            report_checkpoint(&bar, opts.progress, "vae", (done, t.steps), median(&times), &msg);
        }
    }
    bar.finish_and_clear();
    Ok(TrainSummary {
        start_step,
        end_step,
        last,
        median_step_s: median(&times),
        checkpoint,
        n_instances: data.n_instances(),
        n_states: data.n_states(),
    })
}
