//! Area-weighted uniform sampling of points on a triangle mesh surface.
//!
//! The Chamfer metrics (docs/design.md "Metrics") sample 30,000 points per surface; the sampler keeps a
//! cumulative area table so that each sample costs one binary search.

use crate::error::GeomError;
use crate::mesh::TriMesh;
use glam::Vec3;
use rand::Rng;

/// A point sampled on a surface, with the unit normal and index of the face it lies on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceSample {
    /// Position on the surface.
    pub point: Vec3,
    /// Unit normal of the face (following its winding).
    pub normal: Vec3,
    /// Index of the face in the mesh.
    pub face: u32,
}

/// A reusable area-weighted sampler over one mesh (builds the cumulative area table once).
#[derive(Clone, Debug)]
pub struct SurfaceSampler<'a> {
    mesh: &'a TriMesh,
    /// `cumulative[i]` = total area of faces `0..=i`, in f64 so that the last faces of a large
    /// mesh are not starved by rounding.
    cumulative: Vec<f64>,
}

impl<'a> SurfaceSampler<'a> {
    /// Builds the sampler; fails on an invalid, empty or zero-area mesh.
    pub fn new(mesh: &'a TriMesh) -> Result<Self, GeomError> {
        mesh.validate()?;
        if mesh.faces.is_empty() {
            return Err(GeomError::Invalid("cannot sample a mesh without faces".into()));
        }
        let mut acc = 0.0f64;
        let cumulative: Vec<f64> = (0..mesh.faces.len())
            .map(|i| {
                acc += triangle_area_f64(mesh.triangle(i));
                acc
            })
            .collect();
        if !(acc > 0.0 && acc.is_finite()) {
            return Err(GeomError::Invalid(format!(
                "cannot sample a mesh of zero or non-finite area ({} faces, area {acc})",
                mesh.faces.len()
            )));
        }
        Ok(Self { mesh, cumulative })
    }

    /// Total surface area of the mesh.
    pub fn total_area(&self) -> f64 {
        *self.cumulative.last().unwrap_or(&0.0)
    }

    /// Picks a face with probability proportional to its area.
    fn pick_face(&self, rng: &mut impl Rng) -> usize {
        let r = rng.random::<f64>() * self.total_area();
        // First face whose cumulative area exceeds r: zero-area faces (equal consecutive entries)
        // can never be chosen. The clamp guards the r == total edge case of rounding.
        self.cumulative.partition_point(|&c| c <= r).min(self.cumulative.len() - 1)
    }

    /// One uniform sample: the point and the face index.
    pub fn sample_one(&self, rng: &mut impl Rng) -> (Vec3, u32) {
        let f = self.pick_face(rng);
        let [a, b, c] = self.mesh.triangle(f);
        (uniform_in_triangle(a, b, c, rng.random::<f32>(), rng.random::<f32>()), f as u32)
    }

    /// `n` uniform samples: points and face indices.
    pub fn sample(&self, n: usize, rng: &mut impl Rng) -> Vec<(Vec3, u32)> {
        (0..n).map(|_| self.sample_one(rng)).collect()
    }

    /// `n` uniform samples with the face normals.
    pub fn sample_with_normals(&self, n: usize, rng: &mut impl Rng) -> Vec<SurfaceSample> {
        (0..n)
            .map(|_| {
                let (point, face) = self.sample_one(rng);
                SurfaceSample { point, normal: self.mesh.face_normal(face as usize), face }
            })
            .collect()
    }
}

/// `n` points sampled uniformly (area-weighted) on the surface, each with its face index.
pub fn sample_surface(mesh: &TriMesh, n: usize, rng: &mut impl Rng) -> Result<Vec<(Vec3, u32)>, GeomError> {
    Ok(SurfaceSampler::new(mesh)?.sample(n, rng))
}

/// `n` points sampled uniformly on the surface, with the unit normal and index of their face.
pub fn sample_surface_with_normals(
    mesh: &TriMesh,
    n: usize,
    rng: &mut impl Rng,
) -> Result<Vec<SurfaceSample>, GeomError> {
    Ok(SurfaceSampler::new(mesh)?.sample_with_normals(n, rng))
}

