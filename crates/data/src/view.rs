//! The single view: a depth image of the posed object from a tabletop viewpoint, back-projected
//! to camera-frame points with part labels, the visible ratio, and the ground-truth base pose and
//! joint parameters in the camera frame.

use crate::camera::{Intrinsics, ViewRange, Viewpoint, ViewpointConfig, sample_viewpoint};
use crate::error::Result;
use crate::object::ObjectState;
use crate::render::{NO_PART, render_depth};
use crate::sensor_noise::SensorNoise;
use crate::surface::SurfaceSamples;
use glam::Vec3;
use kinediff_geom::{JointKind, Pose};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// How single views are made.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewConfig {
    /// Camera intrinsics.
    pub intrinsics: Intrinsics,
    /// Viewpoint distribution.
    pub viewpoint: ViewpointConfig,
    /// Sensor noise, or `None` for clean depth.
    pub noise: Option<SensorNoise>,
}

impl Default for ViewConfig {
    fn default() -> Self {
        Self { intrinsics: Intrinsics::default(), viewpoint: ViewpointConfig::default(), noise: None }
    }
}

/// One joint's ground truth expressed in the camera frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointInCamera {
    /// Joint name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Parent part index.
    pub parent: usize,
    /// Child part index.
    pub child: usize,
    /// Joint state (radians or metres).
    pub state: f32,
    /// Point on the axis, camera frame (metres).
    pub origin: Vec3,
    /// Unit axis, camera frame.
    pub axis: Vec3,
    /// Limits of the state.
    pub limits: [f32; 2],
}

/// A rendered single view with its ground truth.
#[derive(Clone, Debug)]
pub struct SingleView {
    /// Intrinsics used.
    pub intrinsics: Intrinsics,
    /// Where the camera stood; `viewpoint.base_pose` is the base part's pose (canonical -> camera).
    pub viewpoint: Viewpoint,
    /// Every part's pose in the camera (rest frame -> camera).
    pub part_poses: Vec<Pose>,
    /// Joints in the camera frame.
    pub joints: Vec<JointInCamera>,
    /// Row-major depth (metres, 0 = none), after sensor noise if any.
    pub depth: Vec<f32>,
    /// Row-major part label per pixel ([`NO_PART`] = background).
    pub label_image: Vec<u16>,
    /// Back-projected camera-frame points of valid pixels.
    pub points: Vec<Vec3>,
    /// Part label of each point.
    pub labels: Vec<u32>,
    /// Pixel `(u, v)` of each point.
    pub pixels: Vec<[u32; 2]>,
    /// Visible surface over total surface, measured on the clean render.
    pub visible_ratio: f32,
}

/// Renders one view of `state` from a random tabletop viewpoint.
pub fn render_view(
    state: &ObjectState<'_>,
    surface: &SurfaceSamples,
    range: ViewRange,
    cfg: &ViewConfig,
    rng: &mut impl Rng,
) -> Result<SingleView> {
    cfg.intrinsics.validate()?;
    let (centre, radius) = bounding_sphere(&surface.points);
    let viewpoint = sample_viewpoint(&cfg.viewpoint, range, centre, radius, &cfg.intrinsics, rng);
    render_from(state, surface, viewpoint, cfg, rng)
}

/// Renders `state` from a given viewpoint.
pub fn render_from(
    state: &ObjectState<'_>,
    surface: &SurfaceSamples,
    viewpoint: Viewpoint,
    cfg: &ViewConfig,
    rng: &mut impl Rng,
) -> Result<SingleView> {
    let base = viewpoint.base_pose;
    let intr = cfg.intrinsics;
    let cam_meshes: Vec<_> = state.part_meshes().iter().map(|m| m.transformed(&base)).collect();
    let render = render_depth(&cam_meshes, &intr);
    let visible_ratio = visible_fraction(surface, &base, &render.depth, &intr);
    let mut depth = render.depth;
    if let Some(noise) = &cfg.noise {
        noise.apply(&mut depth, intr.width, intr.height, rng);
    }
    let (mut points, mut labels, mut pixels) = (Vec::new(), Vec::new(), Vec::new());
    for v in 0..intr.height {
        for u in 0..intr.width {
            let i = (v * intr.width + u) as usize;
            if depth[i] > 0.0 && render.label[i] != NO_PART {
                points.push(intr.backproject(u as f32, v as f32, depth[i]));
                labels.push(render.label[i] as u32);
                pixels.push([u, v]);
            }
        }
    }
    let tree = state.object.tree();
    let part_poses = state.motions.iter().map(|m| base * *m).collect();
    let joints = tree
        .joints
        .iter()
        .zip(&state.q)
        .map(|(j, &q)| {
            let cam = j.expressed_in(&base);
            JointInCamera {
                name: j.name.clone(),
                kind: j.kind,
                parent: j.parent,
                child: j.child,
                state: q,
                origin: cam.origin,
                axis: cam.axis,
                limits: j.limits,
            }
        })
        .collect();
    Ok(SingleView {
        intrinsics: intr,
        viewpoint,
        part_poses,
        joints,
        depth,
        label_image: render.label,
        points,
        labels,
        pixels,
        visible_ratio,
    })
}

/// Fraction of surface samples whose projection is the first surface the camera sees.
fn visible_fraction(surface: &SurfaceSamples, base: &Pose, depth: &[f32], intr: &Intrinsics) -> f32 {
    if surface.points.is_empty() {
        return 0.0;
    }
    let mut visible = 0usize;
    for (p, n) in surface.points.iter().zip(&surface.normals) {
        let c = base.apply(*p);
        // A back-facing sample is hidden even when it lies within the depth tolerance.
        if base.apply_vector(*n).dot(c) >= 0.0 {
            continue;
        }
        let Some((u, v)) = intr.project(c) else { continue };
        let (u, v) = (u.round(), v.round());
        if u < 0.0 || v < 0.0 || u >= intr.width as f32 || v >= intr.height as f32 {
            continue;
        }
        let d = depth[(v as u32 * intr.width + u as u32) as usize];
        // Tolerance: a sample and the pixel centre may sit on a slanted face a pixel apart.
        if d > 0.0 && c.z <= d + 0.002 + 0.002 * c.z {
            visible += 1;
        }
    }
    visible as f32 / surface.points.len() as f32
}

/// Centre of the bounding box and the radius around it.
pub fn bounding_sphere(points: &[Vec3]) -> (Vec3, f32) {
    let Some(first) = points.first() else { return (Vec3::ZERO, 0.0) };
    let (lo, hi) = points.iter().fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let c = 0.5 * (lo + hi);
    (c, points.iter().map(|p| (*p - c).length()).fold(0.0, f32::max))
}
