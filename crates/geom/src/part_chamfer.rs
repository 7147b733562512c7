//! CD-w, CD-s and CD-m (docs/design.md "Metrics"): Chamfer distances of a part-labelled prediction
//! against a part-labelled ground truth, on the whole object, its static parts and its movable
//! parts, after A-SDF's unit-sphere normalisation of the ground truth.

use crate::chamfer::{ChamferPair, UnitSphereNormalizer, chamfer_both};
use crate::error::GeomError;
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Part-labelled surface points (`labels[i]` is the part of `points[i]`).
#[derive(Clone, Copy, Debug)]
pub struct LabelledPoints<'a> {
    /// Positions.
    pub points: &'a [Vec3],
    /// Part label of each position.
    pub labels: &'a [u32],
}

/// Chamfer distances (un-scaled, unit-sphere units) of one shape.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PartChamfer {
    /// CD-w: the whole object.
    pub whole: ChamferPair,
    /// CD-s: the static parts; `None` when the prediction has no point there.
    pub static_parts: Option<ChamferPair>,
    /// CD-m: the movable parts; `None` when the prediction has no point there.
    pub movable_parts: Option<ChamferPair>,
}

/// CD-w / CD-s / CD-m of `pred` against `gt`: both are mapped by the ground truth's unit-sphere
/// transform; a part counts as static when `is_static(label)`.
pub fn part_chamfer(
    pred: LabelledPoints<'_>,
    gt: LabelledPoints<'_>,
    is_static: impl Fn(u32) -> bool,
) -> Result<PartChamfer, GeomError> {
    for (what, s) in [("prediction", &pred), ("ground truth", &gt)] {
        if s.points.len() != s.labels.len() {
            return Err(GeomError::Invalid(format!(
                "part Chamfer: the {what} has {} points but {} labels",
                s.points.len(),
                s.labels.len()
            )));
        }
    }
    let norm = UnitSphereNormalizer::from_points(gt.points)?;
    let p = norm.apply(pred.points);
    let g = norm.apply(gt.points);
    let whole = chamfer_both(&p, &g)?;
    let subset = |pts: &[Vec3], labels: &[u32], want_static: bool| -> Vec<Vec3> {
        pts.iter().zip(labels).filter(|(_, l)| is_static(**l) == want_static).map(|(p, _)| *p).collect()
    };
    let side = |want_static: bool| -> Result<Option<ChamferPair>, GeomError> {
        let gs = subset(&g, gt.labels, want_static);
        if gs.is_empty() {
            return Err(GeomError::Invalid(format!(
                "part Chamfer: the ground truth has no {} point",
                if want_static { "static" } else { "movable" }
            )));
        }
        let ps = subset(&p, pred.labels, want_static);
        if ps.is_empty() { Ok(None) } else { chamfer_both(&ps, &gs).map(Some) }
    };
    let static_parts = side(true)?;
    let movable_parts = side(false)?;
    Ok(PartChamfer { whole, static_parts, movable_parts })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(offset: Vec3, n: usize) -> Vec<Vec3> {
        (0..n * n).map(|i| offset + Vec3::new((i % n) as f32 / n as f32, (i / n) as f32 / n as f32, 0.0)).collect()
    }

    #[test]
    fn identical_labelled_sets_score_zero_and_a_moved_part_counts_only_in_cd_m() {
        let mut pts = grid(Vec3::ZERO, 20);
        pts.extend(grid(Vec3::new(0.0, 0.0, 1.0), 20));
        let labels: Vec<u32> = (0..800).map(|i| (i >= 400) as u32).collect();
        let gt = LabelledPoints { points: &pts, labels: &labels };
        let same = part_chamfer(gt, gt, |l| l == 0).unwrap();
        assert_eq!(same.whole.l2, 0.0);
        assert_eq!(same.movable_parts.unwrap().l1, 0.0);

        let moved: Vec<Vec3> =
            pts.iter().zip(&labels).map(|(p, l)| if *l == 1 { *p + Vec3::new(0.0, 0.0, 0.1) } else { *p }).collect();
        let r = part_chamfer(LabelledPoints { points: &moved, labels: &labels }, gt, |l| l == 0).unwrap();
        assert_eq!(r.static_parts.unwrap().l2, 0.0);
        let m = r.movable_parts.unwrap();
        assert!(m.l1 > 0.0 && r.whole.l1 > 0.0 && r.whole.l1 < m.l1);
    }

    #[test]
    fn a_prediction_without_movable_points_has_no_cd_m_and_mismatched_labels_are_refused() {
        let pts = grid(Vec3::ZERO, 10);
        let gl: Vec<u32> = (0..100).map(|i| (i % 2) as u32).collect();
        let pl = vec![0u32; 100];
        let gt = LabelledPoints { points: &pts, labels: &gl };
        let r = part_chamfer(LabelledPoints { points: &pts, labels: &pl }, gt, |l| l == 0).unwrap();
        assert!(r.movable_parts.is_none() && r.static_parts.is_some());
        let bad = part_chamfer(LabelledPoints { points: &pts, labels: &pl[..5] }, gt, |l| l == 0);
        assert!(bad.unwrap_err().to_string().contains("5 labels"));
    }
}
