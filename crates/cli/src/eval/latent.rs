//! `kinediff eval latent`: latent completion from partial views with the ground-truth pose.

use super::{cd, without_per_view};
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::Args;
use kinediff_model::TrainedVae;
use kinediff_model::latent::eval::{BucketSummary, EvalLatentOptions, eval_latent};
use kinediff_model::latent::inference::TrainedLatent;
use std::path::PathBuf;

/// Arguments of `eval latent`.
#[derive(Args)]
pub struct LatentArgs {
    /// The KA-VAE run the latent models were trained against.
    #[arg(long)]
    vae: PathBuf,
    /// Latent run folder(s): the diffusion model and/or the regression baseline.
    #[arg(long, required = true)]
    latent: Vec<PathBuf>,
    /// Dataset folder; its test views are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Print the figures as one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every view) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Evaluate at most this many views (spread evenly).
    #[arg(long)]
    views: Option<usize>,
    /// Samples per view of the diffusion model (default: the run config's).
    #[arg(long)]
    samples: Option<usize>,
    /// Steps of the strided sampler (default: the run config's; 0 skips it).
    #[arg(long)]
    strided_steps: Option<usize>,
    /// Skip the full ancestral sampler.
    #[arg(long)]
    no_full: bool,
    /// Points sampled on each mesh.
    #[arg(long, default_value_t = 30_000)]
    mesh_samples: usize,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Runs `kinediff eval latent`.
pub fn run(a: LatentArgs) -> Result<()> {
    let mut vae = TrainedVae::load(&a.vae).with_context(|| format!("loading the KA-VAE {}", a.vae.display()))?;
    a.mesh.apply(&mut vae)?;
    let models = a
        .latent
        .iter()
        .map(|p| TrainedLatent::load(p).with_context(|| format!("loading the latent model {}", p.display())))
        .collect::<Result<Vec<_>>>()?;
    let cfg = models[0].config().sample.clone();
    let strided = a.strided_steps.unwrap_or(cfg.strided_steps);
    let opts = EvalLatentOptions {
        data: a.data.clone(),
        max_views: a.views,
        samples: a.samples.unwrap_or(cfg.samples).max(1),
        strided_steps: (strided > 0).then_some(strided),
        full: !a.no_full,
        mesh_samples: a.mesh_samples,
        seed: a.seed,
    };
    let refs: Vec<&TrainedLatent> = models.iter().collect();
    let bar = Bar::new(&format!("evaluating the {} latent models", vae.category()));
    let report = eval_latent(&vae, &refs, &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &report)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&without_per_view(serde_json::to_value(&report)?, "rows"))?);
        return Ok(());
    }
    println!(
        "latent completion, {} {} test views of {} (ground-truth pose; mesh {}^3; CD x1000, unit sphere, L1 / L2)",
        report.views,
        report.category,
        report.data.display(),
        report.mesh_nodes
    );
    let b = |s: &BucketSummary| {
        format!(
            "{:>3} views  CD-w {}  CD-s {}  CD-m {}{}",
            s.views,
            cd(&s.cd_w),
            cd(&s.cd_s),
            cd(&s.cd_m),
            if s.empty > 0 { format!("  ({} empty)", s.empty) } else { String::new() }
        )
    };
    for r in &report.rows {
        println!("{}: latent {:.0} ms ({:.0} denoiser calls), decode + mesh {:.0} ms", r.method, r.latent_ms, r.nfe, r.mesh_ms);
        println!("  all        {}", b(&r.all));
        for s in &r.buckets {
            println!("  {:>3}-{:<3} %  {}", (s.range[0] * 100.0) as u32, (s.range[1] * 100.0) as u32, b(s));
        }
    }
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

