//! Dishwasher: body + door, revolute about the door's bottom edge (ArtImage).
//!
//! Design frame: the floor is y = 0, the front edges of the carcass are the plane z = 0 (the body
//! runs back to z = -depth), x = 0 is the middle. The body is an open-front tub built from panels
//! (sides, top, back, tub floor), a recessed kick plate, a control strip across the top front with
//! knobs, buttons or a display, and optionally wire racks and a spray arm inside. The door is a
//! rounded outer panel with an inner liner that fits into the opening, an optional raised front
//! panel and a handle (bar on two posts, or a lip). The door turns about +x through its bottom
//! inner edge, 0 = closed to 90 degrees = open (lying flat, to the front).
//! Ranges: `docs/categories.md`.

use super::kit::{Params, beam, capsule, cylinder, finish, revolute, span};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::{Vec2, Vec3};
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.92;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-70.0, 70.0];
/// Upper limit of the door hinge (radians).
pub const DOOR_MAX: f32 = std::f32::consts::FRAC_PI_2;

/// A rectangular wire basket: bottom and top rims, corner posts and wires along z.
fn rack(x: f32, z0: f32, z1: f32, y: f32, h: f32, wire: f32, n_wires: u32) -> Vec<Solid> {
    let mut v = Vec::new();
    for yy in [y, y + h] {
        let c = [Vec3::new(-x, yy, z0), Vec3::new(x, yy, z0), Vec3::new(x, yy, z1), Vec3::new(-x, yy, z1)];
        for i in 0..4 {
            v.push(capsule(c[i], c[(i + 1) % 4], wire));
        }
    }
    for (cx, cz) in [(-x, z0), (x, z0), (x, z1), (-x, z1)] {
        v.push(capsule(Vec3::new(cx, y, cz), Vec3::new(cx, y + h, cz), wire));
    }
    for i in 1..=n_wires {
        let xx = -x + 2.0 * x * i as f32 / (n_wires + 1) as f32;
        v.push(capsule(Vec3::new(xx, y, z0), Vec3::new(xx, y, z1), 0.8 * wire));
    }
    v
}

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let w = p.uniform(rng, "width_m", 0.45, 0.60);
    let d = p.uniform(rng, "depth_m", 0.55, 0.65);
    let h = p.uniform(rng, "height_m", 0.80, 0.90);
    let tw = p.uniform(rng, "wall_thickness_m", 0.015, 0.03);
    let kick_h = p.uniform(rng, "kick_height_m", 0.08, 0.14);
    let kick_recess = p.uniform(rng, "kick_recess_m", 0.004, 0.06);
    let kick_t = p.uniform(rng, "kick_plate_thickness_m", 0.004, 0.01);
    let ctrl_h = p.uniform(rng, "control_strip_height_m", 0.05, 0.11);
    let td = p.uniform(rng, "door_thickness_m", 0.03, 0.06);
    let side_gap = p.uniform(rng, "door_side_gap_m", 0.002, 0.006);
    let bottom_gap = p.uniform(rng, "door_bottom_gap_m", 0.002, 0.006);
    let top_gap = p.uniform(rng, "door_top_gap_m", 0.002, 0.006);
    let r_door = p.uniform(rng, "door_edge_round_m", 0.002, 0.01);

    // ---- body ----
    let hx = 0.5 * w;
    let r_panel = 0.002;
    let mut body = vec![
        span(Vec3::new(-hx, 0.0, -d), Vec3::new(-hx + tw, h, 0.0), r_panel),
        span(Vec3::new(hx - tw, 0.0, -d), Vec3::new(hx, h, 0.0), r_panel),
        span(Vec3::new(-hx, h - tw, -d), Vec3::new(hx, h, 0.0), r_panel),
        span(Vec3::new(-hx, 0.0, -d), Vec3::new(hx, h, -d + tw), r_panel),
        span(Vec3::new(-hx + tw - 0.003, kick_h - tw, -d + 0.003), Vec3::new(hx - tw + 0.003, kick_h, 0.0), r_panel),
        span(
            Vec3::new(-hx + tw - 0.003, 0.004, -kick_recess - kick_t),
            Vec3::new(hx - tw + 0.003, kick_h - tw + 0.002, -kick_recess),
            0.001,
        ),
    ];
    let ctrl_front = p.uniform(rng, "control_strip_front_m", (td - 0.01).max(0.005), td + 0.01);
    let (cy0, cy1) = (h - ctrl_h, h);
    body.push(span(Vec3::new(-hx, cy0, -tw), Vec3::new(hx, cy1, ctrl_front), 0.003));
    let cy = 0.5 * (cy0 + cy1);
    match p.choose(rng, "control_style", &[("knob", 0.3), ("buttons", 0.4), ("display", 0.3)]) {
        "knob" => {
            let n = p.int(rng, "knob_count", 1, 2);
            let kr = p.uniform(rng, "knob_radius_m", 0.012, (0.4 * ctrl_h).min(0.022));
            let kd = p.uniform(rng, "knob_depth_m", 0.01, 0.02);
            let kx = p.uniform(rng, "knob_x_m", -0.3 * w, 0.3 * w);
            for i in 0..n {
                let x = (kx + i as f32 * 3.0 * kr).min(hx - 2.0 * kr);
                body.push(cylinder(Vec3::new(x, cy, ctrl_front - 0.002), Vec3::new(x, cy, ctrl_front + kd), kr));
            }
        }
        "buttons" => {
            let n = p.int(rng, "button_count", 4, 8);
            let bs = p.uniform(rng, "button_size_m", 0.008, (0.5 * ctrl_h).min(0.018));
            let bd = p.uniform(rng, "button_depth_m", 0.002, 0.005);
            let pitch = bs * p.uniform(rng, "button_pitch_ratio", 1.3, 2.0);
            let x0 = p.uniform(rng, "button_row_x_m", -0.35 * w, 0.35 * w - n as f32 * pitch).max(-hx + 0.02);
            for i in 0..n {
                let x = x0 + i as f32 * pitch;
                body.push(span(
                    Vec3::new(x, cy - 0.5 * bs, ctrl_front - 0.002),
                    Vec3::new(x + bs, cy + 0.5 * bs, ctrl_front + bd),
                    0.001,
                ));
            }
        }
        _ => {
            let dw = p.uniform(rng, "display_width_m", 0.06, 0.14);
            let dx = p.uniform(rng, "display_x_m", -0.3 * w + 0.5 * dw, 0.3 * w - 0.5 * dw);
            let dh = 0.5 * ctrl_h;
            body.push(span(
                Vec3::new(dx - 0.5 * dw, cy - 0.5 * dh, ctrl_front - 0.002),
                Vec3::new(dx + 0.5 * dw, cy + 0.5 * dh, ctrl_front + 0.002),
                0.0008,
            ));
            for s in [-1.0f32, 1.0] {
                let x = dx + s * (0.5 * dw + 0.02);
                body.push(cylinder(Vec3::new(x, cy, ctrl_front - 0.002), Vec3::new(x, cy, ctrl_front + 0.004), 0.006));
            }
        }
    }

    // ---- door (closed) ----
    let y_h = kick_h + bottom_gap;
    let y_top = cy0 - top_gap;
    let dx = hx - side_gap;
    let mut door = vec![span(Vec3::new(-dx, y_h, 0.0), Vec3::new(dx, y_top, td), r_door)];
    let clr = p.uniform(rng, "door_liner_clearance_m", 0.003, 0.01);
    let inner_d = p.uniform(rng, "door_liner_depth_m", 0.005, 0.02);
    // The liner sits on the flat part of the panel's back (clear of its rounded edges).
    let lx = (hx - tw - clr).min(dx - r_door - 0.001);
    let (ly0, ly1) = (y_h + clr.max(r_door + 0.001), (cy0 - clr).min(y_top - r_door - 0.001));
    door.push(span(Vec3::new(-lx, ly0, -inner_d), Vec3::new(lx, ly1, 0.004), 0.003));
    if p.chance(rng, "door_front_panel", 0.4) {
        let ix = p.uniform(rng, "door_panel_inset_m", r_door + 0.002, r_door + 0.025);
        let pt = p.uniform(rng, "door_panel_thickness_m", 0.002, 0.005);
        door.push(span(
            Vec3::new(-dx + ix, y_h + ix, td - 0.002),
            Vec3::new(dx - ix, y_top - 3.0 * ix, td + pt),
            0.001,
        ));
    }
    let max_reach = y_h - 0.005 - td; // a handle must clear the floor when the door lies open
    match p.choose(rng, "handle_style", &[("bar", 0.6), ("lip", 0.4)]) {
        "bar" => {
            let hr = p.uniform(rng, "handle_radius_m", 0.006, 0.012);
            let standoff = p.uniform(rng, "handle_standoff_m", 0.015, 0.035).min(max_reach - 2.0 * hr);
            p.set("handle_standoff_used_m", standoff);
            let hl = p.uniform(rng, "handle_length_m", 0.3 * w, 0.85 * w);
            let from_top = p.uniform(rng, "handle_from_top_m", 0.02, 0.08);
            let (y, z) = (y_top - from_top - hr, td + standoff + hr);
            door.push(capsule(Vec3::new(-0.5 * hl + hr, y, z), Vec3::new(0.5 * hl - hr, y, z), hr));
            for s in [-1.0f32, 1.0] {
                let x = s * (0.5 * hl - 2.0 * hr);
                door.push(span(
                    Vec3::new(x - 0.6 * hr, y - 0.6 * hr, td - 0.002),
                    Vec3::new(x + 0.6 * hr, y + 0.6 * hr, z),
                    0.001,
                ));
            }
        }
        _ => {
            let lip_w = p.uniform(rng, "handle_length_m", 0.3 * w, 0.95 * w).min(2.0 * (dx - r_door - 0.002));
            let lip_h = p.uniform(rng, "handle_lip_height_m", 0.015, 0.035);
            let lip_d = p.uniform(rng, "handle_lip_depth_m", 0.01, 0.025).min(max_reach);
            // Along the top of the door front, on its flat part.
            let ly1 = y_top - r_door - 0.001;
            door.push(span(
                Vec3::new(-0.5 * lip_w, ly1 - lip_h, td - 0.005),
                Vec3::new(0.5 * lip_w, ly1, td + lip_d),
                0.003,
            ));
        }
    }

    // ---- interior ----
    if p.chance(rng, "racks", 0.7) {
        let wire = p.uniform(rng, "rack_wire_radius_m", 0.002, 0.003);
        let n_wires = p.int(rng, "rack_wire_count", 3, 7);
        let rx = hx - tw - 0.015;
        let (rz0, rz1) = (-d + tw + 0.02, -inner_d - 0.03);
        let low_y = kick_h + p.uniform(rng, "lower_rack_height_m", 0.02, 0.05);
        let low_h = p.uniform(rng, "lower_rack_depth_m", 0.08, 0.15);
        body.extend(rack(rx, rz0, rz1, low_y, low_h, wire, n_wires));
        let interior = cy0 - kick_h;
        let up_y = kick_h + interior * p.uniform(rng, "upper_rack_level", 0.5, 0.6);
        let up_h = p.uniform(rng, "upper_rack_depth_m", 0.06, 0.12).min(cy0 - up_y - 0.03);
        body.extend(rack(rx, rz0, rz1, up_y, up_h, wire, n_wires));
    }
    if p.chance(rng, "spray_arm", 0.5) {
        let len = p.uniform(rng, "spray_arm_length_m", 0.35 * w, 0.45 * w);
        let ang = p.uniform(rng, "spray_arm_angle_rad", 0.0, std::f32::consts::PI);
        let c = Vec3::new(0.0, kick_h + 0.012, -0.5 * d);
        let dir = Vec3::new(ang.cos(), 0.0, ang.sin()) * 0.5 * len;
        body.push(cylinder(Vec3::new(0.0, kick_h - 0.001, -0.5 * d), Vec3::new(0.0, kick_h + 0.012, -0.5 * d), 0.015));
        body.push(beam(c - dir, c + dir, Vec3::Y, Vec2::new(0.012, 0.005), 0.003));
    }

    let joint = revolute("door_hinge", 0, 1, Vec3::new(0.0, y_h, 0.0), Vec3::X, DOOR_MAX);
    finish("dishwasher", p, vec![("body", body), ("door", door)], vec![joint], SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_dishwasher_instances_are_valid() {
        harness::check(build, SCALE, 2, 20, |_| vec![[0.0, DOOR_MAX]]);
    }

    #[test]
    fn templates_dishwasher_door_opens_to_the_front() {
        let obj = harness::instance(build, 3);
        let open = obj.at_state(&[DOOR_MAX]).unwrap();
        let zmax = open.part_meshes()[1].vertices.iter().map(|v| v.z).fold(f32::NEG_INFINITY, f32::max);
        let ymax = open.part_meshes()[1].vertices.iter().map(|v| v.y).fold(f32::NEG_INFINITY, f32::max);
        let closed = obj.at_state(&[0.0]).unwrap();
        let ymax0 = closed.part_meshes()[1].vertices.iter().map(|v| v.y).fold(f32::NEG_INFINITY, f32::max);
        let zmax0 = closed.part_meshes()[1].vertices.iter().map(|v| v.z).fold(f32::NEG_INFINITY, f32::max);
        assert!(zmax > zmax0 + 0.5 && ymax < ymax0 - 0.4, "door did not swing down to the front");
    }

    #[test]
    fn templates_dishwasher_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_dishwasher.png"]
    fn templates_dishwasher_look() {
        harness::radius_stats("dishwasher", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_dishwasher.png");
    }
}
