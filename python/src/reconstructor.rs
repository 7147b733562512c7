//! `kinediff.Reconstructor`: a category's model set, loaded once, reconstructing camera-frame
//! observations (point clouds or depth images) with the same pipeline as `kinediff reconstruct`.

use crate::arrays;
use crate::errors::{Kind, input, recon_err};
use crate::reconstruction::Reconstruction;
use glam::Vec3;
use kinediff_data::camera::Intrinsics;
use kinediff_recon::observation::{Source, depth_to_points};
use kinediff_recon::outputs::Outputs;
use kinediff_recon::{ModelSet, ReconConfig, ReconError};
use numpy::prelude::*;
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Reconstructs articulated objects of one category from a single view in the camera frame
/// (OpenCV axes: x right, y down, z forward; metres): its pose, joints and complete mesh.
///
/// category: one of kinediff.categories() ("laptop", "eyeglasses", ...), or the category of the
///     models given in `models`.
/// models: a folder holding pose/, vae/ and latent/ runs (str or os.PathLike). Default: the
///     pretrained models of the category, found as the CLI finds them: $KINEDIFF_MODELS/<category>
///     when that variable is set, else models/<category> of the source tree the package was built
///     from, else models/<category> under the working directory (kinediff.default_models_dir()).
/// rounds: joint-centric refinement rounds after the first estimate (0: the modules' first answer).
///     Default: the model set's inference.toml, as the CLI (5 without one). The rounds' trust
///     region is the set's too (inference.toml max_rotation_deg; none without one), and so is its
///     meshing (inference.toml [mesh], e.g. closed part meshes; the KA-VAE's own without one).
/// pose_modes: how many of the pose hypotheses' densest rotation modes are each completed and
///     refined, the best fit kept (1: the densest only; 2 also tries a nearly symmetric object's flip).
///     Default: the model set's inference.toml, as the CLI (2 without one).
/// seed: seed of every random choice; the same seed on the same input gives the same result.
/// fit_latent: Adam steps fitting the shape code to the view in each round (0: none, the paper's
///     protocol). Default: the model set's inference.toml, as the CLI (0 without one).
///
/// The models load once (a fraction of a second); one Reconstructor can serve several threads at once:
/// reconstruct() releases the GIL while it runs. Raises kinediff.NotFoundError (a
/// FileNotFoundError) when the models folder is missing, kinediff.InputError (a ValueError) for an
/// unknown category or unusable settings.
#[pyclass(frozen, module = "kinediff")]
pub struct Reconstructor {
    models: Arc<ModelSet>,
    cfg: ReconConfig,
    load_ms: f64,
}

fn setting(v: i128, name: &str, min: i128) -> PyResult<u64> {
    let bad = || input(format!("{name} must be an integer of at least {min}, not {v}"));
    u64::try_from(v).ok().filter(|_| v >= min).ok_or_else(bad)
}

#[pymethods]
impl Reconstructor {
    #[new]
    #[pyo3(signature = (category, models=None, *, rounds=None, pose_modes=None, seed=0, fit_latent=None))]
    fn new(
        py: Python<'_>,
        category: &str,
        models: Option<PathBuf>,
        rounds: Option<i128>,
        pose_modes: Option<i128>,
        seed: i128,
        fit_latent: Option<i128>,
    ) -> PyResult<Self> {
        let rounds = rounds.map(|v| setting(v, "rounds", 0)).transpose()?;
        let pose_modes = pose_modes.map(|v| setting(v, "pose_modes", 1)).transpose()?;
        let seed = setting(seed, "seed", 0)?;
        let fit_latent = fit_latent.map(|v| setting(v, "fit_latent", 0)).transpose()?;
        if models.is_none() {
            kinediff_data::Category::parse(category).map_err(crate::errors::data_err)?;
        }
        let t = Instant::now();
        let set = py.detach(|| ModelSet::for_category(category, models.as_deref())).map_err(|e| match e {
            ReconError::NoModels { .. } => Kind::NotFound.err(format!(
                "{e} (pass models=DIR, a folder with pose/, vae/ and latent/ runs, or set KINEDIFF_MODELS)"
            )),
            e => recon_err(e),
        })?;
        let load_ms = t.elapsed().as_secs_f64() * 1e3;
        let mut cfg = ReconConfig::for_models(&set);
        if let Some(n) = rounds {
            cfg.rounds = n as usize;
        }
        if let Some(n) = pose_modes {
            cfg.pose_modes = n as usize;
        }
        cfg.seed = seed;
        if let Some(n) = fit_latent {
            cfg.latent_fit.iterations = n as usize;
        }
        Ok(Self { models: Arc::new(set), cfg, load_ms })
    }

