//! The state vector x of the pose and joint module, and the articulated pose it stands for.
//!
//! `x = [r6d(R_base) (6), (t_base - c) / s (3), per joint: 2A - 1 (1), l / s (3, revolute
//! only), d (3)]`, where `c` is the observed cloud's centroid, `s` the category scale and
//! `A` the joint state normalised by the category's limits. Joint origins `l` and axes `d` are in
//! the canonical frame, so that the child poses follow from the base pose by kinematic chaining
//! and every estimate obeys the kinematic tree by construction. Every entry is of order one, as
//! the VE SDE's noise levels assume.

use crate::nn::kinematics::Kinematics;
use kinediff_geom::{Joint, JointKind, KinematicTree, Mat3, Pose, Vec3, rotation6d};
use serde::{Deserialize, Serialize};

/// A base pose, the joints in the canonical frame and their states: one articulated pose.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArticulatedPose {
    /// Base part pose, canonical -> camera (`p_cam = R p_can + t`).
    pub base: Pose,
    /// Joints in the canonical frame (metres), the category's limits.
    pub tree: KinematicTree,
    /// Joint states (radians / metres), one per joint.
    pub q: Vec<f32>,
}

impl ArticulatedPose {
    /// Every part's pose in the camera frame by kinematic chaining: `T_base * J_1 * ... * J_k`.
    pub fn part_poses(&self) -> Vec<Pose> {
        self.tree.part_motions_unchecked(&self.q).into_iter().map(|m| self.base * m).collect()
    }

    /// Every joint expressed in the camera frame (origin and axis moved by the parent's pose).
    pub fn joints_in_camera(&self) -> Vec<Joint> {
        let poses = self.part_poses();
        self.tree.joints.iter().map(|j| j.expressed_in(&poses[j.parent])).collect()
    }
}

/// Where each group of values lies in x.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseLayout {
    /// The category's kinematic structure and limits.
    pub kinematics: Kinematics,
    /// Category scale `s` (metres).
    pub scale: f32,
}

/// Decoded normalised joint states are clamped to `[-A_MARGIN, 1 + A_MARGIN]`: the category's
/// limits are its first instance's, and other instances' own limits differ (a drawer opens to
/// 0.8 x its own depth), so a true state may lie outside `[0, 1]`.
pub const A_MARGIN: f32 = 0.5;

/// Length of the rotation block of x.
pub const ROT_DIM: usize = 6;
/// Length of the translation block of x.
pub const TRANS_DIM: usize = 3;

impl PoseLayout {
    /// The layout of a category.
    pub fn new(kinematics: Kinematics, scale: f32) -> Self {
        Self { kinematics, scale }
    }

    /// Length of the joint block of x.
    pub fn joint_dim(&self) -> usize {
        self.kinematics
            .joints
            .iter()
            .map(|j| match j.kind {
                JointKind::Revolute => 7,
                JointKind::Prismatic => 4,
            })
            .sum()
    }

    /// Length of x.
    pub fn dim(&self) -> usize {
        ROT_DIM + TRANS_DIM + self.joint_dim()
    }

    /// x of an articulated pose observed through a cloud with centroid `centroid`.
    pub fn encode(&self, pose: &ArticulatedPose, centroid: Vec3) -> Vec<f32> {
        let mut x = Vec::with_capacity(self.dim());
        x.extend_from_slice(&rotation6d::encode(&pose.base.rot));
        x.extend(((pose.base.trans - centroid) / self.scale).to_array());
        let a = self.kinematics.normalise_state(&pose.q);
        for ((slot, joint), a) in self.kinematics.joints.iter().zip(&pose.tree.joints).zip(a) {
            x.push(2.0 * a - 1.0);
            if slot.kind == JointKind::Revolute {
                x.extend((joint.origin / self.scale).to_array());
            }
            x.extend(joint.axis.normalize_or_zero().to_array());
        }
        x
    }

