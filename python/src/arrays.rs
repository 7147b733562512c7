//! NumPy arrays to and from the workspace's types: points `(N, 3)`, depth images `(H, W)`,
//! poses as 4x4 matrices, meshes as `(V, 3)` float32 vertices and `(F, 3)` int32 faces.

use crate::errors::input;
use glam::Vec3;
use kinediff_geom::{JointKind, Pose, TriMesh};
use numpy::ndarray::{Array2, Array3};
use numpy::prelude::*;
use numpy::{PyArray1, PyArray2, PyArray3, PyUntypedArray};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `obj` as a NumPy array (lists and other array-likes are converted as `numpy.asarray` does).
pub fn as_ndarray<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Bound<'py, PyUntypedArray>> {
    let np = obj.py().import("numpy")?;
    let arr = np.call_method1("asarray", (obj,)).map_err(|e| input(format!("{name}: not an array ({e})")))?;
    Ok(arr.cast_into::<PyUntypedArray>()?)
}

/// The dtype's kind character (`f` float, `u` unsigned, `i` signed, `b` boolean) and name.
fn dtype_of(arr: &Bound<'_, PyUntypedArray>) -> (u8, String) {
    let d = arr.dtype();
    (d.kind(), d.to_string())
}

/// `arr` converted to a C-contiguous array of `dtype` (a NumPy dtype name), then read as `T`.
fn contiguous<T: numpy::Element + Copy>(arr: &Bound<'_, PyUntypedArray>, dtype: &str) -> PyResult<Vec<T>> {
    let np = arr.py().import("numpy")?;
    let c = np.call_method1("ascontiguousarray", (arr, dtype))?;
    let typed = c.cast_into::<numpy::PyArrayDyn<T>>()?;
    let ro = typed.readonly();
    Ok(ro.as_slice()?.to_vec())
}

/// A float32 or float64 `(N, 3)` array of points as `Vec3` (float64 rounded to float32).
pub fn points(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<Vec3>> {
    let arr = as_ndarray(obj, name)?;
    let (kind, dtype) = dtype_of(&arr);
    if kind != b'f' {
        return Err(input(format!("{name} must be float32 or float64 (metres), not {dtype}")));
    }
    if arr.ndim() != 2 || arr.shape()[1] != 3 {
        return Err(input(format!("{name} must have shape (N, 3), not {:?}", arr.shape())));
    }
    let flat = contiguous::<f32>(&arr, "float32")?;
    Ok(flat.chunks_exact(3).map(Vec3::from_slice).collect())
}

/// A depth image in metres, row-major, with its width and height: float metres, or uint16
/// millimetres (the sensor format, converted as a 16-bit depth PNG is read).
pub fn depth_image(obj: &Bound<'_, PyAny>) -> PyResult<(Vec<f32>, u32, u32)> {
    let arr = as_ndarray(obj, "depth")?;
    let (kind, dtype) = dtype_of(&arr);
    if arr.ndim() != 2 || arr.shape().contains(&0) {
        return Err(input(format!("depth must be an image of shape (H, W), not {:?}", arr.shape())));
    }
    let (h, w) = (arr.shape()[0] as u32, arr.shape()[1] as u32);
    let depth = match (kind, dtype.as_str()) {
        (b'f', _) => contiguous::<f32>(&arr, "float32")?,
        (b'u', "uint16") => {
            contiguous::<u16>(&arr, "uint16")?.into_iter().map(kinediff_data::files::depth_mm_to_m).collect()
        }
        _ => return Err(input(format!("depth must be float metres or uint16 millimetres, not {dtype}"))),
    };
    Ok((depth, w, h))
}

/// A boolean object mask (or any integer array, non-zero = object) of `h x w` pixels.
pub fn mask(obj: &Bound<'_, PyAny>, w: u32, h: u32) -> PyResult<Vec<bool>> {
    let arr = as_ndarray(obj, "mask")?;
    let (kind, dtype) = dtype_of(&arr);
    if arr.shape() != [h as usize, w as usize] {
        return Err(input(format!("mask has shape {:?} but the depth image ({h}, {w})", arr.shape())));
    }
    match kind {
        b'b' => contiguous::<bool>(&arr, "bool"),
        b'u' | b'i' => {
            let np = arr.py().import("numpy")?;
            let nonzero = np.call_method1("not_equal", (&arr, 0))?.cast_into::<PyUntypedArray>()?;
            contiguous::<bool>(&nonzero, "bool")
        }
        _ => Err(input(format!("mask must be boolean (or integer, non-zero = object), not {dtype}"))),
    }
}

/// Joint states: a 1-D array of `n` finite values (radians / metres).
pub fn joint_states(obj: &Bound<'_, PyAny>, n: usize, name: &str) -> PyResult<Vec<f32>> {
    let arr = as_ndarray(obj, name)?;
    let (kind, dtype) = dtype_of(&arr);
    if !matches!(kind, b'f' | b'i' | b'u') {
        return Err(input(format!("{name} must be numbers (radians / metres), not {dtype}")));
    }
    if arr.shape() != [n] {
        return Err(input(format!("{name} must have shape ({n},): one value per joint, not {:?}", arr.shape())));
    }
    let q = contiguous::<f32>(&arr, "float32")?;
    if let Some(i) = q.iter().position(|v| !v.is_finite()) {
        return Err(input(format!("{name}[{i}] is not finite")));
    }
    Ok(q)
}

/// A pose as its 4x4 homogeneous matrix (float64).
pub fn pose_matrix(p: &Pose) -> [[f64; 4]; 4] {
    let mut m = [[0.0; 4]; 4];
    for (r, row) in m.iter_mut().enumerate().take(3) {
        for (c, v) in row.iter_mut().enumerate().take(3) {
            *v = p.rot.col(c)[r] as f64;
        }
        row[3] = p.trans[r] as f64;
    }
    m[3][3] = 1.0;
    m
}

/// One pose as a `(4, 4)` float64 array.
pub fn pose_array<'py>(py: Python<'py>, p: &Pose) -> Bound<'py, PyArray2<f64>> {
    let m = pose_matrix(p);
    Array2::from_shape_fn((4, 4), |(r, c)| m[r][c]).into_pyarray(py)
}

