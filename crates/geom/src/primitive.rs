//! Analytic solids with exact signed distances and matching tessellations.
//!
//! Procedural objects are unions of these. Every tessellation vertex lies exactly on the analytic
//! surface, so points rendered from the mesh are within the chord tolerance of the true surface.

use crate::mesh::TriMesh;
use crate::transform::Pose;
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

/// Largest distance (metres) between a tessellation and its analytic surface.
pub const CHORD_TOLERANCE: f32 = 5e-5;

/// An analytic solid in its own local frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Primitive {
    /// Box of half-extents `half` centred at the origin, edges rounded with radius `round`
    /// (`round <= min(half)`).
    Cuboid { half: Vec3, round: f32 },
    /// Cylinder of `radius` along local z, from `-half_height` to `half_height`.
    Cylinder { radius: f32, half_height: f32 },
    /// Capsule: the segment from `-half_length` to `half_length` on z, thickened by `radius`.
    Capsule { half_length: f32, radius: f32 },
    /// Torus around local z: tube of radius `minor` around a circle of radius `major`.
    Torus { major: f32, minor: f32 },
    /// A convex polygon in the xy-plane (counter-clockwise) extruded from `-half_height` to
    /// `half_height` along z.
    Prism { polygon: Vec<Vec2>, half_height: f32 },
}

/// A primitive placed in a part's frame: `pose` maps primitive-local points to the part frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Solid {
    /// The analytic shape.
    pub primitive: Primitive,
    /// Primitive-local -> part frame.
    pub pose: Pose,
}

impl Solid {
    /// A primitive placed by `pose`.
    pub fn new(primitive: Primitive, pose: Pose) -> Self {
        Self { primitive, pose }
    }

    /// Signed distance at a part-frame point.
    #[inline]
    pub fn sdf(&self, p: Vec3) -> f32 {
        // pose is rigid, so distances are preserved.
        let local = self.pose.rot.transpose() * (p - self.pose.trans);
        self.primitive.sdf(local)
    }

    /// The tessellation in the part frame.
    pub fn mesh(&self) -> TriMesh {
        self.primitive.mesh().transformed(&self.pose)
    }
}

impl Primitive {
    /// Checks the dimensions: finite, positive, rounding and polygons consistent.
    // Negated comparisons are deliberate: they also reject NaN.
    #[allow(clippy::neg_cmp_op_on_partial_ord, clippy::nonminimal_bool)]
    pub fn validate(&self) -> Result<(), crate::GeomError> {
        let bad = |m: String| Err(crate::GeomError::Invalid(m));
        match self {
            Primitive::Cuboid { half, round } => {
                if !(half.min_element() > 0.0) || !half.is_finite() || !(*round >= 0.0) || *round > half.min_element() {
                    return bad(format!("cuboid half-extents {half} with rounding {round}"));
                }
            }
            Primitive::Cylinder { radius: a, half_height: b }
            | Primitive::Capsule { half_length: b, radius: a }
            | Primitive::Torus { major: a, minor: b } => {
                if !(*a > 0.0 && *b > 0.0) || !a.is_finite() || !b.is_finite() {
                    return bad(format!("{self:?} needs positive finite sizes"));
                }
                if let Primitive::Torus { major, minor } = self
                    && minor >= major
                {
                    return bad(format!("torus minor radius {minor} >= major {major}"));
                }
            }
            Primitive::Prism { polygon, half_height } => {
                if polygon.len() < 3 || !(*half_height > 0.0) {
                    return bad(format!("prism with {} vertices and half height {half_height}", polygon.len()));
                }
                let n = polygon.len();
                for i in 0..n {
                    let (a, b, c) = (polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n]);
                    if (b - a).perp_dot(c - b) <= 0.0 {
                        return bad("prism polygon must be convex and counter-clockwise".into());
                    }
                }
            }
        }
        Ok(())
    }

    /// Exact signed distance at a local point (negative inside).
    pub fn sdf(&self, p: Vec3) -> f32 {
        match self {
            Primitive::Cuboid { half, round } => {
                let q = p.abs() - (*half - Vec3::splat(*round));
                q.max(Vec3::ZERO).length() + q.max_element().min(0.0) - round
            }
            Primitive::Cylinder { radius, half_height } => {
                extrude(Vec2::new(p.x, p.y).length() - radius, p.z, *half_height)
            }
            Primitive::Capsule { half_length, radius } => {
                let z = p.z.clamp(-half_length, *half_length);
                (p - Vec3::new(0.0, 0.0, z)).length() - radius
            }
            Primitive::Torus { major, minor } => Vec2::new(Vec2::new(p.x, p.y).length() - major, p.z).length() - minor,
            Primitive::Prism { polygon, half_height } => {
                extrude(polygon_sdf(polygon, Vec2::new(p.x, p.y)), p.z, *half_height)
            }
        }
    }

    /// A closed, outward-oriented tessellation whose vertices lie on the surface.
    pub fn mesh(&self) -> TriMesh {
        match self {
            Primitive::Cuboid { half, round } => cuboid_mesh(*half, *round),
            Primitive::Cylinder { radius, half_height } => {
                let n = segments(*radius, 2.0 * std::f32::consts::PI);
                let ring: Vec<Vec2> = (0..n).map(|i| angle_dir(i, n) * *radius).collect();
                prism_mesh(&ring, *half_height)
            }
            Primitive::Prism { polygon, half_height } => prism_mesh(polygon, *half_height),
            Primitive::Capsule { half_length, radius } => capsule_mesh(*half_length, *radius),
            Primitive::Torus { major, minor } => torus_mesh(*major, *minor),
        }
    }
}

