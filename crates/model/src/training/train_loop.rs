//! The optimisation loop every trainer shares (KA-VAE, pose, latent, A-SDF): Adam with a step-decayed
//! learning rate, a JSONL loss log kept consistent with the resumed checkpoint, a progress bar,
//! periodic atomic checkpoints (with optional extra files) and a loss-curve PNG.
//!
//! Every random draw belongs to the caller's `loss(model, step)`, which must be a function of
//! the step, so that a resumed run continues exactly like an uninterrupted one.

use crate::error::{ModelError, Result};
use crate::eval::metrics::median;
use crate::training::checkpoint::{CheckpointHeader, load_optimizer, load_weights, read_checkpoint_info, write_checkpoint_with};
use crate::training::loss_curve::plot_series;
use crate::training::run_config::RunConfig;
use crate::training::run_folder::{LogStep, read_log, rewrite_log, write_text};
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::prelude::*;
use indicatif::{ProgressBar, ProgressStyle};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Loss terms of one step, as logged.
pub trait LossTerms: Serialize + DeserializeOwned + Clone + Default + std::fmt::Debug {
    /// The optimised total.
    fn total(&self) -> f32;
    /// Named series drawn in the loss curve (the first is the total).
    fn series() -> Vec<(&'static str, fn(&Self) -> f32)>;
    /// A short progress-bar message.
    fn message(&self) -> String;
}

/// One line of a run's `loss.jsonl`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LogLine<T> {
    /// Steps done.
    pub step: usize,
    /// Learning rate of the step.
    pub lr: f64,
    /// Wall time of the step (seconds).
    pub step_s: f64,
    /// The loss terms.
    #[serde(flatten)]
    pub terms: T,
}

impl<T> LogStep for LogLine<T> {
    fn step(&self) -> usize {
        self.step
    }
}

/// What the loop needs to know of a run.
pub struct LoopSpec<'a> {
    /// Run folder.
    pub out: &'a Path,
    /// The run's config; written beside every checkpoint resolved for the header's category.
    pub config: &'a RunConfig,
    /// Model kind (checkpoint headers).
    pub kind: &'a str,
    /// The run's name in progress lines (`train <label>: step ...`).
    pub label: &'a str,
    /// Header of the run's checkpoints (its `step` is set per checkpoint).
    pub header: CheckpointHeader,
    /// Total steps of the config.
    pub steps: usize,
    /// Stop after this many steps (`None`: `steps`).
    pub stop_after: Option<usize>,
    /// Learning rate: `lr * lr_decay^(step / lr_decay_every)`.
    pub lr: (f64, f64, usize),
    /// Checkpoint period.
    pub checkpoint_every: usize,
    /// Log period.
    pub log_every: usize,
    /// Title of the loss curve and the progress bar.
    pub title: String,
    /// Draw a progress bar.
    pub progress: bool,
    /// Extra files of every checkpoint.
    pub extra: Vec<(&'a str, Vec<u8>)>,
}

/// What the loop did.
#[derive(Clone, Debug)]
pub struct LoopSummary<T> {
    /// Step the session started from.
    pub start_step: usize,
    /// Steps done at the end.
    pub end_step: usize,
    /// Terms of the last step run.
    pub last: T,
    /// Median step time (seconds).
    pub median_step_s: f64,
    /// The last checkpoint written (or resumed from).
    pub checkpoint: Option<PathBuf>,
}

/// The learning rate at step `step` (0-based) of a `(lr, decay, every)` schedule.
pub fn step_lr((lr, decay, every): (f64, f64, usize), step: usize) -> f64 {
    match step.checked_div(every) {
        Some(k) => lr * decay.powi(k.min(i32::MAX as usize) as i32),
        None => lr,
    }
}

