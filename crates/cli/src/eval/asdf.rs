//! `kinediff eval asdf`: the A-SDF-style baseline under A-SDF's protocol, beside ours.

use super::{cd, opt, without_per_view};
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::Args;
use kinediff_model::TrainedVae;
use kinediff_model::baselines::asdf::eval::{EvalAsdfOptions, Ours, eval_asdf};
use kinediff_model::baselines::asdf::inference::TrainedAsdf;
use kinediff_model::latent::inference::{Sampler, TrainedLatent};
use std::path::PathBuf;

/// Arguments of `eval asdf`.
#[derive(Args)]
pub struct AsdfArgs {
    /// The A-SDF run (`kinediff train asdf`).
    #[arg(long)]
    model: PathBuf,
    /// Model set folder (vae/, latent/) of ours for the comparison rows; default: the committed
    /// models of the category, when they exist (`--no-ours` leaves ours out).
    #[arg(long)]
    models: Option<PathBuf>,
    /// Only the A-SDF rows.
    #[arg(long)]
    no_ours: bool,
    /// Dataset folder (the KA-VAE's, with held-out states); its test views are evaluated.
    #[arg(long)]
    data: PathBuf,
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
}

/// Runs `kinediff eval asdf`.
pub fn run(a: AsdfArgs) -> Result<()> {
    let asdf = TrainedAsdf::load(&a.model).with_context(|| format!("loading the A-SDF model {}", a.model.display()))?;
    let ours_dir = match (&a.models, a.no_ours) {
        (_, true) => None,
        (Some(d), false) => Some(d.clone()),
        (None, false) => Some(kinediff_recon::model_set::default_models_dir(asdf.category())).filter(|d| d.join("vae").exists()),
    };
    let loaded = match &ours_dir {
        Some(d) => Some((
            TrainedVae::load(&d.join("vae")).with_context(|| format!("loading the KA-VAE {}", d.join("vae").display()))?,
            TrainedLatent::load(&d.join("latent")).with_context(|| format!("loading the latent model {}", d.join("latent").display()))?,
        )),
        None => None,
    };
    let ours = loaded.as_ref().map(|(vae, latent)| {
        let s = latent.config().sample.clone();
        Ours { vae, latent, sampler: Sampler::Strided(s.strided_steps.max(1)), samples: s.samples.max(1) }
    });
    let opts = EvalAsdfOptions { data: a.data.clone(), max_views: a.views, mesh_samples: a.mesh_samples, seed: a.seed };
    let bar = Bar::new(&format!("evaluating the {} A-SDF baseline", asdf.category()));
    let report = eval_asdf(&asdf, ours.as_ref(), &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &report)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&without_per_view(serde_json::to_value(&report)?, "rows"))?);
        return Ok(());
    }
    println!(
        "A-SDF protocol, {} {} test views of {} (ground-truth pose; CD x1000, unit sphere, L1 / L2)",
        report.views,
        report.category,
        report.data.display()
    );
    for r in &report.rows {
        let mem = r.peak_rss_mb.map(|m| format!(", peak memory {m:.0} MB")).unwrap_or_default();
        println!("{}: fit {:.0} ms, mesh {:.0} ms a shape{mem}", r.method, r.fit_ms, r.mesh_ms);
        let [w, s, m] = &r.reconstruction;
        println!("  reconstruction {:>3} views  CD-w {}  CD-s {}  CD-m {}{}", r.views, cd(w), cd(s), cd(m), if r.empty > 0 { format!("  ({} empty)", r.empty) } else { String::new() });
        let [w, s, m] = &r.generation;
        println!("  generation     {:>3} views  CD-w {}  CD-s {}  CD-m {}", r.generation_views, cd(w), cd(s), cd(m));
        if r.joint_state_deg.is_some() || r.joint_state_cm.is_some() {
            println!("  fitted joint state error: {} / {}", opt(r.joint_state_deg, "deg"), opt(r.joint_state_cm, "cm"));
        }
    }
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

