//! Cutter (snap-off utility knife): handle + blade, prismatic along the handle (ReArtMix).
//!
//! Design frame: the knife lies flat (its wide face in the xz-plane, thickness along y) with the
//! handle centred on the origin and the blade end at the front (+z). The handle is hollow where
//! the blade runs: rounded upper and lower shells around a blade channel in the plane y = 0, side
//! rails, a rear block, a slot in the upper shell along the slider's travel, optionally a tapered
//! metal nose, grip ridges or pads and a lanyard ring. The moving part is the blade (a thin
//! parallelogram prism with a slanted tip) with its carrier in the channel, the stem through the
//! slot and the slider button on top (with optional thumb ridges). The blade slides along +z from
//! 0 (retracted, the tip just inside the handle) to 0.06 m. Ranges: `docs/categories.md`.

use super::kit::{Params, capsule, finish, prism, prismatic, span, torus};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::{Vec2, Vec3};
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.133;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-180.0, 180.0];
/// Blade travel (metres).
pub const TRAVEL: f32 = 0.06;

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let lh = p.uniform(rng, "handle_length_m", 0.12, 0.18);
    let bw = p.uniform(rng, "blade_width_m", 0.009, 0.019);
    let wall = p.uniform(rng, "side_wall_m", 0.003, 0.006);
    let wh = bw + 2.0 * wall;
    p.set("handle_width_m", wh);
    let hh = p.uniform(rng, "handle_thickness_m", 0.009, 0.016);
    let bt = p.uniform(rng, "blade_thickness_m", 0.0004, 0.0007);
    let c = bt + 2.0 * p.uniform(rng, "channel_clearance_m", 0.0003, 0.001);
    let cw = bw + 2.0 * p.uniform(rng, "channel_side_clearance_m", 0.0005, 0.0015);
    // The side walls carry the outer rounding; plates above and below the channel reach into
    // them by more than that rounding, so every seam is flush.
    let side = 0.5 * (wh - cw);
    let r_sh = p.uniform(rng, "handle_edge_round_m", 0.0006, (0.45 * 0.5 * hh).min(0.4 * (side - 0.0004)));
    let rear_len = p.uniform(rng, "rear_block_length_m", 0.008, 0.02);
    let (zr, zf) = (-0.5 * lh, 0.5 * lh);
    let (hx, hy, cy) = (0.5 * wh, 0.5 * hh, 0.5 * c);

    // Blade and carrier at the closed state.
    let tip_inset = p.uniform(rng, "tip_inset_m", 0.002, 0.008);
    let carrier_len = p.uniform(rng, "carrier_length_m", 0.012, 0.025);
    let z_tip = zf - tip_inset;
    // The blade and its carrier must fit between the rear block and the front.
    let bl = p.uniform(rng, "blade_length_drawn_m", 0.075, 0.11).min(z_tip - (zr + rear_len) - carrier_len + 0.002);
    p.set("blade_length_m", bl);
    let alpha = p.uniform(rng, "tip_angle_rad", 50f32.to_radians(), 65f32.to_radians());
    let slant = bw / alpha.tan();
    let z_b0 = z_tip - bl;
    let (zc0, zc1) = (z_b0 - carrier_len + 0.004, z_b0 + 0.004);
    p.set("carrier_start_m", zc0);

    // ---- handle ----
    let mut handle: Vec<Solid> = Vec::new();
    let margin = p.uniform(rng, "slot_margin_m", 0.002, 0.006);
    // A metal nose only where the slot (the slider's whole travel) still ends before it.
    let max_nose = (zf - 0.004) - (zc1 + TRAVEL + margin);
    let nose = p.chance(rng, "metal_nose", 0.5) && max_nose >= 0.01;
    let nose_len = if nose { p.uniform(rng, "nose_length_m", 0.01, max_nose.min(0.025)) } else { 0.0 };
    p.set("metal_nose_used", nose);
    let shell_front = zf - nose_len;
    let sw = p.uniform(rng, "slot_width_m", 0.003, (0.007f32).min(bw));
    let (zs0, zs1) = (zc0 - margin, zc1 + TRAVEL + margin);
    // Side walls, lower plate, upper plates around the slot, rear block closing the channel.
    let ov = r_sh + 0.0002;
    let (px, r_p) = (0.5 * cw + ov, 0.0003);
    for sx in [-1.0f32, 1.0] {
        handle.push(span(Vec3::new(sx * 0.5 * cw, -hy, zr), Vec3::new(sx * hx, hy, shell_front), r_sh));
    }
    handle.push(span(Vec3::new(-px, -hy, zr), Vec3::new(px, -cy, shell_front), r_p));
    handle.push(span(Vec3::new(-px, cy, zr), Vec3::new(px, hy, zs0), r_p));
    handle.push(span(Vec3::new(-px, cy, zs1), Vec3::new(px, hy, shell_front), r_p));
    for sx in [-1.0f32, 1.0] {
        handle.push(span(Vec3::new(sx * 0.5 * sw, cy, zs0 - 2.0 * r_p), Vec3::new(sx * px, hy, zs1 + 2.0 * r_p), r_p));
    }
    handle.push(span(Vec3::new(-px, -cy - 0.0005, zr), Vec3::new(px, cy + 0.0005, zr + rear_len), r_p));
    if nose {
        // Wedges above and below the channel taper the front to a thin metal guide; side pieces
        // close the channel's sides there.
        let tf = p.uniform(rng, "nose_tip_thickness_m", 0.0008, 0.002);
        let nx = hx - r_sh;
        for s in [-1.0f32, 1.0] {
            let prof = [
                Vec2::new(shell_front - 0.002, s * cy),
                Vec2::new(zf, s * cy),
                Vec2::new(zf, s * (cy + tf)),
                Vec2::new(shell_front - 0.002, s * (hy - 0.5 * r_sh)),
            ];
            handle.push(prism(Vec3::ZERO, Vec3::Z, Vec3::Y, &prof, nx));
            let (x0, x1) = (s * 0.5 * cw, s * nx);
            handle.push(span(Vec3::new(x0, -cy - 0.0004, shell_front - 0.002), Vec3::new(x1, cy + 0.0004, zf), 0.0002));
        }
    }
    match p.choose(rng, "grip_style", &[("side_ridges", 0.4), ("side_pads", 0.3), ("bottom_ridges", 0.3)]) {
        "side_ridges" => {
            let n = p.int(rng, "ridge_count", 5, 12);
            let rr = p.uniform(rng, "ridge_radius_m", 0.0007, 0.0015);
            let pitch = p.uniform(rng, "ridge_pitch_m", 0.004, 0.008);
            let z0 = zr + p.uniform(rng, "ridge_start_m", 0.01, 0.03);
            for i in 0..n {
                let z = z0 + i as f32 * pitch;
                let hl = (hy - r_sh - rr - 0.0003).max(0.0005);
                for s in [-1.0f32, 1.0] {
                    let x = s * (hx - 0.5 * rr);
                    handle.push(capsule(Vec3::new(x, -hl, z), Vec3::new(x, hl, z), rr));
                }
            }
        }
        "side_pads" => {
            let pt = p.uniform(rng, "pad_thickness_m", 0.0008, 0.002);
            let pl = lh * p.uniform(rng, "pad_length_ratio", 0.35, 0.6);
            let z0 = zr + p.uniform(rng, "pad_start_m", 0.008, 0.025);
            let ph = (hy - r_sh - 0.0003).max(0.001);
            let r_pad = 0.5 * pt;
            for s in [-1.0f32, 1.0] {
                let (x0, x1) = (s * (hx - r_pad - 0.0003), s * (hx + pt));
                handle.push(span(Vec3::new(x0, -ph, z0), Vec3::new(x1, ph, z0 + pl), r_pad));
            }
        }
        _ => {
            let n = p.int(rng, "ridge_count", 5, 12);
            let rr = p.uniform(rng, "ridge_radius_m", 0.0007, 0.0015);
            let pitch = p.uniform(rng, "ridge_pitch_m", 0.004, 0.008);
            let z0 = zr + p.uniform(rng, "ridge_start_m", 0.01, 0.03);
            for i in 0..n {
                let z = z0 + i as f32 * pitch;
                let y = -hy + 0.5 * rr;
                let hl = (hx - r_sh - rr - 0.0003).max(0.001);
                handle.push(capsule(Vec3::new(-hl, y, z), Vec3::new(hl, y, z), rr));
            }
        }
    }
    if p.chance(rng, "lanyard_ring", 0.3) {
        let major = p.uniform(rng, "ring_radius_m", 0.003, 0.006);
        let minor = p.uniform(rng, "ring_wire_radius_m", 0.0008, 0.0012);
        // Centred on the rear face, so the ring meets it square.
        handle.push(torus(Vec3::new(0.0, 0.0, zr), Vec3::X, major, minor));
    }

    // ---- blade part: blade, carrier, stem, slider ----
    let mut blade: Vec<Solid> = Vec::new();
    let outline = [
        Vec2::new(-0.5 * bw, z_b0),
        Vec2::new(0.5 * bw, z_b0 - slant.min(0.004)),
        Vec2::new(0.5 * bw, z_tip - slant),
        Vec2::new(-0.5 * bw, z_tip),
    ];
    blade.push(prism(Vec3::ZERO, Vec3::X, Vec3::Z, &outline, 0.5 * bt));
    let sb_h = p.uniform(rng, "slider_height_m", 0.002, 0.005);
    let sb_w = wh * p.uniform(rng, "slider_width_ratio", 0.6, 1.0);
    let r_sb = 0.45 * sb_h.min(0.5 * sb_w);
    blade.push(span(
        Vec3::new(-0.5 * cw + 0.0003, -cy + 0.0002, zc0),
        Vec3::new(0.5 * cw - 0.0003, cy - 0.0002, zc1),
        0.0002,
    ));
    let (sz0, sz1) = (zc0 + r_sb + 0.0005, zc1 - r_sb - 0.0005);
    blade.push(span(
        Vec3::new(-0.5 * sw + 0.0003, 0.0, sz0),
        Vec3::new(0.5 * sw - 0.0003, hy + 0.5 * sb_h, sz1),
        0.0002,
    ));
    blade.push(span(Vec3::new(-0.5 * sb_w, hy, zc0), Vec3::new(0.5 * sb_w, hy + sb_h, zc1), r_sb));
    if p.chance(rng, "slider_ridges", 0.6) {
        let n = p.int(rng, "slider_ridge_count", 2, 4);
        let rr = 0.0006;
        let (rz0, rz1) = (zc0 + r_sb + rr + 0.0003, zc1 - r_sb - rr - 0.0003);
        let hl = (0.5 * sb_w - r_sb - rr - 0.0003).max(0.0005);
        for i in 0..n {
            let z = rz0 + (rz1 - rz0) * i as f32 / (n - 1) as f32;
            let y = hy + sb_h - 0.5 * rr;
            blade.push(capsule(Vec3::new(-hl, y, z), Vec3::new(hl, y, z), rr));
        }
    }

    let joint = prismatic("blade_slide", 0, 1, Vec3::Z, TRAVEL);
    finish("cutter", p, vec![("handle", handle), ("blade", blade)], vec![joint], SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_cutter_instances_are_valid() {
        harness::check(build, SCALE, 2, 20, |_| vec![[0.0, TRAVEL]]);
    }

    #[test]
    fn templates_cutter_blade_comes_out_of_the_front() {
        for seed in 0..10 {
            let obj = harness::instance(build, seed);
            let handle_front = obj.parts[0].rest_mesh().vertices.iter().map(|v| v.z).fold(f32::NEG_INFINITY, f32::max);
            let open = obj.at_state(&[TRAVEL]).unwrap();
            let tip = open.part_meshes()[1].vertices.iter().map(|v| v.z).fold(f32::NEG_INFINITY, f32::max);
            let closed_tip = obj.parts[1].rest_mesh().vertices.iter().map(|v| v.z).fold(f32::NEG_INFINITY, f32::max);
            assert!(closed_tip < handle_front, "seed {seed}: blade sticks out when retracted");
            assert!(tip > handle_front + 0.045, "seed {seed}: blade extends only {}", tip - handle_front);
        }
    }

    #[test]
    fn templates_cutter_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_cutter.png"]
    fn templates_cutter_look() {
        harness::radius_stats("cutter", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_cutter.png");
        harness::render_sheet(build, &[4, 5], 2.5, "/tmp/kinediff_cutter_zoom.png");
    }
}
