//! Shared tools of the procedural templates: drawing and recording parameters, placing analytic
//! solids, re-centring an instance on the smallest sphere that holds it over its whole joint
//! range, and the common test harness.
//!
//! Every template builds its parts in a convenient "design frame" (axes already canonical: +y up,
//! +z front, metres) and hands them to [`finish`], which moves the origin to the centre of the
//! instance's swept bounding sphere (see `docs/categories.md`).

use crate::error::{DataError, Result};
use crate::object::{ArticulatedObject, Part};
use glam::{Mat3, Vec2, Vec3};
use kinediff_geom::{Joint, JointKind, KinematicTree, Pose, Primitive, Solid};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Map, Value};

/// The drawn parameters of one instance, recorded as they are drawn (keys carry their unit).
#[derive(Default)]
pub(in crate::templates) struct Params {
    map: Map<String, Value>,
}

impl Params {
    pub(in crate::templates) fn new() -> Self {
        Self::default()
    }

    /// A uniform draw in `[lo, hi)` (just `lo` when the range is empty), recorded under `key`.
    pub(in crate::templates) fn uniform(&mut self, rng: &mut ChaCha8Rng, key: &str, lo: f32, hi: f32) -> f32 {
        let v = if hi > lo { rng.random_range(lo..hi) } else { lo };
        self.set(key, v);
        v
    }

    /// True with probability `p`, recorded under `key`.
    pub(in crate::templates) fn chance(&mut self, rng: &mut ChaCha8Rng, key: &str, p: f64) -> bool {
        let v = rng.random_bool(p.clamp(0.0, 1.0));
        self.set(key, v);
        v
    }

