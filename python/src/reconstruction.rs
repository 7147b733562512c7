//! `kinediff.Reconstruction`: the result of one reconstruction, as arrays, meshes and the files
//! of `kinediff reconstruct --out`.

use crate::arrays::{self, joint_dict, mesh_arrays, pose_array, poses_array, vec_f64};
use crate::errors::{Kind, input, recon_err};
use glam::Vec3;
use kinediff_geom::TriMesh;
use kinediff_recon::observation::Source;
use kinediff_recon::outputs::Outputs;
use kinediff_recon::{ModelSet, ReconConfig};
use numpy::prelude::*;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One reconstructed object: pose, joints, shape code and meshes, in the camera frame.
///
/// Frames and units: the camera frame has OpenCV axes (x right, y down, z forward); the canonical
/// frame is the object's own (+y up, +z front, at the zero joint state); lengths are metres,
/// revolute joint states radians, prismatic ones metres. A pose maps canonical (or part rest)
/// coordinates to the camera: p_cam = R @ p + t, as a 4x4 matrix [[R, t], [0, 1]].
///
/// Made by Reconstructor.reconstruct(); immutable, and safe to share between threads.
#[pyclass(frozen, module = "kinediff")]
pub struct Reconstruction {
    pub(crate) models: Arc<ModelSet>,
    pub(crate) out: Outputs,
    /// The observed points, camera frame.
    pub(crate) points: Vec<Vec3>,
    pub(crate) source: Source,
    pub(crate) cfg: ReconConfig,
    /// The Reconstructor's model loading time, reported in times_ms and config.json.
    pub(crate) load_ms: f64,
}

impl Reconstruction {
    fn meshes_at<'py>(&self, py: Python<'py>, q: &[f32]) -> PyResult<Bound<'py, PyList>> {
        let best = self.out.rec.best();
        let parts: Vec<TriMesh> = self.out.mesh.camera_parts(best, q).map_err(recon_err)?;
        PyList::new(py, parts.iter().map(|m| mesh_arrays(py, m)))
    }

    fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?.call_method1("loads", (v.to_string(),))
    }

    /// config.json's `args`: what produced this reconstruction.
    fn settings(&self, states: &[Vec<f32>]) -> serde_json::Value {
        let input = match &self.source {
            Source::Cloud => json!({"points": self.points.len()}),
            Source::Depth(i) => json!({"depth": [i.height, i.width], "intrinsics": [i.fx, i.fy, i.cx, i.cy]}),
        };
        json!({
            "interface": "python",
            "category": self.models.category(),
            "models": self.models.dir,
            "input": input,
            "rounds": self.cfg.rounds,
            "pose_modes": self.cfg.pose_modes,
            "seed": self.cfg.seed,
            "joints": states,
        })
    }
}

#[pymethods]
impl Reconstruction {
    /// The category reconstructed.
    #[getter]
    fn category(&self) -> &str {
        self.models.category()
    }

