//! `kinediff reconstruct`: one camera-frame observation in; pose, joints, a complete articulated
//! mesh, a URDF and a preview out (the whole pipeline of `kinediff-recon`).

use crate::generate_cmd::{file_stem, parse_states, write_atomically};
use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use glam::{Quat, Vec3};
use kinediff_data::camera::Intrinsics;
use kinediff_data::files::{encode_png, write_json};
use kinediff_data::preview::{framing, hstack, part_color, part_rgba, shaded, three_quarter_parts};
use kinediff_geom::articulated_glb::articulated_glb_nodes;
use kinediff_geom::mesh_io::{write_glb, write_ply, write_point_cloud_ply};
use kinediff_geom::{JointKind, Pose, TriMesh};
use kinediff_model::latent::inference::Sampler;
use kinediff_recon::model_set::default_models_dir;
use kinediff_recon::observation::{PinholeParams, Source, read_observation};
use kinediff_recon::pipeline::{Estimate, ReconMesh, Reconstruction};
use kinediff_recon::{ModelSet, ReconConfig, mesh_estimate, reconstruct};
use serde::Serialize;
use serde_json::json;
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
    /// Refinement rounds (0: the modules' first answer).
    #[arg(long, default_value_t = 5)]
    pub rounds: usize,
    /// Pose modes reconstructed: the pose hypotheses' densest rotation modes (each with at least
    /// 1/8 of them) are each completed and refined, and the best fit is kept (1: the densest
    /// only; 2 also tries a nearly symmetric object's flip).
    #[arg(long, default_value_t = 2)]
    pub pose_modes: usize,
    /// A further pose mode replaces the densest only where its fit's objective is below this
    /// share of the densest's (1: whichever fits best; 0.9 keeps the first answer unless a
    /// flip fits at least 10 % better).
    #[arg(long, default_value_t = 1.0, value_parser = parse_mode_switch_ratio)]
    pub mode_switch_ratio: f32,
    /// Trust region of the refinement: the base rotation stays within this many degrees of the
    /// pose module's estimate (default: unbounded).
    #[arg(long, value_parser = parse_max_rotation_deg)]
    pub max_rotation_deg: Option<f32>,
    /// Latent sampler.
    #[arg(long, value_enum, default_value = "strided")]
    pub sampler: SamplerArg,
    /// Steps of the strided sampler (default: the latent run's).
    #[arg(long)]
    pub steps: Option<usize>,
    /// Latent samples per completion (their mean is decoded; default: the latent run's).
    #[arg(long)]
    pub samples: Option<usize>,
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
    #[serde(skip)]
    pub mesh: crate::mesh_args::MeshArgs,
}

/// `--mode-switch-ratio`: a share in (0, 1].
pub fn parse_mode_switch_ratio(text: &str) -> std::result::Result<f32, String> {
    match text.parse::<f32>() {
        Ok(r) if r > 0.0 && r <= 1.0 => Ok(r),
        _ => Err(format!("expected a ratio above 0 and at most 1, not '{text}'")),
    }
}

/// `--max-rotation-deg`: a finite angle of at least 0 degrees.
pub fn parse_max_rotation_deg(text: &str) -> std::result::Result<f32, String> {
    match text.parse::<f32>() {
        Ok(d) if d.is_finite() && d >= 0.0 => Ok(d),
        _ => Err(format!("expected an angle of 0 degrees or more, not '{text}'")),
    }
}

