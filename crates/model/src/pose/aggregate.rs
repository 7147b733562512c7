//! One estimate from many sampled hypotheses, and how sure it is.
//!
//! A symmetric or ambiguous view gives hypotheses in several modes, and the mean of two modes is
//! neither. So the densest rotation mode is found first (the hypothesis with most others within
//! `mode_angle`), and only that mode is averaged: rotations by the sign-aligned quaternion mean
//! (the chordal mean for a tight mode), translations, joint states and origins by their
//! component-wise medians, joint axes by their sign-aligned mean.

use crate::eval::metrics::median_f32;
use crate::pose::state::ArticulatedPose;
use glam::Quat;
use kinediff_geom::transform::geodesic_angle;
use kinediff_geom::{Mat3, Vec3};
use serde::{Deserialize, Serialize};

/// How far the hypotheses spread around the estimate.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseSpread {
    /// Hypotheses sampled.
    pub hypotheses: usize,
    /// Share of them in the chosen rotation mode.
    pub mode_fraction: f32,
    /// Median rotation angle of all hypotheses from the estimate (degrees).
    pub rotation_deg: f32,
    /// Median distance of all hypotheses' translations from the estimate (metres).
    pub translation_m: f32,
    /// Per joint, the median absolute deviation of the mode's joint states (radians / metres).
    pub joint_state: Vec<f32>,
}

/// The estimate of a set of hypotheses and their spread (`hyps` must not be empty).
pub fn aggregate(hyps: &[ArticulatedPose], mode_angle_deg: f32) -> (ArticulatedPose, PoseSpread) {
    let n = hyps.len();
    let (anchor, mode) = densest_mode(hyps, &(0..n).collect::<Vec<_>>(), mode_angle_deg);
    let (est, joint_spread) = mode_estimate(hyps, anchor, &mode);
    let rot_dev: Vec<f32> = hyps.iter().map(|h| geodesic_angle(&h.base.rot, &est.base.rot).to_degrees()).collect();
    let trans_dev: Vec<f32> = hyps.iter().map(|h| (h.base.trans - est.base.trans).length()).collect();
    let spread = PoseSpread {
        hypotheses: n,
        mode_fraction: mode.len() as f32 / n.max(1) as f32,
        rotation_deg: median_f32(&rot_dev),
        translation_m: median_f32(&trans_dev),
        joint_state: joint_spread,
    };
    (est, spread)
}

/// Every rotation mode of `hyps`, densest first: each mode's estimate (as [`aggregate`] makes
/// it) and its share of the hypotheses. The first is [`aggregate`]'s estimate; the others are
/// found the same way among the hypotheses left over.
pub fn modes(hyps: &[ArticulatedPose], mode_angle_deg: f32) -> Vec<(ArticulatedPose, f32)> {
    let mut left: Vec<usize> = (0..hyps.len()).collect();
    let mut out = Vec::new();
    while !left.is_empty() {
        let (anchor, mode) = densest_mode(hyps, &left, mode_angle_deg);
        out.push((mode_estimate(hyps, anchor, &mode).0, mode.len() as f32 / hyps.len() as f32));
        left.retain(|i| !mode.contains(i));
    }
    out
}

/// Among the hypotheses `among`, the one with most others within `mode_angle_deg` of its
/// rotation (the lowest index on ties) and those others, itself included.
fn densest_mode(hyps: &[ArticulatedPose], among: &[usize], mode_angle_deg: f32) -> (usize, Vec<usize>) {
    let thr = mode_angle_deg.to_radians();
    let close = |a: usize, b: usize| geodesic_angle(&hyps[a].base.rot, &hyps[b].base.rot) < thr;
    let count = |i: usize| among.iter().filter(|&&j| close(i, j)).count();
    let anchor = among.iter().copied().max_by_key(|&i| (count(i), std::cmp::Reverse(i))).unwrap_or(0);
    (anchor, among.iter().copied().filter(|&j| close(anchor, j)).collect())
}

