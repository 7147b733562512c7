//! `kinediff.data` and `kinediff.categories()`: synthetic datasets generated as by
//! `kinediff data generate`, and a dataset's views and samples read back as dicts of arrays.

use crate::arrays::{joint_dict, pose_array, poses_array, vec_f64};
use crate::errors::{Kind, data_err, input};
use kinediff_data::dataset::{Existing, GenerateConfig, Progress, StateEntry, ViewMeta, generate as generate_dataset};
use kinediff_data::files::{open_npz, read_depth_png, read_json};
use kinediff_data::sensor_noise::SensorNoise;
use kinediff_data::{Category, DataError};
use numpy::IntoPyArray;
use numpy::ndarray::ArrayD;
use numpy::prelude::*;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The procedural categories, in the order of the paper's tables.
#[pyfunction]
pub fn categories() -> Vec<&'static str> {
    Category::ALL.iter().map(|c| c.name()).collect()
}

/// Where the pretrained models of `category` are looked for by default.
#[pyfunction]
pub fn default_models_dir(category: &str) -> PathBuf {
    crate::reconstructor::tidy(&kinediff_recon::model_set::default_models_dir(category))
}

/// Progress of a generation run handed to a Python callable `(done, total)`.
struct Callback {
    f: Option<Py<PyAny>>,
    done: AtomicUsize,
    total: AtomicUsize,
    error: Mutex<Option<PyErr>>,
}

impl Callback {
    fn call(&self) {
        let Some(f) = &self.f else { return };
        let (done, total) = (self.done.load(Ordering::SeqCst), self.total.load(Ordering::SeqCst));
        Python::attach(|py| {
            if let Err(e) = f.call1(py, (done, total)) {
                self.error.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(e);
            }
        });
    }
}

impl Progress for Callback {
    fn start(&self, total: usize, done: usize) {
        self.total.store(total, Ordering::SeqCst);
        self.done.store(done, Ordering::SeqCst);
        self.call();
    }

    fn tick(&self) {
        self.done.fetch_add(1, Ordering::SeqCst);
        self.call();
    }
}

/// Generates a dataset (the native half of kinediff.data.generate; see its docstring).
#[pyfunction]
#[pyo3(signature = (category, out, instances, states, views, seed, noise, sdf_samples, sdf_near_fraction,
    surface_samples, test_fraction, urdf, existing, threads, progress))]
