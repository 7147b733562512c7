//! `kinediff generate`: encode a complete object once with the KA-VAE and decode it at any joint
//! states (generation), plus an optional latent interpolation towards a second object.
//!
//! Output folder:
//! ```text
//! config.json                  the resolved arguments, checkpoint and category
//! result.json                  latent, joints read from it, every frame's states and timings
//! sweep/frame_KK/<part>.ply    one PLY per part (canonical metres, coloured by part)
//! sweep/frame_KK/object.glb    the parts as nodes of the kinematic tree
//! sweep.png                    the frames side by side (fixed three-quarter camera)
//! interpolation/frame_KK/...   with --interpolate: latents from the first object to the second
//! interpolation.png
//! ```
//! Everything is written into a sibling folder and renamed into place at the end, so an
//! interrupted run leaves no half-written output.

use anyhow::{Context, Result, bail};
use clap::Args;
use glam::Vec3;
use kinediff_data::camera::Intrinsics;
use kinediff_data::cloud_io::read_point_cloud;
use kinediff_data::files::{encode_png, file_stem, write_json};
use kinediff_data::preview::{framing, hstack, part_color, part_rgba, three_quarter_parts};
use kinediff_geom::articulated_glb::articulated_glb_nodes;
use kinediff_geom::mesh_io::{write_glb, write_ply};
use kinediff_geom::{KinematicTree, TriMesh};
use kinediff_model::TrainedVae;
use kinediff_model::shape_prior::meshing::MeshStats;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `generate`.
#[derive(Args, Serialize)]
pub struct GenerateArgs {
    /// KA-VAE run folder (its latest checkpoint) or one checkpoint folder.
    #[arg(long)]
    model: PathBuf,
    /// Complete point cloud of the object in the canonical frame, metres: a dataset surface file
    /// (samples/iNNNN_sMM.surface.npz) or a .ply / .npy / .xyz cloud.
    #[arg(long)]
    from: PathBuf,
    /// Joint states to decode, in radians (revolute) or metres (prismatic): one state's joints
    /// separated by commas, several states by ';' (e.g. "0.3;1.2;2.0", or "0.2,0.4" for two
    /// joints). Default: a sweep over the category's limits.
    #[arg(long, allow_hyphen_values = true)]
    joints: Option<String>,
    /// Number of evenly spaced states from the lower to the upper limits (every joint at once),
    /// used when --joints is not given.
    #[arg(long, default_value_t = 5)]
    sweep: usize,
    /// A second complete cloud: also decode latents interpolated from --from to it, at the
    /// middle one of the requested joint states.
    #[arg(long)]
    interpolate: Option<PathBuf>,
    /// Latent interpolation frames, both ends included.
    #[arg(long, default_value_t = 5)]
    steps: usize,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Replace the output folder of an earlier kinediff run (never a folder holding files
    /// kinediff did not write, the current folder, one holding it, or the home folder).
    #[arg(long)]
    force: bool,
    /// Seed of the encoder's input resampling.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// One decoded frame in result.json.
#[derive(Serialize)]
pub(crate) struct Frame {
    /// Joint states (radians / metres).
    q: Vec<f32>,
    /// The joint-state head's reading of the decoded shape.
    q_head: Vec<f32>,
    /// Interpolation weight towards the second object (0 for the sweep).
    t: f32,
    /// Faces per part.
    faces: Vec<usize>,
    /// Meshing cost.
    stats: MeshStats,
    /// Folder of the frame's files, relative to the output folder.
    files: String,
}

#[derive(Serialize)]
struct GenerateResult {
    category: String,
    checkpoint: PathBuf,
    latent: Vec<f32>,
    /// The joints read from the latent (canonical metres).
    joints: Vec<kinediff_geom::Joint>,
    encode_ms: f64,
    sweep: Vec<Frame>,
    interpolation: Vec<Frame>,
}

/// Runs `generate`.
pub fn run(a: GenerateArgs) -> Result<()> {
    kinediff_data::output_folder::check_output(&a.out, a.force)?;
    let mut vae = TrainedVae::load(&a.model).with_context(|| format!("loading the KA-VAE {}", a.model.display()))?;
    a.mesh.apply(&mut vae)?;
    let kin = vae.kinematics().clone();
    let states = match &a.joints {
        Some(text) => parse_states(text, kin.n_joints())?,
        None => {
            if a.sweep == 0 {
                bail!("--sweep must be at least 1");
            }
            (0..a.sweep)
                .map(|i| {
                    let t = if a.sweep == 1 { 0.5 } else { i as f32 / (a.sweep - 1) as f32 };
                    kin.joints.iter().map(|j| j.limits[0] + t * (j.limits[1] - j.limits[0])).collect()
                })
                .collect()
        }
    };
    if a.interpolate.is_some() && a.steps < 2 {
        bail!("--steps must be at least 2 (both ends of the interpolation)");
    }
    let cloud = read_point_cloud(&a.from).context("reading --from")?;
    let other = a.interpolate.as_deref().map(read_point_cloud).transpose().context("reading --interpolate")?;
    write_atomically(&a.out, a.force, "generate", |tmp| write_all(&vae, &a, &states, &cloud, other.as_deref(), tmp))?;
    println!("sweep strip: {}", a.out.join("sweep.png").display());
    if a.interpolate.is_some() {
        println!("interpolation strip: {}", a.out.join("interpolation.png").display());
    }
    println!("meshes (PLY per part, GLB): {}/sweep/frame_*/", a.out.display());
    Ok(())
}

fn write_all(
    vae: &TrainedVae,
    a: &GenerateArgs,
    states: &[Vec<f32>],
    cloud: &[Vec3],
    other: Option<&[Vec3]>,
    out: &Path,
) -> Result<()> {
    write_json(
        &out.join("config.json"),
        &serde_json::json!({
            "command": "generate",
            "args": a,
            "checkpoint": vae.info.dir,
            "category": vae.category(),
            "mesh": vae.mesh_config(),
            "generator": concat!("kinediff ", env!("CARGO_PKG_VERSION")),
        }),
    )?;
    let t = Instant::now();
    let z = vae.encode(cloud, a.seed)?;
    let encode_ms = t.elapsed().as_secs_f64() * 1e3;
    let tree = vae.joints_from_latent(&z)?;
    let frames: Vec<(Vec<f32>, Vec<f32>, f32)> = states.iter().map(|q| (z.clone(), q.clone(), 0.0)).collect();
    let sweep = decode_frames(vae, &frames, &out.join("sweep"), "sweep", &out.join("sweep.png"))?;
    let mut interpolation = Vec::new();
    if let Some(other) = other {
        let z2 = vae.encode(other, a.seed)?;
        let q = states[states.len() / 2].clone();
        let frames: Vec<(Vec<f32>, Vec<f32>, f32)> = (0..a.steps)
            .map(|i| {
                let t = i as f32 / (a.steps - 1) as f32;
                (z.iter().zip(&z2).map(|(x, y)| x + t * (y - x)).collect(), q.clone(), t)
            })
            .collect();
        interpolation =
            decode_frames(vae, &frames, &out.join("interpolation"), "interpolation", &out.join("interpolation.png"))?;
    }
    let joints = tree.joints;
    let result = GenerateResult {
        category: vae.category().into(),
        checkpoint: vae.info.dir.clone(),
        latent: z,
        joints,
        encode_ms,
        sweep,
        interpolation,
    };
    write_json(&out.join("result.json"), &result)?;
    Ok(())
}

/// Decodes (latent, state) frames, writes each frame's meshes and the strip image.
pub(crate) fn decode_frames(
    vae: &TrainedVae,
    frames: &[(Vec<f32>, Vec<f32>, f32)],
    dir: &Path,
    rel: &str,
    strip: &Path,
) -> Result<Vec<Frame>> {
    let names = vae.part_names().to_vec();
    let colors: Vec<[f32; 4]> = (0..names.len()).map(part_rgba).collect();
    let bar = crate::progress::Bar::new(&format!("decoding the {rel}"));
    kinediff_data::dataset::Progress::start(&bar, frames.len(), 0);
    let mut meshes: Vec<Vec<TriMesh>> = Vec::new();
    let mut out = Vec::new();
    for (i, (z, q, t)) in frames.iter().enumerate() {
        let tree: KinematicTree = vae.joints_from_latent(z)?;
        let field = vae.field(z, q, &tree)?;
        let m = vae.mesh(&field)?;
        let q_head = vae.predicted_state(&field)?;
        let fdir = dir.join(format!("frame_{i:02}"));
        std::fs::create_dir_all(&fdir).with_context(|| format!("creating {}", fdir.display()))?;
        for (k, part) in m.parts.iter().enumerate() {
            let colours = vec![part_color(k); part.vertices.len()];
            write_ply(fdir.join(format!("{}.ply", file_stem(&names[k]))), part, Some(&colours))?;
        }
        write_glb(fdir.join("object.glb"), &articulated_glb_nodes(&m.parts, &names, &colors, &tree, q)?)?;
        out.push(Frame {
            q: q.clone(),
            q_head,
            t: *t,
            faces: m.parts.iter().map(|p| p.faces.len()).collect(),
            stats: m.stats,
            files: format!("{rel}/frame_{i:02}"),
        });
        meshes.push(m.parts);
        kinediff_data::dataset::Progress::tick(&bar);
    }
    drop(bar);
    let all: Vec<TriMesh> = meshes.iter().flatten().cloned().collect();
    let frame = framing(&all);
    let intr = Intrinsics { width: 320, height: 240, fx: 300.0, fy: 300.0, cx: 159.5, cy: 119.5 };
    let images: Vec<_> = meshes.iter().map(|parts| three_quarter_parts(parts, &intr, frame)).collect();
    encode_png(strip, &image::DynamicImage::ImageRgb8(hstack(&images)))?;
    Ok(out)
}

/// `"0.3;1.2"` -> `[[0.3], [1.2]]` for one joint; every state must give `n` values.
pub(crate) fn parse_states(text: &str, n: usize) -> Result<Vec<Vec<f32>>> {
    let mut states = Vec::new();
    for (i, s) in text.split(';').map(str::trim).filter(|s| !s.is_empty()).enumerate() {
        let vals: Vec<f32> = s
            .split(',')
            .map(|v| v.trim().parse::<f32>().ok().filter(|x| x.is_finite()))
            .collect::<Option<_>>()
            .with_context(|| format!("--joints: state {} '{s}' is not a list of numbers", i + 1))?;
        if vals.len() != n {
            bail!(
                "--joints: state {} '{s}' has {} values but the model has {n} joints (one state's joints are separated by ',', several states by ';')",
                i + 1,
                vals.len()
            );
        }
        states.push(vals);
    }
    if states.is_empty() {
        bail!("--joints: no joint state given");
    }
    Ok(states)
}

/// Writes `command`'s output folder through a sibling `.NAME.partial` folder put in place at the
/// end, so a refused or failed run leaves nothing; an existing `out` is replaced only with
/// `force` and only when kinediff wrote everything in it ([`kinediff_data::output_folder`]).
pub(crate) fn write_atomically(out: &Path, force: bool, command: &str, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    kinediff_data::output_folder::write_folder(out, force, command, write)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_lists_parse_per_state_and_wrong_counts_explain_the_syntax() {
        assert_eq!(parse_states("0.3; 1.2", 1).unwrap(), vec![vec![0.3], vec![1.2]]);
        assert_eq!(parse_states("0.2,0.4", 2).unwrap(), vec![vec![0.2, 0.4]]);
        assert!(parse_states("0.3,1.2", 1).unwrap_err().to_string().contains("several states by ';'"));
        assert!(parse_states("a", 1).is_err());
        assert!(parse_states("nan", 1).is_err());
        assert!(parse_states(" ; ", 1).is_err());
    }

    /// The old output stays readable until the new one is in place: a reader polling it during
    /// repeated `--force` replacements never finds it missing.
    #[test]
    fn a_forced_replacement_never_leaves_the_output_missing() {
        use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("rec");
        let write = |d: &Path| -> Result<()> {
            for i in 0..20 {
                std::fs::write(d.join(format!("part_{i}.ply")), b"ply")?;
            }
            Ok(std::fs::write(d.join("result.json"), b"{}")?)
        };
        write_atomically(&out, false, "test", write).unwrap();
        let (stop, missing) = (AtomicBool::new(false), AtomicUsize::new(0));
        std::thread::scope(|s| {
            s.spawn(|| {
                while !stop.load(Ordering::Relaxed) {
                    if !out.join("result.json").is_file() {
                        missing.fetch_add(1, Ordering::Relaxed);
                    }
                }
            });
            for _ in 0..200 {
                write_atomically(&out, true, "test", write).unwrap();
            }
            stop.store(true, Ordering::Relaxed);
        });
        assert_eq!(missing.load(Ordering::Relaxed), 0, "the output was missing during a replacement");
    }
}
