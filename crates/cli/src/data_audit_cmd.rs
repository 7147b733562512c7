//! `kinediff data audit`: the SDF targets of a dataset audited per part.

use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::Args;
use kinediff_model::RunConfig;
use kinediff_model::eval::data_audit::{AuditOptions, audit_dataset};
use std::path::PathBuf;

/// Arguments of `data audit`.
#[derive(Args)]
pub struct AuditArgs {
    /// Dataset folder.
    data: PathBuf,
    /// Run config whose finest meshing cell the walls are compared with (default:
    /// configs/cpu.toml).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Audit at most this many (instance, state) pairs, spread evenly.
    #[arg(long, default_value_t = 24)]
    states: usize,
    /// Near-wall samples sign-checked per part and state.
    #[arg(long, default_value_t = 200)]
    checks: usize,
    /// Surface points per part and state whose wall thickness is measured.
    #[arg(long, default_value_t = 200)]
    thickness_points: usize,
    /// Seed of the subsets.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
}

/// Runs `kinediff data audit`.
pub fn run(a: AuditArgs) -> Result<()> {
    let path = a.config.clone().unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../configs/cpu.toml"));
    let config = RunConfig::load(&path).with_context(|| format!("reading {}", path.display()))?;
    let finest_cell = config.mesh.fine_cell();
    let opts = AuditOptions {
        data: a.data.clone(),
        max_states: Some(a.states),
        near: finest_cell,
        checks: a.checks,
        thickness_points: a.thickness_points,
        finest_cell,
        seed: a.seed,
    };
    let bar = Bar::new("auditing the SDF targets");
    let r = audit_dataset(&opts, &bar).with_context(|| format!("auditing {}", a.data.display()))?;
    drop(bar);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
        return Ok(());
    }
    println!(
        "{} ({} states of {}): {:.1} % of the samples inside the object; finest meshing cell {:.4} units",
        r.category,
        r.states,
        r.data.display(),
        r.inside_share * 100.0,
        r.finest_cell
    );
    println!("{:<16} {:>9} {:>22} {:>12} {:>12} {:>16}", "part", "inside", "sign errors (checked)", "wall p05", "wall median", "under 2 cells");
    for p in &r.parts {
        println!(
            "{:<16} {:>8.1}% {:>13} ({:>6}) {:>12.4} {:>12.4} {:>15.1}%",
            p.name,
            p.inside_share * 100.0,
            p.sign_disagreements,
            p.sign_checked,
            p.thickness_p05,
            p.thickness_median,
            p.thinner_than_two_cells * 100.0
        );
    }
    Ok(())
}