/// The point of triangle `abc` for two uniform numbers in [0, 1): the square root makes the
/// density uniform over the area (without it, samples crowd toward `a`).
#[inline]
pub fn uniform_in_triangle(a: Vec3, b: Vec3, c: Vec3, r1: f32, r2: f32) -> Vec3 {
    let s = r1.sqrt();
    a * (1.0 - s) + b * (s * (1.0 - r2)) + c * (s * r2)
}

fn triangle_area_f64([a, b, c]: [Vec3; 3]) -> f64 {
    let (a, b, c) = (a.as_dvec3(), b.as_dvec3(), c.as_dvec3());
    0.5 * (b - a).cross(c - a).length()
}

/// Small closed meshes shared by the tests of this crate's geometry modules.
#[cfg(test)]
pub(crate) mod fixtures {
    use crate::mesh::TriMesh;
    use glam::Vec3;
    use std::collections::HashMap;

    /// Makes every face of a mesh that is star-shaped about `center` wind outward.
    fn orient_outward(mut m: TriMesh, center: Vec3) -> TriMesh {
        for i in 0..m.faces.len() {
            let [a, b, c] = m.triangle(i);
            if (b - a).cross(c - a).dot((a + b + c) / 3.0 - center) < 0.0 {
                m.faces[i].swap(1, 2);
            }
        }
        m
    }

