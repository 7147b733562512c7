//! A mesh's topology as mesh tools count it (trimesh's `is_watertight` and `body_count`): edges
//! shared by one face (open), by more than two (non-manifold), manifold edges whose two faces
//! run the same way (inconsistent winding), and bodies (pieces connected through shared edges).
//! Vertices at the same position count as one, as trimesh merges them on load.

use crate::mesh::TriMesh;
use rustc_hash::FxHashMap;
use serde::{Deserialize, Serialize};

/// Topology counts of one mesh.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Topology {
    /// Faces (degenerate ones, with a repeated vertex, left out of everything below).
    pub faces: usize,
    /// Edges of exactly one face: holes and borders.
    pub open_edges: usize,
    /// Edges of three or more faces.
    pub non_manifold_edges: usize,
    /// Two-face edges that both faces traverse in the same direction.
    pub inconsistent_edges: usize,
    /// Pieces connected through shared edges.
    pub bodies: usize,
}

impl Topology {
    /// Counts the topology of `mesh`.
    pub fn of(mesh: &TriMesh) -> Self {
        // Weld by exact position.
        let mut ids: FxHashMap<[u32; 3], u32> = FxHashMap::default();
        let weld: Vec<u32> = mesh
            .vertices
            .iter()
            .map(|v| {
                let n = ids.len() as u32;
                *ids.entry(v.to_array().map(f32::to_bits)).or_insert(n)
            })
            .collect();
        let faces: Vec<[u32; 3]> = mesh
            .faces
            .iter()
            .map(|f| f.map(|v| weld[v as usize]))
            .filter(|[a, b, c]| a != b && b != c && a != c)
            .collect();
        // Every face's three edges as (low, high, face, traversed low -> high), sorted so that
        // the faces sharing an undirected edge are adjacent: one sort, no allocation per edge.
        let mut edges: Vec<(u32, u32, u32, bool)> = Vec::with_capacity(faces.len() * 3);
        for (i, f) in faces.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                edges.push((a.min(b), a.max(b), i as u32, a < b));
            }
        }
        edges.sort_unstable();
        let mut t = Topology { faces: faces.len(), ..Default::default() };
        let mut parent: Vec<u32> = (0..faces.len() as u32).collect();
        for users in edges.chunk_by(|x, y| (x.0, x.1) == (y.0, y.1)) {
            match users.len() {
                1 => t.open_edges += 1,
                2 => t.inconsistent_edges += usize::from(users.iter().filter(|e| e.3).count() != 1),
                _ => t.non_manifold_edges += 1,
            }
            for w in users.windows(2) {
                union(&mut parent, w[0].2, w[1].2);
            }
        }
        t.bodies = (0..faces.len() as u32).filter(|&i| find(&mut parent, i) == i).count();
        t
    }

    /// Watertight as trimesh means it: every edge shared by exactly two faces, wound
    /// consistently (and at least one face).
    pub fn is_watertight(&self) -> bool {
        self.faces > 0 && self.open_edges == 0 && self.non_manifold_edges == 0 && self.inconsistent_edges == 0
    }
}

/// Means of the topology counts over many part meshes (what every evaluation reports).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TopologySummary {
    /// Meshes counted.
    pub meshes: usize,
    /// Share of them that are watertight ([`Topology::is_watertight`]).
    pub watertight: f64,
    /// Mean open edges per mesh.
    pub open_edges: f64,
    /// Mean non-manifold edges per mesh.
    pub non_manifold_edges: f64,
    /// Mean bodies per mesh.
    pub bodies: f64,
}

impl TopologySummary {
    /// Summarises `meshes` (all zero when there are none).
    pub fn of<'a>(meshes: impl IntoIterator<Item = &'a Topology>) -> Self {
        let mut s = TopologySummary::default();
        for t in meshes {
            s.meshes += 1;
            s.watertight += f64::from(u8::from(t.is_watertight()));
            s.open_edges += t.open_edges as f64;
            s.non_manifold_edges += t.non_manifold_edges as f64;
            s.bodies += t.bodies as f64;
        }
        if s.meshes > 0 {
            let n = s.meshes as f64;
            s.watertight /= n;
            s.open_edges /= n;
            s.non_manifold_edges /= n;
            s.bodies /= n;
        }
        s
    }
}

fn find(p: &mut [u32], mut x: u32) -> u32 {
    while p[x as usize] != x {
        p[x as usize] = p[p[x as usize] as usize];
        x = p[x as usize];
    }
    x
}

fn union(p: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(p, a), find(p, b));
    if ra != rb {
        p[rb as usize] = ra;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitive::{Primitive, Solid};
    use glam::Vec3;

    fn cube(c: Vec3) -> TriMesh {
        Solid::new(Primitive::Cuboid { half: Vec3::splat(0.5), round: 0.0 }, crate::Pose::from_translation(c)).mesh()
    }

    #[test]
    fn a_closed_cube_is_watertight_and_one_body() {
        let t = Topology::of(&cube(Vec3::ZERO));
        assert!(t.is_watertight(), "{t:?}");
        assert_eq!(t.bodies, 1);
    }

    #[test]
    fn holes_flips_shared_edges_and_pieces_are_counted() {
        let mut m = cube(Vec3::ZERO);
        let removed = m.faces.pop().unwrap();
        let t = Topology::of(&m);
        assert_eq!(t.open_edges, 3);
        assert!(!t.is_watertight());
        m.faces.push([removed[0], removed[2], removed[1]]);
        let t = Topology::of(&m);
        assert_eq!((t.open_edges, t.inconsistent_edges), (0, 3));
        let mut two = cube(Vec3::ZERO);
        two.append(&cube(Vec3::new(3.0, 0.0, 0.0)));
        assert_eq!(Topology::of(&two).bodies, 2);
        // Two cubes sharing one edge: that edge is used by four faces.
        let mut touching = cube(Vec3::ZERO);
        touching.append(&cube(Vec3::new(1.0, 1.0, 0.0)));
        assert!(Topology::of(&touching).non_manifold_edges >= 1);
    }

    #[test]
    fn a_summary_averages_over_meshes() {
        let closed = Topology::of(&cube(Vec3::ZERO));
        let mut holed = cube(Vec3::ZERO);
        holed.faces.pop();
        let s = TopologySummary::of([&closed, &Topology::of(&holed)]);
        assert_eq!(s.meshes, 2);
        assert_eq!(s.watertight, 0.5);
        assert_eq!(s.open_edges, 1.5);
        assert_eq!(s.bodies, 1.0);
        assert_eq!(TopologySummary::of([]), TopologySummary::default());
    }
}
