//! `kinediff eval recon`: end-to-end reconstruction of a dataset's test views, round by round
//! and by visible ratio.

use super::cd;
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::Args;
use std::path::PathBuf;

/// Arguments of `eval recon`.
#[derive(Args)]
pub struct ReconArgs {
    /// Model set folder (pose/, vae/, latent/); default: the committed models of the dataset's
    /// category.
    #[arg(long)]
    models: Option<PathBuf>,
    /// Dataset folder; its test views are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Refinement rounds, rows 0..=N reported [default: the model set's inference.toml, else 5].
    #[arg(long)]
    rounds: Option<usize>,
    /// Pose modes reconstructed per view, the best fit kept (`kinediff reconstruct --pose-modes`)
    /// [default: the model set's inference.toml, else 2].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pose_modes: Option<u64>,
    /// A further pose mode is kept only where it fits below this share of the densest mode's
    /// objective (`kinediff reconstruct --mode-switch-ratio`).
    #[arg(long, default_value_t = 1.0, value_parser = crate::reconstruct_cmd::parse_mode_switch_ratio)]
    mode_switch_ratio: f32,
    /// Trust region of the refinement in degrees, or `none` (`kinediff reconstruct
    /// --max-rotation-deg`) [default: the model set's inference.toml, else none].
    #[arg(long, value_parser = crate::reconstruct_cmd::parse_max_rotation_deg)]
    max_rotation_deg: Option<crate::reconstruct_cmd::RotationBound>,
    /// Latent sampler (`kinediff reconstruct --sampler`).
    #[arg(long, value_enum, default_value = "strided")]
    sampler: crate::reconstruct_cmd::SamplerArg,
    /// Steps of the strided sampler [default: the model set's inference.toml, else the latent
    /// run's].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    steps: Option<u64>,
    /// Latent samples per completion, their mean decoded [default: the model set's
    /// inference.toml, else the latent run's].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    samples: Option<u64>,
    /// Evaluate at most this many views (spread evenly).
    #[arg(long)]
    views: Option<usize>,
    /// Print the figures as one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every view) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Points sampled on each mesh.
    #[arg(long, default_value_t = 30_000)]
    mesh_samples: usize,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    fit: crate::latent_fit_args::LatentFitArgs,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Runs `kinediff eval recon`.
pub fn run(a: ReconArgs) -> Result<()> {
    use kinediff_recon::eval_recon::{EvalReconOptions, ReconRow, eval_recon};
    let manifest =
        kinediff_data::dataset::Manifest::load(&a.data).with_context(|| format!("reading {}", a.data.display()))?;
    let mut models = crate::reconstruct_cmd::load_models(&manifest.category, a.models.as_deref())?;
    a.mesh.apply(&mut models.vae)?;
    let mut recon = kinediff_recon::ReconConfig::for_models(&models);
    recon.rounds = a.rounds.unwrap_or(recon.rounds);
    recon.seed = a.seed;
    recon.pose_modes = a.pose_modes.map_or(recon.pose_modes, |n| n as usize);
    recon.mode_switch_ratio = a.mode_switch_ratio;
    crate::reconstruct_cmd::apply_sampler(&mut recon, a.sampler, a.steps, a.samples);
    if let Some(crate::reconstruct_cmd::RotationBound(d)) = a.max_rotation_deg {
        recon.refine.max_rotation_deg = d;
    }
    recon.latent_fit = a.fit.over(recon.latent_fit)?;
    let opts = EvalReconOptions { data: a.data.clone(), max_views: a.views, recon, mesh_samples: a.mesh_samples };
    let bar = Bar::new(&format!("reconstructing {} test views", models.category()));
    let report = eval_recon(&models, &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if crate::eval::write_or_print_json(&report, a.report.as_deref(), a.json, "per_view")? {
        return Ok(());
    }
    println!(
        "end-to-end reconstruction, {} {} test views of {} (camera frame; CD x1000, unit sphere, L1 / L2)",
        report.views,
        report.category,
        report.data.display()
    );
    let fit = &report.config.latent_fit;
    if fit.iterations > 0 {
        println!("latent fitted in every round: {} Adam steps, lr {}, pull {}, {} points", fit.iterations, fit.lr, fit.pull, fit.points);
    }
    let line = |r: &ReconRow| {
        println!(
            "  {:<8} {:>3} views  CD-w {}  CD-s {}  CD-m {}  rot {}  trans {}  joint {}{}",
            r.label,
            r.views,
            cd(&r.cd_w),
            cd(&r.cd_s),
            cd(&r.cd_m),
            r.rotation_deg.map(|s| format!("{:.2} deg", s.mean)).unwrap_or_else(|| "-".into()),
            r.translation_m.map(|s| format!("{:.4} m", s.mean)).unwrap_or_else(|| "-".into()),
            match (r.joint_state_deg, r.joint_state_m) {
                (Some(d), Some(m)) => format!("{:.2} deg / {:.4} m", d.mean, m.mean),
                (Some(d), None) => format!("{:.2} deg", d.mean),
                (None, Some(m)) => format!("{:.4} m", m.mean),
                (None, None) => "-".into(),
            },
            if r.empty > 0 { format!("  ({} empty)", r.empty) } else { String::new() }
        )
    };
    println!("refinement rounds:");
    report.by_round.iter().for_each(line);
    let rounds = report.config.rounds;
    println!("visible ratio (after {rounds} round{}):", if rounds == 1 { "" } else { "s" });
    report.by_visibility.iter().for_each(line);
    if report.config.pose_modes > 1 {
        let tried = report.per_view.iter().filter(|v| v.modes.len() > 1).count();
        let kept = report
            .per_view
            .iter()
            .filter(|v| kinediff_recon::kept_mode(&v.modes, rounds, a.mode_switch_ratio) > 0)
            .count();
        println!("pose modes: {tried} of {} views had a further mode to try; {kept} kept one", report.per_view.len());
    }
    let t = &report.times;
    println!(
        "time per view: {:.0} ms (pose {:.0}, latent {:.0}, refinement {:.0}, meshing {:.0})",
        t.total_ms(),
        t.pose_ms,
        t.latent_ms,
        t.refine_ms,
        t.mesh_ms
    );
    println!("part meshes: {}", crate::eval::topology_line(&report.mesh.parts));
    println!(
        "field queries per mesh: {:.0} (a dense 256^3 lattice: {})",
        report.mesh.queries, report.mesh.dense_256_queries
    );
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}
