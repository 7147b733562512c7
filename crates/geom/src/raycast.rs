//! Ray casting against a triangle mesh through parry3d's BVH (used by the depth renderer and
//! visibility tests).

use crate::error::GeomError;
use crate::mesh::TriMesh;
use glam::Vec3;
use parry3d::query::{Ray, RayCast};

/// The first intersection of a ray with a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// Ray parameter of the hit: the hit point is `origin + t * dir` (a distance when `dir` is unit).
    pub t: f32,
    /// Index of the face that was hit, in the mesh given to [`MeshRaycaster::new`].
    pub face: u32,
    /// Unit normal of that face following its winding (so `normal.dot(dir) > 0` for a back face).
    pub normal: Vec3,
}

/// A mesh prepared for ray queries. Queries take `&self` and are `Sync`, so callers may share it
/// across threads; it does no threading itself.
#[derive(Clone)]
pub struct MeshRaycaster {
    shape: parry3d::shape::TriMesh,
    normals: Vec<Vec3>,
}

impl std::fmt::Debug for MeshRaycaster {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshRaycaster").field("faces", &self.normals.len()).finish()
    }
}

impl MeshRaycaster {
    /// Builds the BVH; fails on an invalid or face-less mesh.
    pub fn new(mesh: &TriMesh) -> Result<Self, GeomError> {
        // parry indexes vertices without checking, so bad input must be caught here.
        mesh.validate()?;
        if mesh.faces.is_empty() {
            return Err(GeomError::Invalid("cannot ray-cast a mesh without faces".into()));
        }
        let shape = parry3d::shape::TriMesh::new(mesh.vertices.clone(), mesh.faces.clone())
            .map_err(|e| GeomError::Invalid(format!("ray-cast mesh: {e}")))?;
        let normals = (0..mesh.faces.len()).map(|i| mesh.face_normal(i)).collect();
        Ok(Self { shape, normals })
    }

    /// Number of faces.
    pub fn num_faces(&self) -> usize {
        self.normals.len()
    }

    /// The closest hit with `0 <= t <= max_t`, or `None` (also for a zero or non-finite ray).
    pub fn cast(&self, origin: Vec3, dir: Vec3, max_t: f32) -> Option<RayHit> {
        if !origin.is_finite() || !dir.is_finite() || dir == Vec3::ZERO || max_t.is_nan() || max_t < 0.0 {
            return None;
        }
        // solid = false: a ray starting inside a closed mesh reports the surface, not t = 0.
        let hit = self.shape.cast_local_ray_and_get_normal(&Ray::new(origin, dir), max_t, false)?;
        let face = hit.subshape;
        Some(RayHit { t: hit.time_of_impact, face, normal: self.normals[face as usize] })
    }

    /// True when something lies on the segment from `from` to `to` (excluding a small `eps` at
    /// both ends, so that surface points do not occlude themselves).
    pub fn occluded(&self, from: Vec3, to: Vec3, eps: f32) -> bool {
        let d = to - from;
        let len = d.length();
        if len.is_nan() || len <= 2.0 * eps {
            return false;
        }
        let dir = d / len;
        self.cast(from + dir * eps, dir, len - 2.0 * eps).is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::fixtures::{box_mesh, icosphere};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn assert_sync<T: Sync + Send>() {}

    #[test]
    fn is_sync() {
        assert_sync::<MeshRaycaster>();
    }

    #[test]
    fn box_hits_match_analytic() {
        let c = Vec3::new(0.2, -0.1, 0.4);
        let h = Vec3::new(0.3, 0.5, 0.7);
        let mesh = box_mesh(c, h);
        let rc = MeshRaycaster::new(&mesh).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for axis in 0..3 {
            for sign in [-1.0f32, 1.0] {
                let mut n = Vec3::ZERO;
                n[axis] = sign;
                for _ in 0..20 {
                    // Start 2 m out along the axis, offset within the face, shoot inward.
                    let mut off = Vec3::new(
                        rng.random_range(-0.9..0.9),
                        rng.random_range(-0.9..0.9),
                        rng.random_range(-0.9..0.9),
                    ) * h;
                    off[axis] = 0.0;
                    let origin = c + n * 2.0 + off;
                    let hit = rc.cast(origin, -n, 10.0).expect("must hit");
                    assert!((hit.t - (2.0 - h[axis])).abs() < 1e-5, "t {} for axis {axis}", hit.t);
                    assert!((hit.normal - n).length() < 1e-5, "normal {} vs {n}", hit.normal);
                    assert!((mesh.face_normal(hit.face as usize) - n).length() < 1e-5);
                    // Too short a ray misses; pointing away misses.
                    assert!(rc.cast(origin, -n, 2.0 - h[axis] - 1e-3).is_none());
                    assert!(rc.cast(origin, n, 10.0).is_none());
                }
            }
        }
        // From inside, the ray reports the exit face, a back face.
        let hit = rc.cast(c, Vec3::X, 10.0).unwrap();
        assert!((hit.t - h.x).abs() < 1e-5 && hit.normal.dot(Vec3::X) > 0.99);
    }

    #[test]
    fn sphere_hits_match_analytic() {
        let c = Vec3::new(0.0, 0.3, -0.2);
        let r = 0.6;
        let rc = MeshRaycaster::new(&icosphere(c, r, 4)).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut hits = 0;
        for _ in 0..300 {
            let origin = c + Vec3::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0), 2.0);
            let dir =
                (c + Vec3::new(rng.random_range(-0.8..0.8), rng.random_range(-0.8..0.8), 0.0) - origin).normalize();
            // |o + t d - c|^2 = r^2.
            let oc = origin - c;
            let b = oc.dot(dir);
            let disc = b * b - (oc.length_squared() - r * r);
            let got = rc.cast(origin, dir, 100.0);
            if disc > 0.01 {
                let t = -b - disc.sqrt();
                let hit = got.expect("analytic hit missed");
                assert!((hit.t - t).abs() < 4e-3, "t {} vs {t}", hit.t);
                let p = origin + dir * hit.t;
                assert!(hit.normal.dot((p - c).normalize()) > 0.99);
                hits += 1;
            } else if disc < -0.01 {
                assert!(got.is_none(), "hit where the sphere is missed");
            }
        }
        assert!(hits > 50);
    }

    #[test]
    fn bad_input() {
        assert!(MeshRaycaster::new(&TriMesh::default()).is_err());
        assert!(MeshRaycaster::new(&TriMesh::new(vec![Vec3::ZERO], vec![[0, 1, 2]])).is_err());
        let rc = MeshRaycaster::new(&box_mesh(Vec3::ZERO, Vec3::ONE)).unwrap();
        assert!(rc.cast(Vec3::splat(f32::NAN), Vec3::X, 1.0).is_none());
        assert!(rc.cast(Vec3::Z * 5.0, Vec3::ZERO, 10.0).is_none());
        assert!(rc.occluded(Vec3::Z * 5.0, -Vec3::Z * 5.0, 1e-4));
        assert!(!rc.occluded(Vec3::Z * 5.0, Vec3::new(5.0, 0.0, 5.0), 1e-4));
    }
}
