//! Drawer unit: cabinet + three stacked drawers, each prismatic along the front normal +z
//! (ArtImage).
//!
//! Design frame: the floor is y = 0, the cabinet's front edges are the plane z = 0 (it runs back to
//! z = -depth), x = 0 is the middle. The cabinet is an open-front carcass of panels (sides, top
//! with an optional overhang, bottom, thin back) with horizontal dividers between the openings
//! (full-depth shelves, front rails, or none) on a plinth, legs or directly on the floor. Each
//! drawer is an open-top box (sides, back, bottom) behind a front panel, inset in its opening or
//! overlaying the carcass, with a bar handle on posts, one or two knobs, or a lip; all drawers of
//! an instance share the front and handle styles. Drawer k (bottom = 1) slides from 0 (closed) to
//! 0.8 x its box depth. Ranges: `docs/categories.md`.

use super::kit::{Params, capsule, cylinder, finish, prismatic, span};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::Vec3;
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.87;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-60.0, 60.0];
/// Drawer travel as a fraction of the drawer box depth.
pub const TRAVEL_FRACTION: f32 = 0.8;

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let w = p.uniform(rng, "width_m", 0.4, 0.8);
    let d = p.uniform(rng, "depth_m", 0.35, 0.6);
    let h = p.uniform(rng, "height_m", 0.5, 1.0);
    let tp = p.uniform(rng, "panel_thickness_m", 0.012, 0.025);
    let tbk = p.uniform(rng, "back_thickness_m", 0.003, 0.008);
    let tt = p.uniform(rng, "top_thickness_m", tp, tp + 0.015);
    let hx = 0.5 * w;
    let r_p = 0.0015;

    // ---- cabinet ----
    let mut cab: Vec<Solid> = Vec::new();
    let base = p.choose(rng, "base_style", &[("plinth", 0.35), ("legs", 0.35), ("none", 0.3)]);
    let (y_side, y_bottom) = match base {
        "plinth" => {
            let ph = p.uniform(rng, "plinth_height_m", 0.04, 0.1);
            let recess = p.uniform(rng, "plinth_recess_m", 0.01, 0.04);
            // Boards reach into the sides and the bottom panel (no coincident faces).
            let (bx, by) = (hx - 0.5 * tp, ph + r_p + 0.0005);
            cab.push(span(Vec3::new(-bx, 0.0, -recess - tp), Vec3::new(bx, by, -recess), r_p));
            cab.push(span(Vec3::new(-bx, 0.0, -d + 0.5 * tbk), Vec3::new(bx, by, -d + tbk + tp), r_p));
            (0.0, ph)
        }
        "legs" => {
            let lh = p.uniform(rng, "leg_height_m", 0.05, 0.15);
            let lr = p.uniform(rng, "leg_radius_m", 0.012, 0.02);
            let inset = p.uniform(rng, "leg_inset_m", lr + 0.005, lr + 0.04);
            let round_legs = p.chance(rng, "round_legs", 0.5);
            for sx in [-1.0f32, 1.0] {
                for z in [-inset, -d + inset] {
                    let x = sx * (hx - inset);
                    cab.push(if round_legs {
                        cylinder(Vec3::new(x, 0.0, z), Vec3::new(x, lh + 0.001, z), lr)
                    } else {
                        span(Vec3::new(x - lr, 0.0, z - lr), Vec3::new(x + lr, lh + 0.003, z + lr), 0.002)
                    });
                }
            }
            (lh, lh)
        }
        _ => {
            let raise = p.uniform(rng, "bottom_raise_m", 0.0, 0.03);
            (0.0, raise)
        }
    };
    let y_top = h - tt;
    // Sides, bottom, back, top.
    // Panels overlap their neighbours (half a panel thickness) instead of abutting them.
    let y_side_top = y_top + 0.5 * tt;
    let xin = hx - 0.5 * tp;
    cab.push(span(Vec3::new(-hx, y_side, -d), Vec3::new(-hx + tp, y_side_top, 0.0), r_p));
    cab.push(span(Vec3::new(hx - tp, y_side, -d), Vec3::new(hx, y_side_top, 0.0), r_p));
    cab.push(span(Vec3::new(-xin, y_bottom, -d + 0.3 * tbk), Vec3::new(xin, y_bottom + tp, 0.0), r_p));
    cab.push(span(Vec3::new(-hx, y_side, -d), Vec3::new(hx, y_side_top, -d + tbk), 0.001));
    let overhang =
        if p.chance(rng, "top_overhang", 0.5) { p.uniform(rng, "top_overhang_m", 0.005, 0.025) } else { 0.0 };
    let r_top = p.uniform(rng, "top_edge_round_m", 0.001, (0.5 * tt).min(0.8 * tbk));
    cab.push(span(Vec3::new(-hx - overhang, y_top, -d), Vec3::new(hx + overhang, h, overhang), r_top));

    // Openings and dividers.
    let div_style = p.choose(rng, "divider_style", &[("shelf", 0.45), ("rail", 0.35), ("none", 0.2)]);
    let tdv = if div_style == "none" { 0.0 } else { p.uniform(rng, "divider_thickness_m", 0.012, tp.max(0.0121)) };
    let rail_depth = if div_style == "rail" { p.uniform(rng, "rail_depth_m", 0.04, 0.1) } else { d - tbk };
    let inner_h = y_top - (y_bottom + tp) - 2.0 * tdv;
    let grad = if p.chance(rng, "graduated_drawers", 0.5) { p.uniform(rng, "graduation", 0.1, 0.4) } else { 0.0 };
    let weights = [1.0 + grad, 1.0, 1.0 - 0.5 * grad];
    let wsum: f32 = weights.iter().sum();
    let mut openings = Vec::new(); // (y0, y1) bottom to top
    let mut y = y_bottom + tp;
    for (i, wt) in weights.iter().enumerate() {
        let oh = inner_h * wt / wsum;
        openings.push((y, y + oh));
        y += oh;
        if i < 2 && tdv > 0.0 {
            cab.push(span(Vec3::new(-xin, y, -rail_depth), Vec3::new(xin, y + tdv, 0.0), r_p));
            y += tdv;
        }
    }

    // ---- drawers ----
    let front_style = p.choose(rng, "front_style", &[("inset", 0.5), ("overlay", 0.5)]);
    let tf = p.uniform(rng, "front_thickness_m", 0.015, 0.025);
    let reveal = p.uniform(rng, "front_gap_m", 0.002, 0.004);
    let r_front = p.uniform(rng, "front_edge_round_m", 0.0005, 0.004);
    let slide = p.uniform(rng, "slide_clearance_m", 0.004, 0.013);
    let top_clr = p.uniform(rng, "box_top_clearance_m", 0.01, 0.03);
    let back_clr = p.uniform(rng, "box_back_clearance_m", 0.01, 0.05);
    let ts = p.uniform(rng, "box_wall_thickness_m", 0.008, 0.015);
    let tb = p.uniform(rng, "box_bottom_thickness_m", 0.004, 0.01);
    let handle = p.choose(rng, "handle_style", &[("bar", 0.45), ("knob", 0.3), ("lip", 0.25)]);
    let handle_level =
        if p.chance(rng, "handle_centred", 0.6) { 0.5 } else { p.uniform(rng, "handle_height_fraction", 0.6, 0.8) };
    let bar_r = p.uniform(rng, "bar_radius_m", 0.005, 0.008);
    let bar_len = p.uniform(rng, "bar_length_m", 0.08, (0.5 * w).min(0.3));
    let standoff = p.uniform(rng, "bar_standoff_m", 0.02, 0.035);
    let knob_r = p.uniform(rng, "knob_radius_m", 0.012, 0.02);
    let knob_len = p.uniform(rng, "knob_stem_length_m", 0.015, 0.025);
    let knob_ball = p.chance(rng, "knob_ball", 0.5);
    let two_knobs = w > 0.6 && p.chance(rng, "two_knobs", 0.6);
    let lip_len = p.uniform(rng, "lip_length_m", 0.3 * w, 0.9 * w);
    let lip_h = p.uniform(rng, "lip_height_m", 0.012, 0.025);
    let lip_d = p.uniform(rng, "lip_depth_m", 0.012, 0.025);

    let box_z0 = if front_style == "inset" { -tf } else { 0.0 };
    let box_depth = (-d + tbk + back_clr - box_z0).abs();
    p.set("drawer_box_depth_m", box_depth);
    let mut drawers = Vec::new();
    let mut joints = Vec::new();
    for (i, &(oy0, oy1)) in openings.iter().enumerate() {
        let mut v = Vec::new();
        // Front panel.
        let (fx, fy0, fy1, fz0) = if front_style == "inset" {
            (hx - tp - reveal, oy0 + reveal, oy1 - reveal, -tf)
        } else {
            let below = if i == 0 { tp } else { 0.5 * tdv + 0.5 * reveal };
            let above = if i == 2 { 0.0 } else { 0.5 * tdv + 0.5 * reveal };
            (hx - 0.5 * reveal, oy0 - below + 0.5 * reveal, oy1 + above - 0.5 * reveal, 0.0)
        };
        let fz1 = fz0 + tf;
        v.push(span(Vec3::new(-fx, fy0, fz0), Vec3::new(fx, fy1, fz1), r_front));
        // Box behind it.
        let bx = hx - tp - slide;
        let (by0, by1) = (oy0 + 0.003, oy1 - top_clr);
        let (bz0, bz1) = (box_z0 - box_depth, box_z0);
        // The box's panels overlap each other and reach into the front past its rounding.
        let zin = bz1 + r_front + 0.001;
        let bxi = bx - 0.5 * ts;
        v.push(span(Vec3::new(-bx, by0, bz0), Vec3::new(-bx + ts, by1, zin), 0.001));
        v.push(span(Vec3::new(bx - ts, by0, bz0), Vec3::new(bx, by1, zin), 0.001));
        v.push(span(Vec3::new(-bxi, by0, bz0), Vec3::new(bxi, by1, bz0 + ts), 0.001));
        v.push(span(Vec3::new(-bxi, by0, bz0 + 0.5 * ts), Vec3::new(bxi, by0 + tb, zin), 0.001));
        // Handle.
        let hy = fy0 + handle_level * (fy1 - fy0);
        match handle {
            "bar" => {
                let zb = fz1 + standoff;
                v.push(capsule(Vec3::new(-0.5 * bar_len, hy, zb), Vec3::new(0.5 * bar_len, hy, zb), bar_r));
                for s in [-1.0f32, 1.0] {
                    let x = s * (0.5 * bar_len - 1.5 * bar_r);
                    v.push(cylinder(Vec3::new(x, hy, fz1 - 0.001), Vec3::new(x, hy, zb), 0.8 * bar_r));
                }
            }
            "knob" => {
                let xs: Vec<f32> = if two_knobs { vec![-0.25 * w, 0.25 * w] } else { vec![0.0] };
                for x in xs {
                    let z_end = fz1 + knob_len;
                    v.push(cylinder(Vec3::new(x, hy, fz1 - 0.001), Vec3::new(x, hy, z_end), 0.35 * knob_r));
                    v.push(if knob_ball {
                        capsule(Vec3::new(x, hy, z_end), Vec3::new(x, hy, z_end + 0.1 * knob_r), 0.8 * knob_r)
                    } else {
                        cylinder(Vec3::new(x, hy, z_end - 0.002), Vec3::new(x, hy, z_end + 0.5 * knob_r), knob_r)
                    });
                }
            }
            _ => {
                // A lip runs along the top edge of the front (on its flat part).
                let ly1 = fy1 - r_front - 0.001;
                let lip_half = (0.5 * lip_len).min(fx - r_front - 0.002);
                v.push(span(
                    Vec3::new(-lip_half, ly1 - lip_h, fz1 - 0.004),
                    Vec3::new(lip_half, ly1, fz1 + lip_d),
                    0.003,
                ));
            }
        }
        drawers.push(v);
        joints.push(prismatic(&format!("drawer_{}_slide", i + 1), 0, i + 1, Vec3::Z, TRAVEL_FRACTION * box_depth));
    }
    let mut parts = vec![("cabinet", cab)];
    for (name, v) in ["drawer_1", "drawer_2", "drawer_3"].into_iter().zip(drawers) {
        parts.push((name, v));
    }
    finish("drawer", p, parts, joints, SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_drawer_instances_are_valid() {
        harness::check(build, SCALE, 4, 20, |o| {
            let depth = o.info.params["drawer_box_depth_m"].as_f64().unwrap() as f32;
            vec![[0.0, TRAVEL_FRACTION * depth]; 3]
        });
    }

    #[test]
    fn templates_drawer_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_drawer.png"]
    fn templates_drawer_look() {
        harness::radius_stats("drawer", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_drawer.png");
    }
}
