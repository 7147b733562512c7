//! Nearest-neighbour Chamfer distances (both conventions of docs/design.md "Metrics") and A-SDF's
//! unit-sphere normalisation.
//!
//! Values are un-scaled: reports multiply by 1000.

use crate::error::GeomError;
use glam::Vec3;
use kiddo::{ImmutableKdTree, SquaredEuclidean};

/// Both Chamfer conventions for one pair of point sets.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ChamferPair {
    /// The paper's CD-L1: mean of the two directional mean Euclidean distances.
    pub l1: f64,
    /// A-SDF's CD-L2: sum of the two directional mean squared distances.
    pub l2: f64,
}

fn check_points(pts: &[Vec3], what: &str) -> Result<(), GeomError> {
    if pts.is_empty() {
        return Err(GeomError::Invalid(format!("Chamfer: the {what} point set is empty")));
    }
    if let Some(i) = pts.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::Invalid(format!("Chamfer: {what} point {i} is not finite ({})", pts[i])));
    }
    Ok(())
}

/// For every point of `from`, the index of its nearest point of `to`.
pub fn nearest_indices(from: &[Vec3], to: &[Vec3]) -> Result<Vec<usize>, GeomError> {
    check_points(from, "query")?;
    check_points(to, "target")?;
    let entries: Vec<[f32; 3]> = to.iter().map(|p| p.to_array()).collect();
    let tree: ImmutableKdTree<f32, 3> = ImmutableKdTree::new_from_slice(&entries)
        .map_err(|e| GeomError::Invalid(format!("Chamfer: building the k-d tree failed: {e}")))?;
    let queries: Vec<[f32; 3]> = from.iter().map(|p| p.to_array()).collect();
    let nearest = tree.query_batch(&queries).nearest_one::<SquaredEuclidean<f32>>().execute();
    Ok(nearest.into_iter().map(|n| n.item as usize).collect())
}

/// For every point of `from`, the Euclidean distance to its nearest point of `to`.
pub fn nearest_distances(from: &[Vec3], to: &[Vec3]) -> Result<Vec<f32>, GeomError> {
    // Recomputed from the found item so the value does not carry the tree's f32 squared-distance
    // rounding.
    Ok(from.iter().zip(nearest_indices(from, to)?).map(|(p, n)| p.distance(to[n])).collect())
}

/// Mean distance and mean squared distance from `from` to `to`, accumulated in f64.
fn directional(from: &[Vec3], to: &[Vec3]) -> Result<(f64, f64), GeomError> {
    let d = nearest_distances(from, to)?;
    let n = d.len() as f64;
    let (s, s2) = d.iter().fold((0.0f64, 0.0f64), |(s, s2), &x| (s + x as f64, s2 + (x as f64) * (x as f64)));
    Ok((s / n, s2 / n))
}

/// Both conventions at the cost of one pair of nearest-neighbour passes.
pub fn chamfer_both(a: &[Vec3], b: &[Vec3]) -> Result<ChamferPair, GeomError> {
    let (ab, ab2) = directional(a, b)?;
    let (ba, ba2) = directional(b, a)?;
    Ok(ChamferPair { l1: 0.5 * (ab + ba), l2: ab2 + ba2 })
}

/// CD-L1 (the paper's text): mean of the two directional mean Euclidean nearest-neighbour distances.
pub fn chamfer_l1(a: &[Vec3], b: &[Vec3]) -> Result<f64, GeomError> {
    Ok(chamfer_both(a, b)?.l1)
}

/// CD-L2 (A-SDF's `asdf/metrics/chamfer.py`): sum of the two directional mean squared distances.
pub fn chamfer_l2(a: &[Vec3], b: &[Vec3]) -> Result<f64, GeomError> {
    Ok(chamfer_both(a, b)?.l2)
}

/// A-SDF's unit-sphere transform of a ground truth: `p' = (p - center) * scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitSphereNormalizer {
    /// Centre of the ground truth's axis-aligned bounding box.
    pub center: Vec3,
    /// One over the largest distance of a ground-truth point from `center`.
    pub scale: f32,
}