    /// One of `options` (name, weight), recorded by name under `key`.
    pub(in crate::templates) fn choose(
        &mut self,
        rng: &mut ChaCha8Rng,
        key: &str,
        options: &[(&'static str, f64)],
    ) -> &'static str {
        let total: f64 = options.iter().map(|o| o.1).sum();
        let mut u = rng.random_range(0.0..total);
        let mut pick = options[options.len() - 1].0;
        for &(name, w) in options {
            if u < w {
                pick = name;
                break;
            }
            u -= w;
        }
        self.set(key, pick);
        pick
    }

    /// An integer in `lo..=hi`, recorded under `key`.
    pub(in crate::templates) fn int(&mut self, rng: &mut ChaCha8Rng, key: &str, lo: u32, hi: u32) -> u32 {
        let v = if hi > lo { rng.random_range(lo..=hi) } else { lo };
        self.set(key, v);
        v
    }

    /// Records a derived value.
    pub(in crate::templates) fn set(&mut self, key: &str, v: impl Into<Value>) {
        self.map.insert(key.to_string(), v.into());
    }

    fn into_value(self) -> Value {
        Value::Object(self.map)
    }
}

/// Degrees to radians.
#[cfg(test)]
pub(in crate::templates) fn deg(d: f32) -> f32 {
    d.to_radians()
}

/// A rotation whose third column (local z) is `dir`.
pub(in crate::templates) fn basis_z(dir: Vec3) -> Mat3 {
    let z = dir.normalize();
    let helper = if z.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    let x = helper.cross(z).normalize();
    Mat3::from_cols(x, z.cross(x), z)
}

fn clamp_round(half: Vec3, round: f32) -> f32 {
    round.clamp(0.0, half.min_element())
}

/// A rounded box centred at `centre`, axis-aligned (rounding clamped to the smallest half-extent).
pub(in crate::templates) fn cuboid(centre: Vec3, half: Vec3, round: f32) -> Solid {
    Solid::new(Primitive::Cuboid { half, round: clamp_round(half, round) }, Pose::from_translation(centre))
}

/// An axis-aligned rounded box between two corners.
pub(in crate::templates) fn span(a: Vec3, b: Vec3, round: f32) -> Solid {
    let (lo, hi) = (a.min(b), a.max(b));
    cuboid(0.5 * (lo + hi), 0.5 * (hi - lo), round)
}

/// A rounded box placed by `pose`.
pub(in crate::templates) fn posed_cuboid(pose: Pose, half: Vec3, round: f32) -> Solid {
    Solid::new(Primitive::Cuboid { half, round: clamp_round(half, round) }, pose)
}

/// A rounded box whose long axis (local z) runs from `a` to `b`; `up` fixes the roll: local y is
/// `up` made orthogonal to the long axis. `half_xy` are the cross-section half-extents.
pub(in crate::templates) fn beam(a: Vec3, b: Vec3, up: Vec3, half_xy: Vec2, round: f32) -> Solid {
    let z = (b - a).normalize();
    let y = (up - z * up.dot(z)).normalize();
    let x = y.cross(z);
    let half = Vec3::new(half_xy.x, half_xy.y, 0.5 * (b - a).length());
    posed_cuboid(Pose::new(Mat3::from_cols(x, y, z), 0.5 * (a + b)), half, round)
}

/// A cylinder with its axis from `a` to `b`.
pub(in crate::templates) fn cylinder(a: Vec3, b: Vec3, radius: f32) -> Solid {
    let d = b - a;
    Solid::new(Primitive::Cylinder { radius, half_height: 0.5 * d.length() }, Pose::new(basis_z(d), 0.5 * (a + b)))
}

/// A capsule around the segment from `a` to `b`.
pub(in crate::templates) fn capsule(a: Vec3, b: Vec3, radius: f32) -> Solid {
    let d = b - a;
    let hl = (0.5 * d.length()).max(1e-5);
    let rot = if d.length() > 1e-7 { basis_z(d) } else { Mat3::IDENTITY };
    Solid::new(Primitive::Capsule { half_length: hl, radius }, Pose::new(rot, 0.5 * (a + b)))
}

/// A torus around `centre` whose ring lies in the plane normal to `normal`.
pub(in crate::templates) fn torus(centre: Vec3, normal: Vec3, major: f32, minor: f32) -> Solid {
    Solid::new(Primitive::Torus { major, minor }, Pose::new(basis_z(normal), centre))
}

/// A prism: the convex hull of `pts`, given in the plane spanned by the orthonormal `u` and `v`
/// through `centre`, extruded by `half_height` both ways along `u x v`.
pub(in crate::templates) fn prism(centre: Vec3, u: Vec3, v: Vec3, pts: &[Vec2], half_height: f32) -> Solid {
    let polygon = convex_hull(pts);
    Solid::new(Primitive::Prism { polygon, half_height }, Pose::new(Mat3::from_cols(u, v, u.cross(v)), centre))
}

/// Convex hull (counter-clockwise, collinear points dropped) by the monotone chain.
pub(in crate::templates) fn convex_hull(pts: &[Vec2]) -> Vec<Vec2> {
    let mut p: Vec<Vec2> = pts.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup_by(|a, b| (*a - *b).length() < 1e-7);
    if p.len() < 3 {
        return p;
    }
    let cross = |o: Vec2, a: Vec2, b: Vec2| (a - o).perp_dot(b - o);
    // Points this close to a hull edge count as collinear (relative to the polygon's size).
    let size = p.iter().fold(0.0f32, |m, q| m.max((*q - p[0]).length()));
    let eps = 1e-6 * size * size;
    let mut hull: Vec<Vec2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Vec2>> =
            if pass == 0 { Box::new(p.iter()) } else { Box::new(p.iter().rev()) };
        for &q in iter {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= eps {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// A revolute joint opening from 0 to `hi` radians.
pub(in crate::templates) fn revolute(
    name: &str,
    parent: usize,
    child: usize,
    origin: Vec3,
    axis: Vec3,
    hi: f32,
) -> Joint {
    Joint { name: name.into(), kind: JointKind::Revolute, parent, child, axis, origin, limits: [0.0, hi] }
}

/// A prismatic joint opening from 0 to `hi` metres.
pub(in crate::templates) fn prismatic(name: &str, parent: usize, child: usize, axis: Vec3, hi: f32) -> Joint {
    Joint { name: name.into(), kind: JointKind::Prismatic, parent, child, axis, origin: Vec3::ZERO, limits: [0.0, hi] }
}

/// Points on or near the extremes of a primitive (its local frame), for bounding spheres.
fn probe_points(p: &Primitive) -> Vec<Vec3> {
    let ring = |r: f32, z: f32, n: usize, out: &mut Vec<Vec3>| {
        for i in 0..n {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            out.push(Vec3::new(r * a.cos(), r * a.sin(), z));
        }
    };
    let mut out = Vec::new();
    match p {
        Primitive::Cuboid { half, round } => {
            let inner = *half - Vec3::splat(*round);
            for i in 0..8 {
                let s = Vec3::new(
                    if i & 1 == 0 { -1.0 } else { 1.0 },
                    if i & 2 == 0 { -1.0 } else { 1.0 },
                    if i & 4 == 0 { -1.0 } else { 1.0 },
                );
                let c = inner * s;
                for n in [Vec3::X * s, Vec3::Y * s, Vec3::Z * s, s / 3f32.sqrt()] {
                    out.push(c + *round * n);
                }
            }
        }
        Primitive::Cylinder { radius, half_height } => {
            ring(*radius, -half_height, 16, &mut out);
            ring(*radius, *half_height, 16, &mut out);
        }
        Primitive::Capsule { half_length, radius } => {
            let s = std::f32::consts::FRAC_1_SQRT_2;
            for z in [-1.0f32, 1.0] {
                ring(*radius, z * half_length, 12, &mut out);
                ring(s * radius, z * (half_length + s * radius), 6, &mut out);
                out.push(Vec3::new(0.0, 0.0, z * (half_length + radius)));
            }
        }
        Primitive::Torus { major, minor } => {
            let s = std::f32::consts::FRAC_1_SQRT_2;
            ring(major + minor, 0.0, 24, &mut out);
            for z in [-1.0f32, 1.0] {
                ring(*major, z * minor, 12, &mut out);
                ring(major + s * minor, z * s * minor, 12, &mut out);
            }
        }
        Primitive::Prism { polygon, half_height } => {
            for q in polygon {
                out.push(Vec3::new(q.x, q.y, -half_height));
                out.push(Vec3::new(q.x, q.y, *half_height));
            }
        }
    }
    out
}

/// Probe points of every part swept over the joint range (all joints from lower to upper limit
/// together, `steps + 1` states), in the design frame.
fn swept_points(parts: &[(&str, Vec<Solid>)], tree: &KinematicTree, steps: usize) -> Vec<Vec3> {
    let local: Vec<Vec<Vec3>> = parts
        .iter()
        .map(|(_, solids)| {
            solids.iter().flat_map(|s| probe_points(&s.primitive).into_iter().map(|p| s.pose.apply(p))).collect()
        })
        .collect();
    let moving: Vec<bool> = (0..parts.len()).map(|k| tree.joints.iter().any(|j| j.child == k)).collect();
    let mut out: Vec<Vec3> = local[0].clone();
    for i in 0..=steps {
        let t = i as f32 / steps as f32;
        let q: Vec<f32> = tree.joints.iter().map(|j| j.limits[0] + t * (j.limits[1] - j.limits[0])).collect();
        let motions = tree.part_motions_unchecked(&q);
        for (k, pts) in local.iter().enumerate().skip(1) {
            if moving[k] || i == 0 {
                out.extend(pts.iter().map(|p| motions[k].apply(*p)));
            }
        }
    }
    out
}

/// Centre of (approximately) the smallest sphere holding `pts`; with `fix_x` the centre keeps the
/// bounding box centre's x (mirror-symmetric objects stay symmetric about x = 0).
///
/// Active-set scheme: a pattern search over a small working set (the support points of 64
/// directions), then every point outside that sphere joins the set and the search repeats, until
/// no point lies outside.
fn enclosing_centre(pts: &[Vec3], fix_x: bool) -> Vec3 {
    let lo = pts.iter().fold(Vec3::splat(f32::INFINITY), |a, p| a.min(*p));
    let hi = pts.iter().fold(Vec3::splat(f32::NEG_INFINITY), |a, p| a.max(*p));
    let extent = (hi - lo).max_element().max(1e-6);
    let mut c = 0.5 * (lo + hi);
    // Working set: the extreme point in each of 64 directions (a Fibonacci sphere).
    let mut set: Vec<Vec3> = Vec::new();
    let n_dir = 64;
    for i in 0..n_dir {
        let y = 1.0 - 2.0 * (i as f32 + 0.5) / n_dir as f32;
        let r = (1.0 - y * y).sqrt();
        let phi = i as f32 * 2.399_963_1;
        let dir = Vec3::new(r * phi.cos(), y, r * phi.sin());
        let best = pts.iter().fold((f32::NEG_INFINITY, Vec3::ZERO), |b, p| {
            let v = (*p - c).dot(dir);
            if v > b.0 { (v, *p) } else { b }
        });
        set.push(best.1);
    }
    let mut dirs = Vec::new();
    for dx in -1i32..=1 {
        for dy in -1i32..=1 {
            for dz in -1i32..=1 {
                if (dx, dy, dz) != (0, 0, 0) && !(fix_x && dx != 0) {
                    dirs.push(Vec3::new(dx as f32, dy as f32, dz as f32).normalize());
                }
            }
        }
    }
    for _round in 0..20 {
        let worst = |c: Vec3| set.iter().fold(0.0f32, |m, p| m.max((*p - c).length_squared()));
        let mut best = worst(c);
        let mut step = 0.25 * extent;
        while step > 1e-5 * extent {
            let mut moved = false;
            for d in &dirs {
                let c2 = c + *d * step;
                let v = worst(c2);
                if v < best {
                    best = v;
                    c = c2;
                    moved = true;
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        let limit = best * (1.0 + 1e-5);
        let outside: Vec<Vec3> = pts.iter().filter(|p| (**p - c).length_squared() > limit).copied().collect();
        if outside.is_empty() {
            break;
        }
        set.extend(outside.into_iter().take(256));
    }
    c
}

/// Assembles an instance: moves the canonical origin to the centre of the instance's swept
/// bounding sphere (x kept at the bounding box centre when `symmetric_x`), records that centre
/// (design frame) and the sphere's radius in `params`, and refuses an instance that would not
/// fit `scale`.
pub(in crate::templates) fn finish(
    category: &str,
    mut params: Params,
    parts: Vec<(&str, Vec<Solid>)>,
    joints: Vec<Joint>,
    scale: f32,
    symmetric_x: bool,
) -> Result<ArticulatedObject> {
    let design_tree = KinematicTree::new(parts.len(), joints)?;
    let pts = swept_points(&parts, &design_tree, 16);
    let centre = enclosing_centre(&pts, symmetric_x);
    let radius = pts.iter().fold(0.0f32, |m, p| m.max((*p - centre).length()));
    if !(radius.is_finite() && radius < scale) {
        return Err(DataError::Invalid(format!(
            "{category}: instance radius {radius:.4} m exceeds the category scale {scale} m"
        )));
    }
    params.set("origin_in_design_frame_m", vec![centre.x, centre.y, centre.z]);
    params.set("swept_radius_m", radius);
    let shift = Pose::from_translation(-centre);
    let mut tree = design_tree;
    for j in &mut tree.joints {
        if j.kind == JointKind::Revolute {
            j.origin -= centre;
        }
    }
    let mut out = Vec::with_capacity(parts.len());
    for (name, solids) in parts {
        let moved = solids.into_iter().map(|s| Solid::new(s.primitive, shift * s.pose)).collect();
        out.push(Part::from_solids(name, moved)?);
    }
    ArticulatedObject::new(category, params.into_value(), out, tree, scale)
}

#[cfg(test)]
pub(in crate::templates) mod harness {
    //! The checks every template must pass (see the module docs of each template).
    use super::*;
    use rand::SeedableRng;

    /// A template's `build` function.
    pub(in crate::templates) type Build = fn(&mut ChaCha8Rng) -> Result<ArticulatedObject>;

    /// Builds seed `seed` the way the tests do.
    pub(in crate::templates) fn instance(build: Build, seed: u64) -> ArticulatedObject {
        build(&mut ChaCha8Rng::seed_from_u64(seed)).unwrap_or_else(|e| panic!("seed {seed}: {e}"))
    }

    /// Runs the common checks over `seeds` seeds: build succeeds, `n_parts` parts, joint limits as
    /// `limits` says, every state (lower, middle, upper) inside 0.98 `scale` and reaching past
    /// 0.4 `scale`, no part's tessellation vertex deeper than 2 mm inside another part at the
    /// closed state (and none between the base and a moving part at the other two states),
    /// deterministic and varied parameters.
    pub(in crate::templates) fn check(
        build: Build,
        scale: f32,
        n_parts: usize,
        seeds: u64,
        limits: impl Fn(&ArticulatedObject) -> Vec<[f32; 2]>,
    ) {
        let mut previous: Option<Value> = None;
        for seed in 0..seeds {
            let obj = instance(build, seed);
            assert_eq!(obj.n_parts(), n_parts, "seed {seed}");
            assert_eq!(obj.info.scale, scale);
            let got: Vec<[f32; 2]> = obj.tree().joints.iter().map(|j| j.limits).collect();
            let want = limits(&obj);
            assert_eq!(got.len(), want.len(), "seed {seed}: joint count");
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (g[0] - w[0]).abs() < 1e-6 && (g[1] - w[1]).abs() < 1e-6,
                    "seed {seed}: limits {g:?}, documented {w:?}"
                );
            }
            for t in [0.0f32, 0.5, 1.0] {
                let q: Vec<f32> =
                    obj.tree().joints.iter().map(|j| j.limits[0] + t * (j.limits[1] - j.limits[0])).collect();
                let state = obj.at_state(&q).unwrap();
                let meshes = state.part_meshes();
                let mut max_norm = 0.0f32;
                for (k, m) in meshes.iter().enumerate() {
                    assert!(!m.is_empty() && !m.vertices.is_empty(), "seed {seed}: part {k} is empty");
                    for v in &m.vertices {
                        assert!(v.is_finite());
                        max_norm = max_norm.max(v.length());
                    }
                }
                assert!(max_norm < 0.98 * scale, "seed {seed} t {t}: max vertex norm {max_norm} >= 0.98 x {scale}");
                assert!(max_norm > 0.4 * scale, "seed {seed} t {t}: max vertex norm {max_norm} <= 0.4 x {scale}");
                // Closed: no part inside another; open: no moving part inside the base (or the
                // base inside it). Children may cross each other at open states (temples do).
                for (a, m) in meshes.iter().enumerate() {
                    for b in 0..n_parts {
                        if a == b || (t > 0.0 && a != 0 && b != 0) {
                            continue;
                        }
                        for v in &m.vertices {
                            let d = state.part_sdf(b, *v);
                            assert!(
                                d > -0.002,
                                "seed {seed} t {t}: a vertex of part {a} at {v} lies {d} inside part {b}"
                            );
                        }
                    }
                }
            }
            let again = instance(build, seed);
            assert_eq!(again.info.params, obj.info.params, "seed {seed}: not deterministic");
            if let Some(prev) = &previous {
                assert_ne!(prev, &obj.info.params, "seeds {} and {seed} agree", seed - 1);
            }
            previous = Some(obj.info.params.clone());
        }
    }

    /// Checks that the outer surface of every part has no crevices and no coincident internal
    /// faces: points sampled on a part's tessellation that lie on its outer surface must leave the
    /// part when stepped 0.5 mm along their face normal (what surface sampling relies on).
    /// Returns the worst failure fraction over the seeds and prints where failures are.
    pub(in crate::templates) fn crevices(build: Build, seeds: u64, samples: usize, verbose: bool) -> f32 {
        use kinediff_geom::sampling::SurfaceSampler;
        let tol = 2.0 * kinediff_geom::primitive::CHORD_TOLERANCE + 2e-5;
        let mut worst = 0.0f32;
        for seed in 0..seeds {
            let obj = instance(build, seed);
            let state = obj.at_state(&obj.tree().rest_state()).unwrap();
            for (k, part) in obj.parts.iter().enumerate() {
                let mesh = part.rest_mesh();
                let sampler = SurfaceSampler::new(mesh).unwrap();
                let mut rng = ChaCha8Rng::seed_from_u64(seed * 31 + k as u64);
                let (mut on, mut bad) = (0usize, 0usize);
                for smp in sampler.sample_with_normals(samples, &mut rng) {
                    if state.part_sdf(k, smp.point) < -tol {
                        continue;
                    }
                    on += 1;
                    // Points within the tolerance band of a T-junction (a face entering another
                    // solid) stay within the band when stepped, and facets of small rounded edges
                    // tilt their normals; only a clear re-entry (0.3 mm of the 0.5 mm step) counts.
                    let out = state.part_sdf(k, smp.point + smp.normal * 5e-4);
                    if out < -3e-4 {
                        bad += 1;
                        if verbose
                            && bad <= 3
                            && let crate::object::PartShape::Solids(solids) = &part.shape
                        {
                            let near: Vec<String> = solids
                                .iter()
                                .enumerate()
                                .filter(|(_, so)| {
                                    so.sdf(smp.point).abs() < 1e-3 || so.sdf(smp.point + smp.normal * 5e-4) < 0.0
                                })
                                .map(|(i, so)| format!("#{i} {:?}", std::mem::discriminant(&so.primitive)))
                                .collect();
                            println!(
                                "seed {seed} part {k} ({}): point {} normal {} -> {out}; solids {near:?}",
                                part.name, smp.point, smp.normal
                            );
                        }
                    }
                }
                worst = worst.max(bad as f32 / on.max(1) as f32);
            }
        }
        worst
    }

    /// Prints the spread of swept radii and of the per-state largest vertex norms over many seeds
    /// (used to choose SCALE and the parameter ranges).
    pub(in crate::templates) fn radius_stats(name: &str, build: Build, scale: f32, seeds: u64) {
        let (mut rlo, mut rhi, mut nlo, mut nhi) = (f32::INFINITY, 0.0f32, f32::INFINITY, 0.0f32);
        for seed in 0..seeds {
            let obj = instance(build, seed);
            let r = obj.info.params["swept_radius_m"].as_f64().unwrap() as f32;
            (rlo, rhi) = (rlo.min(r), rhi.max(r));
            for t in [0.0f32, 0.5, 1.0] {
                let q: Vec<f32> =
                    obj.tree().joints.iter().map(|j| j.limits[0] + t * (j.limits[1] - j.limits[0])).collect();
                let state = obj.at_state(&q).unwrap();
                let n = state
                    .part_meshes()
                    .iter()
                    .flat_map(|m| m.vertices.iter().map(|v| v.length()))
                    .fold(0.0f32, f32::max);
                (nlo, nhi) = (nlo.min(n), nhi.max(n));
            }
        }
        println!(
            "{name}: swept radius {rlo:.4} .. {rhi:.4} m; per-state max vertex norm / SCALE {:.3} .. {:.3} (SCALE {scale})",
            nlo / scale,
            nhi / scale
        );
    }

    /// Renders a few shaded views of an instance at its lower, middle and upper states into one PNG
    /// (a tiny z-buffer rasteriser, for looking at the templates).
    pub(in crate::templates) fn render_sheet(build: Build, seeds: &[u64], zoom: f32, path: &str) {
        let (w, h) = (300usize, 300usize);
        let views = [(30.0f32, 25.0f32), (-60.0, 40.0), (150.0, 30.0)];
        let cols = views.len() * 3;
        let mut img = image::RgbImage::new((w * cols) as u32, (h * seeds.len()) as u32);
        let palette = [[200u8, 200, 200], [230, 120, 80], [90, 150, 230], [120, 200, 110], [220, 200, 90]];
        for (row, &seed) in seeds.iter().enumerate() {
            let obj = instance(build, seed);
            let scale = obj.info.scale;
            for (si, t) in [0.0f32, 0.5, 1.0].iter().enumerate() {
                let q: Vec<f32> =
                    obj.tree().joints.iter().map(|j| j.limits[0] + t * (j.limits[1] - j.limits[0])).collect();
                let state = obj.at_state(&q).unwrap();
                let meshes = state.part_meshes();
                for (vi, (az, el)) in views.iter().enumerate() {
                    let (az, el) = (az.to_radians(), el.to_radians());
                    // Camera looking at the origin from azimuth az (0 = front, +z) and elevation el.
                    let back = Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos());
                    let right = Vec3::Y.cross(back).normalize();
                    let up = back.cross(right);
                    let light = (back + 0.5 * up + 0.3 * right).normalize();
                    let mut zbuf = vec![f32::INFINITY; w * h];
                    let mut col = vec![[255u8, 255, 255]; w * h];
                    let px = |p: Vec3| {
                        let s = 0.5 * zoom * w as f32 / scale;
                        (0.5 * w as f32 + p.dot(right) * s, 0.5 * h as f32 - p.dot(up) * s, -p.dot(back))
                    };
                    for (k, m) in meshes.iter().enumerate() {
                        for f in &m.faces {
                            let [a, b, c] =
                                [m.vertices[f[0] as usize], m.vertices[f[1] as usize], m.vertices[f[2] as usize]];
                            let n = (b - a).cross(c - a).normalize_or_zero();
                            let shade = 0.25 + 0.75 * n.dot(light).abs();
                            let (pa, pb, pc) = (px(a), px(b), px(c));
                            let minx = pa.0.min(pb.0).min(pc.0).floor().max(0.0) as usize;
                            let maxx = (pa.0.max(pb.0).max(pc.0).ceil() as usize).min(w - 1);
                            let miny = pa.1.min(pb.1).min(pc.1).floor().max(0.0) as usize;
                            let maxy = (pa.1.max(pb.1).max(pc.1).ceil() as usize).min(h - 1);
                            let area = (pb.0 - pa.0) * (pc.1 - pa.1) - (pb.1 - pa.1) * (pc.0 - pa.0);
                            if area.abs() < 1e-9 {
                                continue;
                            }
                            for y in miny..=maxy {
                                for x in minx..=maxx {
                                    let (fx, fy) = (x as f32 + 0.5, y as f32 + 0.5);
                                    let w0 = ((pb.0 - fx) * (pc.1 - fy) - (pb.1 - fy) * (pc.0 - fx)) / area;
                                    let w1 = ((pc.0 - fx) * (pa.1 - fy) - (pc.1 - fy) * (pa.0 - fx)) / area;
                                    let w2 = 1.0 - w0 - w1;
                                    if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                                        continue;
                                    }
                                    let z = w0 * pa.2 + w1 * pb.2 + w2 * pc.2;
                                    if z < zbuf[y * w + x] {
                                        zbuf[y * w + x] = z;
                                        let c = palette[k % palette.len()];
                                        col[y * w + x] = c.map(|v| (v as f32 * shade) as u8);
                                    }
                                }
                            }
                        }
                    }
                    let ox = (si * views.len() + vi) * w;
                    for y in 0..h {
                        for x in 0..w {
                            // Unit-sphere outline for reference.
                            let (dx, dy) = (x as f32 - 0.5 * w as f32, y as f32 - 0.5 * h as f32);
                            let r = (dx * dx + dy * dy).sqrt() / (0.5 * zoom * w as f32);
                            let c = if zbuf[y * w + x].is_infinite() && (r - 1.0).abs() < 0.006 {
                                [0, 0, 0]
                            } else {
                                col[y * w + x]
                            };
                            img.put_pixel((ox + x) as u32, (row * h + y) as u32, image::Rgb(c));
                        }
                    }
                }
            }
        }
        img.save(path).unwrap();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::Category;

    #[test]
    fn templates_convex_hull_drops_inner_and_collinear_points() {
        let pts = [
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(0.5, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
            Vec2::new(0.5, 0.5),
        ];
        let h = convex_hull(&pts);
        assert_eq!(h.len(), 4);
        assert!(Primitive::Prism { polygon: h, half_height: 0.1 }.validate().is_ok());
    }

    #[test]
    fn templates_enclosing_centre_of_symmetric_points() {
        let pts: Vec<Vec3> = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z, Vec3::splat(0.1)]
            .iter()
            .map(|p| *p + Vec3::new(0.3, -0.2, 0.5))
            .collect();
        let c = enclosing_centre(&pts, false);
        assert!((c - Vec3::new(0.3, -0.2, 0.5)).length() < 1e-3, "{c}");
    }

    #[test]
    #[ignore = "slow: swept radius over 3000 instances per category"]
    fn templates_radius_tails() {
        for cat in Category::ALL {
            let r: Vec<f32> = (0..3000)
                .map(|s| cat.instance(s).unwrap().info.params["swept_radius_m"].as_f64().unwrap() as f32)
                .collect();
            let lo = r.iter().cloned().fold(f32::INFINITY, f32::min);
            let hi = r.iter().cloned().fold(0.0, f32::max);
            println!(
                "{cat}: {lo:.4} .. {hi:.4} m = {:.3} .. {:.3} x SCALE {}",
                lo / cat.scale(),
                hi / cat.scale(),
                cat.scale()
            );
        }
    }
}

#[cfg(test)]
mod crevice_probe {
    use super::harness;
    use crate::templates::Category;
    #[test]
    #[ignore = "diagnostic"]
    fn templates_crevice_probe() {
        for cat in Category::ALL {
            if std::env::var("CAT").is_ok_and(|c| c != cat.name()) {
                continue;
            }
            let b: harness::Build = match cat {
                Category::Laptop => crate::templates::laptop::build,
                Category::Eyeglasses => crate::templates::eyeglasses::build,
                Category::Dishwasher => crate::templates::dishwasher::build,
                Category::Scissors => crate::templates::scissors::build,
                Category::Drawer => crate::templates::drawer::build,
                Category::Box => crate::templates::box_lid::build,
                Category::Stapler => crate::templates::stapler::build,
                Category::Cutter => crate::templates::cutter::build,
            };
            let w = harness::crevices(b, 6, 20000, std::env::var("VERBOSE").is_ok());
            println!("== {cat}: worst failure fraction {w}");
        }
    }
}
