//! What the latent module does to an observed cloud before Gamma sees it, at training and at
//! inference alike: camera-frame points into the normalised canonical frame of a pose (then a
//! fixed-size subsample, [`crate::pose::preprocess::subsample`]).

use kinediff_geom::{Pose, Vec3};

/// Camera-frame points into the normalised canonical frame of `pose`: `R^T (p - t) / scale`.
pub fn canonicalise(points: &[Vec3], pose: &Pose, scale: f32) -> Vec<Vec3> {
    let inv = pose.inverse();
    points.iter().map(|p| inv.apply(*p) / scale).collect()
}

