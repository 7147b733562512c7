//! Marching tetrahedra on a lattice chunk: each cube split into the six tetrahedra of Kuhn's
//! triangulation (the paths from corner 000 to 111), which conform across neighbouring cubes, so
//! the surface is watertight and manifold wherever the field is sampled: every output edge is
//! shared by exactly two triangles. Vertices sit on tetrahedron edges, keyed by the edge's two
//! global nodes so that chunks share them; triangles wind counter-clockwise seen from outside.
//! Written here because no maintained crate meshes a sparse chunked lattice this way.

use crate::mesh::TriMesh;
use glam::Vec3;
use rustc_hash::FxHashMap;

/// Corner `o` of a cube (bit 0 = +x, bit 1 = +y, bit 2 = +z) as an offset.
fn corner(o: usize) -> [i64; 3] {
    [(o & 1) as i64, ((o >> 1) & 1) as i64, ((o >> 2) & 1) as i64]
}

/// The six tetrahedra of a cube, as corner indices.
const TETS: [[usize; 4]; 6] = [
    [0, 1, 3, 7],
    [0, 1, 5, 7],
    [0, 2, 3, 7],
    [0, 2, 6, 7],
    [0, 4, 5, 7],
    [0, 4, 6, 7],
];

/// Where an edge's crossing may sit, as a fraction of the edge: never on a node, so that two
/// crossings of one node's edges never share a position.
const T_MIN: f32 = 1e-3;

/// Accumulates the surface of the chunks given to it, sharing vertices between them.
pub struct TetMesher {
    /// The mesh so far, in world coordinates.
    pub mesh: TriMesh,
    edge_vertex: FxHashMap<(u64, u64), u32>,
    origin: Vec3,
    spacing: f32,
}

impl TetMesher {
    /// An empty mesher for a lattice at `origin` with node spacing `spacing`.
    pub fn new(origin: Vec3, spacing: f32) -> Self {
        Self { mesh: TriMesh::default(), edge_vertex: FxHashMap::default(), origin, spacing }
    }

    /// Meshes the cubes `[0, owned)^3` of a chunk array of `side^3` values (x fastest) whose
    /// local node `l` is global lattice node `base + l`; `key` packs a global node.
    pub fn add_chunk(&mut self, values: &[f32], side: i64, owned: i64, base: [i64; 3], key: &dyn Fn([i64; 3]) -> u64) {
        let at = |l: [i64; 3]| values[(l[0] + side * (l[1] + side * l[2])) as usize];
        for z in 0..owned {
            for y in 0..owned {
                for x in 0..owned {
                    let l = [x, y, z];
                    let v: [f32; 8] = std::array::from_fn(|o| {
                        let c = corner(o);
                        at([l[0] + c[0], l[1] + c[1], l[2] + c[2]])
                    });
                    let inside = v.iter().filter(|&&x| x < 0.0).count();
                    if inside == 0 || inside == 8 {
                        continue;
                    }
                    let g = [base[0] + x, base[1] + y, base[2] + z];
                    for tet in TETS {
                        self.tet(tet.map(|o| {
                            let c = corner(o);
                            ([g[0] + c[0], g[1] + c[1], g[2] + c[2]], v[o])
                        }), key);
                    }
                }
            }
        }
    }

    /// The surface of one tetrahedron of (global node, value) corners.
    fn tet(&mut self, c: [([i64; 3], f32); 4], key: &dyn Fn([i64; 3]) -> u64) {
        // Corners split into inside (negative) and outside, each in corner order; fixed arrays,
        // as this runs for every tetrahedron the surface crosses.
        let (mut ins, mut outs) = ([0usize; 4], [0usize; 4]);
        let (mut ni, mut no) = (0, 0);
        for i in 0..4 {
            if c[i].1 < 0.0 {
                ins[ni] = i;
                ni += 1;
            } else {
                outs[no] = i;
                no += 1;
            }
        }
        let (tris, n_tris): ([[(usize, usize); 3]; 2], usize) = match (ni, no) {
            (1, 3) => ([[(ins[0], outs[0]), (ins[0], outs[1]), (ins[0], outs[2])]; 2], 1),
            (3, 1) => ([[(ins[0], outs[0]), (ins[1], outs[0]), (ins[2], outs[0])]; 2], 1),
            (2, 2) => {
                let (a, b, p, q) = (ins[0], ins[1], outs[0], outs[1]);
                ([[(a, p), (a, q), (b, q)], [(a, p), (b, q), (b, p)]], 2)
            }
            _ => return,
        };
        // Outward: from the inside corners' centroid towards the outside corners'.
        let pos = |i: usize| self.origin + self.spacing * Vec3::new(c[i].0[0] as f32, c[i].0[1] as f32, c[i].0[2] as f32);
        let centroid = |idx: &[usize]| idx.iter().map(|&i| pos(i)).sum::<Vec3>() / idx.len() as f32;
        let outward = centroid(&outs[..no]) - centroid(&ins[..ni]);
        for t in &tris[..n_tris] {
            let ids = t.map(|(i, o)| self.vertex(c[i], c[o], key));
            let p = ids.map(|v| self.mesh.vertices[v as usize]);
            let face = if (p[1] - p[0]).cross(p[2] - p[0]).dot(outward) >= 0.0 { ids } else { [ids[0], ids[2], ids[1]] };
            self.mesh.faces.push(face);
        }
    }

    /// The vertex where the field crosses zero between an inside and an outside corner.
    fn vertex(&mut self, (ni, vi): ([i64; 3], f32), (no, vo): ([i64; 3], f32), key: &dyn Fn([i64; 3]) -> u64) -> u32 {
        let (ki, ko) = (key(ni), key(no));
        let edge = (ki.min(ko), ki.max(ko));
        if let Some(&v) = self.edge_vertex.get(&edge) {
            return v;
        }
        let t = (vi / (vi - vo)).clamp(T_MIN, 1.0 - T_MIN);
        let a = Vec3::new(ni[0] as f32, ni[1] as f32, ni[2] as f32);
        let b = Vec3::new(no[0] as f32, no[1] as f32, no[2] as f32);
        self.mesh.vertices.push(self.origin + self.spacing * (a + (b - a) * t));
        let id = self.mesh.vertices.len() as u32 - 1;
        self.edge_vertex.insert(edge, id);
        id
    }
}
