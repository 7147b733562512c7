//! Laptop: base + lid, one revolute hinge at the rear (ArtImage).
//!
//! Design frame: the hinge axis is the x axis, the base's top deck is the plane y = 0 (the base
//! hangs below it), the base runs from its rear edge z = 0 to its front edge z = depth. The base
//! is a rounded floor slab with a raised top deck built from boxes around a keyboard recess (keys,
//! key rows or a plate inside) and a trackpad recess, hinge barrels along x on the rear edge and
//! optional feet. The lid is a rounded back shell with a screen bezel step (four bezel boxes
//! around a slightly recessed screen) on its inner face, resting on the deck when closed.
//! The lid turns about -x (so it rises up and back) from 0 (closed) to 150 degrees.
//! Ranges: `docs/categories.md`.

use super::kit::{Params, cylinder, finish, revolute, span};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::Vec3;
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.355;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-90.0, 90.0];
/// Upper limit of the lid hinge (radians).
pub const LID_MAX: f32 = 150.0 * std::f32::consts::PI / 180.0;

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let w = p.uniform(rng, "width_m", 0.28, 0.40);
    let aspect = p.uniform(rng, "aspect_width_over_depth", 1.38, 1.62);
    let d = (w / aspect).clamp(0.19, 0.27);
    p.set("depth_m", d);
    let hb = p.uniform(rng, "base_thickness_m", 0.012, 0.025);
    let hl = p.uniform(rng, "lid_thickness_m", 0.004, 0.010);

    // ---- base ----
    let k = p.uniform(rng, "keyboard_recess_depth_m", 0.001, 0.0025);
    // The top deck (boxes around the recesses) shares the floor slab's edge rounding and reaches
    // 2 rounding radii + 0.3 mm into it, so that the outer faces of both meet flush where both
    // are flat (no groove or overhang at the seam).
    let r_base = p.uniform(rng, "base_edge_round_m", 0.0012, (0.3 * (hb - k)).min(0.003));
    let r_deck = r_base;
    let deck_overlap = 2.0 * r_base + 0.0003;
    let mut base: Vec<Solid> = Vec::new();
    base.push(span(Vec3::new(-0.5 * w, -hb, 0.0), Vec3::new(0.5 * w, -k, d), r_base));

    let hinge_style = p.choose(rng, "hinge_style", &[("two_barrels", 0.6), ("one_barrel", 0.4)]);
    let r_h = p.uniform(rng, "hinge_radius_m", 0.003, (0.45 * hb).min(0.0065));
    match hinge_style {
        "two_barrels" => {
            let hl_b = p.uniform(rng, "hinge_half_length_m", 0.008, 0.025);
            let inset = p.uniform(rng, "hinge_inset_m", 0.025 + hl_b, 0.07 + hl_b);
            for s in [-1.0f32, 1.0] {
                let x = s * (0.5 * w - inset);
                base.push(cylinder(Vec3::new(x - hl_b, 0.0, 0.0), Vec3::new(x + hl_b, 0.0, 0.0), r_h));
            }
        }
        _ => {
            let hl_b = p.uniform(rng, "hinge_half_length_m", 0.3 * w, 0.42 * w);
            base.push(cylinder(Vec3::new(-hl_b, 0.0, 0.0), Vec3::new(hl_b, 0.0, 0.0), r_h));
        }
    }

    let side_margin = p.uniform(rng, "keyboard_side_margin_m", 0.012, 0.035);
    let kw = w - 2.0 * side_margin;
    let rear = p.uniform(rng, "keyboard_rear_margin_m", (r_h + 0.005).max(0.012), 0.03);
    let kd_drawn = p.uniform(rng, "keyboard_depth_drawn_m", 0.09, 0.115);
    let kd = kd_drawn.min(d - rear - 0.065);
    p.set("keyboard_depth_m", kd);
    let palm = d - rear - kd;
    let tw = p.uniform(rng, "trackpad_width_m", 0.075, (0.55 * kw).min(0.16));
    let td = p.uniform(rng, "trackpad_depth_m", 0.045, (palm - 0.014).min(0.085));
    let x_off = if p.chance(rng, "trackpad_off_centre", 0.25) {
        let lim = (0.5 * kw - 0.5 * tw).min(0.025);
        p.uniform(rng, "trackpad_x_offset_m", -lim, lim)
    } else {
        0.0
    };
    let gap = p.uniform(rng, "trackpad_gap_to_keyboard_m", 0.006, palm - td - 0.007);
    let pad_recess = p.uniform(rng, "trackpad_recess_m", 0.0002, 0.0012);

    // Deck boxes around the keyboard and trackpad openings; neighbours overlap by 2 rounding radii
    // so that their rounded ends hide inside each other (no grooves at the seams).
    let (y0, y1) = (-k - deck_overlap, 0.0);
    let o = 2.0 * r_deck;
    let (kz0, kz1) = (rear, rear + kd);
    let (tz0, tz1) = (kz1 + gap, kz1 + gap + td);
    let (tx0, tx1) = (x_off - 0.5 * tw, x_off + 0.5 * tw);
    let deck = |x0: f32, x1: f32, z0: f32, z1: f32| span(Vec3::new(x0, y0, z0), Vec3::new(x1, y1, z1), r_deck);
    base.push(deck(-0.5 * w, 0.5 * w, 0.0, kz0));
    base.push(deck(-0.5 * w, -0.5 * kw, kz0 - o, kz1 + o));
    base.push(deck(0.5 * kw, 0.5 * w, kz0 - o, kz1 + o));
    base.push(deck(-0.5 * w, 0.5 * w, kz1, tz0));
    base.push(deck(-0.5 * w, 0.5 * w, tz1, d));
    base.push(deck(-0.5 * w, tx0, tz0 - o, tz1 + o));
    base.push(deck(tx1, 0.5 * w, tz0 - o, tz1 + o));
    // The trackpad plate, a little below the deck (its edges hidden under the deck).
    let e = r_base + 0.0005;
    base.push(span(Vec3::new(tx0 - e, y0, tz0 - e), Vec3::new(tx1 + e, -pad_recess, tz1 + e), 0.0003));

    // Keyboard inside the recess: individual keys, key rows, or one plate.
    let key_style = p.choose(rng, "key_style", &[("keys", 0.45), ("rows", 0.3), ("plate", 0.25)]);
    let key_h = p.uniform(rng, "key_height_m", 0.35 * k, 0.8 * k);
    let margin = p.uniform(rng, "key_margin_m", 0.0015, 0.004);
    let r_key = 0.0005;
    let (ky0, ky1) = (-k - r_key - 0.0003, -k + key_h);
    let (ix0, ix1, iz0, iz1) = (-0.5 * kw + margin, 0.5 * kw - margin, kz0 + margin, kz1 - margin);
    match key_style {
        "keys" | "rows" => {
            let rows = p.int(rng, "key_rows", 5, 6);
            let key_gap = p.uniform(rng, "key_gap_m", 0.0015, 0.0035);
            let pitch_z = (iz1 - iz0 + key_gap) / rows as f32;
            let pitch_x = p.uniform(rng, "key_pitch_m", 0.0175, 0.0195);
            let cols = (((ix1 - ix0 + key_gap) / pitch_x).floor() as usize).max(10);
            let pitch_x = (ix1 - ix0 + key_gap) / cols as f32;
            for r in 0..rows {
                let z0 = iz0 + r as f32 * pitch_z;
                let z1 = z0 + pitch_z - key_gap;
                if key_style == "rows" {
                    base.push(span(Vec3::new(ix0, ky0, z0), Vec3::new(ix1, ky1, z1), r_key));
                    continue;
                }
                let mut c = 0;
                while c < cols {
                    // The front row has a space bar over the middle third of the columns.
                    let n = if r == rows - 1 && c == cols / 3 { cols - 2 * (cols / 3) } else { 1 };
                    let x0 = ix0 + c as f32 * pitch_x;
                    let x1 = x0 + n as f32 * pitch_x - key_gap;
                    base.push(span(Vec3::new(x0, ky0, z0), Vec3::new(x1, ky1, z1), r_key));
                    c += n;
                }
            }
        }
        _ => base.push(span(Vec3::new(ix0, ky0, iz0), Vec3::new(ix1, ky1, iz1), r_key)),
    }

    // Feet under the floor slab.
    match p.choose(rng, "feet_style", &[("none", 0.3), ("pads", 0.45), ("strips", 0.25)]) {
        "pads" => {
            let fr = p.uniform(rng, "foot_radius_m", 0.003, 0.007);
            let fh = p.uniform(rng, "foot_height_m", 0.001, 0.0025);
            let inset = p.uniform(rng, "foot_inset_m", r_base + fr + 0.006, 0.04);
            for sx in [-1.0f32, 1.0] {
                for z in [inset, d - inset] {
                    let x = sx * (0.5 * w - inset);
                    base.push(cylinder(Vec3::new(x, -hb - fh, z), Vec3::new(x, -hb + 0.0005, z), fr));
                }
            }
        }
        "strips" => {
            let fr = p.uniform(rng, "foot_radius_m", 0.0015, 0.003);
            let inset = p.uniform(rng, "foot_inset_m", r_base + fr + 0.006, 0.04);
            for z in [inset, d - inset] {
                let y = -hb + 0.5 * fr;
                base.push(super::kit::capsule(Vec3::new(-0.5 * w + inset, y, z), Vec3::new(0.5 * w - inset, y, z), fr));
            }
        }
        _ => {}
    }

    // ---- lid ----
    let front_inset = p.uniform(rng, "lid_front_inset_m", 0.0, 0.003);
    let side_inset = p.uniform(rng, "lid_side_inset_m", 0.0, 0.002);
    let hinge_gap = p.uniform(rng, "lid_hinge_gap_m", 0.0005, 0.002);
    let (lz0, lz1) = (r_h + hinge_gap, d - front_inset);
    let lx = 0.5 * w - side_inset;
    let step = p.uniform(rng, "bezel_step_m", 0.0006, (0.3 * hl).min(0.002));
    let r_lid = p.uniform(rng, "lid_edge_round_m", 0.0005, 0.45 * (hl - step));
    let bs = p.uniform(rng, "bezel_side_m", 0.004, 0.015);
    let bt = p.uniform(rng, "bezel_top_m", 0.005, 0.02);
    let bc = p.uniform(rng, "bezel_chin_m", 0.008, 0.03);
    let screen_recess = step * p.uniform(rng, "screen_recess_fraction", 0.2, 0.8);
    let mut lid = vec![span(Vec3::new(-lx, step, lz0), Vec3::new(lx, hl, lz1), r_lid)];
    let ob = (0.4 * (hl - step)).min(0.0008);
    let bi = r_lid + 0.0002; // bezel inset from the shell outline, under its flat bottom
    let (bx, bz0, bz1) = (lx - bi, lz0 + bi, lz1 - bi);
    let rb = 0.0003;
    let bezel = |x0: f32, x1: f32, z0: f32, z1: f32| span(Vec3::new(x0, 0.0, z0), Vec3::new(x1, step + ob, z1), rb);
    lid.push(bezel(-bx, bx, bz0, bz0 + bc));
    lid.push(bezel(-bx, bx, bz1 - bt, bz1));
    lid.push(bezel(-bx, -bx + bs, bz0 + bc - 2.0 * rb, bz1 - bt + 2.0 * rb));
    lid.push(bezel(bx - bs, bx, bz0 + bc - 2.0 * rb, bz1 - bt + 2.0 * rb));
    // The screen reaches under the bezel (no coincident faces).
    let se = 2.0 * rb + 0.0002;
    lid.push(span(
        Vec3::new(-bx + bs - se, screen_recess, bz0 + bc - se),
        Vec3::new(bx - bs + se, step + ob, bz1 - bt + se),
        0.0001,
    ));

    let joint = revolute("lid_hinge", 0, 1, Vec3::ZERO, -Vec3::X, LID_MAX);
    finish("laptop", p, vec![("base", base), ("lid", lid)], vec![joint], SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_laptop_instances_are_valid() {
        harness::check(build, SCALE, 2, 20, |_| vec![[0.0, super::super::kit::deg(150.0)]]);
    }

    #[test]
    fn templates_laptop_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_laptop.png"]
    fn templates_laptop_look() {
        harness::radius_stats("laptop", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2], 1.0, "/tmp/kinediff_laptop.png");
        harness::render_sheet(build, &[4, 5], 2.5, "/tmp/kinediff_laptop_zoom.png");
    }
}
