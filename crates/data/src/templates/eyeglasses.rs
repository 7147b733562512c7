//! Eyeglasses: front frame + two temples, each revolute about a vertical axis at the frame's
//! outer corner (ArtImage).
//!
//! Design frame: the lens rims' centre plane is z = 0 (the wearer is at -z), the lens centres
//! are at y = 0, x = 0 is the middle of the bridge. The frame has two lens rims (a torus for
//! round lenses, otherwise a chain of capsules along a superellipse with a vertical taper),
//! lenses (prisms over the rims' centre line, optionally tilted by a wrap angle), an arched
//! bridge (optionally a second top bar), optional nose pads (on arms, or moulded), end pieces
//! at the outer corners and split hinge knuckles. Each temple (acetate: rounded beams; wire:
//! capsules with a plastic ear tip) is bent down at the ear and carries the middle knuckle.
//! State 0 = folded behind the frame (the left temple folds behind the right one), 100 degrees
//! = open (10 degrees past square, swinging back to -z). Ranges: `docs/categories.md`.

use super::kit::{Params, beam, capsule, cylinder, finish, prism, revolute, span, torus};
use crate::error::Result;
use crate::object::ArticulatedObject;
use glam::{Vec2, Vec3};
use kinediff_geom::{Pose, Solid};
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 0.13;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-90.0, 90.0];
/// Upper limit of both temple hinges (radians).
pub const TEMPLE_MAX: f32 = 100.0 * std::f32::consts::PI / 180.0;

fn sgnpow(x: f32, e: f32) -> f32 {
    x.signum() * x.abs().powf(e)
}

/// One lens outline: a tapered superellipse around the lens centre.
struct Lens {
    a: f32,
    b: f32,
    n: f32,
    taper: f32,
}

impl Lens {
    /// Outline point at parameter `t` (0 = outer side, pi/2 = top), lens-local (outer = +u).
    fn local(&self, t: f32) -> Vec2 {
        let v = self.b * sgnpow(t.sin(), 2.0 / self.n);
        let u = self.a * sgnpow(t.cos(), 2.0 / self.n) * (1.0 + self.taper * v / self.b);
        Vec2::new(u, v)
    }
}