    /// Base pose, (4, 4) float64: canonical frame -> camera frame (metres).
    #[getter]
    fn base_pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        pose_array(py, &self.out.rec.best().base)
    }

    /// Every part's pose, (K, 4, 4) float64: part rest frame -> camera frame, at the estimated
    /// joint states (part 0, the base, has the base pose).
    #[getter]
    fn part_poses<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray3<f64>> {
        poses_array(py, &self.out.rec.best().part_poses())
    }

    /// Part names, in label order (the order of part_poses and meshes()).
    #[getter]
    fn part_names(&self) -> Vec<String> {
        self.models.vae.part_names().to_vec()
    }

    /// The joints, one dict each, in the camera frame: name, type ("revolute" or "prismatic"),
    /// parent and child (part names), axis (unit (3,) float64), origin (a point on the axis,
    /// (3,) metres), state (radians or metres), limits ((2,) of the state).
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let best = self.out.rec.best();
        let names = self.models.vae.part_names();
        let cam = best.joints_in_camera();
        let list = PyList::empty(py);
        for (j, (jt, c)) in best.joints.joints.iter().zip(&cam).enumerate() {
            let (parent, child) = (&names[jt.parent], &names[jt.child]);
            list.append(joint_dict(py, &jt.name, jt.kind, parent, child, c.axis, c.origin, best.q[j], jt.limits)?)?;
        }
        Ok(list)
    }

    /// Joint states, (J,) float64: radians (revolute) or metres (prismatic), in joint order.
    #[getter]
    fn joint_states<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_f64(py, &self.out.rec.best().q)
    }

    /// The KA-VAE shape code Z, (D,) float32.
    #[getter]
    fn latent<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f32>> {
        PyArray1::from_slice(py, &self.out.rec.best().z)
    }

    /// How far the pose module's hypotheses spread (None for a regression pose model): a dict
    /// of hypotheses, mode_fraction (their share in the kept rotation mode), rotation_deg and
    /// translation_m (median distances from the estimate), joint_state ((J,) median absolute
    /// deviations, radians / metres).
    #[getter]
    fn spread<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(s) = &self.out.rec.initial.spread else { return Ok(None) };
        let d = PyDict::new(py);
        d.set_item("hypotheses", s.hypotheses)?;
        d.set_item("mode_fraction", s.mode_fraction as f64)?;
        d.set_item("rotation_deg", s.rotation_deg as f64)?;
        d.set_item("translation_m", s.translation_m as f64)?;
        d.set_item("joint_state", vec_f64(py, &s.joint_state))?;
        Ok(Some(d))
    }

    /// Stage wall times in milliseconds: pose, latent, refine, mesh, and reconstruction (their
    /// sum); load_models is the Reconstructor's one-off loading.
    #[getter]
    fn times_ms<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let t = &self.out.rec.times;
        let d = PyDict::new(py);
        for (k, v) in [
            ("load_models", self.load_ms),
            ("pose", t.pose_ms),
            ("latent", t.latent_ms),
            ("refine", t.refine_ms),
            ("mesh", t.mesh_ms),
            ("reconstruction", t.total_ms()),
        ] {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// The refinement objective of the kept estimate (m^2: mean squared distance of the
    /// observed points to the reconstructed surface, outliers capped).
    #[getter]
    fn objective(&self) -> f64 {
        self.out.rec.best().objective as f64
    }

    /// The observed points reconstructed, (N, 3) float32, camera frame, metres (for a depth
    /// image: its back-projected pixels inside the mask).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f32>> {
        arrays::points_array(py, &self.points)
    }

    /// Each observed point's part (index into part_names), (N,) int32, by the decoder's
    /// segmentation of the reconstructed shape.
    fn point_labels<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<i32>>> {
        let labels = py.detach(|| self.out.observed_labels(&self.models, &self.points)).map_err(recon_err)?;
        Ok(PyArray1::from_vec(py, labels.into_iter().map(|l| l as i32).collect()))
    }

    /// The reconstructed parts in the camera frame at the estimated joint states: one
    /// (vertices (V, 3) float32 metres, faces (F, 3) int32) pair per part, in part order.
    fn meshes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        self.meshes_at(py, &self.out.rec.best().q)
    }

    /// The parts moved rigidly to other joint states (no new decoding), camera frame.
    ///
    /// states: (J,) joint states (radians / metres, within the joints' limits) -> a list of
    ///     (vertices, faces) per part as meshes() gives; or (S, J) -> one such list per row.
    fn articulate<'py>(&self, py: Python<'py>, states: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyList>> {
        let n = self.out.rec.best().q.len();
        let arr = arrays::as_ndarray(states, "states")?;
        if arr.ndim() == 2 {
            let rows = PyList::empty(py);
            for (i, row) in arr.try_iter()?.enumerate() {
                let q = arrays::joint_states(&row?, n, &format!("states[{i}]"))?;
                rows.append(self.meshes_at(py, &q).map_err(|e| input(format!("states[{i}]: {e}")))?)?;
            }
            return Ok(rows);
        }
        let q = arrays::joint_states(arr.as_any(), n, "states")?;
        self.meshes_at(py, &q)
    }

    /// Writes what `kinediff reconstruct --out DIR` writes: result.json, config.json,
    /// parts/<part>.ply and observed.ply (camera frame), object.glb (kinematic tree, one
    /// animation per joint), the URDF twin in urdf/ (inertials, convex collision pieces;
    /// docs/twin.md), preview.png, and with joint_states ((S, J) or (J,)) articulated/state_KK/
    /// per state.
    ///
    /// dir: a folder that does not exist or is empty (kinediff.ExistsError, a FileExistsError,
    ///     otherwise); nothing is left behind when writing fails.
    /// density: kg/m³ of every part in the URDF (default: the category's, docs/twin.md "Mass").
    /// max_faces: simplify each part's URDF visual mesh to at most this many triangles.
    /// collision_pieces: the most convex collision pieces per part (1..=256).
    #[pyo3(signature = (dir, *, joint_states=None, density=None, max_faces=None, collision_pieces=16))]
    fn save(
        &self,
        py: Python<'_>,
        dir: PathBuf,
        joint_states: Option<&Bound<'_, PyAny>>,
        density: Option<f32>,
        max_faces: Option<usize>,
        collision_pieces: u32,
    ) -> PyResult<()> {
        let mut twin = kinediff_recon::twin::TwinConfig { density_kg_m3: density, max_visual_faces: max_faces, ..Default::default() };
        twin.collision.max_pieces = collision_pieces;
        twin.validate().map_err(|e| input(e.to_string()))?;
        let n = self.out.rec.best().q.len();
        let states: Vec<Vec<f32>> = match joint_states {
            None => Vec::new(),
            Some(s) => {
                let arr = arrays::as_ndarray(s, "joint_states")?;
                if arr.ndim() == 2 {
                    let row = |(i, r): (usize, PyResult<Bound<'_, PyAny>>)| {
                        arrays::joint_states(&r?, n, &format!("joint_states[{i}]"))
                    };
                    arr.try_iter()?.enumerate().map(row).collect::<PyResult<_>>()?
                } else {
                    vec![arrays::joint_states(arr.as_any(), n, "joint_states")?]
                }
            }
        };
        let existed = dir.exists();
        if existed && (!dir.is_dir() || std::fs::read_dir(&dir).map(|mut d| d.next().is_some()).unwrap_or(true)) {
            return Err(Kind::Exists.err(format!("{} exists and is not an empty folder", dir.display())));
        }
        let args = self.settings(&states);
        py.detach(|| -> kinediff_recon::Result<()> {
            std::fs::create_dir_all(&dir).map_err(|e| kinediff_recon::ReconError::io(&dir, e))?;
            let (models, points, source) = (&self.models, &self.points, &self.source);
            let res = self.out.write(models, &args, points, source, &states, &self.cfg, &twin, self.load_ms, &dir).map(|_| ());
            if res.is_err() {
                // Only what this call wrote: the folder was absent or empty.
                let _ = std::fs::remove_dir_all(&dir);
                if existed {
                    let _ = std::fs::create_dir(&dir);
                }
            }
            res
        })
        .map_err(recon_err)?;
        // The CLI's owner marker, so that `kinediff reconstruct --force` may later replace it.
        kinediff_data::output_folder::OwnerMarker::seal(&dir, "reconstruct").map_err(crate::errors::data_err)
    }

    /// result.json's content as a dict (what save() writes, less `twin`, which save() computes
    /// with the URDF; its times_ms.write is 0 and peak_rss_mb is the process's at this call; file
    /// paths are relative to the saved folder).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = py
            .detach(|| -> kinediff_recon::Result<serde_json::Value> {
                let labels = self.out.observed_labels(&self.models, &self.points)?;
                let urdf = kinediff_recon::twin::urdf::urdf_path(Path::new("urdf"), self.models.category());
                self.out.result_json(&self.models, &labels, &urdf, Path::new(""), &[], self.load_ms, 0.0)
            })
            .map_err(recon_err)?;
        Self::json_to_py(py, &v)
    }

    fn __repr__(&self) -> String {
        let best = self.out.rec.best();
        let t = best.base.trans;
        format!(
            "<kinediff.Reconstruction of a {} from {} points: translation ({:.3}, {:.3}, {:.3}) m, joint states {:?}>",
            self.models.category(),
            self.points.len(),
            t.x,
            t.y,
            t.z,
            best.q
        )
    }
}