/// Loads the models of `a` (refusing another category), checking before anything is written.
pub fn load_models(category: &str, models: Option<&Path>) -> Result<ModelSet> {
    let dir = models.map(Path::to_path_buf).unwrap_or_else(|| default_models_dir(category));
    if models.is_none() && !dir.is_dir() {
        bail!(
            "no pretrained models for '{category}' at {} (pass --models DIR: a folder with pose/, vae/ and latent/ runs)",
            dir.display()
        );
    }
    let set = ModelSet::load(&dir).with_context(|| format!("loading the models in {}", dir.display()))?;
    set.check_category(category)?;
    Ok(set)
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
    cfg.rounds = a.rounds;
    cfg.seed = a.seed;
    cfg.pose_modes = a.pose_modes.max(1);
    cfg.mode_switch_ratio = a.mode_switch_ratio;
    cfg.refine.max_rotation_deg = a.max_rotation_deg;
    if let Some(n) = a.samples {
        cfg.samples = n.max(1);
    }
    cfg.sampler = match a.sampler {
        SamplerArg::Full => Sampler::Full,
        SamplerArg::Strided => Sampler::Strided(a.steps.unwrap_or(models.latent.config().sample.strided_steps).max(1)),
    };
    let out = Outputs::compute(&models, &points, &cfg)?;
    write_atomically(&a.out, a.force, "reconstruct", |tmp| out.write(&models, &a, &points, &source, &states, &cfg, load_ms, tmp))?;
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
    println!("meshes: {} (camera frame), {} (kinematic tree)", a.out.join("parts").display(), a.out.join("object.glb").display());
    println!("URDF: {}", a.out.join("urdf").join(format!("{}.urdf", models.category())).display());
    Ok(())
}

/// The computed reconstruction and its mesh, before anything is written.
pub struct Outputs {
    /// The pipeline's result (meshing time filled in).
    pub rec: Reconstruction,
    /// The mesh of the kept estimate.
    pub mesh: ReconMesh,
}

impl Outputs {
    /// Runs the pipeline and meshes the result.
    pub fn compute(models: &ModelSet, points: &[Vec3], cfg: &ReconConfig) -> Result<Self> {
        let mut rec = reconstruct(models, points, cfg).context("reconstructing")?;
        let t = Instant::now();
        let mesh = mesh_estimate(&models.vae, rec.best()).context("meshing the reconstruction")?;
        rec.times.mesh_ms = t.elapsed().as_secs_f64() * 1e3;
        Ok(Self { rec, mesh })
    }