/// Draws one instance.
pub fn build(rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    let mut p = Params::new();
    let wf = p.uniform(rng, "frame_width_m", 0.12, 0.15);
    let bw = p.uniform(rng, "bridge_width_m", 0.014, 0.022);
    let r = 0.5 * p.uniform(rng, "rim_thickness_m", 0.002, 0.006);
    let el = p.uniform(rng, "end_piece_length_m", 0.003, 0.009);
    let r_b = p.uniform(rng, "hinge_radius_m", 0.001, 0.0018);
    let x_a = 0.5 * wf - r_b;
    let mut a: f32 = 0.5 * (x_a - el - 0.5 * bw);
    let shape = p.choose(rng, "rim_shape", &[("round", 0.15), ("oval", 0.3), ("rectangular", 0.3), ("aviator", 0.25)]);
    let lens = match shape {
        "round" => {
            a = a.min(p.uniform(rng, "lens_radius_max_m", 0.019, 0.025));
            Lens { a, b: a, n: 2.0, taper: 0.0 }
        }
        _ => {
            let (n_lo, n_hi, t_lo, t_hi) = match shape {
                "oval" => (2.0, 2.6, -0.05, 0.08),
                "rectangular" => (3.0, 5.0, -0.04, 0.1),
                _ => (2.0, 2.5, 0.1, 0.22),
            };
            let n = p.uniform(rng, "rim_superellipse_exponent", n_lo, n_hi);
            let taper = p.uniform(rng, "lens_taper", t_lo, t_hi);
            let h = p.uniform(rng, "lens_height_m", 0.03, (0.05f32).min(1.9 * a));
            Lens { a, b: 0.5 * h, n, taper }
        }
    };
    p.set("lens_half_width_m", lens.a);
    p.set("lens_half_height_m", lens.b);
    let wrap = p.uniform(rng, "wrap_angle_rad", 0.0, 0.1);
    let lens_t = p.uniform(rng, "lens_thickness_m", 0.0015, 0.003).min(2.2 * r);
    let half_rim = shape != "round" && p.chance(rng, "half_rim", 0.15);

    // Rim point of side s (+1 right, -1 left) at outline parameter t, in the design frame.
    let wrap_pose = |s: f32| Pose::rotation_about_line(Vec3::new(s * 0.5 * bw, 0.0, 0.0), Vec3::Y, s * wrap);
    let centre_of = |s: f32| Vec3::new(s * (0.5 * bw + lens.a), 0.0, 0.0);
    let rim_point = |s: f32, t: f32| {
        let l = lens.local(t);
        wrap_pose(s).apply(centre_of(s) + Vec3::new(s * l.x, l.y, 0.0))
    };
    let mut frame: Vec<Solid> = Vec::new();
    let n_seg = 20;
    let mut min_z = 0.0f32;
    for s in [-1.0f32, 1.0] {
        let wp = wrap_pose(s);
        if shape == "round" {
            frame.push(torus(wp.apply(centre_of(s)), wp.apply_vector(Vec3::Z), lens.a, r));
        } else {
            for i in 0..n_seg {
                let (t0, t1) = (
                    i as f32 / n_seg as f32 * std::f32::consts::TAU,
                    (i + 1) as f32 / n_seg as f32 * std::f32::consts::TAU,
                );
                let (q0, q1) = (rim_point(s, t0), rim_point(s, t1));
                if half_rim && q0.y.min(q1.y) < -0.2 * lens.b {
                    continue;
                }
                frame.push(capsule(q0, q1, r));
            }
        }
        let outline: Vec<Vec2> = (0..48).map(|i| lens.local(i as f32 / 48.0 * std::f32::consts::TAU)).collect();
        frame.push(prism(wp.apply(centre_of(s)), wp.apply_vector(s * Vec3::X), Vec3::Y, &outline, 0.5 * lens_t));
        for i in 0..48 {
            min_z = min_z.min(rim_point(s, i as f32 / 48.0 * std::f32::consts::TAU).z);
        }
    }

    // Bridge: an arch between the upper inner rims, optionally a straight top bar.
    let tb = p.uniform(rng, "bridge_height_param_rad", 0.15, 0.6);
    let rise = p.uniform(rng, "bridge_rise_m", 0.001, 0.006);
    let r_br = r * p.uniform(rng, "bridge_thickness_ratio", 0.6, 1.0);
    let (pr, pl) = (rim_point(1.0, std::f32::consts::PI - tb), rim_point(-1.0, std::f32::consts::PI - tb));
    let ctrl = 0.5 * (pr + pl) + Vec3::new(0.0, 2.0 * rise, 0.0);
    let bez = |u: f32| (1.0 - u) * (1.0 - u) * pr + 2.0 * u * (1.0 - u) * ctrl + u * u * pl;
    for i in 0..4 {
        frame.push(capsule(bez(i as f32 / 4.0), bez((i + 1) as f32 / 4.0), r_br));
    }
    if p.chance(rng, "top_bar", if shape == "aviator" { 0.7 } else { 0.15 }) {
        let rt = p.uniform(rng, "top_bar_radius_m", 0.0007, 0.0012);
        let t = 0.6 * std::f32::consts::PI;
        frame.push(capsule(rim_point(1.0, t), rim_point(-1.0, t), rt));
    }

    // Nose pads.
    match p.choose(rng, "nose_pad_style", &[("none", 0.2), ("arms", 0.5), ("moulded", 0.3)]) {
        "arms" => {
            let tp = p.uniform(rng, "nose_pad_param_rad", 0.35, 0.7);
            let depth = p.uniform(rng, "nose_pad_depth_m", 0.004, 0.008);
            let ph = p.uniform(rng, "nose_pad_height_m", 0.007, 0.011);
            for s in [-1.0f32, 1.0] {
                let q = rim_point(s, std::f32::consts::PI + tp);
                let pad = Vec3::new(q.x + s * 0.002, q.y - 0.001, -r - depth);
                frame.push(capsule(q, pad + Vec3::new(0.0, 0.0, 0.001), 0.0005));
                frame.push(span(
                    pad - Vec3::new(0.0025, 0.5 * ph, 0.0008),
                    pad + Vec3::new(0.0025, 0.5 * ph, 0.0008),
                    0.0007,
                ));
            }
        }
        "moulded" => {
            let tp = p.uniform(rng, "nose_pad_param_rad", 0.35, 0.7);
            let ph = p.uniform(rng, "nose_pad_height_m", 0.008, 0.014);
            for s in [-1.0f32, 1.0] {
                let q = rim_point(s, std::f32::consts::PI + tp);
                let hi = Vec3::new(q.x + s * 0.0015, q.y + 0.3 * ph, q.z + 0.5 * r);
                let lo = Vec3::new(q.x - s * 0.0012, q.y - 0.7 * ph, q.z - r - 0.002);
                frame.push(span(lo, hi, 0.0008));
            }
        }
        _ => {}
    }

    // End pieces and the frame's hinge knuckles (above and below the temple's).
    let th = p.uniform(rng, "hinge_height_param_rad", 0.35, 0.8);
    let kh = p.uniform(rng, "knuckle_height_m", 0.0015, 0.0025);
    let k1 = 0.5 * kh;
    let hinge_gap = p.uniform(rng, "hinge_gap_m", 0.0002, 0.001);
    let z_a = min_z - r - r_b - hinge_gap;
    let y_h = rim_point(1.0, th).y;
    p.set("hinge_y_m", y_h);
    p.set("hinge_z_m", z_a);
    for s in [-1.0f32, 1.0] {
        let q = rim_point(s, th);
        let axis = Vec3::new(s * x_a, y_h, z_a);
        let to_rim = Vec3::new(q.x - axis.x, 0.0, q.z - axis.z).normalize();
        // The end piece stops 0.6 mm short of the knuckles; two leaves at the frame knuckles'
        // heights reach into them (the temple's knuckle turns between the leaves).
        let stop = axis + (r_b + 0.0006) * to_rim;
        frame.push(beam(q, stop, Vec3::Y, Vec2::new(0.85 * r_b, k1 + kh), 0.0004));
        for sy in [-1.0f32, 1.0] {
            let yc = sy * (k1 + 0.5 * kh);
            frame.push(beam(
                stop + to_rim * 0.001 + Vec3::Y * yc,
                axis + to_rim * 0.3 * r_b + Vec3::Y * yc,
                Vec3::Y,
                Vec2::new(0.6 * r_b, 0.5 * kh - 0.0002),
                0.0,
            ));
            frame.push(cylinder(axis + Vec3::Y * sy * k1, axis + Vec3::Y * sy * (k1 + kh), r_b));
        }
    }

    // Temples.
    let len = p.uniform(rng, "temple_length_m", 0.12, 0.15);
    let bend = p.uniform(rng, "temple_bend_fraction", 0.72, 0.82);
    let beta = p.uniform(rng, "temple_bend_angle_rad", 20f32.to_radians(), 40f32.to_radians());
    let style = p.choose(rng, "temple_style", &[("acetate", 0.65), ("wire", 0.35)]);
    let (ls, le) = (bend * len, (1.0 - bend) * len);
    // Thickness across the temple (horizontal) and the other section sizes.
    let (thick, h_t, h_t2, rw, r_tip) = if style == "acetate" {
        let t = p.uniform(rng, "temple_thickness_m", 0.0015, 0.0035);
        let h = p.uniform(rng, "temple_height_m", 0.003, 0.008);
        let h2 = p.uniform(rng, "temple_rear_height_m", 0.0025, h);
        (t, h, h2, 0.0, 0.0)
    } else {
        let rw = p.uniform(rng, "temple_wire_radius_m", 0.0008, 0.0013);
        let rt = p.uniform(rng, "temple_tip_radius_m", 0.0018, 0.0028);
        (2.0 * rt, 2.0 * rw, 2.0 * rw, rw, rt)
    };
    let e_r = r_b + 0.0002;
    let e_l = e_r + thick + 0.0006;
    p.set("temple_offset_right_m", e_r);
    p.set("temple_offset_left_m", e_l);
    let temple = |s: f32, e: f32| -> Vec<Solid> {
        let o = Vec3::new(s * x_a, y_h, z_a);
        let dir = -s * Vec3::X;
        let back = e + 0.5 * thick;
        let pt = |sd: f32, dy: f32| o + dir * sd + Vec3::new(0.0, dy, -back);
        let ear_end = pt(ls + le * beta.cos(), -le * beta.sin());
        let mut v = vec![
            cylinder(o - Vec3::Y * k1, o + Vec3::Y * k1, r_b),
            span(Vec3::new(o.x - 0.85 * r_b, y_h - k1, z_a - back), Vec3::new(o.x + 0.85 * r_b, y_h + k1, z_a), 0.0),
        ];
        if style == "acetate" {
            let half = |h: f32| Vec2::new(0.5 * thick, 0.5 * h);
            v.push(beam(pt(-r_b, 0.0), pt(0.3 * ls, 0.0), Vec3::Y, half(h_t), 0.0006));
            v.push(beam(
                pt(0.25 * ls, 0.0),
                pt(ls + 0.3 * h_t2, 0.0),
                Vec3::Y,
                Vec2::new(0.45 * thick, 0.5 * h_t2),
                0.0006,
            ));
            v.push(beam(pt(ls - 0.3 * h_t2, 0.0), ear_end, Vec3::Y, Vec2::new(0.45 * thick, 0.45 * h_t2), 0.0006));
        } else {
            v.push(capsule(pt(-r_b + rw, 0.0), pt(ls, 0.0), rw));
            v.push(capsule(pt(ls, 0.0), ear_end, rw));
            v.push(capsule(pt(ls - 0.2 * le, 0.0), pt(ls, 0.0), 0.8 * r_tip));
            v.push(capsule(pt(ls, 0.0), ear_end, r_tip));
        }
        v
    };
    let (right, left) = (temple(1.0, e_r), temple(-1.0, e_l));
    let joints = vec![
        revolute("right_temple_hinge", 0, 1, Vec3::new(x_a, y_h, z_a), -Vec3::Y, TEMPLE_MAX),
        revolute("left_temple_hinge", 0, 2, Vec3::new(-x_a, y_h, z_a), Vec3::Y, TEMPLE_MAX),
    ];
    finish("eyeglasses", p, vec![("frame", frame), ("right_temple", right), ("left_temple", left)], joints, SCALE, true)
}

