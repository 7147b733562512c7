//! The category's kinematic structure as the networks see it: which part each joint moves, its
//! kind and the category-level state limits used to normalise joint states to `A in [0, 1]`.
//!
//! Every instance of a category must share the structure (part count, joint kinds, parents and
//! children); joint origins and axes vary per instance and are inputs (or predictions) of the
//! decoder. Joint states are normalised with the category's limits (the manifest's, those of
//! instance 0), so a value outside `[0, 1]` is possible for instances with wider limits.

use crate::error::{ModelError, Result};
use kinediff_geom::{JointKind, KinematicTree};
use serde::{Deserialize, Serialize};

/// One joint of the category's tree.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointSlot {
    /// Joint name (of the template).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Parent part index.
    pub parent: usize,
    /// Child part index (the part this joint moves).
    pub child: usize,
    /// Category-level state limits `[lower, upper]` (radians or metres).
    pub limits: [f32; 2],
}

/// The kinematic structure shared by a category's instances; joints ordered parent-first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Kinematics {
    /// Number of rigid parts K (the base is part 0).
    pub n_parts: usize,
    /// The K - 1 joints, every parent's joint before its children's.
    pub joints: Vec<JointSlot>,
}

impl Kinematics {
    /// The structure of a tree, with its joints' limits as the category's.
    pub fn from_tree(tree: &KinematicTree) -> Self {
        let joints = tree
            .joints
            .iter()
            .map(|j| JointSlot {
                name: j.name.clone(),
                kind: j.kind,
                parent: j.parent,
                child: j.child,
                limits: j.limits,
            })
            .collect();
        Self { n_parts: tree.n_parts, joints }
    }

    /// Checks the structure is a tree over `n_parts` parts rooted at part 0: K - 1 joints, each
    /// moving its own child (not the base) from a parent already placed by an earlier joint,
    /// with finite limits `lower <= upper`. Says what is wrong otherwise.
    pub fn check(&self) -> std::result::Result<(), String> {
        if self.n_parts == 0 {
            return Err("has no part".into());
        }
        if self.joints.len() + 1 != self.n_parts {
            return Err(format!("has {} joints for {} parts (a tree has one joint fewer)", self.joints.len(), self.n_parts));
        }
        let mut placed = vec![false; self.n_parts];
        placed[0] = true;
        for (i, j) in self.joints.iter().enumerate() {
            if j.parent >= self.n_parts || j.child >= self.n_parts {
                return Err(format!(
                    "joint {i} ('{}') links parts {} -> {} of {} parts",
                    j.name, j.parent, j.child, self.n_parts
                ));
            }
            if !placed[j.parent] || placed[j.child] {
                return Err(format!(
                    "joint {i} ('{}') moves part {} from part {}: not a parent-first tree rooted at part 0",
                    j.name, j.child, j.parent
                ));
            }
            placed[j.child] = true;
            if !(j.limits[0].is_finite() && j.limits[1].is_finite() && j.limits[0] <= j.limits[1]) {
                return Err(format!("joint {i} ('{}') has limits {:?}", j.name, j.limits));
            }
        }
        Ok(())
    }

    /// Number of joints (K - 1).
    pub fn n_joints(&self) -> usize {
        self.joints.len()
    }

    /// Checks that `tree` has this structure (parts, joint kinds, parents and children, order);
    /// `what` names the instance in the message.
    pub fn check_same_structure(&self, tree: &KinematicTree, what: &str) -> Result<()> {
        let same = tree.n_parts == self.n_parts
            && tree.joints.len() == self.joints.len()
            && tree
                .joints
                .iter()
                .zip(&self.joints)
                .all(|(j, s)| j.kind == s.kind && j.parent == s.parent && j.child == s.child);
        if same {
            Ok(())
        } else {
            Err(ModelError::Invalid(format!(
                "{what} has another kinematic structure ({} parts, joints {:?}) than the category ({} parts, joints {:?})",
                tree.n_parts,
                tree.joints.iter().map(|j| (j.kind, j.parent, j.child)).collect::<Vec<_>>(),
                self.n_parts,
                self.joints.iter().map(|j| (j.kind, j.parent, j.child)).collect::<Vec<_>>()
            )))
        }
    }

    /// Joint states (radians / metres) -> normalised `A = (q - lower) / (upper - lower)`.
    pub fn normalise_state(&self, q: &[f32]) -> Vec<f32> {
        self.joints
            .iter()
            .zip(q)
            .map(|(j, &v)| {
                let w = j.limits[1] - j.limits[0];
                if w > 0.0 { (v - j.limits[0]) / w } else { 0.0 }
            })
            .collect()
    }

    /// Normalised `A` -> joint states (radians / metres).
    pub fn denormalise_state(&self, a: &[f32]) -> Vec<f32> {
        self.joints.iter().zip(a).map(|(j, &v)| j.limits[0] + v * (j.limits[1] - j.limits[0])).collect()
    }
}
