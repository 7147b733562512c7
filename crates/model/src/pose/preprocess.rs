//! What the pose module does to an observed cloud before its networks see it, at training and
//! at inference alike: a fixed-size subsample, centred on its centroid and divided by the
//! category scale.

use kinediff_geom::Vec3;
use rand::Rng;

/// `n` of `points` (without replacement when there are enough, else repeated).
pub fn subsample(points: &[Vec3], n: usize, rng: &mut impl Rng) -> Vec<Vec3> {
    if points.len() > n {
        rand::seq::index::sample(rng, points.len(), n).into_iter().map(|i| points[i]).collect()
    } else {
        (0..n).map(|i| if i < points.len() { points[i] } else { points[rng.random_range(0..points.len())] }).collect()
    }
}

/// `n` points of `points` drawn with `rng` (without replacement when there are enough), centred
/// on their centroid and divided by `scale`; returns the flat cloud and the centroid.
pub fn prepare_cloud(points: &[Vec3], n: usize, scale: f32, rng: &mut impl Rng) -> (Vec<f32>, Vec3) {
    let chosen = subsample(points, n, rng);
    let centroid = chosen.iter().copied().sum::<Vec3>() / chosen.len().max(1) as f32;
    let cloud = chosen.iter().flat_map(|p| ((*p - centroid) / scale).to_array()).collect();
    (cloud, centroid)
}

