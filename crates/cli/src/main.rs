//! `kinediff`: category-level reconstruction, pose estimation and generation of articulated
//! objects from a single depth view (KineDiff3D).

mod bench;
mod data_audit_cmd;
mod data_cmd;
mod demo;
mod eval;
mod generate_cmd;
mod latent_fit_args;
mod mesh_args;
mod paper_numbers;
mod progress;
mod reconstruct_canonical_cmd;
mod reconstruct_cmd;
mod train_cmd;
mod twin_args;
mod view_cmd;

use clap::{Parser, Subcommand};

/// KineDiff3D for articulated objects: data generation, training, evaluation, reconstruction.
#[derive(Parser)]
#[command(name = "kinediff", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The benchmark: a suite's datasets from fixed seeds, every model trained (or resumed) and
    /// evaluated, the paper's tables written to docs/bench/<suite>.md and .json.
    Bench(bench::BenchArgs),
    /// Synthetic single-view datasets: generate, inspect, preview.
    #[command(subcommand)]
    Data(data_cmd::DataCommand),
    /// Runs the built-in demonstration (no download, no training).
    Demo(demo::DemoArgs),
    /// Trains the learned models: `train vae` (KA-VAE shape prior), `train pose` (pose and
    /// joint score model or baseline), `train latent` (latent diffusion or baseline).
    #[command(subcommand)]
    Train(train_cmd::TrainCommand),
    /// Evaluates trained models on a dataset's test instances: `eval vae`, `eval pose`,
    /// `eval latent`, `eval recon`.
    #[command(subcommand)]
    Eval(eval::EvalCommand),
    /// Encodes a complete object with a KA-VAE and decodes it at any joint states (meshes per
    /// part, GLB, preview strips), optionally interpolating towards a second object.
    Generate(generate_cmd::GenerateArgs),
    /// Completes a dataset view, canonicalised with its ground-truth pose, into a KA-VAE latent
    /// with the latent model, and writes the decoded part meshes (PLY, GLB) and a preview.
    ReconstructCanonical(reconstruct_canonical_cmd::ReconstructCanonicalArgs),
    /// Reconstructs one camera-frame observation (point cloud or depth image): pose, joints, a
    /// complete part-segmented mesh refined by joint-centric rounds, PLY / GLB / URDF exports and
    /// a preview; `--joints` re-articulates the result.
    Reconstruct(reconstruct_cmd::ReconstructArgs),
    /// Writes OUT/viewer.html for a reconstruction folder OUT: one self-contained page (three.js
    /// inlined, opens from file://) with the parts in their preview colours, the observed points,
    /// the joint axes and a slider per joint that moves its part within the limits.
    View(view_cmd::ViewArgs),
}

fn main() {
    // Rust ignores SIGPIPE, so printing into a closed pipe (`kinediff ... | head`) panicked;
    // the default action ends the process quietly, as other command-line tools do.
    #[cfg(unix)]
    // SAFETY: setting a signal disposition before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Bench(args) => bench::run(args),
        Command::Data(cmd) => data_cmd::run(cmd),
        Command::Demo(args) => demo::run(args),
        Command::Train(cmd) => train_cmd::run(cmd),
        Command::Eval(cmd) => eval::run(cmd),
        Command::Generate(args) => generate_cmd::run(args),
        Command::ReconstructCanonical(args) => reconstruct_canonical_cmd::run(args),
        Command::Reconstruct(args) => reconstruct_cmd::run(args),
        Command::View(args) => view_cmd::run(args),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
