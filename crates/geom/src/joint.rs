//! Revolute and prismatic joints and kinematic trees (docs/design.md "Conventions").
//!
//! Joint parameters live in the canonical frame (the base part's frame at the zero joint state):
//! revolute `(theta, l, d)` with `J = Tr(l) Rot(d, theta) Tr(-l)`, prismatic `(theta, d)` with
//! `J = Tr(theta d)`. A part's motion is its parent's motion composed with its own joint, so a
//! child's pose in the camera is `T_base * J_parent * ... * J_child`.

use crate::GeomError;
use crate::transform::{Pose, rodrigues};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// The kind of a one-degree-of-freedom joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Rotation by `theta` radians about the line through `origin` along `axis`.
    Revolute,
    /// Translation by `theta` metres along `axis`.
    Prismatic,
}

/// One joint between a parent part and a child part.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    /// Human-readable name (URDF joint name or template name).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Index of the parent part.
    pub parent: usize,
    /// Index of the child part.
    pub child: usize,
    /// Unit direction `d` in the canonical frame.
    pub axis: Vec3,
    /// A point `l` on the axis in the canonical frame (unused by prismatic joints).
    pub origin: Vec3,
    /// Joint state limits `[lower, upper]` (radians or metres).
    pub limits: [f32; 2],
}

impl Joint {
    /// The child's rigid motion at joint state `theta`, in the canonical frame.
    pub fn transform(&self, theta: f32) -> Pose {
        match self.kind {
            JointKind::Revolute => {
                let rot = rodrigues(self.axis, theta);
                Pose::new(rot, self.origin - rot * self.origin)
            }
            JointKind::Prismatic => Pose::from_translation(self.axis.normalize() * theta),
        }
    }

    /// True when `theta` is within the limits (with a small tolerance for rounding).
    pub fn within_limits(&self, theta: f32) -> bool {
        let tol = 1e-5 * (1.0 + self.limits[1].abs().max(self.limits[0].abs()));
        theta.is_finite() && theta >= self.limits[0] - tol && theta <= self.limits[1] + tol
    }

    /// This joint's parameters seen through `pose` (e.g. canonical -> camera): the origin is
    /// transformed as a point, the axis as a direction.
    pub fn expressed_in(&self, pose: &Pose) -> Joint {
        Joint { origin: pose.apply(self.origin), axis: pose.apply_vector(self.axis), ..self.clone() }
    }

    /// Number of values of [`Joint::param_vector`]: 7 for revolute `(theta, l, d)`, 4 for
    /// prismatic `(theta, d)`.
    pub fn param_len(&self) -> usize {
        match self.kind {
            JointKind::Revolute => 7,
            JointKind::Prismatic => 4,
        }
    }

    /// The paper's joint parameter vector at state `theta`.
    pub fn param_vector(&self, theta: f32) -> Vec<f32> {
        let d = self.axis;
        match self.kind {
            JointKind::Revolute => {
                let l = self.origin;
                vec![theta, l.x, l.y, l.z, d.x, d.y, d.z]
            }
            JointKind::Prismatic => vec![theta, d.x, d.y, d.z],
        }
    }
}

/// A tree of rigid parts linked by joints; part 0 is the base.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KinematicTree {
    /// Number of rigid parts (the base included).
    pub n_parts: usize,
    /// Joints, ordered so that every parent's joint comes before its children's.
    pub joints: Vec<Joint>,
}

