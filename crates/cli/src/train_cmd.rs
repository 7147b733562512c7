//! `kinediff train ...`: training of the learned models (the KA-VAE shape prior, the pose and
//! joint score model and its regression baseline, the latent model and its baseline, and the
//! A-SDF-style auto-decoder baseline).

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use kinediff_model::baselines::asdf::train::{AsdfTrainOptions, train_asdf};
use kinediff_model::latent::train::{LatentMethod, LatentTrainOptions, train_latent};
use kinediff_model::pose::train::{PoseMethod, PoseTrainOptions, train_pose};
use kinediff_model::{RunConfig, TrainOptions, train_vae};
use std::path::PathBuf;

/// Training commands.
#[derive(Subcommand)]
pub enum TrainCommand {
    /// Trains the KA-VAE shape prior of one category on a dataset folder.
    Vae(VaeArgs),
    /// Trains the pose and joint estimator of one category on a dataset folder's single views:
    /// the VE-SDE score model (default) or the direct-regression baseline.
    Pose(PoseArgs),
    /// Trains the latent diffusion model of one category (or its regression baseline): it
    /// completes the KA-VAE latent from a partial view canonicalised with its pose.
    Latent(LatentArgs),
    /// Trains the A-SDF-style baseline of one category: an auto-decoder SDF network of a shape
    /// code and the joint states, with one code per training instance (no encoder, no parts).
    Asdf(AsdfArgs),
}

/// Arguments of `train asdf`.
#[derive(Args)]
pub struct AsdfArgs {
    /// Dataset folder (the KA-VAE's: its SDF samples are used).
    #[arg(long)]
    data: PathBuf,
    /// Run config (TOML) with an [asdf] section, e.g. configs/cpu.toml.
    #[arg(long, default_value = "configs/cpu.toml")]
    config: PathBuf,
    /// Run folder: config, loss log and curve, checkpoints.
    #[arg(long)]
    out: PathBuf,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    resume: bool,
}

/// Which latent estimator to train.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum LatentMethodArg {
    /// The Z0-predicting DDPM denoiser (the paper's).
    Diffusion,
    /// One-shot regression with the same PointNet++ encoder (the baseline).
    Regression,
}

/// Arguments of `train latent`.
#[derive(Args)]
pub struct LatentArgs {
    /// The trained KA-VAE run whose latents are the targets.
    #[arg(long)]
    vae: PathBuf,
    /// Dataset folder with the KA-VAE's instances (its single views and surfaces are used).
    #[arg(long)]
    data: PathBuf,
    /// Run config (TOML) with a [latent] section, e.g. configs/cpu.toml.
    #[arg(long, default_value = "configs/cpu.toml")]
    config: PathBuf,
    /// Run folder.
    #[arg(long)]
    out: PathBuf,
    /// Estimator to train.
    #[arg(long, value_enum, default_value = "diffusion")]
    method: LatentMethodArg,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    resume: bool,
}

/// Which pose estimator to train.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MethodArg {
    /// VE-SDE score network, sampled by the probability-flow ODE (GenPose-style).
    Score,
    /// Direct regression with the same encoder (the baseline).
    Regression,
}

/// Arguments of `train pose`.
#[derive(Args)]
pub struct PoseArgs {
    /// Dataset folder (written by `kinediff data generate`; its single views are used).
    #[arg(long)]
    data: PathBuf,
    /// Run config (TOML) with a [pose] section, e.g. configs/cpu.toml.
    #[arg(long, default_value = "configs/cpu.toml")]
    config: PathBuf,
    /// Run folder: config, loss log and curve, checkpoints.
    #[arg(long)]
    out: PathBuf,
    /// Estimator to train.
    #[arg(long, value_enum, default_value = "score")]
    method: MethodArg,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    resume: bool,
}

/// Arguments of `train vae`.
#[derive(Args)]
pub struct VaeArgs {
    /// Dataset folder (written by `kinediff data generate`).
    #[arg(long)]
    data: PathBuf,
    /// Run config (TOML), e.g. configs/cpu.toml.
    #[arg(long, default_value = "configs/cpu.toml")]
    config: PathBuf,
    /// Run folder: config, loss log and curve, checkpoints.
    #[arg(long)]
    out: PathBuf,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    resume: bool,
}