/// Exact SDF of a 2D region (distance `d2` in the plane) extruded over `|z| <= h`.
#[inline]
fn extrude(d2: f32, z: f32, h: f32) -> f32 {
    let w = Vec2::new(d2, z.abs() - h);
    w.max_element().min(0.0) + w.max(Vec2::ZERO).length()
}

/// Exact signed distance to a simple polygon (Quilez's formula).
fn polygon_sdf(v: &[Vec2], p: Vec2) -> f32 {
    let n = v.len();
    let mut d = (p - v[0]).length_squared();
    let mut s = 1.0f32;
    let mut j = n - 1;
    for i in 0..n {
        let e = v[j] - v[i];
        let w = p - v[i];
        let b = w - e * (w.dot(e) / e.dot(e)).clamp(0.0, 1.0);
        d = d.min(b.length_squared());
        let c = [p.y >= v[i].y, p.y < v[j].y, e.x * w.y > e.y * w.x];
        if c.iter().all(|&x| x) || c.iter().all(|&x| !x) {
            s = -s;
        }
        j = i;
    }
    s * d.sqrt()
}

/// Segments needed for an arc of `radius` and `angle` within [`CHORD_TOLERANCE`].
fn segments(radius: f32, angle: f32) -> usize {
    let max_step = 2.0 * (1.0 - CHORD_TOLERANCE / radius).clamp(-1.0, 1.0).acos();
    ((angle / max_step.max(1e-3)).ceil() as usize).clamp(4, 256)
}

fn angle_dir(i: usize, n: usize) -> Vec2 {
    let a = i as f32 / n as f32 * std::f32::consts::TAU;
    Vec2::new(a.cos(), a.sin())
}

/// Extrusion of a convex CCW polygon: two fan caps and side quads.
fn prism_mesh(poly: &[Vec2], h: f32) -> TriMesh {
    let n = poly.len() as u32;
    let mut vertices = Vec::with_capacity(2 * n as usize);
    vertices.extend(poly.iter().map(|p| Vec3::new(p.x, p.y, -h)));
    vertices.extend(poly.iter().map(|p| Vec3::new(p.x, p.y, h)));
    let mut faces = Vec::new();
    for i in 1..n - 1 {
        faces.push([0, i + 1, i]); // bottom faces -z
        faces.push([n, n + i, n + i + 1]); // top faces +z
    }
    for i in 0..n {
        let j = (i + 1) % n;
        faces.push([i, j, n + j]);
        faces.push([i, n + j, n + i]);
    }
    TriMesh::new(vertices, faces)
}