impl KinematicTree {
    /// Builds a tree, checking that every non-base part has exactly one joint, that parents
    /// precede children and that axes are usable; joints are reordered parent-first.
    // The negated limit comparison is deliberate: it also rejects NaN.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn new(n_parts: usize, mut joints: Vec<Joint>) -> Result<Self, GeomError> {
        if n_parts == 0 {
            return Err(GeomError::Invalid("a kinematic tree needs at least one part".into()));
        }
        if joints.len() + 1 != n_parts {
            return Err(GeomError::Invalid(format!(
                "{n_parts} parts need {} joints, got {}",
                n_parts - 1,
                joints.len()
            )));
        }
        let mut seen_child = vec![false; n_parts];
        for j in &mut joints {
            if j.parent >= n_parts || j.child >= n_parts || j.child == 0 || j.parent == j.child {
                return Err(GeomError::Invalid(format!(
                    "joint '{}' links parts {} -> {} of {n_parts}",
                    j.name, j.parent, j.child
                )));
            }
            if std::mem::replace(&mut seen_child[j.child], true) {
                return Err(GeomError::Invalid(format!("part {} has two parent joints", j.child)));
            }
            j.axis = j
                .axis
                .try_normalize()
                .ok_or_else(|| GeomError::Invalid(format!("joint '{}' has a zero or non-finite axis", j.name)))?;
            if !(j.limits[0] <= j.limits[1]) || !j.origin.is_finite() {
                return Err(GeomError::Invalid(format!(
                    "joint '{}' has limits {:?} or origin {}",
                    j.name, j.limits, j.origin
                )));
            }
        }
        // Topological order from the base; a part that is never reached means a cycle.
        let mut ordered = Vec::with_capacity(joints.len());
        let mut reached = vec![false; n_parts];
        reached[0] = true;
        while !joints.is_empty() {
            let before = joints.len();
            let mut rest = Vec::new();
            for j in joints.drain(..) {
                if reached[j.parent] {
                    reached[j.child] = true;
                    ordered.push(j);
                } else {
                    rest.push(j);
                }
            }
            joints = rest;
            if joints.len() == before {
                return Err(GeomError::Invalid("the joints do not form a tree rooted at part 0".into()));
            }
        }
        Ok(Self { n_parts, joints: ordered })
    }

    /// Number of joints (`n_parts - 1`).
    pub fn n_joints(&self) -> usize {
        self.joints.len()
    }

    /// Checks a joint state vector: right length, finite, within every joint's limits.
    pub fn check_state(&self, q: &[f32]) -> Result<(), GeomError> {
        if q.len() != self.joints.len() {
            return Err(GeomError::Invalid(format!(
                "{} joint values given, the object has {} joints",
                q.len(),
                self.joints.len()
            )));
        }
        for (j, &t) in self.joints.iter().zip(q) {
            if !j.within_limits(t) {
                return Err(GeomError::Invalid(format!(
                    "joint '{}' state {t} is outside its limits [{}, {}]",
                    j.name, j.limits[0], j.limits[1]
                )));
            }
        }
        Ok(())
    }

    /// Every part's rigid motion at joint state `q` (indexed like `joints`), in the canonical
    /// frame: part 0 is the identity, a child is its parent's motion times its own joint.
    pub fn part_motions(&self, q: &[f32]) -> Result<Vec<Pose>, GeomError> {
        self.check_state(q)?;
        Ok(self.part_motions_unchecked(q))
    }

    /// [`KinematicTree::part_motions`] without the limit check (for optimisers that may step
    /// outside the limits; `q` must still have one value per joint).
    pub fn part_motions_unchecked(&self, q: &[f32]) -> Vec<Pose> {
        let mut m = vec![Pose::IDENTITY; self.n_parts];
        for (j, &t) in self.joints.iter().zip(q) {
            m[j.child] = m[j.parent] * j.transform(t);
        }
        m
    }

    /// Every part's pose in the camera frame: `T_base * motion_k`.
    pub fn part_poses(&self, base: &Pose, q: &[f32]) -> Result<Vec<Pose>, GeomError> {
        Ok(self.part_motions(q)?.into_iter().map(|m| *base * m).collect())
    }

    /// The zero (closed) joint state clamped into the limits.
    pub fn rest_state(&self) -> Vec<f32> {
        self.joints.iter().map(|j| 0.0f32.clamp(j.limits[0], j.limits[1])).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Mat3;

    fn hinge(parent: usize, child: usize, origin: Vec3, axis: Vec3) -> Joint {
        Joint { name: format!("j{child}"), kind: JointKind::Revolute, parent, child, axis, origin, limits: [0.0, 2.0] }
    }

    #[test]
    fn revolute_fixes_its_axis_and_rotates_the_rest() {
        let j = hinge(0, 1, Vec3::new(0.1, 0.2, 0.0), Vec3::Y);
        let t = j.transform(0.8);
        let on_axis = Vec3::new(0.1, 0.7, 0.0);
        assert!((t.apply(on_axis) - on_axis).length() < 1e-6);
        let p = Vec3::new(0.6, 0.2, 0.0);
        let q = t.apply(p);
        assert!(((q - j.origin).length() - 0.5).abs() < 1e-5);
        let expect = j.origin + Mat3::from_rotation_y(0.8) * (p - j.origin);
        assert!((q - expect).length() < 1e-5);
    }

    #[test]
    fn prismatic_translates_along_axis() {
        let j = Joint {
            kind: JointKind::Prismatic,
            limits: [0.0, 0.5],
            ..hinge(0, 1, Vec3::ZERO, Vec3::new(0.0, 0.0, 2.0))
        };
        let tree = KinematicTree::new(2, vec![j]).unwrap();
        let m = tree.part_motions(&[0.3]).unwrap();
        assert!((m[1].apply(Vec3::ONE) - Vec3::new(1.0, 1.0, 1.3)).length() < 1e-6);
    }

    #[test]
    fn chain_composes_parent_before_child() {
        // Part 2 hangs off part 1, given first to test reordering.
        let j2 = hinge(1, 2, Vec3::new(1.0, 0.0, 0.0), Vec3::Z);
        let j1 = hinge(0, 1, Vec3::ZERO, Vec3::Z);
        let tree = KinematicTree::new(3, vec![j2, j1]).unwrap();
        assert_eq!(tree.joints[0].child, 1);
        let q = [0.5, 0.3]; // joint order after reordering: j1 then j2
        let m = tree.part_motions(&q).unwrap();
        let p = Vec3::new(2.0, 0.0, 0.0);
        let manual = tree.joints[0].transform(0.5).apply(tree.joints[1].transform(0.3).apply(p));
        assert!((m[2].apply(p) - manual).length() < 1e-6);
        // The tip ends at angle 0.8 from 1 unit past the first link's end.
        let elbow = Vec3::new(0.5f32.cos(), 0.5f32.sin(), 0.0);
        let tip = elbow + Vec3::new(0.8f32.cos(), 0.8f32.sin(), 0.0);
        assert!((m[2].apply(p) - tip).length() < 1e-5);
        let base = Pose::rotation_about_line(Vec3::new(0.0, 0.0, 1.0), Vec3::X, 0.4);
        let poses = tree.part_poses(&base, &q).unwrap();
        assert!((poses[2].apply(p) - base.apply(tip)).length() < 1e-5);
    }

    #[test]
    fn bad_trees_and_states_are_refused() {
        assert!(KinematicTree::new(2, vec![]).is_err());
        assert!(KinematicTree::new(2, vec![hinge(0, 1, Vec3::ZERO, Vec3::ZERO)]).is_err());
        assert!(
            KinematicTree::new(3, vec![hinge(2, 1, Vec3::ZERO, Vec3::Z), hinge(1, 2, Vec3::ZERO, Vec3::Z)]).is_err()
        );
        let tree = KinematicTree::new(2, vec![hinge(0, 1, Vec3::ZERO, Vec3::Z)]).unwrap();
        let err = tree.part_motions(&[2.5]).unwrap_err().to_string();
        assert!(err.contains("outside its limits"), "{err}");
        assert!(tree.part_motions(&[f32::NAN]).is_err());
        assert!(tree.part_motions(&[]).is_err());
    }
}
