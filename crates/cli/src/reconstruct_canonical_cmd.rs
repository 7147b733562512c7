//! `kinediff reconstruct-canonical`: a dataset view canonicalised with its ground-truth pose,
//! completed by the latent model into a KA-VAE latent, decoded and meshed (the paper's
//! reconstruction module alone; `reconstruct` will estimate the pose instead).

use crate::generate_cmd::{decode_frames, parse_states, write_atomically};
use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use kinediff_data::cloud_io::{check_cloud, read_point_cloud};
use kinediff_data::dataset::ViewMeta;
use kinediff_data::files::{read_json, write_json};
use kinediff_model::TrainedVae;
use kinediff_model::latent::inference::{Sampler, TrainedLatent};
use kinediff_model::latent::preprocess::canonicalise;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Which latent sampler to use.
#[derive(Clone, Copy, ValueEnum, Serialize)]
enum SamplerArg {
    /// The full ancestral DDPM (all T steps).
    Full,
    /// The strided deterministic sampler (`--steps`).
    Strided,
}

/// Arguments of `reconstruct-canonical`.
#[derive(Args, Serialize)]
pub struct ReconstructCanonicalArgs {
    /// The KA-VAE run the latent model was trained against.
    #[arg(long)]
    vae: PathBuf,
    /// The latent model run (diffusion or regression baseline).
    #[arg(long)]
    latent: PathBuf,
    /// A dataset view, `views/iNNNN_sMM_vKK.npz` (camera-frame points); the `.json` beside it
    /// gives the ground-truth pose and joint state.
    #[arg(long)]
    input: PathBuf,
    /// Joint states to decode at ("a;b", `,` between joints); default: the view's own state.
    #[arg(long)]
    joints: Option<String>,
    /// Latent sampler.
    #[arg(long, value_enum, default_value = "strided")]
    sampler: SamplerArg,
    /// Steps of the strided sampler (default: the run config's).
    #[arg(long)]
    steps: Option<usize>,
    /// Samples drawn in one batch (their mean latent is decoded; default: the run config's).
    #[arg(long)]
    samples: Option<usize>,
    /// Output folder (created; a non-empty one is refused unless --force).
    #[arg(long)]
    out: PathBuf,
    /// Replace the output folder of an earlier kinediff run (never a folder holding files
    /// kinediff did not write, the current folder, one holding it, or the home folder).
    #[arg(long)]
    force: bool,
    /// Seed of the subsample and the sampler.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    #[serde(skip)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Runs the command; everything is written to a sibling folder renamed at the end:
/// `frames/frame_KK/` (the mean latent at each requested state), `samples/frame_KK/` (each
/// sample at the first state), `reconstruction.png`, `samples.png`, `result.json`, `config.json`.
pub fn run(a: ReconstructCanonicalArgs) -> Result<()> {
    kinediff_data::output_folder::check_output(&a.out, a.force)?;
    let mut vae = TrainedVae::load(&a.vae).with_context(|| format!("loading the KA-VAE {}", a.vae.display()))?;
    a.mesh.apply(&mut vae)?;
    let latent =
        TrainedLatent::load(&a.latent).with_context(|| format!("loading the latent model {}", a.latent.display()))?;
    latent.check_vae(&vae)?;
    let points = read_point_cloud(&a.input).context("reading --input")?;
    check_cloud(&points, &a.input)?;
    let meta_path = a.input.with_extension("json");
    if !meta_path.is_file() {
        bail!(
            "{} has no ground-truth {} beside it: reconstruct-canonical needs a dataset view (use `kinediff reconstruct` for any cloud)",
            a.input.display(),
            meta_path.display()
        );
    }
    let meta: ViewMeta = read_json(&meta_path)?;
    let n = vae.kinematics().n_joints();
    let states = match &a.joints {
        Some(text) => parse_states(text, n)?,
        None => vec![meta.joints.iter().map(|j| j.state).collect()],
    };
    if states.iter().any(|q| q.len() != n) {
        bail!("the view's ground truth has {} joints, the KA-VAE {n}", meta.joints.len());
    }
    let cfg = latent.config().sample.clone();
    let sampler = match a.sampler {
        SamplerArg::Full => Sampler::Full,
        SamplerArg::Strided => Sampler::Strided(a.steps.unwrap_or(cfg.strided_steps).max(1)),
    };
    let samples = a.samples.unwrap_or(cfg.samples).max(1);
    write_atomically(&a.out, a.force, "reconstruct-canonical", |tmp| write_all(&vae, &latent, &a, &points, &meta, &states, sampler, samples, tmp))?;
    println!("reconstruction of {} ({} samples): {}", a.input.display(), samples, a.out.display());
    println!("preview: {}", a.out.join("reconstruction.png").display());
    if samples > 1 {
        println!("each sample: {}", a.out.join("samples.png").display());
    }
    println!("meshes (PLY per part, GLB): {}/frames/frame_*/", a.out.display());
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn write_all(
    vae: &TrainedVae,
    latent: &TrainedLatent,
    a: &ReconstructCanonicalArgs,
    points: &[kinediff_geom::Vec3],
    meta: &ViewMeta,
    states: &[Vec<f32>],
    sampler: Sampler,
    samples: usize,
    out: &Path,
) -> Result<()> {
    write_json(
        &out.join("config.json"),
        &serde_json::json!({
            "command": "reconstruct-canonical",
            "args": a,
            "vae": vae.info.dir,
            "latent": latent.info.dir,
            "sampler": sampler,
            "samples": samples,
            "generator": concat!("kinediff ", env!("CARGO_PKG_VERSION")),
        }),
    )?;
    let canonical = canonicalise(points, &meta.viewpoint.base_pose, vae.scale());
    let z = latent.complete(&canonical, sampler, samples, a.seed)?;
    let frames: Vec<(Vec<f32>, Vec<f32>, f32)> = states.iter().map(|q| (z.mean.clone(), q.clone(), 0.0)).collect();
    let decoded = decode_frames(vae, &frames, &out.join("frames"), "frames", &out.join("reconstruction.png"))?;
    // Every sample on its own, at the first state: how much the completion varies.
    let each: Vec<(Vec<f32>, Vec<f32>, f32)> =
        z.samples.iter().enumerate().map(|(i, zi)| (zi.clone(), states[0].clone(), i as f32)).collect();
    let per_sample = if each.len() > 1 {
        decode_frames(vae, &each, &out.join("samples"), "samples", &out.join("samples.png"))?
    } else {
        Vec::new()
    };
    write_json(
        &out.join("result.json"),
        &serde_json::json!({
            "category": vae.category(),
            "view": meta.id,
            "visible_ratio": meta.visible_ratio,
            "latent": z.mean,
            "samples": z.samples,
            "latent_ms": z.ms,
            "nfe": z.nfe,
            "frames": decoded,
            "per_sample": per_sample,
        }),
    )?;
    Ok(())
}