    /// Writes everything into `dir`: `result.json`, `config.json`, `parts/*.ply` and
    /// `observed.ply` (camera frame), `object.glb` (canonical frame, kinematic tree),
    /// `urdf/`, `preview.png`, and `articulated/state_KK/` for each extra joint state.
    #[allow(clippy::too_many_arguments)]
    pub fn write(
        &self,
        models: &ModelSet,
        a: &impl Serialize,
        points: &[Vec3],
        source: &Source,
        states: &[Vec<f32>],
        cfg: &ReconConfig,
        load_ms: f64,
        dir: &Path,
    ) -> Result<()> {
        let t = Instant::now();
        let best = self.rec.best();
        let names = models.vae.part_names().to_vec();
        let stems: Vec<String> = names.iter().map(|n| file_stem(n)).collect();
        write_json(
            &dir.join("config.json"),
            &json!({
                "command": "reconstruct",
                "args": a,
                "models": models.dir,
                "pose": models.pose.info.dir,
                "vae": models.vae.info.dir,
                "latent": models.latent.info.dir,
                "recon": cfg,
                "mesh": models.vae.mesh_config(),
                "generator": concat!("kinediff ", env!("CARGO_PKG_VERSION")),
            }),
        )?;
        // The observed points labelled by the decoder's segmentation head.
        let canonical: Vec<Vec3> = points.iter().map(|p| best.base.inverse().apply(*p)).collect();
        let field = models.vae.field(&best.z, &best.q, &best.joints)?;
        let (_, labels) = field.sdf_and_labels(&canonical)?;
        let colours: Vec<[u8; 3]> = labels.iter().map(|l| part_color(*l as usize)).collect();
        write_point_cloud_ply(dir.join("observed.ply"), points, Some(&colours), Some(&labels))?;

        let cam = self.mesh.camera_parts(best, &best.q)?;
        let parts_dir = dir.join("parts");
        std::fs::create_dir_all(&parts_dir)?;
        for (k, m) in cam.iter().enumerate() {
            write_ply(parts_dir.join(format!("{}.ply", stems[k])), m, Some(&vec![part_color(k); m.vertices.len()]))?;
        }
        let rgba: Vec<[f32; 4]> = (0..names.len()).map(part_rgba).collect();
        write_glb(dir.join("object.glb"), &articulated_glb_nodes(&self.mesh.canonical.parts, &names, &rgba, &best.joints, &best.q)?)?;
        let urdf = kinediff_recon::urdf_export::write_urdf(&dir.join("urdf"), models.category(), &names, &self.mesh.rest, &best.joints)?;

        let camera = match source {
            Source::Depth(i) => *i,
            Source::Cloud => Intrinsics::default(),
        };
        let intr = zoomed(&camera, points, 480, 360);
        let canon_parts = self.mesh.canonical_parts(best, &best.q)?;
        let frame = framing(&canon_parts);
        let preview = hstack(&[
            overlay(&[], points, &labels, &intr, 6000),
            overlay(&cam, points, &labels, &intr, 800),
            three_quarter_parts(&canon_parts, &three_quarter_intrinsics(), frame),
        ]);
        encode_png(&dir.join("preview.png"), &image::DynamicImage::ImageRgb8(preview))?;

        let mut extra = Vec::new();
        for (i, q) in states.iter().enumerate() {
            let sdir = dir.join("articulated").join(format!("state_{i:02}"));
            std::fs::create_dir_all(&sdir)?;
            let parts = self.mesh.camera_parts(best, q).with_context(|| format!("--joints state {}", i + 1))?;
            for (k, m) in parts.iter().enumerate() {
                write_ply(sdir.join(format!("{}.ply", stems[k])), m, Some(&vec![part_color(k); m.vertices.len()]))?;
            }
            let canon = self.mesh.canonical_parts(best, q)?;
            write_glb(sdir.join("object.glb"), &articulated_glb_nodes(&canon, &names, &rgba, &best.joints, q)?)?;
            extra.push((q.clone(), canon));
        }
        if !extra.is_empty() {
            let all: Vec<TriMesh> = extra.iter().flat_map(|(_, c)| c.iter().cloned()).collect();
            let f = framing(&all);
            let imgs: Vec<_> = extra.iter().map(|(_, c)| three_quarter_parts(c, &three_quarter_intrinsics(), f)).collect();
            encode_png(&dir.join("articulated").join("sweep.png"), &image::DynamicImage::ImageRgb8(hstack(&imgs)))?;
        }
        let write_ms = t.elapsed().as_secs_f64() * 1e3;
        let result = result_json(models, &self.rec, best, &names, &stems, &labels, &urdf, dir, states, load_ms, write_ms, &self.mesh);
        write_json(&dir.join("result.json"), &result)?;
        Ok(())
    }
}

#[allow(clippy::too_many_arguments)]
fn result_json(
    models: &ModelSet,
    rec: &Reconstruction,
    best: &Estimate,
    names: &[String],
    stems: &[String],
    labels: &[u32],
    urdf: &Path,
    dir: &Path,
    states: &[Vec<f32>],
    load_ms: f64,
    write_ms: f64,
    mesh: &ReconMesh,
) -> serde_json::Value {
    let poses = best.part_poses();
    let cam_joints = best.joints_in_camera();
    let rel = |p: &Path| p.strip_prefix(dir).unwrap_or(p).display().to_string();
    json!({
        "category": models.category(),
        "frames": "camera: OpenCV (x right, y down, z forward), metres; canonical: +y up, +z front, metres",
        "n_points": rec.n_points,
        "base_pose": pose_json(&best.base),
        "joints": best.joints.joints.iter().enumerate().map(|(j, jt)| json!({
            "name": jt.name,
            "type": match jt.kind { JointKind::Revolute => "revolute", JointKind::Prismatic => "prismatic" },
            "parent": names[jt.parent],
            "child": names[jt.child],
            "state": best.q[j],
            "limits": jt.limits,
            "axis_camera": cam_joints[j].axis.to_array(),
            "origin_camera": cam_joints[j].origin.to_array(),
            "axis_canonical": jt.axis.to_array(),
            "origin_canonical": jt.origin.to_array(),
        })).collect::<Vec<_>>(),
        "parts": names.iter().enumerate().map(|(k, n)| json!({
            "name": n,
            "pose": pose_json(&poses[k]),
            "mesh": format!("parts/{}.ply", stems[k]),
            "faces": mesh.canonical.parts[k].faces.len(),
            "observed_points": labels.iter().filter(|l| **l as usize == k).count(),
        })).collect::<Vec<_>>(),
        "latent": best.z,
        "objective_m2": best.objective,
        "initial": {
            "base_pose": pose_json(&rec.initial.estimate.base),
            "joint_states": rec.initial.estimate.q,
            "spread": rec.initial.spread,
            "nfe": rec.initial.nfe,
        },
        "rounds": rec.rounds,
        "converged_after_round": rec.converged_after,
        "pose_modes": rec.modes,
        "times_ms": {
            "load_models": load_ms,
            "pose": rec.times.pose_ms,
            "latent": rec.times.latent_ms,
            "refine": rec.times.refine_ms,
            "mesh": rec.times.mesh_ms,
            "write": write_ms,
            "reconstruction": rec.times.total_ms(),
        },
        "peak_rss_mb": kinediff_model::training::peak_memory::peak_rss_mb(),
        "meshing": mesh.canonical.stats,
        "files": {
            "observed": "observed.ply",
            "glb": "object.glb",
            "urdf": rel(urdf),
            "preview": "preview.png",
            "articulated": (0..states.len()).map(|i| json!({"state": states[i], "dir": format!("articulated/state_{i:02}")})).collect::<Vec<_>>(),
        },
    })
}

