//! Indexed triangle meshes.

use crate::transform::Pose;
use glam::Vec3;

/// An indexed triangle mesh (counter-clockwise faces seen from outside).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub vertices: Vec<Vec3>,
    /// Triangles as vertex indices.
    pub faces: Vec<[u32; 3]>,
}

impl TriMesh {
    /// A mesh from vertices and faces.
    pub fn new(vertices: Vec<Vec3>, faces: Vec<[u32; 3]>) -> Self {
        Self { vertices, faces }
    }

    /// True when the mesh has no triangle.
    pub fn is_empty(&self) -> bool {
        self.faces.is_empty()
    }

    /// The three corners of face `i`.
    #[inline]
    pub fn triangle(&self, i: usize) -> [Vec3; 3] {
        let [a, b, c] = self.faces[i];
        [self.vertices[a as usize], self.vertices[b as usize], self.vertices[c as usize]]
    }

    /// Area of face `i`.
    pub fn face_area(&self, i: usize) -> f32 {
        let [a, b, c] = self.triangle(i);
        0.5 * (b - a).cross(c - a).length()
    }

    /// Unit normal of face `i` (zero for a degenerate face).
    pub fn face_normal(&self, i: usize) -> Vec3 {
        let [a, b, c] = self.triangle(i);
        (b - a).cross(c - a).normalize_or_zero()
    }

    /// Total surface area.
    pub fn area(&self) -> f32 {
        (0..self.faces.len()).map(|i| self.face_area(i) as f64).sum::<f64>() as f32
    }

