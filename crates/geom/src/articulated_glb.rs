//! Part meshes of an articulated object as GLB nodes of its kinematic tree: each part's mesh in
//! its own rest frame and its node transform the joint motion relative to its parent, so a
//! viewer's scene graph is the kinematic chain; one animation per joint sweeps its range.

use crate::error::GeomError;
use crate::joint::KinematicTree;
use crate::mesh::TriMesh;
use crate::mesh_io::{GlbAnimation, GlbNode, GlbTrack};
use glam::Quat;

/// Keyframes of one joint sweep (about; each leg gets at least one): a revolute joint's 180°
/// range then moves about 6° a keyframe, where interpolating the pivot's translation linearly
/// leaves the arc by under 0.2 % of its radius.
const SWEEP_KEYFRAMES: usize = 61;
/// Seconds a sweep takes from the lower limit to the upper one and back.
const SWEEP_SECONDS: f32 = 4.0;

/// GLB nodes of `parts` (meshes in the object frame at joint state `q`), named `names`,
/// coloured `colors` (linear RGBA), placed by `tree`'s motions at `q`.
pub fn articulated_glb_nodes(
    parts: &[TriMesh],
    names: &[String],
    colors: &[[f32; 4]],
    tree: &KinematicTree,
    q: &[f32],
) -> Result<Vec<GlbNode>, GeomError> {
    if parts.len() != tree.n_parts || names.len() != tree.n_parts || colors.len() != tree.n_parts {
        return Err(GeomError::Invalid(format!(
            "articulated GLB: {} meshes, {} names and {} colours for {} parts",
            parts.len(),
            names.len(),
            colors.len(),
            tree.n_parts
        )));
    }
    if q.len() != tree.joints.len() {
        return Err(GeomError::Invalid(format!(
            "articulated GLB: {} joint values for {} joints",
            q.len(),
            tree.joints.len()
        )));
    }
    let motions = tree.part_motions_unchecked(q);
    let mut parent = vec![None; tree.n_parts];
    for j in &tree.joints {
        parent[j.child] = Some(j.parent);
    }
    Ok((0..tree.n_parts)
        .map(|k| {
            let local = match parent[k] {
                Some(p) => motions[p].inverse() * motions[k],
                None => motions[k],
            };
            GlbNode {
                name: names[k].clone(),
                mesh: parts[k].transformed(&motions[k].inverse()),
                color: colors[k],
                parent: parent[k],
                local,
            }
        })
        .collect())
}

