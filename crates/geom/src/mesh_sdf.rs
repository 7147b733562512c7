//! Signed distance to a triangle mesh: unsigned distance and closest point from parry3d's BVH, the
//! sign from angle-weighted pseudo-normals (closed, consistently oriented meshes) or from the
//! generalized winding number (anything else, e.g. PartNet-Mobility OBJ parts with holes).

use crate::error::GeomError;
use crate::mesh::TriMesh;
use glam::{DVec3, Vec3};
use parry3d::query::PointQueryWithLocation;
use parry3d::shape::TriMeshFlags;
use std::collections::HashMap;

/// How the inside/outside sign of a query is decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SignMode {
    /// Sign of the offset to the closest point against the angle-weighted pseudo-normal of the
    /// closest feature (Baerentzen & Aanaes 2005). Exact and O(log n), but only meaningful for a
    /// closed, consistently oriented surface that does not intersect itself: inside one of two
    /// overlapping closed parts, the closest surface may be the other part's, seen from outside.
    /// Mesh such unions part by part (minimum of the parts' distances) or use winding numbers.
    PseudoNormal,
    /// Inside when the generalized winding number (Jacobson et al. 2013) exceeds 1/2 in absolute
    /// value. Robust to holes, overlapping parts and a globally inverted mesh, but costs one solid
    /// angle per triangle per query (about 20 ns each: 0.4 ms per query for 20k triangles on this
    /// project's CPU), so keep such meshes small or the queries few.
    WindingNumber,
}

/// The full answer of one signed-distance query.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SdfQuery {
    /// Signed distance (negative inside).
    pub distance: f32,
    /// Closest point on the surface.
    pub closest: Vec3,
    /// Index of the face of the input mesh that holds the closest point.
    pub face: u32,
}

/// A mesh prepared for signed-distance queries; `Sync`, queries take `&self`.
#[derive(Clone)]
pub struct MeshSdf {
    shape: parry3d::shape::TriMesh,
    /// Parry triangle index -> face index of the input mesh (degenerate faces are dropped).
    face_ids: Vec<u32>,
    /// Triangles for the winding number (welded, and flipped when the closed mesh was inverted).
    tris: Vec<[Vec3; 3]>,
    bounds: (Vec3, Vec3),
    mode: SignMode,
    watertight: bool,
}

impl std::fmt::Debug for MeshSdf {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshSdf")
            .field("faces", &self.face_ids.len())
            .field("mode", &self.mode)
            .field("watertight", &self.watertight)
            .finish()
    }
}

/// Bit pattern of a position, with -0.0 folded onto +0.0, for exact vertex welding.
fn position_key(v: Vec3) -> [u32; 3] {
    [(v.x + 0.0).to_bits(), (v.y + 0.0).to_bits(), (v.z + 0.0).to_bits()]
}

/// True when every directed edge appears exactly once and its reverse exactly once: the mesh is
/// closed, edge-manifold and consistently oriented.
fn closed_and_consistent(faces: &[[u32; 3]]) -> bool {
    let mut directed: HashMap<(u32, u32), u32> = HashMap::with_capacity(faces.len() * 3);
    for f in faces {
        for k in 0..3 {
            *directed.entry((f[k], f[(k + 1) % 3])).or_default() += 1;
        }
    }
    directed.iter().all(|(&(a, b), &n)| n == 1 && directed.get(&(b, a)) == Some(&1))
}

fn signed_volume(vertices: &[Vec3], faces: &[[u32; 3]]) -> f64 {
    faces
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|i| vertices[i as usize].as_dvec3());
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

impl MeshSdf {
    /// Prepares `mesh`, choosing [`SignMode::PseudoNormal`] when it is watertight (closed and
    /// consistently oriented after welding identical vertices) and [`SignMode::WindingNumber`]
    /// otherwise.
    pub fn new(mesh: &TriMesh) -> Result<Self, GeomError> {
        Self::build(mesh, None)
    }

    /// Prepares `mesh` with a forced sign mode (pseudo-normals on an open mesh give wrong signs
    /// near its holes; use only to compare).
    pub fn with_sign_mode(mesh: &TriMesh, mode: SignMode) -> Result<Self, GeomError> {
        Self::build(mesh, Some(mode))
    }

