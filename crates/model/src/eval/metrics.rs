//! The figures every evaluation shares: Chamfer pairs ([`Cd`], x1000 in the truth's unit
//! sphere, both conventions of docs/design.md "Metrics"), the ground truth of a dataset state
//! ([`Truth`]), a decoded mesh against it ([`compare_mesh`]) and the statistics of a figure over
//! shapes or views ([`mean`], [`mean_cd`], [`median`], [`Stat`]).

use crate::error::{ModelError, Result};
use crate::shape_prior::meshing::PartMeshes;
use glam::Vec3;
use kinediff_data::dataset::{StateEntry, derive_seed};
use kinediff_data::files::{npz_array, open_npz};
use kinediff_geom::chamfer::ChamferPair;
use kinediff_geom::part_chamfer::{LabelledPoints, part_chamfer};
use kinediff_geom::sampling::sample_surface;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A Chamfer pair x1000 (unit-sphere units).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Cd {
    /// CD-L1 x1000 (the paper's text).
    pub l1: f64,
    /// CD-L2 x1000 (A-SDF's code).
    pub l2: f64,
}

impl From<ChamferPair> for Cd {
    fn from(c: ChamferPair) -> Self {
        Self { l1: c.l1 * 1000.0, l2: c.l2 * 1000.0 }
    }
}

/// Ground truth of one (instance, state): its surface samples (canonical metres) and labels.
pub struct Truth {
    /// Surface points, canonical metres.
    pub points: Vec<Vec3>,
    /// Part label of every point.
    pub labels: Vec<u32>,
}

/// Reads a state's `surface.npz`.
pub fn read_truth(dir: &Path, st: &StateEntry) -> Result<Truth> {
    let path = dir.join(&st.surface);
    let mut npz = open_npz(&path)?;
    let pts = npz_array::<f32>(&mut npz, &path, "points")?;
    let labels = npz_array::<u8>(&mut npz, &path, "labels")?;
    let n = pts.shape()[0];
    if pts.ndim() != 2 || pts.shape()[1] != 3 || labels.len() != n || n == 0 {
        return Err(ModelError::Invalid(format!(
            "{}: 'points' {:?} and 'labels' {:?} do not describe N > 0 labelled points",
            path.display(),
            pts.shape(),
            labels.shape()
        )));
    }
    let v: Vec<f32> = pts.iter().copied().collect();
    Ok(Truth {
        points: v.chunks_exact(3).map(Vec3::from_slice).collect(),
        labels: labels.iter().map(|&l| l as u32).collect(),
    })
}

/// CD-w, CD-s and CD-m (x1000, unit sphere of the truth) of a decoded mesh against the ground
/// truth, from `samples` area-weighted mesh samples; all `None` for an empty mesh (counted by
/// the callers, never given a value).
pub fn compare_mesh(meshes: &PartMeshes, truth: &Truth, samples: usize, seed: u64) -> Result<(Option<Cd>, Option<Cd>, Option<Cd>)> {
    let (pred_pts, pred_labels) = labelled_samples(meshes, samples, seed)?;
    if pred_pts.is_empty() {
        return Ok((None, None, None));
    }
    let c = part_chamfer(
        LabelledPoints { points: &pred_pts, labels: &pred_labels },
        LabelledPoints { points: &truth.points, labels: &truth.labels },
        |l| l == 0,
    )
    .map_err(|e| ModelError::Invalid(e.to_string()))?;
    Ok((Some(c.whole.into()), c.static_parts.map(Cd::from), c.movable_parts.map(Cd::from)))
}

/// `n` area-weighted samples of the object mesh with their faces' part labels (empty for an
/// empty mesh).
pub fn labelled_samples(meshes: &PartMeshes, n: usize, seed: u64) -> Result<(Vec<Vec3>, Vec<u32>)> {
    if meshes.object.is_empty() || meshes.object.area() <= 0.0 {
        return Ok((Vec::new(), Vec::new()));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x5A3]));
    let s = sample_surface(&meshes.object, n, &mut rng)
        .map_err(|e| ModelError::Invalid(format!("sampling the mesh: {e}")))?;
    Ok(s.into_iter().map(|(p, f)| (p, meshes.face_labels[f as usize])).unzip())
}

/// Mean of the values (`None` when there are none).
pub fn mean(v: impl IntoIterator<Item = f64>) -> Option<f64> {
    let (s, n) = v.into_iter().fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    (n > 0).then(|| s / n as f64)
}

/// Mean of Chamfer pairs (`None` when there are none).
pub fn mean_cd<'a>(v: impl Iterator<Item = &'a Cd> + Clone) -> Option<Cd> {
    Some(Cd { l1: mean(v.clone().map(|c| c.l1))?, l2: mean(v.map(|c| c.l2))? })
}

/// Median of a slice (0 when empty; the mean of the two middle values for even lengths).
pub fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mut s = v.to_vec();
    s.sort_by(|a, b| a.total_cmp(b));
    let n = s.len();
    if n % 2 == 1 { s[n / 2] } else { 0.5 * (s[n / 2 - 1] + s[n / 2]) }
}

/// [`median`] of f32 values (computed in f64).
pub fn median_f32(v: &[f32]) -> f32 {
    median(&v.iter().map(|x| *x as f64).collect::<Vec<_>>()) as f32
}

/// Mean and median of a figure over views (and joints).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stat {
    /// Mean.
    pub mean: f32,
    /// Median.
    pub median: f32,
    /// Values averaged.
    pub n: usize,
}

impl Stat {
    /// The statistic of `v`; `None` when empty.
    pub fn of(v: &[f32]) -> Option<Self> {
        if v.is_empty() {
            return None;
        }
        Some(Self { mean: v.iter().sum::<f32>() / v.len() as f32, median: median_f32(v), n: v.len() })
    }
}

