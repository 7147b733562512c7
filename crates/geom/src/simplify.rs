//! Quadric edge-collapse simplification (meshoptimizer): a lighter visual mesh for a twin.

use crate::mesh::TriMesh;

/// `mesh` simplified to at most `max_faces` triangles (meshoptimizer's quadric simplifier, its
/// error bound left open so the face budget decides), unused vertices dropped. A mesh already
/// within the budget is returned unchanged.
pub fn simplified(mesh: &TriMesh, max_faces: usize) -> TriMesh {
    if mesh.faces.len() <= max_faces {
        return mesh.clone();
    }
    let positions: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.to_array()).collect();
    let indices: Vec<u32> = mesh.faces.iter().flatten().copied().collect();
    // Prune drops the small disconnected bits first, where a reconstruction's noise lives.
    let kept = meshopt::simplify_decoder(&indices, &positions, max_faces * 3, 1.0, meshopt::SimplifyOptions::Prune, None);
    let mut remap = vec![u32::MAX; mesh.vertices.len()];
    let mut out = TriMesh::default();
    for tri in kept.chunks_exact(3) {
        let mut f = [0u32; 3];
        for (k, &i) in tri.iter().enumerate() {
            if remap[i as usize] == u32::MAX {
                remap[i as usize] = out.vertices.len() as u32;
                out.vertices.push(mesh.vertices[i as usize]);
            }
            f[k] = remap[i as usize];
        }
        out.faces.push(f);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::fixtures::icosphere;
    use glam::Vec3;

    /// A fine sphere cut to a tenth of its faces keeps its shape: every kept vertex on the sphere,
    /// the area within a few percent; a mesh within budget is untouched.
    #[test]
    fn a_sphere_keeps_its_shape_at_a_tenth_of_its_faces() {
        let s = icosphere(Vec3::new(0.1, 0.2, 0.3), 0.5, 4);
        let budget = s.faces.len() / 10;
        let lo = simplified(&s, budget);
        assert!(lo.faces.len() <= budget && lo.faces.len() > budget / 2, "{} faces", lo.faces.len());
        assert!(lo.faces.iter().flatten().all(|&i| (i as usize) < lo.vertices.len()));
        for v in &lo.vertices {
            assert!((v.distance(Vec3::new(0.1, 0.2, 0.3)) - 0.5).abs() < 1e-5);
        }
        assert!((lo.area() / s.area() - 1.0).abs() < 0.05, "{} against {}", lo.area(), s.area());
        assert_eq!(simplified(&s, s.faces.len()), s);
    }
}