fn pose_json(p: &Pose) -> serde_json::Value {
    let q = Quat::from_mat3(&p.rot).normalize();
    json!({
        "rotation": [p.rot.row(0).to_array(), p.rot.row(1).to_array(), p.rot.row(2).to_array()],
        "translation": p.trans.to_array(),
        "quaternion_xyzw": q.to_array(),
    })
}

/// The camera `intr` (its optical centre and axes) zoomed onto `points` in a `w x h` image: the
/// focal length scaled and the principal point moved so the points fill about 80 % of it.
fn zoomed(intr: &Intrinsics, points: &[Vec3], w: u32, h: u32) -> Intrinsics {
    let (mut lo, mut hi) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
    for p in points.iter().filter(|p| p.z > 1e-3) {
        let (x, y) = (p.x / p.z, p.y / p.z);
        lo = [lo[0].min(x), lo[1].min(y)];
        hi = [hi[0].max(x), hi[1].max(y)];
    }
    if !(lo[0] < hi[0] && lo[1] < hi[1]) {
        return Intrinsics { width: w, height: h, cx: w as f32 / 2.0, cy: h as f32 / 2.0, ..*intr };
    }
    // Normalised image coordinates x/z, y/z; one focal length for both axes keeps pixels square.
    let f = 0.8 * (w as f32 / (hi[0] - lo[0])).min(h as f32 / (hi[1] - lo[1]));
    let (mx, my) = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
    Intrinsics { fx: f, fy: f, cx: w as f32 / 2.0 - f * mx, cy: h as f32 / 2.0 - f * my, width: w, height: h }
}

fn three_quarter_intrinsics() -> Intrinsics {
    Intrinsics { width: 480, height: 360, fx: 450.0, fy: 450.0, cx: 239.5, cy: 179.5 }
}

/// The camera-frame parts shaded (none: a blank canvas), with at most `max_points` of the
/// observed points drawn over them in their part's colour, darkened over a mesh so both show.
fn overlay(parts_cam: &[TriMesh], points: &[Vec3], labels: &[u32], intr: &Intrinsics, max_points: usize) -> image::RgbImage {
    use rand::SeedableRng;
    let mut img = shaded(parts_cam, intr);
    let shade = if parts_cam.is_empty() { 1.0 } else { 0.45 };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let picks = rand::seq::index::sample(&mut rng, points.len(), points.len().min(max_points));
    for (p, l) in picks.iter().map(|i| (&points[i], &labels[i])) {
        let Some((u, v)) = intr.project(*p) else { continue };
        let c = part_color(*l as usize).map(|x| (x as f32 * shade) as u8);
        let (x, y) = (u.round() as i64, v.round() as i64);
        if x >= 0 && y >= 0 && x < intr.width as i64 && y < intr.height as i64 {
            img.put_pixel(x as u32, y as u32, image::Rgb(c));
        }
    }
    img
}