/// Grid coordinates along one axis of a rounded box face: flat middle, tan-spaced bands.
fn rounded_axis(half: f32, round: f32) -> Vec<f32> {
    let inner = half - round;
    if round <= 0.0 {
        return vec![-half, half];
    }
    let m = segments(round, std::f32::consts::FRAC_PI_2).div_ceil(2).max(2);
    let band: Vec<f32> = (1..=m).map(|k| round * (k as f32 / m as f32 * std::f32::consts::FRAC_PI_4).tan()).collect();
    let mut c: Vec<f32> = band.iter().rev().map(|b| -inner - b).collect();
    c.push(-inner);
    if inner > 0.0 {
        c.push(inner);
    }
    c.extend(band.iter().map(|b| inner + b));
    c
}

/// Rounded box: each face a grid mapped onto the rounded surface (duplicate seam vertices are
/// harmless for rendering and sampling).
fn cuboid_mesh(half: Vec3, round: f32) -> TriMesh {
    let inner = half - Vec3::splat(round);
    let axes = [rounded_axis(half.x, round), rounded_axis(half.y, round), rounded_axis(half.z, round)];
    let mut mesh = TriMesh::default();
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let (cu, cv) = (&axes[u], &axes[v]);
            let base = mesh.vertices.len() as u32;
            for &b in cv {
                for &a in cu {
                    let mut q = Vec3::ZERO;
                    q[axis] = sign * half[axis];
                    q[u] = a;
                    q[v] = b;
                    let c = q.clamp(-inner, inner);
                    let dir = (q - c).normalize_or_zero();
                    mesh.vertices.push(if round > 0.0 { c + dir * round } else { q });
                }
            }
            let w = cu.len() as u32;
            for j in 0..cv.len() as u32 - 1 {
                for i in 0..w - 1 {
                    let (a, b, c, d) =
                        (base + j * w + i, base + j * w + i + 1, base + (j + 1) * w + i + 1, base + (j + 1) * w + i);
                    // (u, v, axis) is right-handed, so CCW in (u, v) faces +axis.
                    if sign > 0.0 {
                        mesh.faces.extend([[a, b, c], [a, c, d]]);
                    } else {
                        mesh.faces.extend([[a, c, b], [a, d, c]]);
                    }
                }
            }
        }
    }
    mesh
}

