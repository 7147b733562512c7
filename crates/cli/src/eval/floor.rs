//! `kinediff eval floor`: the mesher's floor, the ground truth's own SDF meshed at the run
//! config's meshing settings and compared with the true surface.

use super::cd;
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::Args;
use kinediff_data::dataset::Split;
use kinediff_model::RunConfig;
use kinediff_model::eval::floor::{FloorOptions, eval_floor};
use std::path::PathBuf;

/// Arguments of `eval floor`.
#[derive(Args)]
pub struct FloorArgs {
    /// Dataset folder; the ground truth of its test instances is meshed.
    #[arg(long)]
    data: PathBuf,
    /// Run config whose `[mesh]` section is measured (default: configs/cpu.toml).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Mesh at most this many instances.
    #[arg(long)]
    instances: Option<usize>,
    /// Mesh the train instances instead of the test ones.
    #[arg(long)]
    train_split: bool,
    /// Points sampled on each mesh.
    #[arg(long, default_value_t = 30_000)]
    samples: usize,
    /// Seed of the mesh sampling.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Offset every surface outward by this many finest cells before meshing (the SDF becomes
    /// `min(s, |s| - tau)`, so no shell is thinner than twice that), as a KA-VAE trained on
    /// thickened targets would decode them.
    #[arg(long, default_value_t = 0.0)]
    thicken_cells: f32,
    /// Print the figures as one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every shape) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Runs `kinediff eval floor`.
pub fn run(a: FloorArgs) -> Result<()> {
    let path =
        a.config.clone().unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../configs/cpu.toml"));
    let config = RunConfig::load(&path).with_context(|| format!("reading {}", path.display()))?;
    let mesh = a.mesh.over(&config.mesh);
    let finest_cell = mesh.fine_cell();
    let opts = FloorOptions {
        thicken: a.thicken_cells * finest_cell,
        data: a.data.clone(),
        split: if a.train_split { Split::Train } else { Split::Test },
        max_instances: a.instances,
        mesh,
        samples: a.samples,
        seed: a.seed,
    };
    let bar = Bar::new("meshing the ground truth");
    let report =
        eval_floor(&opts, &bar).with_context(|| format!("meshing the ground truth of {}", a.data.display()))?;
    drop(bar);
    if crate::eval::write_or_print_json(&report, a.report.as_deref(), a.json, "shapes")? {
        return Ok(());
    }
    let s = &report.summary;
    println!(
        "mesher floor, {} {} shapes of {} (mesh {}^3 coarse to fine, fine cell {:.4} units; CD x1000, unit sphere, L1 / L2)",
        s.shapes,
        report.category,
        report.data.display(),
        report.mesh_nodes,
        report.finest_cell
    );
    println!("  CD-w {}  CD-s {}  CD-m {}", cd(&s.cd_w), cd(&s.cd_s), cd(&s.cd_m));
    println!("  part meshes: {}", crate::eval::topology_line(&s.parts));
    println!(
        "  field queries per shape {:.0} (a dense 256^3 lattice: {}), {:.0} ms a shape",
        s.part_evaluations, report.dense_256_evaluations, s.mesh_ms
    );
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}