#[allow(clippy::too_many_arguments)]
pub fn generate<'py>(
    py: Python<'py>,
    category: &str,
    out: PathBuf,
    instances: usize,
    states: usize,
    views: usize,
    seed: u64,
    noise: bool,
    sdf_samples: usize,
    sdf_near_fraction: f32,
    surface_samples: usize,
    test_fraction: f32,
    urdf: Vec<PathBuf>,
    existing: &str,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    if urdf.is_empty() {
        Category::parse(category).map_err(data_err)?;
    }
    let instances = if urdf.is_empty() { instances } else { urdf.len() };
    let mut cfg = GenerateConfig::new(category, instances, states, views, seed);
    cfg.urdf = urdf.iter().map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone())).collect();
    cfg.sdf.count = sdf_samples;
    cfg.sdf.near_fraction = sdf_near_fraction;
    cfg.surface_samples = surface_samples;
    cfg.test_fraction = test_fraction;
    if noise {
        cfg.view.noise = Some(SensorNoise::default());
    }
    let existing = match existing {
        "refuse" => Existing::Refuse,
        "overwrite" => Existing::Overwrite,
        "resume" => Existing::Resume,
        other => return Err(input(format!("existing must be 'refuse', 'overwrite' or 'resume', not '{other}'"))),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| Kind::Model.err(format!("starting {threads:?} worker threads: {e}")))?;
    let cb = Callback { f: progress, done: AtomicUsize::new(0), total: AtomicUsize::new(0), error: Mutex::new(None) };
    let manifest = py.detach(|| pool.install(|| generate_dataset(&cfg, &out, existing, &cb))).map_err(|e| match e {
        DataError::Invalid(m) if m.contains("not empty") => Kind::Exists.err(m),
        e => data_err(e),
    })?;
    if let Some(e) = cb.error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let text = serde_json::to_string(&manifest).map_err(|e| Kind::Model.err(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// Every array of an NPZ archive into `d`, under `prefix + name`: floats as float32, the rest as
/// uint8 (labels).
fn npz_into(d: &Bound<'_, PyDict>, path: &Path, prefix: &str) -> PyResult<()> {
    let py = d.py();
    let mut npz = open_npz(path).map_err(data_err)?;
    for key in npz.names() {
        let a = npz.array(&key).map_err(data_err)?;
        let fail = |e: String| data_err(DataError::format(path, format!("array '{key}': {e}")));
        let shape = numpy::ndarray::IxDyn(&a.shape);
        let value = if a.dtype.kind == 'f' {
            ArrayD::from_shape_vec(shape, a.to_f32()).map_err(|e| fail(e.to_string()))?.into_pyarray(py).into_any()
        } else {
            let bytes = a.to_u8().map_err(fail)?;
            ArrayD::from_shape_vec(shape, bytes).map_err(|e| fail(e.to_string()))?.into_pyarray(py).into_any()
        };
        d.set_item(format!("{prefix}{key}"), value)?;
    }
    Ok(())
}

/// `path` without the `suffixes` it ends with (the first that matches).
fn stem_of(path: &Path, suffixes: &[&str]) -> PathBuf {
    let s = path.to_string_lossy();
    for suf in suffixes {
        if let Some(stem) = s.strip_suffix(suf) {
            return PathBuf::from(stem);
        }
    }
    path.to_path_buf()
}

fn must_exist(path: &Path) -> PyResult<()> {
    if path.is_file() { Ok(()) } else { Err(Kind::NotFound.err(format!("{}: no such file", path.display()))) }
}

/// The files `stem + ext` for every `ext`, all of which must exist.
fn files_of<const N: usize>(stem: &Path, exts: [&str; N]) -> PyResult<[PathBuf; N]> {
    let files = exts.map(|ext| PathBuf::from(format!("{}{ext}", stem.display())));
    files.iter().try_for_each(|f| must_exist(f))?;
    Ok(files)
}

/// One dataset view as a dict of arrays (the native half of kinediff.data.load_view).
#[pyfunction]
pub fn load_view<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let stem = stem_of(&path, &[".depth.png", ".label.png", ".npz", ".json"]);
    let [npz, meta, depth_png, label_png] = files_of(&stem, [".npz", ".json", ".depth.png", ".label.png"])?;
    let m: ViewMeta = read_json(&meta).map_err(data_err)?;
    let d = PyDict::new(py);
    d.set_item("id", &m.id)?;
    npz_into(&d, &npz, "")?;
    let (depth, w, h) = read_depth_png(&depth_png).map_err(data_err)?;
    d.set_item("depth", numpy::PyArray1::from_vec(py, depth).reshape([h as usize, w as usize])?)?;
    let labels = image::open(&label_png)
        .map_err(|e| data_err(DataError::format(&label_png, format!("unreadable PNG: {e}"))))?
        .into_luma8();
    let (lw, lh) = labels.dimensions();
    d.set_item("label_image", numpy::PyArray1::from_vec(py, labels.into_raw()).reshape([lh as usize, lw as usize])?)?;
    let i = &m.intrinsics;
    d.set_item("intrinsics", vec_f64(py, &[i.fx, i.fy, i.cx, i.cy]))?;
    d.set_item("image_size", (i.width, i.height))?;
    d.set_item("base_pose", pose_array(py, &m.viewpoint.base_pose))?;
    d.set_item("part_poses", poses_array(py, &m.part_poses))?;
    let joints = PyList::empty(py);
    for j in &m.joints {
        joints.append(joint_dict(py, &j.name, j.kind, j.parent, j.child, j.axis, j.origin, j.state, j.limits)?)?;
    }
    d.set_item("joints", joints)?;
    d.set_item("joint_states", vec_f64(py, &m.joints.iter().map(|j| j.state).collect::<Vec<_>>()))?;
    d.set_item("visible_ratio", m.visible_ratio as f64)?;
    d.set_item("noisy", m.noisy)?;
    d.set_item("instance", m.instance)?;
    d.set_item("state", m.state)?;
    let v = &m.viewpoint;
    d.set_item("viewpoint", (v.azimuth_deg as f64, v.elevation_deg as f64, v.distance_m as f64))?;
    Ok(d)
}

/// One dataset (instance, state) sample as a dict of arrays (the native half of
/// kinediff.data.load_sample).
#[pyfunction]
pub fn load_sample<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let stem = stem_of(&path, &[".surface.npz", ".sdf.npz", ".state.json"]);
    let [surface, sdf, state] = files_of(&stem, [".surface.npz", ".sdf.npz", ".state.json"])?;
    let st: StateEntry = read_json(&state).map_err(data_err)?;
    let d = PyDict::new(py);
    d.set_item("id", stem.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default())?;
    npz_into(&d, &surface, "")?;
    npz_into(&d, &sdf, "sdf_")?;
    d.set_item("joint_states", vec_f64(py, &st.q))?;
    d.set_item("heldout", st.heldout)?;
    d.set_item("views", st.views.iter().map(|v| v.id.clone()).collect::<Vec<_>>())?;
    Ok(d)
}

/// A PNG image as an array: 16-bit grey as (H, W) uint16 (a depth PNG's millimetres), 8-bit
/// grey as (H, W) uint8, colour as (H, W, 3) or (H, W, 4) uint8.
#[pyfunction]
pub fn read_image<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyAny>> {
    must_exist(&path)?;
    let img = image::open(&path).map_err(|e| data_err(DataError::format(&path, format!("unreadable image: {e}"))))?;
    let (w, h) = (img.width() as usize, img.height() as usize);
    use image::DynamicImage::{ImageLuma8, ImageLuma16, ImageRgba8};
    let array = |v, dims: &[usize]| numpy::PyArray1::from_vec(py, v).reshape(dims).map(|a| a.into_any());
    Ok(match img {
        ImageLuma16(i) => numpy::PyArray1::from_vec(py, i.into_raw()).reshape([h, w])?.into_any(),
        ImageLuma8(i) => array(i.into_raw(), &[h, w])?,
        ImageRgba8(i) => array(i.into_raw(), &[h, w, 4])?,
        other => array(other.into_rgb8().into_raw(), &[h, w, 3])?,
    })
}