    /// Axis-aligned bounds `(min, max)`, or `None` for a mesh without vertices.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let first = *self.vertices.first()?;
        Some(self.vertices.iter().fold((first, first), |(lo, hi), v| (lo.min(*v), hi.max(*v))))
    }

    /// A copy with every vertex transformed.
    pub fn transformed(&self, pose: &Pose) -> TriMesh {
        TriMesh { vertices: self.vertices.iter().map(|v| pose.apply(*v)).collect(), faces: self.faces.clone() }
    }

    /// Appends `other` to `self` (a triangle soup; no vertex welding).
    pub fn append(&mut self, other: &TriMesh) {
        let off = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.faces.extend(other.faces.iter().map(|f| [f[0] + off, f[1] + off, f[2] + off]));
    }

    /// Several meshes merged into one.
    pub fn merged<'a>(meshes: impl IntoIterator<Item = &'a TriMesh>) -> TriMesh {
        let mut out = TriMesh::default();
        for m in meshes {
            out.append(m);
        }
        out
    }

    /// Area-weighted vertex normals.
    pub fn vertex_normals(&self) -> Vec<Vec3> {
        let mut n = vec![Vec3::ZERO; self.vertices.len()];
        for (i, f) in self.faces.iter().enumerate() {
            let [a, b, c] = self.triangle(i);
            let w = (b - a).cross(c - a); // length = 2 * area
            for &v in f {
                n[v as usize] += w;
            }
        }
        n.into_iter().map(|v| v.normalize_or_zero()).collect()
    }

    /// Signed volume (positive for a closed outward-oriented mesh).
    pub fn signed_volume(&self) -> f32 {
        let mut v = 0.0f64;
        for i in 0..self.faces.len() {
            let [a, b, c] = self.triangle(i);
            v += a.dot(b.cross(c)) as f64 / 6.0;
        }
        v as f32
    }

    /// True when every undirected edge is shared by exactly two faces (a closed surface).
    pub fn is_closed(&self) -> bool {
        let mut count: rustc_hash::FxHashMap<(u32, u32), u32> = Default::default();
        for f in &self.faces {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                *count.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        !count.is_empty() && count.values().all(|&c| c == 2)
    }

    /// The faces whose index passes `keep`, with only the vertices they use (re-indexed in order).
    pub fn select_faces(&self, keep: impl FnMut(usize) -> bool) -> TriMesh {
        self.select_faces_mapped(keep).0
    }

    /// [`TriMesh::select_faces`], also returning the old index of every kept vertex.
    pub fn select_faces_mapped(&self, mut keep: impl FnMut(usize) -> bool) -> (TriMesh, Vec<u32>) {
        let mut remap = vec![u32::MAX; self.vertices.len()];
        let mut out = TriMesh::default();
        let mut old = Vec::new();
        for (i, f) in self.faces.iter().enumerate() {
            if !keep(i) {
                continue;
            }
            let face = f.map(|v| {
                let r = &mut remap[v as usize];
                if *r == u32::MAX {
                    *r = out.vertices.len() as u32;
                    out.vertices.push(self.vertices[v as usize]);
                    old.push(v);
                }
                *r
            });
            out.faces.push(face);
        }
        (out, old)
    }

    /// Connected component of every face (faces sharing a vertex are connected), numbered
    /// from 0, and the number of components.
    pub fn face_components(&self) -> (Vec<u32>, usize) {
        // Union-find over vertices; path halving keeps it near-linear.
        let mut parent: Vec<u32> = (0..self.vertices.len() as u32).collect();
        fn find(p: &mut [u32], mut x: u32) -> u32 {
            while p[x as usize] != x {
                p[x as usize] = p[p[x as usize] as usize];
                x = p[x as usize];
            }
            x
        }
        for f in &self.faces {
            let a = find(&mut parent, f[0]);
            for &v in &f[1..] {
                let b = find(&mut parent, v);
                if a != b {
                    parent[b as usize] = a;
                }
            }
        }
        // Component number by root vertex, in order of first appearance.
        let mut ids = vec![u32::MAX; self.vertices.len()];
        let mut n = 0u32;
        let comp = self
            .faces
            .iter()
            .map(|f| {
                let r = find(&mut parent, f[0]) as usize;
                if ids[r] == u32::MAX {
                    ids[r] = n;
                    n += 1;
                }
                ids[r]
            })
            .collect();
        (comp, n as usize)
    }

    /// Which faces belong to a component whose area is at least `min_fraction` of the largest
    /// component of the same group (small floating pieces fail). A component's group is the
    /// `face_groups` value (e.g. a part label) covering most of its area; pass one group for all
    /// faces to compare every piece with the largest.
    pub fn large_component_faces(&self, min_fraction: f32, face_groups: &[u32]) -> Vec<bool> {
        let (comp, n) = self.face_components();
        let mut area: Vec<rustc_hash::FxHashMap<u32, f64>> = vec![Default::default(); n];
        for (i, &c) in comp.iter().enumerate() {
            let g = face_groups.get(i).copied().unwrap_or(0);
            *area[c as usize].entry(g).or_default() += self.face_area(i) as f64;
        }
        // (group, total area) of every component.
        let summary: Vec<(u32, f64)> = area
            .iter()
            .map(|m| {
                let group = m
                    .iter()
                    .fold((0u32, -1.0f64), |b, (g, a)| if *a > b.1 || (*a == b.1 && *g < b.0) { (*g, *a) } else { b })
                    .0;
                (group, m.values().sum())
            })
            .collect();
        let mut largest: rustc_hash::FxHashMap<u32, f64> = Default::default();
        for &(g, a) in &summary {
            let e = largest.entry(g).or_default();
            *e = e.max(a);
        }
        comp.iter()
            .map(|&c| {
                let (g, a) = summary[c as usize];
                a >= min_fraction as f64 * largest[&g]
            })
            .collect()
    }

    /// Checks that every index is in range and every coordinate finite.
    pub fn validate(&self) -> Result<(), crate::GeomError> {
        let n = self.vertices.len() as u32;
        if let Some(f) = self.faces.iter().find(|f| f.iter().any(|&i| i >= n)) {
            return Err(crate::GeomError::Invalid(format!("face {f:?} indexes past {n} vertices")));
        }
        if self.vertices.iter().any(|v| !v.is_finite()) {
            return Err(crate::GeomError::Invalid("mesh has a NaN or infinite vertex".into()));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::fixtures::{box_mesh, icosphere};

    #[test]
    fn small_floating_pieces_are_found_and_selection_keeps_closed_pieces_closed() {
        let mut m = icosphere(Vec3::ZERO, 1.0, 2);
        m.append(&box_mesh(Vec3::new(3.0, 0.0, 0.0), Vec3::splat(0.05)));
        let (comp, n) = m.face_components();
        assert_eq!(n, 2);
        let one_group = vec![0; m.faces.len()];
        let keep = m.large_component_faces(0.02, &one_group);
        let kept = m.select_faces(|i| keep[i]);
        assert_eq!(kept.faces.len(), m.faces.len() - 12, "the small box goes, the sphere stays");
        // In a group of its own (another part), the small box is the largest of its group: kept.
        let groups: Vec<u32> = (0..m.faces.len()).map(|i| (i >= m.faces.len() - 12) as u32).collect();
        assert!(m.large_component_faces(0.02, &groups).iter().all(|&k| k));
        let (_, old) = m.select_faces_mapped(|i| i >= m.faces.len() - 12);
        assert_eq!(old.len(), 8);
        assert!(old.iter().all(|&v| m.vertices[v as usize].x > 2.0));
        assert!(kept.is_closed() && kept.vertices.iter().all(|v| v.x < 2.0));
        assert_eq!(comp.iter().filter(|&&c| c == comp[comp.len() - 1]).count(), 12);
        let mut open = kept.clone();
        open.faces.pop();
        assert!(!open.is_closed());
    }
}
