//! Rigid transforms in SE(3): `p' = R p + t`.

use glam::{Mat3, Mat4, Vec3};
use serde::{Deserialize, Serialize};

/// A rigid transform: rotation `rot` then translation `trans` (`p' = rot * p + trans`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Rotation matrix (orthonormal, det +1).
    pub rot: Mat3,
    /// Translation in metres.
    pub trans: Vec3,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Pose {
    /// The identity transform.
    pub const IDENTITY: Pose = Pose { rot: Mat3::IDENTITY, trans: Vec3::ZERO };

    /// A transform from a rotation and a translation.
    pub fn new(rot: Mat3, trans: Vec3) -> Self {
        Self { rot, trans }
    }

    /// A pure translation.
    pub fn from_translation(trans: Vec3) -> Self {
        Self { rot: Mat3::IDENTITY, trans }
    }

    /// A pure rotation.
    pub fn from_rotation(rot: Mat3) -> Self {
        Self { rot, trans: Vec3::ZERO }
    }

    /// Rotation by `angle` radians about the line through `point` with unit direction `axis`.
    pub fn rotation_about_line(point: Vec3, axis: Vec3, angle: f32) -> Self {
        let rot = Mat3::from_axis_angle(axis.normalize(), angle);
        Self { rot, trans: point - rot * point }
    }

    /// Applies the transform to a point.
    #[inline]
    pub fn apply(&self, p: Vec3) -> Vec3 {
        self.rot * p + self.trans
    }

    /// Applies only the rotation (for directions and normals).
    #[inline]
    pub fn apply_vector(&self, v: Vec3) -> Vec3 {
        self.rot * v
    }

    /// The inverse transform.
    pub fn inverse(&self) -> Self {
        let rt = self.rot.transpose();
        Self { rot: rt, trans: -(rt * self.trans) }
    }

    /// Composition `self * other`: apply `other` first, then `self`.
    pub fn compose(&self, other: &Pose) -> Self {
        Self { rot: self.rot * other.rot, trans: self.rot * other.trans + self.trans }
    }

    /// The 4x4 homogeneous matrix.
    pub fn to_mat4(&self) -> Mat4 {
        Mat4::from_cols(
            self.rot.x_axis.extend(0.0),
            self.rot.y_axis.extend(0.0),
            self.rot.z_axis.extend(0.0),
            self.trans.extend(1.0),
        )
    }

    /// Geodesic angle (radians) between the rotations of two poses.
    pub fn rotation_angle_to(&self, other: &Pose) -> f32 {
        geodesic_angle(&self.rot, &other.rot)
    }
}

impl std::ops::Mul for Pose {
    type Output = Pose;
    fn mul(self, rhs: Pose) -> Pose {
        self.compose(&rhs)
    }
}

/// Geodesic angle (radians) of `a b^T`, in [0, pi].
pub fn geodesic_angle(a: &Mat3, b: &Mat3) -> f32 {
    let m = *a * b.transpose();
    let tr = m.x_axis.x + m.y_axis.y + m.z_axis.z;
    ((tr - 1.0) * 0.5).clamp(-1.0, 1.0).acos()
}

/// The skew-symmetric matrix `[v]_x` with `[v]_x w = v x w`.
pub fn skew(v: Vec3) -> Mat3 {
    Mat3::from_cols(Vec3::new(0.0, v.z, -v.y), Vec3::new(-v.z, 0.0, v.x), Vec3::new(v.y, -v.x, 0.0))
}

/// Rodrigues' formula `I cos(theta) + (1 - cos(theta)) d d^T + sin(theta) [d]_x`, as in the paper.
pub fn rodrigues(axis: Vec3, theta: f32) -> Mat3 {
    let d = axis.normalize();
    let (s, c) = theta.sin_cos();
    let ddt = Mat3::from_cols(d * d.x, d * d.y, d * d.z);
    Mat3::IDENTITY * c + ddt * (1.0 - c) + skew(d) * s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_and_compose_round_trip() {
        let a = Pose::rotation_about_line(Vec3::new(0.1, -0.2, 0.3), Vec3::new(1.0, 2.0, -0.5), 0.7);
        let b = Pose::new(Mat3::from_rotation_y(-1.1), Vec3::new(0.5, 0.0, 2.0));
        let p = Vec3::new(0.3, 0.4, -0.9);
        let ab = a * b;
        assert!((ab.apply(p) - a.apply(b.apply(p))).length() < 1e-5);
        assert!((ab.inverse().apply(ab.apply(p)) - p).length() < 1e-5);
        assert!(a.rotation_angle_to(&a) < 1e-3);
    }

    #[test]
    fn rodrigues_matches_axis_angle() {
        let axis = Vec3::new(0.3, -0.5, 0.8).normalize();
        for theta in [-2.0f32, -0.3, 0.0, 0.9, 3.0] {
            let r = rodrigues(axis, theta);
            let g = Mat3::from_axis_angle(axis, theta);
            assert!((r - g).abs_diff_eq(Mat3::ZERO, 1e-5), "theta {theta}");
            let ang = geodesic_angle(&r, &Mat3::IDENTITY);
            assert!((ang - theta.abs()).abs() < 1e-3, "angle {ang} vs {theta}");
        }
    }
}
