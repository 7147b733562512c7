//! `kinediff reconstruct`: one camera-frame observation in; pose, joints, a complete articulated
//! mesh, a URDF and a preview out (the whole pipeline of `kinediff-recon`).

use crate::generate_cmd::{parse_states, write_atomically};
use anyhow::{Context, Result, anyhow};
use clap::{Args, ValueEnum};
use kinediff_geom::JointKind;
use kinediff_model::latent::inference::Sampler;
use kinediff_recon::observation::{PinholeParams, read_observation};
use kinediff_recon::outputs::Outputs;
use kinediff_recon::{ModelSet, ReconConfig, ReconError};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Which latent sampler to use.
#[derive(Clone, Copy, ValueEnum, Serialize)]
pub enum SamplerArg {
    /// The full ancestral DDPM (all T steps).
    Full,
    /// The strided deterministic sampler (`--steps`).
    Strided,
}

/// Arguments of `reconstruct`.
#[derive(Args, Serialize)]
pub struct ReconstructArgs {
    /// Object category (selects the committed models when --models is not given).
    #[arg(long)]
    pub category: String,
    /// Model set folder holding pose/, vae/ and latent/ (default: the pretrained models
    /// committed for the category, models/<category>).
    #[arg(long)]
    pub models: Option<PathBuf>,
    /// The observation, camera frame (OpenCV axes, metres): a point cloud (.ply, .npy [N,3],
    /// .npz, .xyz/.txt) or a depth image (16-bit .png in millimetres, or .npy [H,W] in metres).
    #[arg(long)]
    pub input: PathBuf,
    /// Pinhole intrinsics of a depth image, "fx,fy,cx,cy" in pixels.
    #[arg(long)]
    pub intrinsics: Option<PinholeParams>,
    /// Object mask of a depth image (PNG of the same size; non-zero = object).
    #[arg(long)]
    pub mask: Option<PathBuf>,
    /// Also write the object at these joint states ("a;b", `,` between joints), moving the
    /// reconstructed parts rigidly (no new decoding).
    #[arg(long)]
    pub joints: Option<String>,
    /// Refinement rounds (0: the modules' first answer) [default: the model set's
    /// inference.toml, else 5].
    #[arg(long)]
    pub rounds: Option<usize>,
    /// Pose modes reconstructed: the pose hypotheses' densest rotation modes (each with at least
    /// 1/8 of them) are each completed and refined, and the best fit is kept (1: the densest
    /// only; 2 also tries a nearly symmetric object's flip) [default: the model set's
    /// inference.toml, else 2].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub pose_modes: Option<u64>,
    /// A further pose mode replaces the densest only where its fit's objective is below this
    /// share of the densest's (1: whichever fits best; 0.9 keeps the first answer unless a
    /// flip fits at least 10 % better).
    #[arg(long, default_value_t = 1.0, value_parser = parse_mode_switch_ratio)]
    pub mode_switch_ratio: f32,
    /// Trust region of the refinement: the base rotation stays within this many degrees of the
    /// pose module's estimate; `none` lifts it [default: the model set's inference.toml, else
    /// none].
    #[arg(long, value_parser = parse_max_rotation_deg)]
    pub max_rotation_deg: Option<RotationBound>,
    /// Latent sampler.
    #[arg(long, value_enum, default_value = "strided")]
    pub sampler: SamplerArg,
    /// Steps of the strided sampler [default: the model set's inference.toml, else the latent
    /// run's].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub steps: Option<u64>,
    /// Latent samples per completion, their mean decoded [default: the model set's
    /// inference.toml, else the latent run's].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub samples: Option<u64>,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output folder (created; a non-empty one is refused unless --force).
    #[arg(long)]
    pub out: PathBuf,
    /// Replace the output folder of an earlier kinediff run (never a folder holding files
    /// kinediff did not write, the current folder, one holding it, or the home folder).
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub fit: crate::latent_fit_args::LatentFitArgs,
    #[command(flatten)]
    #[serde(skip)]
    pub mesh: crate::mesh_args::MeshArgs,
    #[command(flatten)]
    pub twin: crate::twin_args::TwinArgs,
}

/// `--sampler`, `--steps` and `--samples` over `cfg`'s (the model set's, else the latent run's).
pub fn apply_sampler(cfg: &mut ReconConfig, sampler: SamplerArg, steps: Option<u64>, samples: Option<u64>) {
    if let Some(n) = samples {
        cfg.samples = n as usize;
    }
    cfg.sampler = match (sampler, steps) {
        (SamplerArg::Full, _) => Sampler::Full,
        (SamplerArg::Strided, Some(n)) => Sampler::Strided(n as usize),
        (SamplerArg::Strided, None) => cfg.sampler,
    };
}

/// `--mode-switch-ratio`: a share in (0, 1].
pub fn parse_mode_switch_ratio(text: &str) -> std::result::Result<f32, String> {
    match text.parse::<f32>() {
        Ok(r) if r > 0.0 && r <= 1.0 => Ok(r),
        _ => Err(format!("expected a ratio above 0 and at most 1, not '{text}'")),
    }
}