/// One animation per joint of `tree`, named after it: the joint goes from its state in `q` to its
/// lower limit, up to its upper limit and back to `q` while the other joints hold their states
/// in `q`. Tracks the child part's node of [`articulated_glb_nodes`] (whose local transform is
/// the joint's motion).
pub fn joint_sweeps(tree: &KinematicTree, q: &[f32]) -> Result<Vec<GlbAnimation>, GeomError> {
    if q.len() != tree.joints.len() {
        return Err(GeomError::Invalid(format!("joint sweeps: {} joint values for {} joints", q.len(), tree.joints.len())));
    }
    let n = SWEEP_KEYFRAMES;
    Ok(tree
        .joints
        .iter()
        .zip(q)
        .map(|(j, &q0)| {
            let [lo, hi] = j.limits;
            let q0 = q0.clamp(lo, hi);
            // q0 -> lo -> hi -> q0 at constant speed, both limits exact keyframes.
            let legs = [(q0, lo), (lo, hi), (hi, q0)];
            let total: f32 = legs.iter().map(|(a, b)| (b - a).abs()).sum();
            let mut values = Vec::with_capacity(n + 3);
            for (a, b) in legs {
                let steps = if total > 0.0 { ((b - a).abs() / total * (n - 1) as f32).round().max(1.0) as usize } else { 1 };
                values.extend((0..steps).map(|i| a + (b - a) * i as f32 / steps as f32));
            }
            values.push(q0);
            let mut rotations: Vec<Quat> = Vec::with_capacity(values.len());
            let mut translations = Vec::with_capacity(values.len());
            for v in &values {
                let m = j.transform(*v);
                let mut r = Quat::from_mat3(&m.rot).normalize();
                if rotations.last().is_some_and(|p| p.dot(r) < 0.0) {
                    r = -r;
                }
                rotations.push(r);
                translations.push(m.trans);
            }
            let times: Vec<f32> = (0..values.len()).map(|i| SWEEP_SECONDS * i as f32 / (values.len() - 1) as f32).collect();
            GlbAnimation { name: j.name.clone(), times, tracks: vec![GlbTrack { node: j.child, rotations, translations }] }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::joint::{Joint, JointKind};
    use crate::transform::Pose;
    use glam::Vec3;

    #[test]
    fn chaining_the_node_transforms_puts_every_part_back_where_it_was() {
        let j = |parent, child, kind, axis: Vec3, origin: Vec3| Joint {
            name: format!("j{child}"),
            kind,
            parent,
            child,
            axis,
            origin,
            limits: [-2.0, 2.0],
        };
        let tree = KinematicTree::new(
            3,
            vec![
                j(0, 1, JointKind::Revolute, Vec3::X, Vec3::new(0.0, 0.1, -0.2)),
                j(1, 2, JointKind::Prismatic, Vec3::Y, Vec3::ZERO),
            ],
        )
        .unwrap();
        let q = [0.7, 0.05];
        let tri = |o: Vec3| TriMesh::new(vec![o, o + Vec3::X * 0.1, o + Vec3::Y * 0.1], vec![[0, 1, 2]]);
        let parts = vec![tri(Vec3::ZERO), tri(Vec3::new(0.0, 0.3, 0.1)), tri(Vec3::new(0.2, 0.4, 0.0))];
        let names: Vec<String> = (0..3).map(|k| format!("p{k}")).collect();
        let nodes = articulated_glb_nodes(&parts, &names, &[[1.0; 4]; 3], &tree, &q).unwrap();
        assert_eq!(nodes[2].parent, Some(1));
        for (k, part) in parts.iter().enumerate() {
            let mut world = Pose::IDENTITY;
            let mut n = Some(k);
            while let Some(i) = n {
                world = nodes[i].local * world;
                n = nodes[i].parent;
            }
            for (a, b) in nodes[k].mesh.transformed(&world).vertices.iter().zip(&part.vertices) {
                assert!(a.distance(*b) < 1e-5, "part {k}: {a} != {b}");
            }
        }
        assert!(articulated_glb_nodes(&parts[..2], &names, &[[1.0; 4]; 3], &tree, &q).is_err());

        // Each joint's sweep starts and ends at q, reaches both limits, and its keyframes are
        // that joint's motion (the node's local transform) at the swept values.
        let sweeps = joint_sweeps(&tree, &q).unwrap();
        assert_eq!(sweeps.len(), 2);
        for (j, s) in sweeps.iter().enumerate() {
            let joint = &tree.joints[j];
            let t = &s.tracks[0];
            assert_eq!((s.name.as_str(), t.node), (joint.name.as_str(), joint.child));
            let at = |k: usize| Pose::new(glam::Mat3::from_quat(t.rotations[k]), t.translations[k]);
            let close = |a: &Pose, b: &Pose| (a.rot - b.rot).abs_diff_eq(glam::Mat3::ZERO, 1e-5) && a.trans.distance(b.trans) < 1e-5;
            assert!(close(&at(0), &joint.transform(q[j])) && close(&at(t.rotations.len() - 1), &joint.transform(q[j])));
            let probe = joint.origin + Vec3::new(0.3, -0.2, 0.1);
            let reach = |lim: f32| t.rotations.iter().enumerate().any(|(k, _)| at(k).apply(probe).distance(joint.transform(lim).apply(probe)) < 1e-4);
            assert!(reach(joint.limits[0]) && reach(joint.limits[1]), "joint {j} misses a limit");
        }
        assert!(joint_sweeps(&tree, &q[..1]).is_err());
    }
}
