//! Scissors: two blades with their handles, revolute about the pivot screw (ArtImage).
//!
//! Design frame: the scissors lie flat (blade plane = xz, pivot axis = y) with the pivot at the
//! origin, the blades pointing to +z (the working end is the front) and the handles to -z.
//! Blade A (part 0) lies in the layer y in [-t, 0], blade B (part 1) in [0, t]. Each part has a
//! tapered blade (a prism: a slanted cutting edge and a concave-tapered back, pointed or blunt),
//! a pivot boss with a screw head on its outer face, a metal tang in its layer, a thicker plastic
//! shank and a handle loop (a torus, or an elliptic ring of capsules; the two loops differ), and
//! optionally a finger rest. B turns about +y (its blade swings to +x, its handle outwards to -x),
//! 0 = closed to 60 degrees. Ranges: `docs/categories.md`.

use super::kit::{Params, beam, capsule, cylinder, finish, prism, revolute, torus};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::{Vec2, Vec3};
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.145;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-180.0, 180.0];
/// Upper limit of the pivot (radians).
pub const PIVOT_MAX: f32 = 60.0 * std::f32::consts::PI / 180.0;

/// The shape of one handle loop (an ellipse in the blade plane; torus when nearly round).
struct Loop {
    rx: f32,
    rz: f32,
    tube: f32,
}

