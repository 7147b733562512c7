//! Pinhole depth camera (OpenCV frame: x right, y down, z forward) and tabletop viewpoints.

use glam::{Mat3, Vec3};
use kinediff_geom::Pose;
use rand::Rng;
use serde::{Deserialize, Serialize};

/// Pinhole intrinsics; pixel `(u, v)` integer coordinates are pixel centres (OpenCV).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Intrinsics {
    /// Focal length in pixels along x.
    pub fx: f32,
    /// Focal length in pixels along y.
    pub fy: f32,
    /// Principal point x in pixels.
    pub cx: f32,
    /// Principal point y in pixels.
    pub cy: f32,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

impl Default for Intrinsics {
    /// A tabletop RGB-D sensor: 640x480, fx = fy = 615 px, principal point at the centre.
    fn default() -> Self {
        Self { fx: 615.0, fy: 615.0, cx: 319.5, cy: 239.5, width: 640, height: 480 }
    }
}

impl Intrinsics {
    /// Pixel coordinates of a camera-frame point in front of the camera.
    #[inline]
    pub fn project(&self, p: Vec3) -> Option<(f32, f32)> {
        (p.z > 1e-6).then(|| (self.fx * p.x / p.z + self.cx, self.fy * p.y / p.z + self.cy))
    }

    /// The camera-frame point at pixel `(u, v)` and depth `z`.
    #[inline]
    pub fn backproject(&self, u: f32, v: f32, z: f32) -> Vec3 {
        Vec3::new((u - self.cx) * z / self.fx, (v - self.cy) * z / self.fy, z)
    }

    /// Half of the smaller field of view (radians).
    pub fn half_fov_min(&self) -> f32 {
        let hx = (self.width as f32 * 0.5 / self.fx).atan();
        let hy = (self.height as f32 * 0.5 / self.fy).atan();
        hx.min(hy)
    }

    /// Checks the numbers are usable.
    pub fn validate(&self) -> crate::Result<()> {
        let ok = self.fx > 0.0
            && self.fy > 0.0
            && self.cx.is_finite()
            && self.cy.is_finite()
            && self.width > 0
            && self.height > 0
            && self.width <= MAX_IMAGE_SIDE
            && self.height <= MAX_IMAGE_SIDE;
        if ok { Ok(()) } else { Err(crate::DataError::Invalid(format!("unusable camera intrinsics {self:?}"))) }
    }
}

/// Largest image side of a camera, in pixels (a bound for every image allocated from one).
pub const MAX_IMAGE_SIDE: u32 = 16_384;

/// How viewpoints are drawn around an object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewpointConfig {
    /// Elevation above the object's horizontal plane, degrees (`None`: the category's range).
    pub elevation_deg: Option<[f32; 2]>,
    /// Camera distance limits, metres.
    pub distance_m: [f32; 2],
    /// Fraction of the smaller half field of view the object's bounding sphere spans.
    pub fill: [f32; 2],
    /// Largest in-plane roll, degrees.
    pub max_roll_deg: f32,
    /// Look-at jitter as a fraction of the object radius.
    pub target_jitter: f32,
}

impl Default for ViewpointConfig {
    fn default() -> Self {
        Self { elevation_deg: None, distance_m: [0.4, 2.5], fill: [0.45, 0.85], max_roll_deg: 3.0, target_jitter: 0.1 }
    }
}

/// A drawn viewpoint: the object base pose in the camera and where the camera stood.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Viewpoint {
    /// Canonical -> camera (`p_cam = R p_can + t`).
    pub base_pose: Pose,
    /// Azimuth about canonical +y, degrees (0 = in front, +z).
    pub azimuth_deg: f32,
    /// Elevation, degrees.
    pub elevation_deg: f32,
    /// Camera-to-target distance, metres.
    pub distance_m: f32,
}

/// The half-space an object is usually seen from: azimuth about canonical +y (0 = front) and
/// elevation above the horizontal, degrees.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewRange {
    /// Azimuth range.
    pub azimuth_deg: [f32; 2],
    /// Elevation range.
    pub elevation_deg: [f32; 2],
}

/// Draws a tabletop viewpoint looking at a sphere (`centre`, `radius`) in canonical coordinates.
pub fn sample_viewpoint(
    cfg: &ViewpointConfig,
    range: ViewRange,
    centre: Vec3,
    radius: f32,
    intr: &Intrinsics,
    rng: &mut impl Rng,
) -> Viewpoint {
    let az = rng.random_range(range.azimuth_deg[0]..=range.azimuth_deg[1]);
    let [e0, e1] = cfg.elevation_deg.unwrap_or(range.elevation_deg);
    let el = rng.random_range(e0..=e1);
    let fill = rng.random_range(cfg.fill[0]..=cfg.fill[1]);
    let dist = (radius / (fill * intr.half_fov_min()).tan()).clamp(cfg.distance_m[0], cfg.distance_m[1]);
    let jitter = Vec3::new(rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0))
        * (cfg.target_jitter * radius);
    let roll = rng.random_range(-cfg.max_roll_deg..=cfg.max_roll_deg).to_radians();
    let (a, e) = (az.to_radians(), el.to_radians());
    let target = centre + jitter;
    let eye = target + dist * Vec3::new(e.cos() * a.sin(), e.sin(), e.cos() * a.cos());
    Viewpoint { base_pose: look_at(eye, target, Vec3::Y, roll), azimuth_deg: az, elevation_deg: el, distance_m: dist }
}

/// The canonical -> camera transform of an OpenCV camera at `eye` looking at `target`.
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3, roll: f32) -> Pose {
    let forward = (target - eye).normalize();
    let right = forward.cross(up).try_normalize().unwrap_or(Vec3::X);
    let down = forward.cross(right);
    let cam_to_world = Mat3::from_cols(right, down, forward) * Mat3::from_rotation_z(roll);
    let rot = cam_to_world.transpose();
    Pose::new(rot, -(rot * eye))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projection_round_trips() {
        let k = Intrinsics::default();
        let p = Vec3::new(0.1, -0.05, 0.8);
        let (u, v) = k.project(p).unwrap();
        assert!((k.backproject(u, v, p.z) - p).length() < 1e-6);
        assert_eq!(k.project(Vec3::new(0.0, 0.0, 1.0)), Some((319.5, 239.5)));
    }

    #[test]
    fn look_at_puts_target_on_the_optical_axis_with_up_on_top() {
        let pose = look_at(Vec3::new(0.0, 0.5, 1.0), Vec3::ZERO, Vec3::Y, 0.0);
        let t = pose.apply(Vec3::ZERO);
        assert!(t.x.abs() < 1e-6 && t.y.abs() < 1e-6 && t.z > 0.0);
        // A point above the target appears higher in the image (smaller v, y is down).
        assert!(pose.apply(Vec3::new(0.0, 0.1, 0.0)).y < 0.0);
        // The object's +x appears on the right when seen from the front.
        assert!(pose.apply(Vec3::new(0.1, 0.0, 0.0)).x > 0.0);
        assert!((pose.rot.determinant() - 1.0).abs() < 1e-5);
    }
}