impl UnitSphereNormalizer {
    /// The transform that maps the ground truth `gt` (mesh vertices or samples) into the unit sphere.
    pub fn from_points(gt: &[Vec3]) -> Result<Self, GeomError> {
        check_points(gt, "ground-truth")?;
        let (lo, hi) = gt.iter().fold((gt[0], gt[0]), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let center = (lo + hi) * 0.5;
        let radius = gt.iter().map(|p| (*p - center).length()).fold(0.0f32, f32::max);
        if radius <= 0.0 {
            return Err(GeomError::Invalid("unit-sphere normalisation: all ground-truth points coincide".into()));
        }
        Ok(Self { center, scale: 1.0 / radius })
    }

    /// One point mapped into the normalised frame.
    #[inline]
    pub fn apply_point(&self, p: Vec3) -> Vec3 {
        (p - self.center) * self.scale
    }

    /// Points mapped into the normalised frame.
    pub fn apply(&self, pts: &[Vec3]) -> Vec<Vec3> {
        pts.iter().map(|p| self.apply_point(*p)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random_points(n: usize, rng: &mut impl Rng) -> Vec<Vec3> {
        (0..n)
            .map(|_| Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-0.5..0.5)))
            .collect()
    }

    fn brute_nearest(from: &[Vec3], to: &[Vec3]) -> Vec<f64> {
        from.iter()
            .map(|p| to.iter().map(|q| p.as_dvec3().distance(q.as_dvec3())).fold(f64::INFINITY, f64::min))
            .collect()
    }

    #[test]
    fn matches_brute_force_in_both_conventions() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let a = random_points(600, &mut rng);
        let b: Vec<Vec3> = random_points(900, &mut rng).into_iter().map(|p| p * 1.3 + Vec3::X * 0.2).collect();
        let dab = brute_nearest(&a, &b);
        let dba = brute_nearest(&b, &a);
        let got = nearest_distances(&a, &b).unwrap();
        for (g, w) in got.iter().zip(&dab) {
            assert!((*g as f64 - w).abs() < 1e-6, "{g} vs {w}");
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let sq = |v: &[f64]| v.iter().map(|x| x * x).collect::<Vec<_>>();
        let l1 = 0.5 * (mean(&dab) + mean(&dba));
        let l2 = mean(&sq(&dab)) + mean(&sq(&dba));
        let pair = chamfer_both(&a, &b).unwrap();
        assert!((pair.l1 - l1).abs() < 1e-6 * l1, "l1 {} vs {l1}", pair.l1);
        assert!((pair.l2 - l2).abs() < 1e-6 * l2, "l2 {} vs {l2}", pair.l2);
        assert_eq!(chamfer_l1(&a, &b).unwrap(), pair.l1);
        assert_eq!(chamfer_l2(&a, &b).unwrap(), pair.l2);
        // Symmetric.
        let rev = chamfer_both(&b, &a).unwrap();
        assert!((rev.l1 - pair.l1).abs() < 1e-12 && (rev.l2 - pair.l2).abs() < 1e-12);
    }

    #[test]
    fn conventions_on_a_known_offset() {
        // Every point of b is a point of a shifted by 0.01 along z, far from the others.
        let a: Vec<Vec3> = (0..50).map(|i| Vec3::new(i as f32, 0.0, 0.0)).collect();
        let b: Vec<Vec3> = a.iter().map(|p| *p + Vec3::Z * 0.01).collect();
        let pair = chamfer_both(&a, &b).unwrap();
        assert!((pair.l1 - 0.01).abs() < 1e-7, "mean of means, not a sum: {}", pair.l1);
        assert!((pair.l2 - 2e-4).abs() < 1e-9, "sum of mean squares: {}", pair.l2);
    }

    #[test]
    fn zero_for_identical_sets_and_errors_on_bad_input() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let a = random_points(300, &mut rng);
        let pair = chamfer_both(&a, &a).unwrap();
        assert_eq!(pair.l1, 0.0);
        assert_eq!(pair.l2, 0.0);
        assert!(chamfer_l1(&a, &[]).is_err());
        assert!(chamfer_l2(&[], &a).is_err());
        assert!(nearest_distances(&[Vec3::NAN], &a).is_err());
        assert!(UnitSphereNormalizer::from_points(&[]).is_err());
        assert!(UnitSphereNormalizer::from_points(&[Vec3::ONE, Vec3::ONE]).is_err());
    }

    #[test]
    fn unit_sphere_normalizer() {
        let gt = vec![
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::new(3.0, 2.0, 3.0),
            Vec3::new(2.0, 6.0, 3.0),
            Vec3::new(2.0, 2.0, 4.0),
        ];
        let n = UnitSphereNormalizer::from_points(&gt).unwrap();
        // Bounding-box centre (not the mean); the largest norm after centring is |(-1, -2, -0.5)|.
        assert!((n.center - Vec3::new(2.0, 4.0, 3.5)).length() < 1e-6);
        let out = n.apply(&gt);
        let max = out.iter().map(|p| p.length()).fold(0.0f32, f32::max);
        assert!((max - 1.0).abs() < 1e-6);
        assert!((n.scale - 1.0 / 5.25f32.sqrt()).abs() < 1e-6);
    }
}
