//! Point-set sampling and grouping of PointNet++ (Qi et al. 2017): farthest point sampling of
//! centres and ball queries around them.
//!
//! Farthest point sampling is written out (O(N M), a few lines; no maintained crate offers it).
//! Ball queries use kiddo's `best_n_within`, which keeps the first `n` points by index inside the
//! radius: PointNet++'s own convention, so groups do not depend on the tree's traversal order.

use crate::error::GeomError;
use glam::Vec3;
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use std::num::NonZeroUsize;

/// Indices of `m` points of `points` chosen by farthest point sampling from `points[start]`:
/// each next point is the one farthest from those chosen so far (ties: the lowest index).
/// Returns every index (in sampling order) when `m >= points.len()`.
pub fn farthest_point_sampling(points: &[Vec3], m: usize, start: usize) -> Vec<usize> {
    let n = points.len();
    if n == 0 || m == 0 {
        return Vec::new();
    }
    let m = m.min(n);
    let mut chosen = Vec::with_capacity(m);
    let mut dist = vec![f32::INFINITY; n];
    let mut next = start.min(n - 1);
    for _ in 0..m {
        chosen.push(next);
        let c = points[next];
        let mut best = (f32::NEG_INFINITY, 0usize);
        for (i, p) in points.iter().enumerate() {
            let d = dist[i].min(p.distance_squared(c));
            dist[i] = d;
            if d > best.0 {
                best = (d, i);
            }
        }
        next = best.1;
    }
    chosen
}

/// For every centre, the indices of the first `samples` points (by index) within `radius` of it
/// (inclusive), padded to `samples` by repeating the first one found; a centre with no point
/// in reach gets its nearest point (PointNet++ pads with the centre itself, which is always one
/// of the points when the centres come from [`farthest_point_sampling`]).
pub fn ball_query(points: &[Vec3], centres: &[Vec3], radius: f32, samples: usize) -> Result<Vec<Vec<usize>>, GeomError> {
    if points.is_empty() || samples == 0 {
        return Err(GeomError::Invalid("ball query: no points or no samples asked for".into()));
    }
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(GeomError::Invalid(format!("ball query: radius {radius} must be positive")));
    }
    if let Some(i) = points.iter().chain(centres).position(|p| !p.is_finite()) {
        return Err(GeomError::Invalid(format!("ball query: point {i} is not finite")));
    }
    let entries: Vec<[f32; 3]> = points.iter().map(|p| p.to_array()).collect();
    let tree: ImmutableKdTree<f32, 3> = ImmutableKdTree::new_from_slice(&entries)
        .map_err(|e| GeomError::Invalid(format!("ball query: building the k-d tree failed: {e}")))?;
    let n = NonZeroUsize::new(samples).unwrap_or(NonZeroUsize::MIN);
    let r2 = radius * radius;
    let mut groups = Vec::with_capacity(centres.len());
    for c in centres {
        let q = c.to_array();
        let mut found: Vec<usize> =
            tree.query(&q).best_n_within::<SquaredEuclidean<f32>>(r2, n).execute().into_iter().map(|nb| nb.item as usize).collect();
        found.sort_unstable();
        if found.is_empty() {
            found.push(tree.query(&q).nearest_one::<SquaredEuclidean<f32>>().execute().item as usize);
        }
        let first = found[0];
        found.resize(samples, first);
        groups.push(found);
    }
    Ok(groups)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cloud(n: usize, seed: u32) -> Vec<Vec3> {
        // A deterministic scatter (no RNG dependency in geom's tests).
        let mut s = seed.wrapping_mul(2654435761) | 1;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s as f32 / u32::MAX as f32) * 2.0 - 1.0
        };
        (0..n).map(|_| Vec3::new(next(), next(), next())).collect()
    }

    fn fps_brute(points: &[Vec3], m: usize, start: usize) -> Vec<usize> {
        let mut chosen = vec![start];
        while chosen.len() < m {
            let (mut best, mut arg) = (f32::NEG_INFINITY, 0);
            for (i, p) in points.iter().enumerate() {
                let d = chosen.iter().map(|&c| p.distance_squared(points[c])).fold(f32::INFINITY, f32::min);
                if d > best {
                    (best, arg) = (d, i);
                }
            }
            chosen.push(arg);
        }
        chosen
    }

    #[test]
    fn farthest_point_sampling_matches_brute_force() {
        let pts = cloud(500, 7);
        assert_eq!(farthest_point_sampling(&pts, 64, 3), fps_brute(&pts, 64, 3));
        let all = farthest_point_sampling(&pts[..10], 50, 0);
        let mut sorted = all.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..10).collect::<Vec<_>>(), "every point once when m >= n");
    }

    #[test]
    fn ball_query_matches_brute_force() {
        let pts = cloud(800, 11);
        let centres: Vec<Vec3> = farthest_point_sampling(&pts, 40, 0).into_iter().map(|i| pts[i]).collect();
        let (r, k) = (0.3f32, 16);
        let groups = ball_query(&pts, &centres, r, k).unwrap();
        for (c, g) in centres.iter().zip(&groups) {
            let inside: Vec<usize> = (0..pts.len()).filter(|&i| pts[i].distance_squared(*c) <= r * r).collect();
            let mut want: Vec<usize> = inside.iter().copied().take(k).collect();
            want.resize(k, inside[0]);
            assert_eq!(g, &want);
        }
        let far = ball_query(&pts, &[Vec3::splat(10.0)], 0.1, 4).unwrap();
        let nearest = (0..pts.len()).min_by(|&a, &b| pts[a].distance(Vec3::splat(10.0)).total_cmp(&pts[b].distance(Vec3::splat(10.0)))).unwrap();
        assert_eq!(far[0], vec![nearest; 4]);
        assert!(ball_query(&pts, &centres, -1.0, 4).is_err());
    }
}
