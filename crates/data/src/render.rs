//! Z-buffer rasterisation of labelled triangle meshes into a pinhole depth image.
//!
//! Written by hand because what we need is small and hot: per-pixel exact depth (ray–plane
//! intersection, not interpolated 1/z), the part and face under each pixel, and nothing else.
//! Ray casting every pixel through a BVH is several times slower for a full 640x480 frame.

use crate::camera::Intrinsics;
use glam::{Vec2, Vec3};
use kinediff_geom::TriMesh;

/// Label of a pixel that sees no object.
pub const NO_PART: u16 = u16::MAX;
/// Triangles with a vertex closer than this to the camera plane are skipped (metres).
const NEAR: f32 = 0.05;

/// A rendered view: depth (metres, 0 = no hit), the part label and face index per pixel.
#[derive(Clone, Debug)]
pub struct DepthRender {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Row-major depth along the optical axis, metres; 0 where nothing was hit.
    pub depth: Vec<f32>,
    /// Row-major part label, [`NO_PART`] where nothing was hit.
    pub label: Vec<u16>,
    /// Row-major index of the visible face within its part mesh (undefined where no hit).
    pub face: Vec<u32>,
}

impl DepthRender {
    /// Index of pixel `(u, v)`.
    #[inline]
    pub fn index(&self, u: u32, v: u32) -> usize {
        (v * self.width + u) as usize
    }

    /// Number of pixels that see the object.
    pub fn hit_count(&self) -> usize {
        self.depth.iter().filter(|d| **d > 0.0).count()
    }
}

/// Renders part meshes given in the camera frame; part `k` of `parts` gets label `k`.
pub fn render_depth(parts: &[TriMesh], intr: &Intrinsics) -> DepthRender {
    let (w, h) = (intr.width, intr.height);
    let n = (w * h) as usize;
    let mut out =
        DepthRender { width: w, height: h, depth: vec![f32::INFINITY; n], label: vec![NO_PART; n], face: vec![0; n] };
    for (k, mesh) in parts.iter().enumerate() {
        for (fi, f) in mesh.faces.iter().enumerate() {
            let tri = [mesh.vertices[f[0] as usize], mesh.vertices[f[1] as usize], mesh.vertices[f[2] as usize]];
            raster_triangle(&tri, intr, &mut out, k as u16, fi as u32);
        }
    }
    for d in &mut out.depth {
        if !d.is_finite() {
            *d = 0.0;
        }
    }
    out
}

fn raster_triangle(tri: &[Vec3; 3], intr: &Intrinsics, out: &mut DepthRender, label: u16, face: u32) {
    if tri.iter().any(|p| p.z < NEAR) {
        return;
    }
    let normal = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
    let plane = normal.dot(tri[0]);
    // Back faces and edge-on triangles: closed meshes are covered by their front faces.
    if plane >= 0.0 {
        return;
    }
    let s: [Vec2; 3] = std::array::from_fn(|i| {
        let p = tri[i];
        Vec2::new(intr.fx * p.x / p.z + intr.cx, intr.fy * p.y / p.z + intr.cy)
    });
    let lo = s[0].min(s[1]).min(s[2]);
    let hi = s[0].max(s[1]).max(s[2]);
    let (w, h) = (intr.width as f32, intr.height as f32);
    if hi.x < 0.0 || hi.y < 0.0 || lo.x > w - 1.0 || lo.y > h - 1.0 {
        return;
    }
    let (u0, v0) = (lo.x.max(0.0).ceil() as u32, lo.y.max(0.0).ceil() as u32);
    let (u1, v1) = (hi.x.min(w - 1.0).floor() as u32, hi.y.min(h - 1.0).floor() as u32);
    let area = edge(s[0], s[1], s[2]);
    if area.abs() < 1e-12 {
        return;
    }
    for v in v0..=v1 {
        for u in u0..=u1 {
            let p = Vec2::new(u as f32, v as f32);
            let (e0, e1, e2) = (edge(s[1], s[2], p), edge(s[2], s[0], p), edge(s[0], s[1], p));
            // Inside when all edge functions share the triangle's orientation (edges inclusive).
            let inside =
                if area > 0.0 { e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0 } else { e0 <= 0.0 && e1 <= 0.0 && e2 <= 0.0 };
            if !inside {
                continue;
            }
            let ray = Vec3::new((p.x - intr.cx) / intr.fx, (p.y - intr.cy) / intr.fy, 1.0);
            let denom = normal.dot(ray);
            if denom.abs() < 1e-12 {
                continue;
            }
            let z = plane / denom;
            let i = (v * intr.width + u) as usize;
            if z > NEAR && z < out.depth[i] {
                out.depth[i] = z;
                out.label[i] = label;
                out.face[i] = face;
            }
        }
    }
}

#[inline]
fn edge(a: Vec2, b: Vec2, p: Vec2) -> f32 {
    (b - a).perp_dot(p - a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinediff_geom::Primitive;

    #[test]
    fn renders_a_box_at_its_exact_depth() {
        let k = Intrinsics::default();
        // A 0.2 m cube whose front face is the plane z = 0.9.
        let cube = Primitive::Cuboid { half: Vec3::splat(0.1), round: 0.0 }
            .mesh()
            .transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.0, 1.0)));
        let r = render_depth(&[cube], &k);
        let c = r.index(320, 240);
        assert!((r.depth[c] - 0.9).abs() < 1e-5, "depth {}", r.depth[c]);
        assert_eq!(r.label[c], 0);
        // The front face spans fx * 0.2 / 0.9 = 136.7 px; the corner pixel sees nothing.
        assert_eq!(r.depth[r.index(0, 0)], 0.0);
        let hits = r.hit_count() as f32;
        let expect = (615.0f32 * 0.2 / 0.9).powi(2);
        assert!((hits / expect - 1.0).abs() < 0.03, "hits {hits} vs {expect}");
    }

    #[test]
    fn nearer_part_wins_the_z_test() {
        let k = Intrinsics::default();
        let far = Primitive::Cuboid { half: Vec3::splat(0.2), round: 0.0 }
            .mesh()
            .transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.0, 2.0)));
        let near = Primitive::Cuboid { half: Vec3::splat(0.05), round: 0.0 }
            .mesh()
            .transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.0, 1.0)));
        let r = render_depth(&[far, near], &k);
        assert_eq!(r.label[r.index(320, 240)], 1);
        assert!((r.depth[r.index(320, 240)] - 0.95).abs() < 1e-5);
        assert_eq!(r.label[r.index(320, 190)], 0);
    }
}