fn loop_solids(c: Vec3, l: &Loop) -> Vec<Solid> {
    if l.rz / l.rx < 1.05 {
        return vec![torus(c, Vec3::Y, 0.5 * (l.rx + l.rz), l.tube)];
    }
    let n = 16;
    let pt = |i: usize| {
        let a = i as f32 / n as f32 * std::f32::consts::TAU;
        c + Vec3::new(l.rx * a.cos(), 0.0, l.rz * a.sin())
    };
    (0..n).map(|i| capsule(pt(i), pt(i + 1), l.tube)).collect()
}

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let total = p.uniform(rng, "length_m", 0.13, 0.25);
    let lb = total * p.uniform(rng, "blade_fraction", 0.42, 0.58);
    p.set("blade_length_m", lb);
    let w0 = total * p.uniform(rng, "blade_width_ratio", 0.07, 0.1);
    p.set("blade_width_m", w0);
    let tip_w = p.uniform(rng, "tip_width_m", 0.0, 0.003);
    let k = p.uniform(rng, "taper_exponent", 1.0, 3.0);
    let t = p.uniform(rng, "blade_thickness_m", 0.0012, 0.0025);
    let edge_shift = p.uniform(rng, "edge_shift_m", 0.0, 0.002);
    let tip_x = w0 * p.uniform(rng, "tip_offset_ratio", 0.0, 0.2);
    let blunt = p.chance(rng, "blunt_tip", 0.35);
    let rp = 0.5 * w0 * p.uniform(rng, "pivot_boss_ratio", 0.9, 1.2);
    let rh = p.uniform(rng, "screw_head_radius_m", 0.003, 0.006).min(0.9 * rp);
    let hs = p.uniform(rng, "screw_head_height_m", 0.0005, 0.0015);
    let th_drawn = p.uniform(rng, "handle_thickness_m", 0.003, 0.007);
    let wsh = p.uniform(rng, "handle_width_m", 0.006, 0.012);
    let ws = w0 * p.uniform(rng, "tang_width_ratio", 0.6, 0.9);
    let zs = rp + p.uniform(rng, "tang_length_m", 0.005, 0.015);
    let xs = 0.25 * (ws + wsh) + 0.0015;
    let gap = p.uniform(rng, "loop_gap_m", 0.002, 0.008);
    let tube = p.uniform(rng, "loop_tube_radius_m", 0.002, 0.0045);
    // The shank is no thicker than the loop's tube, so it ends inside it.
    let th = th_drawn.min(1.8 * tube);
    p.set("handle_thickness_used_m", th);
    let small = Loop { rx: p.uniform(rng, "thumb_loop_radius_m", 0.007, 0.012), rz: 0.0, tube };
    let small = Loop { rz: small.rx * p.uniform(rng, "thumb_loop_elongation", 1.0, 1.3), ..small };
    let big_r = p.uniform(rng, "finger_loop_radius_m", small.rx, 0.02);
    let big = Loop { rx: big_r, rz: big_r * p.uniform(rng, "finger_loop_elongation", 1.0, 1.8), tube };
    let thumb_on_a = p.chance(rng, "thumb_loop_on_a", 0.5);
    let rest = p.chance(rng, "finger_rest", 0.3);
    let handle_len = total - lb;

    // s = +1: part A (layer below, handle at +x, cutting edge on its +x side); s = -1: part B.
    let part = |s: f32, lp: &Loop, finger: bool| -> Vec<Solid> {
        let yc = -s * 0.5 * t;
        let mut v = Vec::new();
        // Blade outline in (x, z) for A; mirrored in x for B.
        let edge = |z: f32| (0.5 * w0 - edge_shift) * (1.0 - z / lb) + tip_x * (z / lb);
        let width = |z: f32| tip_w + (w0 - tip_w) * (1.0 - (z / lb).powf(k));
        let mut pts = Vec::new();
        for i in 0..=12 {
            let z = lb * i as f32 / 12.0;
            pts.push(Vec2::new(s * edge(z), z));
            pts.push(Vec2::new(s * (edge(z) - width(z).max(0.0)), z));
        }
        v.push(prism(Vec3::new(0.0, yc, 0.0), Vec3::X, Vec3::Z, &pts, 0.5 * t));
        if blunt {
            let rt = (0.5 * tip_w).max(0.0015);
            let c = Vec3::new(s * (tip_x - 0.5 * tip_w), yc, lb - rt);
            v.push(cylinder(c - Vec3::Y * 0.5 * t, c + Vec3::Y * 0.5 * t, rt));
        }
        // Pivot boss and the screw head on the outer face.
        v.push(cylinder(Vec3::new(0.0, yc - 0.5 * t, 0.0), Vec3::new(0.0, yc + 0.5 * t, 0.0), rp));
        // The head starts inside the boss (no coincident faces).
        let (y_in, y_head) = (yc, -s * (t + hs));
        v.push(cylinder(Vec3::new(0.0, y_in, 0.0), Vec3::new(0.0, y_head, 0.0), rh));
        // Tang (in the layer), plastic shank, loop.
        let s1 = Vec3::new(s * xs, yc, -zs);
        v.push(beam(Vec3::new(0.0, yc, 0.0), s1, Vec3::Y, Vec2::new(0.5 * ws, 0.5 * t), 0.0003));
        // Round joints where the tang meets the shank (no mitre gaps).
        v.push(cylinder(s1 - Vec3::Y * 0.5 * t, s1 + Vec3::Y * 0.5 * t, 0.5 * ws));
        v.push(cylinder(s1 - Vec3::Y * 0.5 * th, s1 + Vec3::Y * 0.5 * th, 0.5 * wsh));
        let c = Vec3::new(s * (lp.rx + lp.tube + gap), yc, -(handle_len - lp.rz - lp.tube));
        let front = c + Vec3::new(0.0, 0.0, lp.rz);
        v.push(beam(s1, front, Vec3::Y, Vec2::new(0.5 * wsh, 0.5 * th), 0.001));
        v.extend(loop_solids(c, lp));
        if finger {
            let a = c + Vec3::new(s * 0.5 * lp.rx, 0.0, -lp.rz * 0.85);
            v.push(capsule(a, a + Vec3::new(s * 0.006, 0.0, -0.014), 0.7 * tube));
        }
        v
    };
    let (loop_a, loop_b) = if thumb_on_a { (&small, &big) } else { (&big, &small) };
    let part_a = part(1.0, loop_a, rest && !thumb_on_a);
    let part_b = part(-1.0, loop_b, rest && thumb_on_a);
    let joint = revolute("pivot", 0, 1, Vec3::ZERO, Vec3::Y, PIVOT_MAX);
    finish("scissors", p, vec![("blade_a", part_a), ("blade_b", part_b)], vec![joint], SCALE, false)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_scissors_instances_are_valid() {
        harness::check(build, SCALE, 2, 20, |_| vec![[0.0, PIVOT_MAX]]);
    }

    #[test]
    fn templates_scissors_open_apart() {
        // Opening moves B's blade tip to +x and its handle to -x.
        let obj = harness::instance(build, 11);
        let tips = |q: f32| {
            let m = &obj.at_state(&[q]).unwrap().part_meshes()[1];
            let front =
                m.vertices.iter().cloned().fold(Vec3::splat(f32::NEG_INFINITY), |a, v| if v.z > a.z { v } else { a });
            let xmin = m.vertices.iter().map(|v| v.x).fold(f32::INFINITY, f32::min);
            (front.x, xmin)
        };
        let (c, o) = (tips(0.0), tips(PIVOT_MAX));
        assert!(o.0 > c.0 + 0.03 && o.1 < c.1 - 0.01, "closed {c:?} open {o:?}");
    }

    #[test]
    fn templates_scissors_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_scissors.png"]
    fn templates_scissors_look() {
        harness::radius_stats("scissors", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_scissors.png");
    }
}
