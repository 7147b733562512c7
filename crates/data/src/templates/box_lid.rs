//! Box: body + hinged lid, revolute at the rear top edge (ReArtMix "box").
//!
//! Design frame: the body's bottom face is y = 0, the body is centred on x = 0 and z = 0 (front
//! at +z). The body is an open-top box of five walls (the four side walls overlap at the corners
//! so that their rounded edges leave no seams), optionally on feet, with optional hinge barrels
//! and leaves on the rear wall and a latch catch on the front. The lid is a rounded slab, flat
//! (possibly overhanging), with a skirt hanging outside the walls, or with an inset lip that
//! plugs into the opening; it may carry a knob or a strap handle and a latch tab. The lid turns
//! about -x (up and back) through its lowest rear edge, 0 = closed to 135 degrees.
//! Ranges: `docs/categories.md`.

use super::kit::{Params, capsule, cylinder, finish, revolute, span};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::Vec3;
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.52;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-120.0, 120.0];
/// Upper limit of the lid hinge (radians).
pub const LID_MAX: f32 = 135.0 * std::f32::consts::PI / 180.0;

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let w = p.uniform(rng, "width_m", 0.25, 0.40);
    let d = w * p.uniform(rng, "depth_ratio", 0.7, 1.0);
    p.set("depth_m", d);
    let hb = (w * p.uniform(rng, "height_ratio", 0.35, 0.7)).max(0.08);
    p.set("body_height_m", hb);
    let wt = p.uniform(rng, "wall_thickness_m", 0.003, 0.010);
    let r_w = p.uniform(rng, "wall_edge_round_m", 0.0003, 0.5 * wt);
    let (hx, hz) = (0.5 * w, 0.5 * d);

    // ---- body: five walls ----
    let mut body: Vec<Solid> = vec![
        span(Vec3::new(-hx + 0.5 * wt, 0.0, -hz + 0.5 * wt), Vec3::new(hx - 0.5 * wt, wt, hz - 0.5 * wt), 0.0),
        span(Vec3::new(-hx, 0.0, hz - wt), Vec3::new(hx, hb, hz), r_w),
        span(Vec3::new(-hx, 0.0, -hz), Vec3::new(hx, hb, -hz + wt), r_w),
        span(Vec3::new(-hx, 0.0, -hz), Vec3::new(-hx + wt, hb, hz), r_w),
        span(Vec3::new(hx - wt, 0.0, -hz), Vec3::new(hx, hb, hz), r_w),
    ];
    if p.chance(rng, "feet", 0.3) {
        let fh = p.uniform(rng, "foot_height_m", 0.004, 0.012);
        let fs = p.uniform(rng, "foot_size_m", 0.008, 0.02);
        for sx in [-1.0f32, 1.0] {
            for sz in [-1.0f32, 1.0] {
                let c = Vec3::new(sx * (hx - fs), 0.0, sz * (hz - fs));
                body.push(span(
                    c - Vec3::new(0.5 * fs, fh, 0.5 * fs),
                    c + Vec3::new(0.5 * fs, 0.0015, 0.5 * fs),
                    0.001,
                ));
            }
        }
    }

    // ---- lid ----
    let lt = p.uniform(rng, "lid_thickness_m", 0.003, 0.012);
    let r_lid = p.uniform(rng, "lid_edge_round_m", 0.0005, 0.5 * lt);
    let style = p.choose(rng, "lid_style", &[("flat", 0.4), ("skirt", 0.35), ("inset_lip", 0.25)]);
    let mut lid: Vec<Solid> = Vec::new();
    // The lid's outline (x half-width, front z, rear z) and its lowest rear edge (the hinge line).
    let (lx, lz_front, lz_rear, y_axis) = match style {
        "flat" => {
            let ov = p.uniform(rng, "lid_overhang_m", 0.0, 0.006);
            (hx + ov, hz + ov, -hz - ov, hb)
        }
        "skirt" => {
            let sh = p.uniform(rng, "skirt_height_m", 0.01, (0.4 * hb).min(0.04));
            let st = wt * p.uniform(rng, "skirt_thickness_ratio", 0.6, 1.0);
            // Clearance so the front skirt clears the front wall as the lid starts to turn.
            let clr = p.uniform(rng, "skirt_clearance_m", 0.0005, 0.002).max(sh * sh / (2.0 * d) + 0.0005);
            p.set("skirt_clearance_used_m", clr);
            let (ox, oz) = (hx + clr + st, hz + clr + st);
            let (y0, y1) = (hb - sh, hb + 0.5 * lt);
            lid.push(span(Vec3::new(-ox, y0, oz - st), Vec3::new(ox, y1, oz), r_w));
            lid.push(span(Vec3::new(-ox, y0, -oz), Vec3::new(ox, y1, -oz + st), r_w));
            lid.push(span(Vec3::new(-ox, y0, -oz), Vec3::new(-ox + st, y1, oz), r_w));
            lid.push(span(Vec3::new(ox - st, y0, -oz), Vec3::new(ox, y1, oz), r_w));
            (ox, oz, -oz, y0)
        }
        _ => {
            let lh = p.uniform(rng, "lip_height_m", 0.005, 0.02);
            let lpt = p.uniform(rng, "lip_thickness_m", 0.002, 0.006);
            let clr = p.uniform(rng, "lip_clearance_m", 0.0005, 0.002).max(lh * lh / (2.0 * d) + 0.0005);
            p.set("lip_clearance_used_m", clr);
            let (ix, iz) = (hx - wt - clr, hz - wt - clr);
            let (y0, y1) = (hb - lh, hb + 0.5 * lt);
            lid.push(span(Vec3::new(-ix, y0, iz - lpt), Vec3::new(ix, y1, iz), 0.0005));
            lid.push(span(Vec3::new(-ix, y0, -iz), Vec3::new(ix, y1, -iz + lpt), 0.0005));
            lid.push(span(Vec3::new(-ix, y0, -iz), Vec3::new(-ix + lpt, y1, iz), 0.0005));
            lid.push(span(Vec3::new(ix - lpt, y0, -iz), Vec3::new(ix, y1, iz), 0.0005));
            (hx, hz, -hz, hb)
        }
    };
    lid.push(span(Vec3::new(-lx, hb, lz_rear), Vec3::new(lx, hb + lt, lz_front), r_lid));

    // Hinge: barrels on the body behind the lid's rear edge, or the bare rear edge.
    let barrels = p.chance(rng, "hinge_barrels", 0.5);
    let r_h = if barrels { p.uniform(rng, "hinge_radius_m", 0.002, 0.005) } else { 0.0 };
    let axis = Vec3::new(0.0, y_axis, lz_rear - r_h);
    if barrels {
        let half = p.uniform(rng, "hinge_half_length_m", 0.008, 0.025);
        let inset = p.uniform(rng, "hinge_inset_m", half + 0.01, half + 0.06).min(hx - half - 0.002);
        for s in [-1.0f32, 1.0] {
            let x = s * (hx - inset);
            body.push(cylinder(Vec3::new(x - half, axis.y, axis.z), Vec3::new(x + half, axis.y, axis.z), r_h));
            // Leaf from the barrel (its top through the barrel's axis, so it meets the barrel
            // square) down to the rear wall.
            body.push(span(
                Vec3::new(x - half, axis.y - 4.0 * r_h, axis.z + 0.3 * r_h),
                Vec3::new(x + half, axis.y, -hz + 0.001),
                0.0003,
            ));
        }
    }

    // Latch (flat and inset lids): a tab on the lid front over a catch on the front wall.
    if style != "skirt" && p.chance(rng, "latch", 0.35) {
        let lw = p.uniform(rng, "latch_width_m", 0.012, 0.03);
        let tab_h = p.uniform(rng, "latch_tab_height_m", 0.008, 0.02).min(0.5 * hb);
        let tab_t = p.uniform(rng, "latch_thickness_m", 0.0015, 0.003);
        let z0 = lz_front + 0.0005;
        lid.push(span(Vec3::new(-0.5 * lw, hb - tab_h, z0), Vec3::new(0.5 * lw, hb + 0.5 * lt, z0 + tab_t), 0.0005));
        body.push(span(
            Vec3::new(-0.4 * lw, hb - tab_h - 0.006, hz - 0.0005),
            Vec3::new(0.4 * lw, hb - tab_h - 0.0005, z0 + tab_t + 0.002),
            0.0005,
        ));
    }

    // Lid handle.
    let top = hb + lt;
    let zc = 0.5 * (lz_front + lz_rear);
    match p.choose(rng, "lid_handle", &[("none", 0.65), ("knob", 0.15), ("strap", 0.2)]) {
        "knob" => {
            let kr = p.uniform(rng, "knob_radius_m", 0.008, 0.018);
            lid.push(cylinder(Vec3::new(0.0, top - 0.001, zc), Vec3::new(0.0, top + kr, zc), 0.4 * kr));
            lid.push(capsule(Vec3::new(0.0, top + 1.4 * kr, zc), Vec3::new(0.0, top + 1.5 * kr, zc), kr));
        }
        "strap" => {
            let sl = p.uniform(rng, "strap_length_m", 0.06, 0.4 * w);
            let sr = p.uniform(rng, "strap_radius_m", 0.003, 0.006);
            let sh = p.uniform(rng, "strap_standoff_m", 0.012, 0.025);
            lid.push(capsule(Vec3::new(-0.5 * sl, top + sh, zc), Vec3::new(0.5 * sl, top + sh, zc), sr));
            for s in [-1.0f32, 1.0] {
                let x = s * 0.5 * sl;
                lid.push(cylinder(Vec3::new(x, top - 0.001, zc), Vec3::new(x, top + sh, zc), sr));
            }
        }
        _ => {}
    }

    p.set("hinge_y_m", axis.y);
    p.set("hinge_z_m", axis.z);
    let joint = revolute("lid_hinge", 0, 1, axis, -Vec3::X, LID_MAX);
    finish("box", p, vec![("body", body), ("lid", lid)], vec![joint], SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_box_instances_are_valid() {
        harness::check(build, SCALE, 2, 20, |_| vec![[0.0, LID_MAX]]);
    }

    #[test]
    fn templates_box_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_box.png"]
    fn templates_box_look() {
        harness::radius_stats("box", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_box.png");
    }
}