/// The estimate of the mode `members` around `anchor`, and per joint the median absolute
/// deviation of its members' states.
fn mode_estimate(hyps: &[ArticulatedPose], anchor: usize, members: &[usize]) -> (ArticulatedPose, Vec<f32>) {
    let mode: Vec<&ArticulatedPose> = members.iter().map(|&j| &hyps[j]).collect();
    let qa = Quat::from_mat3(&hyps[anchor].base.rot);
    let qsum = mode.iter().fold(glam::Vec4::ZERO, |acc, h| {
        let q = Quat::from_mat3(&h.base.rot);
        let v = glam::Vec4::from(q);
        acc + if q.dot(qa) < 0.0 { -v } else { v }
    });
    let rot = Mat3::from_quat(Quat::from_vec4(qsum).normalize());
    let trans = median_vec3(mode.iter().map(|h| h.base.trans));

    let mut est = hyps[anchor].clone();
    est.base.rot = rot;
    est.base.trans = trans;
    let mut joint_spread = Vec::with_capacity(est.q.len());
    for (k, joint) in est.tree.joints.iter_mut().enumerate() {
        let states: Vec<f32> = mode.iter().map(|h| h.q[k]).collect();
        let m = median_f32(&states);
        est.q[k] = m;
        joint_spread.push(median_f32(&states.iter().map(|v| (v - m).abs()).collect::<Vec<_>>()));
        joint.origin = median_vec3(mode.iter().map(|h| h.tree.joints[k].origin));
        let a0 = hyps[anchor].tree.joints[k].axis;
        let sum = mode.iter().map(|h| h.tree.joints[k].axis).fold(Vec3::ZERO, |acc, a| acc + if a.dot(a0) < 0.0 { -a } else { a });
        joint.axis = sum.try_normalize().unwrap_or(a0);
    }
    (est, joint_spread)
}


fn median_vec3(it: impl Iterator<Item = Vec3>) -> Vec3 {
    let v: Vec<Vec3> = it.collect();
    let c = |f: fn(&Vec3) -> f32| median_f32(&v.iter().map(f).collect::<Vec<_>>());
    Vec3::new(c(|p| p.x), c(|p| p.y), c(|p| p.z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinediff_geom::{KinematicTree, Pose};

    fn hyp(axis: Vec3, angle: f32, t: Vec3) -> ArticulatedPose {
        ArticulatedPose {
            base: Pose::new(Mat3::from_axis_angle(axis, angle), t),
            tree: KinematicTree { n_parts: 1, joints: vec![] },
            q: vec![],
        }
    }

    #[test]
    fn the_densest_mode_wins_over_the_mean_of_modes() {
        // Six hypotheses near 20 degrees about z, four near 200 degrees (a symmetric flip).
        let mut hyps = Vec::new();
        for i in 0..6 {
            hyps.push(hyp(Vec3::Z, (20.0 + i as f32 - 2.5).to_radians(), Vec3::new(0.0, 0.0, 1.0 + 0.01 * i as f32)));
        }
        for i in 0..4 {
            hyps.push(hyp(Vec3::Z, (200.0 + i as f32).to_radians(), Vec3::new(0.5, 0.0, 1.0)));
        }
        let (est, spread) = aggregate(&hyps, 15.0);
        let want = Mat3::from_axis_angle(Vec3::Z, 20.0f32.to_radians());
        assert!(geodesic_angle(&est.base.rot, &want).to_degrees() < 0.5);
        assert!((est.base.trans - Vec3::new(0.0, 0.0, 1.025)).length() < 1e-4);
        assert!((spread.mode_fraction - 0.6).abs() < 1e-6);
        assert!(spread.rotation_deg > 1.0 && spread.rotation_deg < 10.0);
        // The flip is the second mode, densest first, with the first mode equal to aggregate's.
        let m = modes(&hyps, 15.0);
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].0, est);
        assert!((m[0].1 - 0.6).abs() < 1e-6 && (m[1].1 - 0.4).abs() < 1e-6, "{:?}", m.iter().map(|m| m.1).collect::<Vec<_>>());
        let flip = Mat3::from_axis_angle(Vec3::Z, 201.5f32.to_radians());
        assert!(geodesic_angle(&m[1].0.base.rot, &flip).to_degrees() < 0.5);
        assert!((m[1].0.base.trans - Vec3::new(0.5, 0.0, 1.0)).length() < 1e-6);
    }
}
