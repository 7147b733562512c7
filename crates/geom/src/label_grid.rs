//! Labels of a few scattered points spread over a grid, to label millions of other points by a
//! cell lookup instead of a nearest-neighbour search each (an observed depth view's parts from
//! the decoder's labels of a subsample).

use crate::chamfer::nearest_indices;
use crate::error::GeomError;
use glam::{UVec3, Vec3};

/// A grid over the labelled points' bounds whose every cell holds the label of the labelled point
/// nearest its centre.
#[derive(Debug, Clone)]
pub struct LabelGrid {
    lo: Vec3,
    cell: f32,
    dims: UVec3,
    labels: Vec<u32>,
}

impl LabelGrid {
    /// The grid of about `cells` cubes over `points`, labelled `labels`.
    pub fn new(points: &[Vec3], labels: &[u32], cells: usize) -> Result<Self, GeomError> {
        if points.len() != labels.len() {
            return Err(GeomError::Invalid(format!("label grid: {} labels for {} points", labels.len(), points.len())));
        }
        if points.is_empty() {
            return Err(GeomError::Invalid("label grid: no labelled points".into()));
        }
        let (lo, hi) = points.iter().fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let size = (hi - lo).max(Vec3::splat(1e-6));
        let cell = ((size.x * size.y * size.z) / cells.max(1) as f32).cbrt().min(size.max_element() / 4.0).max(1e-6);
        let dims = (size / cell).ceil().max(Vec3::ONE).as_uvec3();
        let centres: Vec<Vec3> = (0..dims.z)
            .flat_map(|k| (0..dims.y).flat_map(move |j| (0..dims.x).map(move |i| UVec3::new(i, j, k))))
            .map(|c| lo + (c.as_vec3() + 0.5) * cell)
            .collect();
        let nearest = nearest_indices(&centres, points)?;
        Ok(Self { lo, cell, dims, labels: nearest.into_iter().map(|n| labels[n]).collect() })
    }

    /// The label of the cell holding `p` (a point outside the grid: of the nearest border cell).
    pub fn label(&self, p: Vec3) -> u32 {
        let c = ((p - self.lo) / self.cell).floor();
        let idx = |v: f32, n: u32| (v.max(0.0) as u32).min(n - 1);
        let (i, j, k) = (idx(c.x, self.dims.x), idx(c.y, self.dims.y), idx(c.z, self.dims.z));
        self.labels[((k * self.dims.y + j) * self.dims.x + i) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two clusters labelled 0 and 1: points near each take its label, far outside the bounds
    /// too; mismatched inputs are refused.
    #[test]
    fn points_take_the_label_of_the_nearest_labelled_cluster() {
        let a: Vec<Vec3> = (0..100).map(|i| Vec3::new(-0.5 + 0.001 * i as f32, 0.0, 0.0)).collect();
        let b: Vec<Vec3> = (0..100).map(|i| Vec3::new(0.4 + 0.001 * i as f32, 0.1, 0.0)).collect();
        let labels: Vec<u32> = (0..200).map(|i| (i >= 100) as u32).collect();
        let grid = LabelGrid::new(&[a, b].concat(), &labels, 4096).unwrap();
        assert_eq!(grid.label(Vec3::new(-0.45, 0.01, 0.0)), 0);
        assert_eq!(grid.label(Vec3::new(0.45, 0.09, 0.0)), 1);
        assert_eq!(grid.label(Vec3::new(-9.0, 0.0, 5.0)), 0);
        assert_eq!(grid.label(Vec3::new(9.0, 0.1, -5.0)), 1);
        assert!(LabelGrid::new(&[Vec3::ZERO], &[0, 1], 10).is_err());
        assert!(LabelGrid::new(&[], &[], 10).is_err());
    }
}
