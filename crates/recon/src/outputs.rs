//! The files of one reconstruction, as `kinediff reconstruct --out` and the Python package's
//! `Reconstruction.save` write them: `result.json`, `config.json`, one PLY per part and the
//! observed cloud (camera frame), a GLB (kinematic tree, one animation per joint), the URDF twin
//! (inertials, convex collision pieces), `preview.png`, and the object at further joint states.
//! One writer for every front-end, so their folders are the same.

use crate::error::{ReconError, Result};
use crate::model_set::ModelSet;
use crate::observation::Source;
use crate::pipeline::{ReconMesh, Reconstruction};
use crate::twin::TwinConfig;
use crate::twin::urdf::UrdfTwin;
use crate::{ReconConfig, mesh_estimate, reconstruct};
use glam::{Quat, Vec3};
use kinediff_data::camera::Intrinsics;
use kinediff_data::files::{encode_png, file_stem, write_json};
use kinediff_data::preview::{framing, hstack, part_color, part_rgba, shaded, three_quarter_parts};
use kinediff_geom::articulated_glb::{articulated_glb_nodes, joint_sweeps};
use kinediff_geom::mesh_io::{write_animated_glb, write_ply, write_point_cloud_ply};
use kinediff_geom::{JointKind, Pose, TriMesh};
use serde::Serialize;
use serde_json::json;
use std::path::Path;
use std::time::Instant;