/// A surface of revolution around z from a profile `(r, z)` running from bottom to top.
fn revolve(profile: &[Vec2], n: usize, closed_loop: bool) -> TriMesh {
    let rows = profile.len();
    let mut vertices = Vec::with_capacity(rows * n);
    for p in profile {
        for i in 0..n {
            let d = angle_dir(i, n);
            vertices.push(Vec3::new(d.x * p.x, d.y * p.x, p.y));
        }
    }
    let mut faces = Vec::new();
    let row_pairs = if closed_loop { rows } else { rows - 1 };
    for r in 0..row_pairs {
        let r2 = (r + 1) % rows;
        for i in 0..n {
            let j = (i + 1) % n;
            let (a, b, c, d) = ((r * n + i) as u32, (r * n + j) as u32, (r2 * n + j) as u32, (r2 * n + i) as u32);
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
    }
    TriMesh::new(vertices, faces)
}

fn capsule_mesh(hl: f32, r: f32) -> TriMesh {
    let m = segments(r, std::f32::consts::FRAC_PI_2);
    let mut profile = Vec::new();
    // Bottom hemisphere from the pole up, then the top one; the poles are tiny rings.
    for k in 0..=m {
        let a = -std::f32::consts::FRAC_PI_2 + k as f32 / m as f32 * std::f32::consts::FRAC_PI_2;
        profile.push(Vec2::new(r * a.cos(), -hl + r * a.sin()));
    }
    for k in 0..=m {
        let a = k as f32 / m as f32 * std::f32::consts::FRAC_PI_2;
        profile.push(Vec2::new(r * a.cos(), hl + r * a.sin()));
    }
    let n = segments(r, std::f32::consts::TAU);
    let mut mesh = revolve(&profile, n, false);
    // Collapse the pole rings onto the axis so the mesh is closed.
    for i in 0..n {
        mesh.vertices[i] = Vec3::new(0.0, 0.0, -hl - r);
        let last = (profile.len() - 1) * n + i;
        mesh.vertices[last] = Vec3::new(0.0, 0.0, hl + r);
    }
    mesh
}

fn torus_mesh(major: f32, minor: f32) -> TriMesh {
    let m = segments(minor, std::f32::consts::TAU);
    // Tube cross-section, counter-clockwise in the (r, z) plane so normals point outward.
    let profile: Vec<Vec2> = (0..m)
        .map(|k| {
            let a = -(k as f32) / m as f32 * std::f32::consts::TAU;
            Vec2::new(major + minor * a.cos(), -minor * a.sin())
        })
        .collect();
    revolve(&profile, segments(major + minor, std::f32::consts::TAU), true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Mat3;

    fn all() -> Vec<Primitive> {
        vec![
            Primitive::Cuboid { half: Vec3::new(0.2, 0.1, 0.05), round: 0.0 },
            Primitive::Cuboid { half: Vec3::new(0.2, 0.1, 0.05), round: 0.01 },
            Primitive::Cylinder { radius: 0.05, half_height: 0.1 },
            Primitive::Capsule { half_length: 0.1, radius: 0.02 },
            Primitive::Torus { major: 0.05, minor: 0.01 },
            Primitive::Prism {
                polygon: vec![Vec2::new(0.0, 0.0), Vec2::new(0.2, 0.0), Vec2::new(0.1, 0.05)],
                half_height: 0.01,
            },
        ]
    }

    #[test]
    fn sdf_matches_closed_forms() {
        let b = Primitive::Cuboid { half: Vec3::new(0.2, 0.1, 0.05), round: 0.0 };
        assert!((b.sdf(Vec3::new(0.5, 0.0, 0.0)) - 0.3).abs() < 1e-6);
        assert!((b.sdf(Vec3::ZERO) + 0.05).abs() < 1e-6);
        assert!((b.sdf(Vec3::new(0.3, 0.2, 0.0)) - 2f32.sqrt() * 0.1).abs() < 1e-6);
        let r = Primitive::Cuboid { half: Vec3::new(0.2, 0.1, 0.05), round: 0.01 };
        // At a rounded corner the surface is 0.01 inside the sharp corner along the diagonal.
        let corner = Vec3::new(0.19, 0.09, 0.04) + Vec3::ONE.normalize() * 0.01;
        assert!(r.sdf(corner).abs() < 1e-6);
        let c = Primitive::Cylinder { radius: 0.05, half_height: 0.1 };
        assert!((c.sdf(Vec3::new(0.08, 0.0, 0.0)) - 0.03).abs() < 1e-6);
        assert!((c.sdf(Vec3::new(0.0, 0.0, 0.3)) - 0.2).abs() < 1e-6);
        assert!((c.sdf(Vec3::new(0.0, 0.0, 0.09)) + 0.01).abs() < 1e-6);
        let t = Primitive::Torus { major: 0.05, minor: 0.01 };
        assert!((t.sdf(Vec3::ZERO) - 0.04).abs() < 1e-6);
        assert!((t.sdf(Vec3::new(0.05, 0.0, 0.0)) + 0.01).abs() < 1e-6);
        let k = Primitive::Capsule { half_length: 0.1, radius: 0.02 };
        assert!((k.sdf(Vec3::new(0.0, 0.0, 0.15)) - 0.03).abs() < 1e-6);
        let p =
            Primitive::Prism { polygon: vec![Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0)], half_height: 0.1 };
        assert!((p.sdf(Vec3::new(1.0, 1.0, 0.0)) - 0.5f32.sqrt()).abs() < 1e-5);
        assert!((p.sdf(Vec3::new(0.1, 0.1, 0.0)) + 0.1).abs() < 1e-5);
        assert!((p.sdf(Vec3::new(-0.5, 0.5, 0.0)) - 0.5).abs() < 1e-5);
    }

    #[test]
    fn sdf_is_one_lipschitz_and_consistent_with_gradient_steps() {
        // Walking along -grad by the SDF value must land on the surface for exact SDFs.
        let mut state = 12345u32;
        let mut rnd = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
        };
        for prim in all() {
            for _ in 0..200 {
                let p = Vec3::new(rnd(), rnd(), rnd()) * 0.3;
                let d = prim.sdf(p);
                let h = 1e-3;
                let g = Vec3::new(
                    prim.sdf(p + Vec3::X * h) - prim.sdf(p - Vec3::X * h),
                    prim.sdf(p + Vec3::Y * h) - prim.sdf(p - Vec3::Y * h),
                    prim.sdf(p + Vec3::Z * h) - prim.sdf(p - Vec3::Z * h),
                ) / (2.0 * h);
                assert!(g.length() < 1.0 + 1e-2, "{prim:?} gradient {g} at {p}");
                if d > 0.0 && g.length() > 0.99 {
                    let on = p - g.normalize() * d;
                    assert!(prim.sdf(on).abs() < 2e-3, "{prim:?}: {} at {on}", prim.sdf(on));
                }
            }
        }
    }

    #[test]
    fn tessellations_lie_on_their_surface_and_face_outward() {
        for prim in all() {
            prim.validate().unwrap();
            let m = prim.mesh();
            for v in &m.vertices {
                assert!(prim.sdf(*v).abs() < 1e-5, "{prim:?} vertex {v} sdf {}", prim.sdf(*v));
            }
            // Face centroids sit on the surface within the chord tolerance (slightly inside).
            for i in 0..m.faces.len() {
                let [a, b, c] = m.triangle(i);
                let d = prim.sdf((a + b + c) / 3.0);
                assert!(d < 1e-5 && d > -2.0 * CHORD_TOLERANCE - 1e-5, "{prim:?} face {i} centroid sdf {d}");
            }
            assert!(m.signed_volume() > 0.0, "{prim:?} is inside out");
        }
    }

    #[test]
    fn solid_pose_moves_the_shape() {
        let s = Solid::new(
            Primitive::Cylinder { radius: 0.05, half_height: 0.1 },
            Pose::new(Mat3::from_rotation_x(std::f32::consts::FRAC_PI_2), Vec3::new(1.0, 0.0, 0.0)),
        );
        // The cylinder axis is now the y axis through x = 1.
        assert!((s.sdf(Vec3::new(1.0, 0.09, 0.0)) + 0.01).abs() < 1e-5);
        assert!((s.sdf(Vec3::new(1.0, 0.0, 0.08)) - 0.03).abs() < 1e-5);
        for v in s.mesh().vertices {
            assert!(s.sdf(v).abs() < 1e-5);
        }
    }

    #[test]
    fn bad_dimensions_are_refused() {
        assert!(Primitive::Cuboid { half: Vec3::new(0.1, 0.0, 0.1), round: 0.0 }.validate().is_err());
        assert!(Primitive::Cuboid { half: Vec3::splat(0.1), round: 0.2 }.validate().is_err());
        assert!(Primitive::Torus { major: 0.01, minor: 0.02 }.validate().is_err());
        let cw = vec![Vec2::ZERO, Vec2::new(0.0, 1.0), Vec2::new(1.0, 0.0)];
        assert!(Primitive::Prism { polygon: cw, half_height: 0.1 }.validate().is_err());
    }
}