/// A `--max-rotation-deg` value: degrees, or none (unbounded).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RotationBound(pub Option<f32>);

/// `--max-rotation-deg`: a finite angle of at least 0 degrees, or `none` (unbounded).
pub fn parse_max_rotation_deg(text: &str) -> std::result::Result<RotationBound, String> {
    if text == "none" {
        return Ok(RotationBound(None));
    }
    match text.parse::<f32>() {
        Ok(d) if d.is_finite() && d >= 0.0 => Ok(RotationBound(Some(d))),
        _ => Err(format!("expected an angle of 0 degrees or more, or 'none', not '{text}'")),
    }
}

/// Loads the models of `category` (refusing another category), checking before anything is written.
pub fn load_models(category: &str, models: Option<&Path>) -> Result<ModelSet> {
    ModelSet::for_category(category, models).map_err(|e| match e {
        ReconError::NoModels { .. } => anyhow!("{e} (pass --models DIR: a folder with pose/, vae/ and latent/ runs)"),
        e => anyhow::Error::new(e),
    })
}

/// Runs the command.
pub fn run(a: ReconstructArgs) -> Result<()> {
    kinediff_data::output_folder::check_output(&a.out, a.force)?;
    let t0 = Instant::now();
    let mut models = load_models(&a.category, a.models.as_deref())?;
    a.mesh.apply(&mut models.vae)?;
    let load_ms = t0.elapsed().as_secs_f64() * 1e3;
    let (points, source) = read_observation(&a.input, a.intrinsics, a.mask.as_deref()).context("reading --input")?;
    let states = match &a.joints {
        Some(text) => parse_states(text, models.vae.kinematics().n_joints())?,
        None => Vec::new(),
    };
    let mut cfg = ReconConfig::for_models(&models);
    cfg.rounds = a.rounds.unwrap_or(cfg.rounds);
    cfg.seed = a.seed;
    cfg.pose_modes = a.pose_modes.map_or(cfg.pose_modes, |n| n as usize);
    cfg.mode_switch_ratio = a.mode_switch_ratio;
    if let Some(RotationBound(d)) = a.max_rotation_deg {
        cfg.refine.max_rotation_deg = d;
    }
    cfg.latent_fit = a.fit.over(cfg.latent_fit)?;
    apply_sampler(&mut cfg, a.sampler, a.steps, a.samples);
    let out = Outputs::compute(&models, &points, &cfg).context("reconstructing")?;
    let twin = a.twin.config();
    twin.validate()?;
    let t_write = Instant::now();
    let mut written = None;
    let write = |tmp: &Path| {
        written = Some(out.write(&models, &a, &points, &source, &states, &cfg, &twin, load_ms, tmp)?);
        Ok(())
    };
    write_atomically(&a.out, a.force, "reconstruct", write)?;
    let write_ms = t_write.elapsed().as_secs_f64() * 1e3;
    let best = out.rec.best();
    println!(
        "reconstructed a {} from {} points in {:.0} ms (pose {:.0}, latent {:.0}, refinement {:.0}, meshing {:.0})",
        models.category(),
        points.len(),
        out.rec.times.total_ms(),
        out.rec.times.pose_ms,
        out.rec.times.latent_ms,
        out.rec.times.refine_ms,
        out.rec.times.mesh_ms
    );
    let joints: Vec<String> = best
        .joints
        .joints
        .iter()
        .zip(&best.q)
        .map(|(j, q)| match j.kind {
            JointKind::Revolute => format!("{} {:.1} deg", j.name, q.to_degrees()),
            JointKind::Prismatic => format!("{} {:.3} m", j.name, q),
        })
        .collect();
    println!("joints: {}", joints.join(", "));
    println!("result: {}", a.out.join("result.json").display());
    println!("preview: {}", a.out.join("preview.png").display());
    println!(
        "meshes: {} (camera frame), {} (kinematic tree)",
        a.out.join("parts").display(),
        a.out.join("object.glb").display()
    );
    let urdf = kinediff_recon::twin::urdf::urdf_path(&a.out.join("urdf"), models.category());
    println!(
        "URDF: {} ({}), outputs written in {write_ms:.0} ms",
        urdf.display(),
        written.map(|w| twin_line(&w)).unwrap_or_default()
    );
    println!("a page with a slider per joint: kinediff view {}", a.out.display());
    Ok(())
}

/// "lid 0.410 kg, 6 collision pieces; ..." for the URDF twin written.
fn twin_line(twin: &kinediff_recon::twin::urdf::UrdfTwin) -> String {
    let link = |l: &kinediff_recon::twin::urdf::LinkSummary| {
        format!("{} {:.3} kg, {} collision pieces", l.part, l.mass_kg, l.collision_pieces)
    };
    twin.links.iter().map(link).collect::<Vec<_>>().join("; ")
}
