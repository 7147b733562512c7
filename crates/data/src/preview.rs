//! Preview images: a view's points coloured by part over its depth image, and shaded renderings
//! of the complete object.

use crate::camera::{Intrinsics, look_at};
use crate::object::ObjectState;
use crate::render::{NO_PART, render_depth};
use glam::Vec3;
use image::{Rgb, RgbImage};
use kinediff_geom::{Pose, TriMesh};

/// Distinct colours for part labels (base first).
pub const PART_COLORS: [[u8; 3]; 8] = [
    [90, 140, 230],
    [235, 110, 60],
    [90, 190, 100],
    [220, 190, 60],
    [170, 100, 210],
    [70, 200, 200],
    [230, 90, 150],
    [150, 150, 150],
];

/// The colour of part `k`.
pub fn part_color(k: usize) -> [u8; 3] {
    PART_COLORS[k % PART_COLORS.len()]
}

/// The colour of part `k` as RGBA in [0, 1] (for GLB materials).
pub fn part_rgba(k: usize) -> [f32; 4] {
    let c = part_color(k);
    [c[0] as f32 / 255.0, c[1] as f32 / 255.0, c[2] as f32 / 255.0, 1.0]
}

/// The depth image in grey (near = bright) with `points` drawn in their part's colour.
pub fn depth_with_points(depth: &[f32], intr: &Intrinsics, pixels: &[[u32; 2]], labels: &[u32]) -> RgbImage {
    let valid: Vec<f32> = depth.iter().copied().filter(|d| *d > 0.0).collect();
    let (lo, hi) = valid.iter().fold((f32::INFINITY, 0.0f32), |(lo, hi), d| (lo.min(*d), hi.max(*d)));
    let span = (hi - lo).max(1e-3);
    let mut img = RgbImage::from_pixel(intr.width, intr.height, Rgb([20, 20, 24]));
    // A depth buffer of another size than the camera is drawn as far as it fits.
    for (i, d) in depth.iter().enumerate().take(intr.width as usize * intr.height as usize) {
        if *d > 0.0 {
            let g = (230.0 - 170.0 * (d - lo) / span) as u8;
            img.put_pixel(i as u32 % intr.width, i as u32 / intr.width, Rgb([g, g, g]));
        }
    }
    // Blend part colours over the depth shading so the depth structure stays readable.
    for (px, &l) in pixels.iter().zip(labels).filter(|(px, _)| px[0] < intr.width && px[1] < intr.height) {
        let c = part_color(l as usize);
        let p = img.get_pixel_mut(px[0], px[1]);
        for ch in 0..3 {
            p.0[ch] = ((p.0[ch] as u16 + 2 * c[ch] as u16) / 3) as u8;
        }
    }
    img
}

/// Lambert-shaded rendering of part meshes given in the camera frame, coloured by part.
pub fn shaded(parts_cam: &[TriMesh], intr: &Intrinsics) -> RgbImage {
    let r = render_depth(parts_cam, intr);
    let mut img = RgbImage::from_pixel(intr.width, intr.height, Rgb([245, 245, 245]));
    for v in 0..intr.height {
        for u in 0..intr.width {
            let i = r.index(u, v);
            if r.label[i] == NO_PART {
                continue;
            }
            let k = r.label[i] as usize;
            let n = parts_cam[k].face_normal(r.face[i] as usize);
            let ray = intr.backproject(u as f32, v as f32, 1.0).normalize();
            let light = (-n.dot(ray)).clamp(0.0, 1.0);
            let s = 0.3 + 0.7 * light;
            let c = part_color(k);
            img.put_pixel(u, v, Rgb(c.map(|x| (x as f32 * s).min(255.0) as u8)));
        }
    }
    img
}

/// The complete object at `state` seen from a fixed three-quarter front viewpoint.
pub fn three_quarter_view(state: &ObjectState<'_>, intr: &Intrinsics) -> RgbImage {
    let meshes = state.part_meshes();
    let frame = framing(&meshes);
    three_quarter_parts(&meshes, intr, frame)
}

/// Centre and radius of part meshes (their merged bounding box centre, farthest vertex).
pub fn framing(parts: &[TriMesh]) -> (Vec3, f32) {
    let all = TriMesh::merged(parts.iter());
    let (lo, hi) = all.bounds().unwrap_or((Vec3::ZERO, Vec3::ONE));
    let centre = 0.5 * (lo + hi);
    let radius = all.vertices.iter().map(|v| (*v - centre).length()).fold(1e-3, f32::max);
    (centre, radius)
}

/// Part meshes (canonical frame, +y up, +z front) seen from the three-quarter front viewpoint
/// that frames a sphere `(centre, radius)`; a fixed framing keeps a sweep's frames comparable.
pub fn three_quarter_parts(parts: &[TriMesh], intr: &Intrinsics, (centre, radius): (Vec3, f32)) -> RgbImage {
    let (az, el) = (35f32.to_radians(), 25f32.to_radians());
    let dist = radius / (0.8 * intr.half_fov_min()).tan();
    let eye = centre + dist * Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos());
    let pose: Pose = look_at(eye, centre, Vec3::Y, 0.0);
    let cam: Vec<TriMesh> = parts.iter().map(|m| m.transformed(&pose)).collect();
    shaded(&cam, intr)
}

/// Images side by side, separated by a thin gap.
pub fn hstack(images: &[RgbImage]) -> RgbImage {
    let gap = 6;
    let w = images.iter().map(|i| i.width()).sum::<u32>() + gap * images.len().saturating_sub(1) as u32;
    let h = images.iter().map(|i| i.height()).max().unwrap_or(1);
    let mut out = RgbImage::from_pixel(w.max(1), h, Rgb([255, 255, 255]));
    let mut x = 0;
    for img in images {
        image::imageops::replace(&mut out, img, x as i64, 0);
        x += img.width() + gap;
    }
    out
}