#[cfg(test)]
mod tests {
    use super::super::kit::{deg, harness};
    use super::*;

    #[test]
    fn templates_eyeglasses_instances_are_valid() {
        harness::check(build, SCALE, 3, 20, |_| vec![[0.0, deg(100.0)], [0.0, deg(100.0)]]);
    }

    #[test]
    fn templates_eyeglasses_temples_open_backwards() {
        let obj = harness::instance(build, 7);
        let open = obj.at_state(&[TEMPLE_MAX, TEMPLE_MAX]).unwrap();
        let closed = obj.at_state(&[0.0, 0.0]).unwrap();
        for k in 1..3 {
            let zmin = |s: &crate::object::ObjectState| {
                s.part_meshes()[k].vertices.iter().map(|v| v.z).fold(f32::INFINITY, f32::min)
            };
            assert!(zmin(&open) < zmin(&closed) - 0.08, "temple {k} does not swing back");
        }
    }

    #[test]
    fn templates_eyeglasses_surface_has_no_crevices() {
        // Outer-surface samples step out of their part along their normals (see harness).
        let worst = harness::crevices(build, 3, 4000, false);
        assert!(worst < 0.005, "{worst} of the surface samples point into their own part");
    }

    #[test]
    #[ignore = "prints radius statistics and writes /tmp/kinediff_eyeglasses.png"]
    fn templates_eyeglasses_look() {
        harness::radius_stats("eyeglasses", build, SCALE, 300);
        harness::render_sheet(build, &[0, 1, 2, 3], 1.0, "/tmp/kinediff_eyeglasses.png");
        harness::render_sheet(build, &[4, 5], 2.0, "/tmp/kinediff_eyeglasses_zoom.png");
    }
}