/// Poses as a `(K, 4, 4)` float64 array.
pub fn poses_array<'py>(py: Python<'py>, poses: &[Pose]) -> Bound<'py, PyArray3<f64>> {
    let ms: Vec<_> = poses.iter().map(pose_matrix).collect();
    Array3::from_shape_fn((ms.len(), 4, 4), |(k, r, c)| ms[k][r][c]).into_pyarray(py)
}

/// A vector as a float64 array.
pub fn vec_f64<'py>(py: Python<'py>, v: &[f32]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v.iter().map(|x| *x as f64).collect())
}

/// A 3-vector as a `(3,)` float64 array.
pub fn vec3<'py>(py: Python<'py>, v: Vec3) -> Bound<'py, PyArray1<f64>> {
    vec_f64(py, &v.to_array())
}

/// Points as an `(N, 3)` float32 array.
pub fn points_array<'py>(py: Python<'py>, pts: &[Vec3]) -> Bound<'py, PyArray2<f32>> {
    Array2::from_shape_fn((pts.len(), 3), |(i, c)| pts[i][c]).into_pyarray(py)
}

/// One joint as a dict: name, type ("revolute" / "prismatic"), parent, child, axis, origin,
/// state, limits (camera frame: the caller's values).
#[allow(clippy::too_many_arguments)]
pub fn joint_dict<'py>(
    py: Python<'py>,
    name: &str,
    kind: JointKind,
    parent: impl IntoPyObject<'py>,
    child: impl IntoPyObject<'py>,
    axis: Vec3,
    origin: Vec3,
    state: f32,
    limits: [f32; 2],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", name)?;
    d.set_item(
        "type",
        match kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        },
    )?;
    d.set_item("parent", parent)?;
    d.set_item("child", child)?;
    d.set_item("axis", vec3(py, axis))?;
    d.set_item("origin", vec3(py, origin))?;
    d.set_item("state", state as f64)?;
    d.set_item("limits", vec_f64(py, &limits))?;
    Ok(d)
}

/// A mesh as `(vertices (V, 3) float32, faces (F, 3) int32)`.
pub fn mesh_arrays<'py>(py: Python<'py>, m: &TriMesh) -> (Bound<'py, PyArray2<f32>>, Bound<'py, PyArray2<i32>>) {
    let faces = Array2::from_shape_fn((m.faces.len(), 3), |(f, c)| m.faces[f][c] as i32);
    (points_array(py, &m.vertices), faces.into_pyarray(py))
}
