//! `kinediff eval ...`: evaluation of trained models on a dataset's test instances, one file per
//! subcommand:
//!
//! - [`vae`]: the KA-VAE (reconstruction and generation);
//! - [`pose`]: the pose and joint models;
//! - [`latent`]: latent completion with the ground-truth pose;
//! - [`recon`]: end-to-end reconstruction (refinement and occlusion ablations);
//! - [`asdf`]: the A-SDF-style baseline under its protocol;
//! - [`floor`]: the mesher's floor (the ground truth's SDF meshed at our settings);
//! - [`summary`]: every category's committed reports in one table.

pub mod asdf;
pub mod floor;
pub mod latent;
pub mod pose;
pub mod recon;
pub mod summary;
pub mod vae;

use anyhow::Result;
use clap::Subcommand;
use kinediff_model::eval::metrics::Cd;

/// Evaluation commands.
#[derive(Subcommand)]
pub enum EvalCommand {
    /// KA-VAE reconstruction (complete test cloud in, same state out) and generation (decode at
    /// joint states held out from training): CD-w/s/m in both conventions, segmentation
    /// accuracy, joint-head errors, time per shape.
    Vae(vae::VaeArgs),
    /// Pose and joint estimation from single views of test instances: per-part rotation and
    /// translation error, joint state, axis and position errors, time and NFE per cloud, one
    /// row per model (pass --model several times to compare the score model and the baseline).
    Pose(pose::PoseArgs),
    /// Latent completion from partial views with ground-truth pose: CD-w/s/m (both
    /// conventions) by visible-ratio bucket, for the KA-VAE encoder's latent (complete clouds), the
    /// diffusion model (full and strided sampling) and the regression baseline, with times.
    Latent(latent::LatentArgs),
    /// End-to-end reconstruction of test views with a model set (pose, KA-VAE, latent): CD-w/s/m
    /// in the camera frame, per-part rotation and translation, joint state errors, round by
    /// round (refinement ablation) and by visible ratio (occlusion ablation), with stage times.
    Recon(recon::ReconArgs),
    /// The A-SDF-style baseline under A-SDF's protocol (ground-truth pose; the code, and the
    /// joint state or not, fitted at test time) beside our latent diffusion given the same pose:
    /// reconstruction at the view's state and generation at a held-out state (CD-w for A-SDF,
    /// CD-w/s/m for ours), joint-state error and times.
    Asdf(asdf::AsdfArgs),
    /// One table across categories from the reports `models/make.sh` wrote
    /// (`<models>/<category>/eval/{vae,pose,recon}.json`), with the paper's published numbers
    /// beside ours; evaluates nothing.
    Summary(summary::SummaryArgs),
    /// The mesher's floor: the ground truth's own SDF meshed at the config's meshing settings and
    /// compared with the true surface (CD-w/s/m), with the meshes' topology (watertight parts,
    /// open and non-manifold edges, bodies) and the field queries they cost; evaluates no model.
    Floor(floor::FloorArgs),
}

/// Runs an evaluation command.
pub fn run(cmd: EvalCommand) -> Result<()> {
    match cmd {
        EvalCommand::Vae(a) => vae::run(a),
        EvalCommand::Pose(a) => pose::run(a),
        EvalCommand::Latent(a) => latent::run(a),
        EvalCommand::Recon(a) => recon::run(a),
        EvalCommand::Asdf(a) => asdf::run(a),
        EvalCommand::Summary(a) => summary::run(a),
        EvalCommand::Floor(a) => floor::run(a),
    }
}

/// A Chamfer pair as `L1 / L2`, "-" where there is none.
pub fn cd(c: &Option<Cd>) -> String {
    c.map(|c| format!("{:.3} / {:.3}", c.l1, c.l2)).unwrap_or_else(|| "-".into())
}

/// Part-mesh topology as one line: the watertight share and the counts per part.
pub fn topology_line(t: &kinediff_geom::mesh_topology::TopologySummary) -> String {
    format!(
        "{:.0} % watertight; per part {:.1} open edges, {:.1} non-manifold edges, {:.2} bodies",
        t.watertight * 100.0,
        t.open_edges,
        t.non_manifold_edges,
        t.bodies
    )
}

/// A figure with its unit, "-" where there is none.
pub fn opt(v: Option<f64>, unit: &str) -> String {
    v.map(|v| format!("{v:.3} {unit}")).unwrap_or_else(|| "-".into())
}

/// Writes `report` to `path` when given and, with `json`, prints it without its top-level list
/// `records` (the per-item records `--report` keeps). True when it printed the JSON, so the
/// caller prints no text.
pub fn write_or_print_json(report: &impl serde::Serialize, path: Option<&std::path::Path>, json: bool, records: &str) -> anyhow::Result<bool> {
    if let Some(path) = path {
        kinediff_data::files::write_json(path, report)?;
    }
    if json {
        let mut v = serde_json::to_value(report)?;
        if let Some(o) = v.as_object_mut() {
            o.remove(records);
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    }
    Ok(json)
}

/// The JSON report without the per-view records of each entry of `list` (what `--json` prints;
/// `--report` keeps them).
pub fn without_per_view(mut v: serde_json::Value, list: &str) -> serde_json::Value {
    if let Some(items) = v.get_mut(list).and_then(|m| m.as_array_mut()) {
        for item in items {
            if let Some(o) = item.as_object_mut() {
                o.remove("per_view");
            }
        }
    }
    v
}