    fn build(mesh: &TriMesh, mode: Option<SignMode>) -> Result<Self, GeomError> {
        mesh.validate()?;
        // Weld exactly coincident vertices: OBJ/PLY exporters often split vertices at UV or normal
        // seams, and both the watertightness test and the pseudo-normals need shared indices.
        let mut key_to_index: HashMap<[u32; 3], u32> = HashMap::with_capacity(mesh.vertices.len());
        let mut vertices = Vec::with_capacity(mesh.vertices.len());
        let remap: Vec<u32> = mesh
            .vertices
            .iter()
            .map(|v| {
                *key_to_index.entry(position_key(*v)).or_insert_with(|| {
                    vertices.push(*v);
                    vertices.len() as u32 - 1
                })
            })
            .collect();
        let mut faces = Vec::with_capacity(mesh.faces.len());
        let mut face_ids = Vec::with_capacity(mesh.faces.len());
        for (i, f) in mesh.faces.iter().enumerate() {
            let g = f.map(|k| remap[k as usize]);
            // A face that repeats a vertex has no area and would carry a zero pseudo-normal.
            if g[0] != g[1] && g[1] != g[2] && g[0] != g[2] {
                faces.push(g);
                face_ids.push(i as u32);
            }
        }
        if faces.is_empty() {
            return Err(GeomError::Invalid(format!(
                "signed distance: the mesh has no non-degenerate face ({} faces given)",
                mesh.faces.len()
            )));
        }

        let mut watertight = closed_and_consistent(&faces);
        if watertight {
            let vol = signed_volume(&vertices, &faces);
            if vol < 0.0 {
                // Closed but inward-facing as a whole: flip it rather than invert every sign.
                for f in &mut faces {
                    f.swap(1, 2);
                }
            } else if vol == 0.0 {
                // Closed with no volume (e.g. a double-sided sheet): no inside to speak of.
                watertight = false;
            }
        }
        let mode = mode.unwrap_or(if watertight { SignMode::PseudoNormal } else { SignMode::WindingNumber });

        let tris = faces.iter().map(|f| f.map(|k| vertices[k as usize])).collect();
        let bounds = vertices.iter().fold((vertices[0], vertices[0]), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
        let flags = match mode {
            // ORIENTED makes parry compute the vertex/edge pseudo-normals and use them for
            // `is_inside`; they need shared vertex indices, hence MERGE_DUPLICATE_VERTICES (already
            // welded above, kept so parry's own invariants hold).
            SignMode::PseudoNormal => TriMeshFlags::ORIENTED | TriMeshFlags::MERGE_DUPLICATE_VERTICES,
            SignMode::WindingNumber => TriMeshFlags::MERGE_DUPLICATE_VERTICES,
        };
        let shape = parry3d::shape::TriMesh::with_flags(vertices, faces, flags)
            .map_err(|e| GeomError::Invalid(format!("signed distance: {e}")))?;
        Ok(Self { shape, face_ids, tris, bounds, mode, watertight })
    }

    /// The sign mode in use.
    pub fn sign_mode(&self) -> SignMode {
        self.mode
    }

    /// True when the mesh is closed and consistently oriented (after welding identical vertices).
    pub fn is_watertight(&self) -> bool {
        self.watertight
    }

    /// Signed distance, closest point and closest face; `None` for a non-finite query point.
    pub fn query(&self, p: Vec3) -> Option<SdfQuery> {
        if !p.is_finite() {
            return None;
        }
        // solid = false: project onto the surface even from inside.
        let (proj, (tri, _loc)) = self.shape.project_local_point_and_get_location(p, false);
        let d = p.distance(proj.point);
        let inside = match self.mode {
            SignMode::PseudoNormal => proj.is_inside,
            SignMode::WindingNumber => self.inside_by_winding(p),
        };
        // The BVH answers a finite query with a real triangle id.
        let face = *self.face_ids.get(tri as usize)?;
        Some(SdfQuery { distance: if inside { -d } else { d }, closest: proj.point, face })
    }

    /// Signed distance (negative inside); NaN for a non-finite point.
    pub fn signed_distance(&self, p: Vec3) -> f32 {
        self.query(p).map_or(f32::NAN, |q| q.distance)
    }

    /// Closest point on the surface; the input itself for a non-finite point.
    pub fn closest_point(&self, p: Vec3) -> Vec3 {
        self.query(p).map_or(p, |q| q.closest)
    }

    /// Signed distances of many points.
    pub fn signed_distances(&self, pts: &[Vec3]) -> Vec<f32> {
        pts.iter().map(|p| self.signed_distance(*p)).collect()
    }

    fn inside_by_winding(&self, p: Vec3) -> bool {
        // Outside the bounding box nothing is inside; saves the O(n) sum for far points.
        let (lo, hi) = self.bounds;
        if p.cmplt(lo).any() || p.cmpgt(hi).any() {
            return false;
        }
        self.winding_number(p).abs() > 0.5
    }

    /// Generalized winding number at `p`: about 1 inside a closed outward mesh, 0 outside, and
    /// in between near holes. Costs O(faces).
    pub fn winding_number(&self, p: Vec3) -> f32 {
        let p = p.as_dvec3();
        let total: f64 = self.tris.iter().map(|t| solid_angle(t.map(|v| v.as_dvec3() - p))).sum();
        (total / (4.0 * std::f64::consts::PI)) as f32
    }
}

/// Signed solid angle of a triangle seen from the origin (Van Oosterom & Strackee 1983), in f64
/// because the sum over thousands of triangles must resolve 1/2.
fn solid_angle([a, b, c]: [DVec3; 3]) -> f64 {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let num = a.dot(b.cross(c));
    let den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    2.0 * num.atan2(den)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::fixtures::{box_mesh, icosphere};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn box_sdf(p: Vec3, c: Vec3, h: Vec3) -> f32 {
        let q = (p - c).abs() - h;
        q.max(Vec3::ZERO).length() + q.max_element().min(0.0)
    }

    #[test]
    fn box_matches_analytic_in_both_modes() {
        let (c, h) = (Vec3::new(0.1, 0.2, -0.3), Vec3::new(0.3, 0.5, 0.7));
        let mesh = box_mesh(c, h);
        let pn = MeshSdf::new(&mesh).unwrap();
        assert!(pn.is_watertight());
        assert_eq!(pn.sign_mode(), SignMode::PseudoNormal);
        let wn = MeshSdf::with_sign_mode(&mesh, SignMode::WindingNumber).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for i in 0..3000 {
            // Mix far points with points hugging the surface (near edges and corners too).
            let p = if i % 2 == 0 {
                c + Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
            } else {
                let s = Vec3::new(
                    rng.random_range(-1.05..1.05),
                    rng.random_range(-1.05..1.05),
                    rng.random_range(-1.05..1.05),
                );
                c + s * h
            };
            let want = box_sdf(p, c, h);
            for sdf in [&pn, &wn] {
                let got = sdf.signed_distance(p);
                assert!((got - want).abs() < 1e-5, "{:?} at {p}: {got} vs {want}", sdf.sign_mode());
            }
            let cp = pn.closest_point(p);
            assert!((cp.distance(p) - want.abs()).abs() < 1e-5);
            assert!(box_sdf(cp, c, h).abs() < 1e-5, "closest point off the surface");
        }
    }

    #[test]
    fn sphere_matches_analytic_within_tessellation() {
        let (c, r) = (Vec3::new(-0.2, 0.1, 0.05), 0.5);
        let mesh = icosphere(c, r, 3);
        let pn = MeshSdf::new(&mesh).unwrap();
        assert_eq!(pn.sign_mode(), SignMode::PseudoNormal);
        let wn = MeshSdf::with_sign_mode(&mesh, SignMode::WindingNumber).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        for _ in 0..400 {
            let dir = Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
                .normalize();
            for rad in [0.0f32, 0.2, 0.45, 0.49, 0.51, 0.55, 1.2] {
                let p = c + dir * rad;
                let want = rad - r;
                for sdf in [&pn, &wn] {
                    let got = sdf.signed_distance(p);
                    // Chord sagitta at 3 subdivisions of r = 0.5 is about 2 mm.
                    assert!((got - want).abs() < 4e-3, "{:?} r {rad}: {got} vs {want}", sdf.sign_mode());
                    assert_eq!(got < 0.0, want < 0.0, "sign at r {rad}");
                }
            }
        }
        let q = pn.query(c + Vec3::X * 2.0).unwrap();
        assert!(mesh.face_normal(q.face as usize).dot(Vec3::X) > 0.9, "closest face faces +x");
    }

    #[test]
    fn inverted_closed_mesh_is_flipped() {
        let mut mesh = icosphere(Vec3::ZERO, 1.0, 2);
        for f in &mut mesh.faces {
            f.swap(1, 2);
        }
        let sdf = MeshSdf::new(&mesh).unwrap();
        assert!(sdf.is_watertight());
        assert!(sdf.signed_distance(Vec3::ZERO) < -0.9);
        assert!(sdf.signed_distance(Vec3::splat(0.9)) > 0.0);
    }

    #[test]
    fn split_seams_are_welded() {
        // A box whose faces each own their vertices (as OBJ exporters do) is still watertight.
        let b = box_mesh(Vec3::ZERO, Vec3::ONE);
        let mut soup = TriMesh::default();
        for i in 0..b.faces.len() {
            soup.append(&TriMesh::new(b.triangle(i).to_vec(), vec![[0, 1, 2]]));
        }
        let sdf = MeshSdf::new(&soup).unwrap();
        assert!(sdf.is_watertight());
        assert_eq!(sdf.sign_mode(), SignMode::PseudoNormal);
        assert!((sdf.signed_distance(Vec3::new(0.5, 0.0, 0.0)) + 0.5).abs() < 1e-6);
    }

    #[test]
    fn mesh_with_a_hole_gets_the_right_sign() {
        let mut mesh = icosphere(Vec3::ZERO, 1.0, 3);
        // Cut a cap off the top: an open bowl, as in a broken scan.
        let keep: Vec<[u32; 3]> = (0..mesh.faces.len())
            .filter(|&i| {
                let [a, b, c] = mesh.triangle(i);
                (a + b + c).z / 3.0 < 0.9
            })
            .map(|i| mesh.faces[i])
            .collect();
        assert!(keep.len() < mesh.faces.len());
        mesh.faces = keep;
        let sdf = MeshSdf::new(&mesh).unwrap();
        assert!(!sdf.is_watertight());
        assert_eq!(sdf.sign_mode(), SignMode::WindingNumber);
        for p in [Vec3::ZERO, Vec3::new(0.3, -0.2, 0.1), Vec3::new(0.0, 0.0, -0.8), Vec3::new(0.0, 0.0, 0.6)] {
            let d = sdf.signed_distance(p);
            assert!(d < 0.0, "{p} should be inside, got {d}");
            if p.z < 0.3 {
                // Away from the hole the distance is still the sphere's.
                assert!((d + (1.0 - p.length())).abs() < 0.02, "{p}: {d}");
            }
        }
        for p in
            [Vec3::new(1.5, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.2), Vec3::new(0.0, 0.0, 1.5), Vec3::new(0.7, 0.7, 0.7)]
        {
            assert!(sdf.signed_distance(p) > 0.0, "{p} should be outside");
        }
        assert!((sdf.winding_number(Vec3::ZERO) - 1.0).abs() < 0.1);
    }

    fn assert_sync<T: Sync + Send>() {}

    #[test]
    fn bad_input() {
        assert_sync::<MeshSdf>();
        assert!(MeshSdf::new(&TriMesh::default()).is_err());
        assert!(MeshSdf::new(&TriMesh::new(vec![Vec3::ZERO; 3], vec![[0, 1, 2]])).is_err());
        assert!(MeshSdf::new(&TriMesh::new(vec![Vec3::ZERO; 3], vec![[0, 1, 3]])).is_err());
        let sdf = MeshSdf::new(&box_mesh(Vec3::ZERO, Vec3::ONE)).unwrap();
        assert!(sdf.signed_distance(Vec3::NAN).is_nan());
        assert!(sdf.query(Vec3::INFINITY).is_none());
    }
}