    /// An axis-aligned box with the given half extents, centred at `center` (12 outward faces).
    pub fn box_mesh(center: Vec3, half: Vec3) -> TriMesh {
        let vertices = (0..8)
            .map(|i| {
                let s = Vec3::new(
                    if i & 1 != 0 { 1.0 } else { -1.0 },
                    if i & 2 != 0 { 1.0 } else { -1.0 },
                    if i & 4 != 0 { 1.0 } else { -1.0 },
                );
                center + s * half
            })
            .collect();
        // Quads as corner bit patterns, in cyclic order.
        let quads: [[u32; 4]; 6] = [[0, 2, 6, 4], [1, 3, 7, 5], [0, 1, 5, 4], [2, 3, 7, 6], [0, 1, 3, 2], [4, 5, 7, 6]];
        let faces = quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).collect();
        orient_outward(TriMesh::new(vertices, faces), center)
    }

    /// A subdivided icosahedron projected on the sphere (closed, shared vertices, outward).
    pub fn icosphere(center: Vec3, radius: f32, subdivisions: u32) -> TriMesh {
        let t = (1.0 + 5f32.sqrt()) / 2.0;
        let mut v: Vec<Vec3> = [
            [-1.0, t, 0.0],
            [1.0, t, 0.0],
            [-1.0, -t, 0.0],
            [1.0, -t, 0.0],
            [0.0, -1.0, t],
            [0.0, 1.0, t],
            [0.0, -1.0, -t],
            [0.0, 1.0, -t],
            [t, 0.0, -1.0],
            [t, 0.0, 1.0],
            [-t, 0.0, -1.0],
            [-t, 0.0, 1.0],
        ]
        .iter()
        .map(|p| Vec3::from_array(*p).normalize())
        .collect();
        let mut f: Vec<[u32; 3]> = vec![
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ];
        for _ in 0..subdivisions {
            let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
            let mut midpoint = |a: u32, b: u32, v: &mut Vec<Vec3>| {
                *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                    v.push(((v[a as usize] + v[b as usize]) * 0.5).normalize());
                    v.len() as u32 - 1
                })
            };
            let mut nf = Vec::with_capacity(f.len() * 4);
            for [a, b, c] in f {
                let ab = midpoint(a, b, &mut v);
                let bc = midpoint(b, c, &mut v);
                let ca = midpoint(c, a, &mut v);
                nf.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
            }
            f = nf;
        }
        let vertices = v.into_iter().map(|p| center + p * radius).collect();
        orient_outward(TriMesh::new(vertices, f), center)
    }

    /// True when every undirected edge is shared by exactly two faces.
    pub fn is_closed(m: &TriMesh) -> bool {
        m.is_closed()
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::{box_mesh, icosphere};
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// Barycentric coordinates of `p` in triangle `abc` (assumes `p` in its plane).
    fn barycentric(p: Vec3, [a, b, c]: [Vec3; 3]) -> Vec3 {
        let (v0, v1, v2) = (b - a, c - a, p - a);
        let (d00, d01, d11, d20, d21) = (v0.dot(v0), v0.dot(v1), v1.dot(v1), v2.dot(v0), v2.dot(v1));
        let den = d00 * d11 - d01 * d01;
        let v = (d11 * d20 - d01 * d21) / den;
        let w = (d00 * d21 - d01 * d20) / den;
        Vec3::new(1.0 - v - w, v, w)
    }

    #[test]
    fn samples_lie_on_their_face() {
        let mesh = icosphere(Vec3::new(0.1, -0.2, 0.3), 0.7, 2);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let s = sample_surface_with_normals(&mesh, 2000, &mut rng).unwrap();
        for smp in &s {
            let tri = mesh.triangle(smp.face as usize);
            let n = mesh.face_normal(smp.face as usize);
            assert!((smp.point - tri[0]).dot(n).abs() < 1e-5, "off the face plane");
            let bc = barycentric(smp.point, tri);
            assert!(bc.min_element() > -1e-4 && bc.max_element() < 1.0 + 1e-4, "outside face: {bc}");
            assert!((smp.normal - n).length() < 1e-6);
        }
    }

    #[test]
    fn face_fractions_match_area_fractions() {
        // Faces of 1 x 2 x 3: areas 6, 3 and 2 per pair, i.e. unequal triangles.
        let mesh = box_mesh(Vec3::ZERO, Vec3::new(0.5, 1.0, 1.5));
        let total = mesh.area() as f64;
        let n = 40_000;
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let s = sample_surface(&mesh, n, &mut rng).unwrap();
        let mut hits = vec![0usize; mesh.faces.len()];
        for (_, f) in &s {
            hits[*f as usize] += 1;
        }
        for (i, &h) in hits.iter().enumerate() {
            let p = mesh.face_area(i) as f64 / total;
            let sigma = (p * (1.0 - p) / n as f64).sqrt();
            let frac = h as f64 / n as f64;
            assert!((frac - p).abs() < 5.0 * sigma, "face {i}: {frac} vs {p}");
        }
    }

    #[test]
    fn density_is_uniform_within_a_triangle() {
        // Without the sqrt trick the mean barycentric weight of the first corner would be 1/2.
        let tri = [Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.3, 1.0, 0.0)];
        let mesh = TriMesh::new(tri.to_vec(), vec![[0, 1, 2]]);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let n = 20_000;
        let mean = sample_surface(&mesh, n, &mut rng)
            .unwrap()
            .iter()
            .map(|(p, _)| barycentric(*p, tri))
            .fold(Vec3::ZERO, |a, b| a + b)
            / n as f32;
        assert!((mean - Vec3::splat(1.0 / 3.0)).abs().max_element() < 0.01, "mean weights {mean}");
    }

    #[test]
    fn degenerate_meshes_are_rejected() {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        assert!(sample_surface(&TriMesh::default(), 10, &mut rng).is_err());
        let flat = TriMesh::new(vec![Vec3::ONE; 3], vec![[0, 1, 2]]);
        assert!(sample_surface(&flat, 10, &mut rng).is_err());
        let bad = TriMesh::new(vec![Vec3::ZERO; 3], vec![[0, 1, 5]]);
        assert!(sample_surface(&bad, 10, &mut rng).is_err());
        // Zero-area faces beside real ones are never picked.
        let mut mixed = box_mesh(Vec3::ZERO, Vec3::ONE);
        mixed.faces.insert(0, [0, 0, 1]);
        let s = sample_surface(&mixed, 500, &mut rng).unwrap();
        assert!(s.iter().all(|(_, f)| *f != 0));
    }
}