/// Runs (or resumes from `resume_from`) the optimisation of `fresh` with `loss(model, step)`.
pub fn run_loop<M: Module, T: LossTerms>(
    spec: LoopSpec<'_>,
    resume_from: Option<PathBuf>,
    fresh: M,
    mut loss: impl FnMut(&M, usize) -> (Tensor<1>, T),
) -> Result<LoopSummary<T>> {
    let mut optim: ModuleOptimizer = AdamConfig::new().init();
    let (mut model, start_step, mut checkpoint) = match &resume_from {
        Some(dir) => {
            let info = read_checkpoint_info(dir, &[spec.kind])?;
            optim = load_optimizer(dir, optim)?;
            (load_weights(dir, fresh)?, info.header.step, Some(dir.clone()))
        }
        None => (fresh, 0, None),
    };
    let end_step = spec.stop_after.map_or(spec.steps, |s| s.min(spec.steps)).max(start_step);
    // The category's own [model] and no other category's table, as `train vae` writes it.
    let config = spec.config.for_category(&spec.header.category)?;
    write_text(&spec.out.join("config.toml"), &config.to_toml()?)?;
    let log_path = spec.out.join("loss.jsonl");
    let mut log: Vec<LogLine<T>> = read_log(&log_path, start_step)?;
    rewrite_log(&log_path, &log)?;
    let bar = if spec.progress { ProgressBar::new(spec.steps as u64) } else { ProgressBar::hidden() };
    bar.set_style(
        ProgressStyle::with_template(&format!("train {} [{{bar:30.cyan/blue}}] {{pos}}/{{len}} {{msg}} ({{per_sec}}, eta {{eta}})", spec.label))
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_position(start_step as u64);
    let mut log_file = std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(&log_path)
        .map_err(|e| ModelError::io(&log_path, e))?;
    let mut times = Vec::new();
    let mut last = T::default();
    for step in start_step..end_step {
        let t0 = Instant::now();
        let (l, terms) = loss(&model, step);
        if !terms.total().is_finite() {
            return Err(ModelError::Invalid(format!(
                "the loss became non-finite at step {step} ({terms:?}); lower the learning rate (the last checkpoint is kept)"
            )));
        }
        let grads = GradientsParams::from_grads(l.backward(), &model);
        let lr = step_lr(spec.lr, step);
        model = optim.step(lr, model, grads);
        let done = step + 1;
        let dt = t0.elapsed().as_secs_f64();
        times.push(dt);
        last = terms.clone();
        if done % spec.log_every == 0 || done == end_step {
            let line = LogLine { step: done, lr, step_s: dt, terms: terms.clone() };
            let text = serde_json::to_string(&line).map_err(|e| ModelError::Invalid(e.to_string()))?;
            writeln!(log_file, "{text}").and_then(|_| log_file.flush()).map_err(|e| ModelError::io(&log_path, e))?;
            log.push(line);
        }
        bar.set_message(terms.message());
        bar.set_position(done as u64);
        if done % spec.checkpoint_every == 0 || done == end_step {
            let recent: Vec<f32> = log.iter().rev().take(10).map(|l| l.terms.total()).collect();
            let recent_total = recent.iter().sum::<f32>() / recent.len().max(1) as f32;
            let metrics = serde_json::json!({ "step": done, "last": terms, "recent_total": recent_total, "median_step_s": median(&times) });
            let mut header = spec.header.clone();
            header.step = done;
            checkpoint =
                Some(write_checkpoint_with(spec.out, &header, &config, &metrics, &model, Some(&optim), &spec.extra)?);
            let series: Vec<(&str, Vec<(usize, f32)>)> =
                T::series().into_iter().map(|(n, f)| (n, log.iter().map(|l| (l.step, f(&l.terms))).collect())).collect();
            plot_series(&spec.out.join("loss.png"), &spec.title, &series)?;
            report_checkpoint(&bar, spec.progress, spec.label, (done, spec.steps), median(&times), &terms.message());
        }
    }
    bar.finish_and_clear();
    Ok(LoopSummary { start_step, end_step, last, median_step_s: median(&times), checkpoint })
}

/// Writes one plain line per checkpoint to stderr where progress was asked for but the bar cannot
/// draw (stderr is a log file, not a terminal), so that a long run in the background still
/// says how far it is.
fn report_checkpoint(bar: &ProgressBar, asked: bool, what: &str, (done, steps): (usize, usize), step_s: f64, msg: &str) {
    if asked && bar.is_hidden() {
        let left_s = steps.saturating_sub(done) as f64 * step_s;
        let left = if done >= steps {
            String::new()
        } else if left_s < 90.0 {
            format!(", about {left_s:.0} s left")
        } else {
            format!(", about {:.0} min left", left_s / 60.0)
        };
        eprintln!("train {what}: step {done}/{steps}, {msg}, {step_s:.2} s a step{left}");
    }
}
