//! Part meshes of an articulated object as GLB nodes of its kinematic tree: each part's mesh in
//! its own rest frame and its node transform the joint motion relative to its parent, so a
//! viewer's scene graph is the kinematic chain.

use crate::error::GeomError;
use crate::joint::KinematicTree;
use crate::mesh::TriMesh;
use crate::mesh_io::GlbNode;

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
    }
}