    /// Reconstructs one view, a point cloud or a depth image with its intrinsics, and returns a
    /// Reconstruction.
    ///
    /// points: (N, 3) float32 or float64, the observed surface points in the camera frame
    ///     (OpenCV axes: x right, y down, z forward), metres.
    /// depth: (H, W) depth image instead of points: float metres, or uint16 millimetres (the
    ///     sensor format); 0, negative and non-finite values mean no measurement.
    /// intrinsics: the depth camera's pinhole parameters in pixels, (fx, fy, cx, cy) or the 3x3
    ///     matrix K; required with depth.
    /// mask: (H, W) boolean (or integer, non-zero = object) mask of the object's pixels; optional.
    ///
    /// Raises kinediff.InputError (a ValueError) for an empty cloud, NaN or infinite points, a
    /// wrong shape or dtype, or a depth image with no valid pixel in the mask.
    #[pyo3(signature = (points=None, *, depth=None, intrinsics=None, mask=None))]
    fn reconstruct(
        &self,
        py: Python<'_>,
        points: Option<&Bound<'_, PyAny>>,
        depth: Option<&Bound<'_, PyAny>>,
        intrinsics: Option<&Bound<'_, PyAny>>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Reconstruction> {
        let (pts, source) = match (points, depth) {
            (Some(p), None) => {
                if intrinsics.is_some() || mask.is_some() {
                    return Err(input("intrinsics and mask go with depth=, not with points="));
                }
                (arrays::points(p, "points")?, Source::Cloud)
            }
            (None, Some(d)) => depth_points(d, intrinsics, mask)?,
            (Some(_), Some(_)) => return Err(input("give points= or depth=, not both")),
            (None, None) => return Err(input("give points=(N, 3) metres, or depth=(H, W) with intrinsics=")),
        };
        let (models, cfg) = (self.models.clone(), self.cfg.clone());
        let out = py.detach(|| Outputs::compute(&models, &pts, &cfg)).map_err(recon_err)?;
        Ok(Reconstruction { models, out, points: pts, source, cfg, load_ms: self.load_ms })
    }

    /// The category of the models.
    #[getter]
    fn category(&self) -> &str {
        self.models.category()
    }

    /// The folder the models were loaded from.
    #[getter]
    fn models(&self) -> PathBuf {
        tidy(&self.models.dir)
    }

    /// Part names, in label order (part 0 is the base).
    #[getter]
    fn part_names(&self) -> Vec<String> {
        self.models.vae.part_names().to_vec()
    }

    /// Joint names, in the order of every joint-state vector.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.models.vae.kinematics().joints.iter().map(|j| j.name.clone()).collect()
    }

    /// Refinement rounds.
    #[getter]
    fn rounds(&self) -> usize {
        self.cfg.rounds
    }

    /// Pose modes reconstructed.
    #[getter]
    fn pose_modes(&self) -> usize {
        self.cfg.pose_modes
    }

    /// Adam steps of the latent fit in each round (0: none; by default the model set's
    /// inference.toml).
    #[getter]
    fn fit_latent(&self) -> usize {
        self.cfg.latent_fit.iterations
    }

    /// Seed of every random choice.
    #[getter]
    fn seed(&self) -> u64 {
        self.cfg.seed
    }

    /// Time the models took to load (ms).
    #[getter]
    fn load_ms(&self) -> f64 {
        self.load_ms
    }

    fn __repr__(&self) -> String {
        format!(
            "Reconstructor('{}', models='{}', rounds={}, pose_modes={}, seed={}, fit_latent={})",
            self.models.category(),
            tidy(&self.models.dir).display(),
            self.cfg.rounds,
            self.cfg.pose_modes,
            self.cfg.seed,
            self.cfg.latent_fit.iterations
        )
    }
}

/// `path` without `..` and symbolic links where it exists.
pub fn tidy(path: &std::path::Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

/// The pinhole parameters of `obj`: `(fx, fy, cx, cy)` or a 3x3 matrix K.
fn pinhole(obj: &Bound<'_, PyAny>, w: u32, h: u32) -> PyResult<Intrinsics> {
    let arr = arrays::as_ndarray(obj, "intrinsics")?;
    let np = arr.py().import("numpy")?;
    let v: Vec<f64> = np.call_method1("ravel", (np.call_method1("asarray", (&arr, "float64"))?,))?.extract()?;
    let (fx, fy, cx, cy) = match arr.shape() {
        [4] => (v[0], v[1], v[2], v[3]),
        [3, 3] => (v[0], v[4], v[2], v[5]),
        s => return Err(input(format!("intrinsics must be (fx, fy, cx, cy) or a 3x3 matrix K, not shape {s:?}"))),
    };
    let intr = Intrinsics { fx: fx as f32, fy: fy as f32, cx: cx as f32, cy: cy as f32, width: w, height: h };
    let bad = |_| input(format!("intrinsics: fx and fy must be positive, cx and cy finite ({fx}, {fy}, {cx}, {cy})"));
    intr.validate().map_err(bad)?;
    Ok(intr)
}

/// A depth image's camera-frame points, as `kinediff reconstruct --input depth --mask` reads them.
fn depth_points(
    depth: &Bound<'_, PyAny>,
    intrinsics: Option<&Bound<'_, PyAny>>,
    mask: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Vec<Vec3>, Source)> {
    let (d, w, h) = arrays::depth_image(depth)?;
    let Some(k) = intrinsics else {
        return Err(input("a depth image needs the camera intrinsics= (fx, fy, cx, cy) in pixels"));
    };
    let intr = pinhole(k, w, h)?;
    let m = mask.map(|m| arrays::mask(m, w, h)).transpose()?;
    let pts = depth_to_points(&d, &intr, m.as_deref());
    if pts.is_empty() {
        return Err(input("the depth image has no valid pixel (finite, above 0) inside the mask"));
    }
    Ok((pts, Source::Depth(intr)))
}
