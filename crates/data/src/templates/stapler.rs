//! Stapler: base + arm, revolute at the rear (ReArtMix).
//!
//! Design frame: the base's bottom face is y = 0, the base runs from z = -length/2 (rear) to
//! +length/2 (front, the nose end), x = 0 is the middle. The base is a long rounded slab (square
//! or round-nosed in plan) with an anvil plate under the nose, optionally a rubber pad underneath,
//! and a hinge support at the rear: a post under the arm or two side cheeks with pin caps. The arm
//! is a side-profile prism (the magazine body, its top sloping down to the front) under a rounded
//! top cover, a rear knuckle around the hinge axis, a nose block dropping towards the anvil and
//! optionally a rear cap. The arm turns about -x (the nose rises) through the rear hinge,
//! 0 = closed (resting) to 45 degrees. Ranges: `docs/categories.md`.

use super::kit::{Params, beam, cylinder, finish, prism, revolute, span};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::{Vec2, Vec3};
use kinediff_geom::Solid;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.13;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-180.0, 180.0];
/// Upper limit of the arm hinge (radians).
pub const ARM_MAX: f32 = 45.0 * std::f32::consts::PI / 180.0;

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let len = p.uniform(rng, "length_m", 0.12, 0.20);
    let wb = p.uniform(rng, "base_width_m", 0.03, 0.05);
    let hb = p.uniform(rng, "base_thickness_m", 0.006, 0.014);
    let r_base = p.uniform(rng, "base_edge_round_m", 0.0015, 0.45 * hb);
    let (z_rear, z_front) = (-0.5 * len, 0.5 * len);

    // ---- base ----
    let mut base: Vec<Solid> = Vec::new();
    let round_nose = p.chance(rng, "round_nose", 0.5);
    let zc = z_front - 0.5 * wb;
    if round_nose {
        base.push(span(Vec3::new(-0.5 * wb, 0.0, z_rear), Vec3::new(0.5 * wb, hb, zc), r_base));
        base.push(cylinder(Vec3::new(0.0, 0.0, zc), Vec3::new(0.0, hb, zc), 0.5 * wb));
    } else {
        base.push(span(Vec3::new(-0.5 * wb, 0.0, z_rear), Vec3::new(0.5 * wb, hb, z_front), r_base));
    }
    if p.chance(rng, "foot_pad", 0.5) {
        let fp = p.uniform(rng, "foot_pad_thickness_m", 0.001, 0.003);
        let inset = p.uniform(rng, "foot_pad_inset_m", r_base + 0.001, r_base + 0.005);
        base.push(span(
            Vec3::new(-0.5 * wb + inset, -fp, z_rear + inset),
            Vec3::new(0.5 * wb - inset, 0.0011, z_front - inset - 0.5 * wb),
            0.0008,
        ));
    }
    let at = p.uniform(rng, "anvil_thickness_m", 0.0008, 0.0015);
    let al = p.uniform(rng, "anvil_length_m", 0.018, 0.03);
    let aw = p.uniform(rng, "anvil_width_m", 0.01, (wb - 0.008).min(0.018)).min(wb - 2.0 * r_base - 0.001);
    let a_off = p.uniform(rng, "anvil_from_front_m", 0.012, 0.03).max(0.5 * wb * 0.3);

    // ---- hinge ----
    let hinge_from_rear = p.uniform(rng, "hinge_from_rear_m", 0.008, 0.02);
    let throat = p.uniform(rng, "throat_gap_m", 0.008, 0.02);
    let wa = p.uniform(rng, "arm_width_m", 0.025, wb.min(0.045));
    let ha = p.uniform(rng, "arm_height_m", 0.02, 0.04);
    let r_a = p.uniform(rng, "arm_knuckle_radius_m", 0.004, 0.35 * ha);
    let y_bot = hb + throat;
    let axis = Vec3::new(0.0, y_bot + r_a, z_rear + hinge_from_rear);
    // Supports stand on the flat part of the base's top.
    let flat_x = 0.5 * wb - r_base - 0.0003;
    let flat_z0 = z_rear + r_base + 0.0005;
    let support = p.choose(rng, "hinge_support", &[("post", 0.5), ("cheeks", 0.5)]);
    let ct = p.uniform(rng, "cheek_thickness_m", 0.0015, 0.003);
    let cheeks_fit = 0.5 * wa + 0.0005 + ct <= flat_x;
    let support = if support == "cheeks" && !cheeks_fit { "post" } else { support };
    p.set("hinge_support_used", support);
    match support {
        "post" => {
            let pl = p.uniform(rng, "post_length_m", 0.01, 0.02);
            let pw = (wa * p.uniform(rng, "post_width_ratio", 0.6, 1.0)).min(2.0 * flat_x);
            let pz0 = (axis.z - 0.5 * pl).max(flat_z0);
            base.push(span(Vec3::new(-0.5 * pw, hb - 0.002, pz0), Vec3::new(0.5 * pw, y_bot, pz0 + pl), 0.001));
        }
        _ => {
            let rc = p.uniform(rng, "cheek_radius_m", r_a, 1.5 * r_a).min(axis.z - flat_z0);
            for s in [-1.0f32, 1.0] {
                let x0 = s * (0.5 * wa + 0.0005);
                let x1 = x0 + s * ct;
                base.push(span(Vec3::new(x0, hb - 0.001, axis.z - rc), Vec3::new(x1, axis.y, axis.z + rc), 0.0005));
                base.push(cylinder(Vec3::new(x0, axis.y, axis.z), Vec3::new(x1, axis.y, axis.z), rc));
                base.push(cylinder(Vec3::new(x1, axis.y, axis.z), Vec3::new(x1 + s * 0.001, axis.y, axis.z), 0.4 * rc));
            }
        }
    }

    // ---- arm (closed = resting) ----
    let nose_back = p.uniform(rng, "arm_front_setback_m", 0.0, 0.01);
    let z_n = z_front - nose_back;
    let y_top = y_bot + ha;
    let hn = ha * p.uniform(rng, "nose_face_height_ratio", 0.4, 0.8);
    let slope_len = (z_n - axis.z) * p.uniform(rng, "nose_slope_fraction", 0.2, 0.4);
    let hc = ha * p.uniform(rng, "cover_thickness_ratio", 0.4, 0.7);
    let mut arm: Vec<Solid> = Vec::new();
    // The magazine body (profile prism) is narrower than the rounded top cover and lies within
    // the cover's flat underside, so their seams leave no crevice.
    let cover_round = (0.49 * hc).min(0.25 * wa);
    let pw = 0.5 * wa - cover_round - 0.0003;
    arm.push(cylinder(axis - Vec3::X * pw, axis + Vec3::X * pw, r_a));
    // Side profile of the magazine body in (z, y), extruded across x.
    let y_body_top = y_top - 0.5 * hc;
    let y_nose_top = (y_bot + hn).min(y_body_top);
    let profile = [
        Vec2::new(axis.z, y_bot),
        Vec2::new(z_n, y_bot),
        Vec2::new(z_n, y_nose_top),
        Vec2::new(z_n - slope_len, y_body_top),
        Vec2::new(axis.z, y_body_top),
    ];
    arm.push(prism(Vec3::ZERO, Vec3::Z, Vec3::Y, &profile, pw));
    // Rounded top cover: a level beam and a beam sloping down to the nose, both centred on the
    // profile's top edge (so the profile's top lies at the cover's mid-height).
    let (c0, c1) = (Vec3::new(0.0, y_body_top, axis.z), Vec3::new(0.0, y_body_top, z_n - slope_len));
    let nose_top = Vec3::new(0.0, y_nose_top, z_n);
    let slope_dir = (nose_top - c1).normalize();
    let c2 = nose_top - slope_dir * 0.5 * hc;
    let half = Vec2::new(0.5 * wa, 0.5 * hc);
    arm.push(beam(c0, c1 + Vec3::Z * 0.3 * hc, Vec3::Y, half, cover_round));
    arm.push(beam(c1 - slope_dir * 0.3 * hc, c2, Vec3::Y, half, cover_round));
    // Nose block above the anvil.
    let nl = p.uniform(rng, "nose_length_m", 0.008, 0.016);
    let nd = p.uniform(rng, "nose_drop_m", 0.001, 0.006).min(throat - at - 0.002);
    p.set("nose_drop_used_m", nd);
    let nw = (0.3 * wa).min(pw - 0.0005);
    arm.push(span(Vec3::new(-nw, y_bot - nd, z_n - nl), Vec3::new(nw, y_bot + 0.002, z_n), 0.001));
    if p.chance(rng, "rear_cap", 0.4) {
        let cap = p.uniform(rng, "rear_cap_length_m", 0.01, 0.025);
        arm.push(span(
            Vec3::new(-0.5 * wa, axis.y + 0.25 * r_a, axis.z),
            Vec3::new(0.5 * wa, y_top, axis.z + cap),
            0.3 * wa.min(ha),
        ));
    }
    // Anvil plate under the nose.
    // It stays on the flat part of the base's top.
    let front_limit = if round_nose {
        zc + ((0.5 * wb).powi(2) - (0.5 * aw).powi(2)).max(0.0).sqrt() - 0.0005
    } else {
        z_front - r_base - 0.0005
    };
    let anvil_front = (z_n - 0.5 * nl + 0.5 * al).min(z_front - a_off + al).min(front_limit);
    base.push(span(
        Vec3::new(-0.5 * aw, hb - 0.0006, anvil_front - al),
        Vec3::new(0.5 * aw, hb + at, anvil_front),
        0.0003,
    ));

    p.set("hinge_y_m", axis.y);
    p.set("hinge_z_m", axis.z);
    let joint = revolute("arm_hinge", 0, 1, axis, -Vec3::X, ARM_MAX);
    finish("stapler", p, vec![("base", base), ("arm", arm)], vec![joint], SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::harness;
    use super::*;

    #[test]
    fn templates_stapler_instances_are_valid() {
        harness::check(build, SCALE, 2, 20, |_| vec![[0.0, ARM_MAX]]);
    }

    #[test]
    fn templates_stapler_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_stapler.png"]
    fn templates_stapler_look() {
        harness::radius_stats("stapler", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_stapler.png");
        harness::render_sheet(build, &[4, 5], 1.8, "/tmp/kinediff_stapler_zoom.png");
    }
}