/// Observed points labelled through the decoder at most (about 12 µs each); beyond, a stride of
/// this many is decoded and every other point takes the label of the decoded point nearest its
/// cell of a [`LABEL_CELLS`] grid, so writing stays flat in the cloud's size (docs/recon.md,
/// "Outputs").
pub const DECODED_LABELS: usize = 4096;
/// Cells of the grid that spreads the decoded labels: a laptop's are about 1 cm.
pub const LABEL_CELLS: usize = 40_000;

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
        let mut rec = reconstruct(models, points, cfg)?;
        let t = Instant::now();
        let mesh = mesh_estimate(&models.vae, rec.best())?;
        rec.times.mesh_ms = t.elapsed().as_secs_f64() * 1e3;
        Ok(Self { rec, mesh })
    }

    /// Writes everything into the existing folder `dir`: `result.json`, `config.json` (`a`: the
    /// front-end's arguments), `parts/*.ply` and `observed.ply` (camera frame), `object.glb`
    /// (canonical frame, kinematic tree, joint sweeps), `urdf/` (the twin of `twin`),
    /// `preview.png`, and `articulated/state_KK/` for each extra joint state. Returns what the
    /// URDF twin holds.
    #[allow(clippy::too_many_arguments)]
    pub fn write(
        &self,
        models: &ModelSet,
        a: &impl Serialize,
        points: &[Vec3],
        source: &Source,
        states: &[Vec<f32>],
        cfg: &ReconConfig,
        twin: &TwinConfig,
        load_ms: f64,
        dir: &Path,
    ) -> Result<UrdfTwin> {
        twin.validate()?;
        let t = Instant::now();
        let best = self.rec.best();
        let names = models.vae.part_names().to_vec();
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
                "twin": twin,
                "mesh": models.vae.mesh_config(),
                "generator": concat!("kinediff ", env!("CARGO_PKG_VERSION")),
            }),
        )?;
        let rgba: Vec<[f32; 4]> = (0..names.len()).map(part_rgba).collect();
        // The labels first, on every core (the decoder's); then three jobs at once: the twin
        // (convex decomposition, mass: CPU), the observed cloud (a depth camera's millions of
        // points: mostly the disk) and the meshes and previews.
        let labels = self.observed_labels(models, points)?;
        let colours: Vec<[u8; 3]> = labels.iter().map(|l| part_color(*l as usize)).collect();
        let category = models.category().to_string();
        let (urdf_dir, rest, tree) = (dir.join("urdf"), &self.mesh.rest, &best.joints);
        let (urdf, twin_ms) = std::thread::scope(|scope| -> Result<_> {
            let twin_job = scope.spawn(|| {
                let t_twin = Instant::now();
                let urdf = crate::twin::urdf::write_urdf(&urdf_dir, &category, &names, rest, &rgba, tree, twin)?;
                Ok::<_, ReconError>((urdf, t_twin.elapsed().as_secs_f64() * 1e3))
            });
            let cloud_job =
                scope.spawn(|| write_point_cloud_ply(dir.join("observed.ply"), points, Some(&colours), Some(&labels)));
            let meshes = self.write_meshes(points, source, states, &names, &rgba, &labels, dir);
            let cloud = cloud_job.join().map_err(|_| ReconError::Invalid("writing observed.ply panicked".into()))?;
            let twin = twin_job.join().map_err(|_| ReconError::Invalid("the URDF export panicked".into()))?;
            meshes?;
            cloud?;
            twin
        })?;
        let write_ms = t.elapsed().as_secs_f64() * 1e3;
        let mut result = self.result_json(models, &labels, &urdf.path, dir, states, load_ms, write_ms)?;
        result["times_ms"]["twin"] = json!(twin_ms);
        result["twin"] = twin_json(&urdf);
        write_json(&dir.join("result.json"), &result)?;
        Ok(urdf)
    }

    /// Writes `parts/*.ply` (camera frame), `object.glb` with its joint sweeps, `preview.png`
    /// (observed points coloured by `labels`), and `articulated/` for each of `states`.
    #[allow(clippy::too_many_arguments)]
    fn write_meshes(
        &self,
        points: &[Vec3],
        source: &Source,
        states: &[Vec<f32>],
        names: &[String],
        rgba: &[[f32; 4]],
        labels: &[u32],
        dir: &Path,
    ) -> Result<()> {
        let best = self.rec.best();
        let stems: Vec<String> = names.iter().map(|n| file_stem(n)).collect();
        let cam = self.mesh.camera_parts(best, &best.q)?;
        let parts_dir = dir.join("parts");
        create_dir(&parts_dir)?;
        for (k, m) in cam.iter().enumerate() {
            write_ply(parts_dir.join(format!("{}.ply", stems[k])), m, Some(&vec![part_color(k); m.vertices.len()]))?;
        }
        let nodes = articulated_glb_nodes(&self.mesh.canonical.parts, names, rgba, &best.joints, &best.q)?;
        write_animated_glb(dir.join("object.glb"), &nodes, &joint_sweeps(&best.joints, &best.q)?)?;

        let camera = match source {
            Source::Depth(i) => *i,
            Source::Cloud => Intrinsics::default(),
        };
        let intr = zoomed(&camera, points, 480, 360);
        let canon_parts = self.mesh.canonical_parts(best, &best.q)?;
        let frame = framing(&canon_parts);
        let preview = hstack(&[
            overlay(&[], points, labels, &intr, 6000),
            overlay(&cam, points, labels, &intr, 800),
            three_quarter_parts(&canon_parts, &three_quarter_intrinsics(), frame),
        ]);
        encode_png(&dir.join("preview.png"), &image::DynamicImage::ImageRgb8(preview))?;

        let mut extra = Vec::new();
        for (i, q) in states.iter().enumerate() {
            let sdir = dir.join("articulated").join(format!("state_{i:02}"));
            create_dir(&sdir)?;
            let parts = self
                .mesh
                .camera_parts(best, q)
                .map_err(|e| ReconError::Invalid(format!("joint state {}: {e}", i + 1)))?;
            for (k, m) in parts.iter().enumerate() {
                write_ply(sdir.join(format!("{}.ply", stems[k])), m, Some(&vec![part_color(k); m.vertices.len()]))?;
            }
            let canon = self.mesh.canonical_parts(best, q)?;
            let nodes = articulated_glb_nodes(&canon, names, rgba, &best.joints, q)?;
            write_animated_glb(sdir.join("object.glb"), &nodes, &joint_sweeps(&best.joints, q)?)?;
            extra.push((q.clone(), canon));
        }
        if !extra.is_empty() {
            let all: Vec<TriMesh> = extra.iter().flat_map(|(_, c)| c.iter().cloned()).collect();
            let f = framing(&all);
            let imgs: Vec<_> =
                extra.iter().map(|(_, c)| three_quarter_parts(c, &three_quarter_intrinsics(), f)).collect();
            encode_png(&dir.join("articulated").join("sweep.png"), &image::DynamicImage::ImageRgb8(hstack(&imgs)))?;
        }
        Ok(())
    }

    /// The observed points' part labels by the decoder's segmentation head (the kept estimate):
    /// up to [`DECODED_LABELS`] points decoded, the others labelled from them by a
    /// [`LabelGrid`](kinediff_geom::label_grid::LabelGrid).
    pub fn observed_labels(&self, models: &ModelSet, points: &[Vec3]) -> Result<Vec<u32>> {
        let best = self.rec.best();
        let inv = best.base.inverse();
        let field = models.vae.field(&best.z, &best.q, &best.joints)?;
        if points.len() <= DECODED_LABELS {
            let canonical: Vec<Vec3> = points.iter().map(|p| inv.apply(*p)).collect();
            return Ok(field.sdf_and_labels(&canonical)?.1);
        }
        // An even stride over the cloud: deterministic, and it follows the cloud's density.
        let picks: Vec<usize> = (0..DECODED_LABELS).map(|i| i * points.len() / DECODED_LABELS).collect();
        let decoded: Vec<Vec3> = picks.iter().map(|&i| inv.apply(points[i])).collect();
        let labels = field.sdf_and_labels(&decoded)?.1;
        let camera: Vec<Vec3> = picks.iter().map(|&i| points[i]).collect();
        let grid = kinediff_geom::label_grid::LabelGrid::new(&camera, &labels, LABEL_CELLS)?;
        Ok(points.iter().map(|p| grid.label(*p)).collect())
    }

    /// `result.json`'s content for a folder `dir` whose URDF is at `urdf`, with `labels` the
    /// observed points' parts and `states` the further joint states written.
    #[allow(clippy::too_many_arguments)]
    pub fn result_json(
        &self,
        models: &ModelSet,
        labels: &[u32],
        urdf: &Path,
        dir: &Path,
        states: &[Vec<f32>],
        load_ms: f64,
        write_ms: f64,
    ) -> Result<serde_json::Value> {
        let (rec, best, mesh) = (&self.rec, self.rec.best(), &self.mesh);
        let names = models.vae.part_names();
        let stems: Vec<String> = names.iter().map(|n| file_stem(n)).collect();
        let poses = best.part_poses();
        let cam_joints = best.joints_in_camera();
        let rel = |p: &Path| p.strip_prefix(dir).unwrap_or(p).display().to_string();
        Ok(json!({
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
        }))
    }
}

/// result.json's `twin`: the density and each link's mass and collision pieces.
fn twin_json(urdf: &UrdfTwin) -> serde_json::Value {
    json!({
        "density_kg_m3": urdf.density_kg_m3,
        "total_mass_kg": urdf.links.iter().map(|l| l.mass_kg).sum::<f32>(),
        "links": urdf.links,
    })
}

fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| ReconError::io(dir, e))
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
fn overlay(
    parts_cam: &[TriMesh],
    points: &[Vec3],
    labels: &[u32],
    intr: &Intrinsics,
    max_points: usize,
) -> image::RgbImage {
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
