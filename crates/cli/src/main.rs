//! `kinediff`: category-level reconstruction, pose estimation and generation of articulated
//! objects from a single depth view (KineDiff3D).

mod data_cmd;
mod demo;
mod progress;
mod train_cmd;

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
    /// Synthetic single-view datasets: generate, inspect, preview.
    #[command(subcommand)]
    Data(data_cmd::DataCommand),
    /// Runs the built-in demonstration (no download, no training).
    Demo(demo::DemoArgs),
    /// Trains the learned models: `train vae` (KA-VAE shape prior).
    #[command(subcommand)]
    Train(train_cmd::TrainCommand),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Data(cmd) => data_cmd::run(cmd),
        Command::Demo(args) => demo::run(args),
        Command::Train(cmd) => train_cmd::run(cmd),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