    /// The articulated pose of an x (any values: the rotation is orthonormalised, axes made
    /// unit length, normalised joint states clamped to `[-A_MARGIN, 1 + A_MARGIN]`).
    pub fn decode(&self, x: &[f32], centroid: Vec3) -> ArticulatedPose {
        let v = |i: usize| x.get(i).copied().filter(|v| v.is_finite()).unwrap_or(0.0);
        let r6: [f32; 6] = std::array::from_fn(v);
        let rot = rotation6d::decode(&r6).unwrap_or(Mat3::IDENTITY);
        let trans = centroid + Vec3::new(v(6), v(7), v(8)) * self.scale;
        let mut i = ROT_DIM + TRANS_DIM;
        let mut joints = Vec::with_capacity(self.kinematics.n_joints());
        let mut a = Vec::with_capacity(self.kinematics.n_joints());
        for slot in &self.kinematics.joints {
            a.push(((v(i) + 1.0) * 0.5).clamp(-A_MARGIN, 1.0 + A_MARGIN));
            i += 1;
            let origin = if slot.kind == JointKind::Revolute {
                i += 3;
                Vec3::new(v(i - 3), v(i - 2), v(i - 1)) * self.scale
            } else {
                Vec3::ZERO
            };
            let axis = Vec3::new(v(i), v(i + 1), v(i + 2)).try_normalize().unwrap_or(Vec3::X);
            i += 3;
            joints.push(Joint {
                name: slot.name.clone(),
                kind: slot.kind,
                parent: slot.parent,
                child: slot.child,
                axis,
                origin,
                limits: slot.limits,
            });
        }
        let q = self.kinematics.denormalise_state(&a);
        ArticulatedPose { base: Pose::new(rot, trans), tree: KinematicTree { n_parts: self.kinematics.n_parts, joints }, q }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::kinematics::JointSlot;

    fn layout() -> PoseLayout {
        let joints = vec![
            JointSlot { name: "hinge".into(), kind: JointKind::Revolute, parent: 0, child: 1, limits: [0.0, 2.5] },
            JointSlot { name: "slide".into(), kind: JointKind::Prismatic, parent: 0, child: 2, limits: [0.0, 0.3] },
        ];
        PoseLayout::new(Kinematics { n_parts: 3, joints }, 0.4)
    }

    fn pose(l: &PoseLayout) -> ArticulatedPose {
        let joints = l
            .kinematics
            .joints
            .iter()
            .enumerate()
            .map(|(i, s)| Joint {
                name: s.name.clone(),
                kind: s.kind,
                parent: s.parent,
                child: s.child,
                axis: if i == 0 { Vec3::X } else { Vec3::Z },
                origin: if i == 0 { Vec3::new(0.0, 0.01, -0.12) } else { Vec3::ZERO },
                limits: s.limits,
            })
            .collect();
        let base = Pose::new(Mat3::from_axis_angle(Vec3::new(1.0, 2.0, -0.5).normalize(), 1.1), Vec3::new(0.1, -0.05, 0.9));
        ArticulatedPose { base, tree: KinematicTree { n_parts: 3, joints }, q: vec![1.2, 0.1] }
    }

    #[test]
    fn encode_decode_round_trip() {
        let l = layout();
        let p = pose(&l);
        let c = Vec3::new(0.08, -0.02, 0.95);
        let x = l.encode(&p, c);
        assert_eq!(x.len(), l.dim());
        assert_eq!(l.dim(), 9 + 7 + 4);
        let back = l.decode(&x, c);
        assert!(back.base.rot.abs_diff_eq(p.base.rot, 1e-5));
        assert!(back.base.trans.abs_diff_eq(p.base.trans, 1e-5));
        for (a, b) in back.q.iter().zip(&p.q) {
            assert!((a - b).abs() < 1e-5);
        }
        for (a, b) in back.tree.joints.iter().zip(&p.tree.joints) {
            assert!(a.origin.abs_diff_eq(b.origin, 1e-5) && a.axis.abs_diff_eq(b.axis, 1e-5));
        }
    }

    #[test]
    fn decode_repairs_any_vector() {
        let l = layout();
        let x = vec![f32::NAN; l.dim()];
        let p = l.decode(&x, Vec3::ZERO);
        assert!(p.q.iter().all(|v| v.is_finite()));
        assert!((p.base.rot.determinant() - 1.0).abs() < 1e-5);
    }
}