/// Runs a training command.
pub fn run(cmd: TrainCommand) -> Result<()> {
    match cmd {
        TrainCommand::Vae(a) => {
            let config = RunConfig::load(&a.config)?;
            let opts = TrainOptions {
                data: a.data.clone(),
                out: a.out.clone(),
                config,
                resume: a.resume,
                progress: true,
                stop_after: None,
            };
            let s = train_vae(&opts).with_context(|| format!("training the KA-VAE on {}", a.data.display()))?;
            if already_trained(s.start_step, s.end_step, s.checkpoint.as_deref(), &a.out) {
                return Ok(());
            }
            println!(
                "trained KA-VAE steps {}..{} on {} instances / {} states: loss {:.5} (sdf {:.5}, seg {:.4}, joint state {:.4}, joint params {:.4}, kl {:.3}, mu std {:.3}); median step {:.1} ms",
                s.start_step,
                s.end_step,
                s.n_instances,
                s.n_states,
                s.last.total,
                s.last.sdf,
                s.last.seg,
                s.last.joint_state,
                s.last.joint_params,
                s.last.kl,
                s.last.mu_std,
                s.median_step_s * 1e3
            );
            print_outputs(s.checkpoint.as_deref(), &a.out);
            Ok(())
        }
        TrainCommand::Pose(a) => {
            let config = RunConfig::load(&a.config)?;
            let method = match a.method {
                MethodArg::Score => PoseMethod::Score,
                MethodArg::Regression => PoseMethod::Regression,
            };
            let opts = PoseTrainOptions {
                data: a.data.clone(),
                out: a.out.clone(),
                config,
                method,
                resume: a.resume,
                progress: true,
                stop_after: None,
            };
            let s = train_pose(&opts).with_context(|| format!("training the pose model on {}", a.data.display()))?;
            if already_trained(s.start_step, s.end_step, s.checkpoint.as_deref(), &a.out) {
                return Ok(());
            }
            println!(
                "trained pose {} steps {}..{} on {} views of {} instances: loss {:.5} (rotation {:.5}, translation {:.5}, joints {:.5}); median step {:.1} ms",
                method.kind(),
                s.start_step,
                s.end_step,
                s.n_views,
                s.n_instances,
                s.last.total,
                s.last.rotation,
                s.last.translation,
                s.last.joints,
                s.median_step_s * 1e3
            );
            print_outputs(s.checkpoint.as_deref(), &a.out);
            Ok(())
        }
        TrainCommand::Latent(a) => {
            let config = RunConfig::load(&a.config)?;
            let method = match a.method {
                LatentMethodArg::Diffusion => LatentMethod::Diffusion,
                LatentMethodArg::Regression => LatentMethod::Regression,
            };
            let opts = LatentTrainOptions {
                vae: a.vae.clone(),
                data: a.data.clone(),
                out: a.out.clone(),
                config,
                method,
                resume: a.resume,
                progress: true,
                stop_after: None,
            };
            let s = train_latent(&opts).with_context(|| format!("training the latent model on {}", a.data.display()))?;
            if already_trained(s.start_step, s.end_step, s.checkpoint.as_deref(), &a.out) {
                return Ok(());
            }
            println!(
                "trained {} steps {}..{} on {} views of {} (instance, state) targets: loss {:.5}; median step {:.1} ms",
                method.kind(),
                s.start_step,
                s.end_step,
                s.n_views,
                s.n_targets,
                s.last.total,
                s.median_step_s * 1e3
            );
            print_outputs(s.checkpoint.as_deref(), &a.out);
            Ok(())
        }
        TrainCommand::Asdf(a) => {
            let config = RunConfig::load(&a.config)?;
            let opts = AsdfTrainOptions {
                data: a.data.clone(),
                out: a.out.clone(),
                config,
                resume: a.resume,
                progress: true,
                stop_after: None,
            };
            let s = train_asdf(&opts).with_context(|| format!("training the A-SDF baseline on {}", a.data.display()))?;
            if already_trained(s.start_step, s.end_step, s.checkpoint.as_deref(), &a.out) {
                return Ok(());
            }
            println!(
                "trained asdf steps {}..{} on {} instances / {} states: loss {:.5} (sdf {:.5}, code {:.4}); median step {:.1} ms",
                s.start_step,
                s.end_step,
                s.n_instances,
                s.n_states,
                s.last.total,
                s.last.sdf,
                s.last.code,
                s.median_step_s * 1e3
            );
            print_outputs(s.checkpoint.as_deref(), &a.out);
            Ok(())
        }
    }
}

/// Says so (with the outputs) when a resumed run had nothing left to train.
fn already_trained(start: usize, end: usize, checkpoint: Option<&std::path::Path>, out: &std::path::Path) -> bool {
    if start != end {
        return false;
    }
    println!("already trained: {} has a checkpoint at step {end} (nothing to do)", out.display());
    print_outputs(checkpoint, out);
    true
}

/// Where a training run left its last checkpoint and its loss log.
fn print_outputs(checkpoint: Option<&std::path::Path>, out: &std::path::Path) {
    if let Some(c) = checkpoint {
        println!("checkpoint: {}", c.display());
    }
    println!("loss log: {}", out.join("loss.jsonl").display());
}
