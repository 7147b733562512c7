//! The continuous 6D rotation representation (Zhou et al. 2019; GenPose): the first two columns of
//! R, decoded by Gram–Schmidt.

use glam::{Mat3, Vec3};

/// Encodes a rotation as its first two columns `[a1; a2]`.
pub fn encode(rot: &Mat3) -> [f32; 6] {
    let (a, b) = (rot.x_axis, rot.y_axis);
    [a.x, a.y, a.z, b.x, b.y, b.z]
}

/// Decodes any 6-vector into a rotation by Gram–Schmidt; `None` when the two columns are
/// (numerically) parallel or not finite.
pub fn decode(v: &[f32; 6]) -> Option<Mat3> {
    let a1 = Vec3::new(v[0], v[1], v[2]);
    let a2 = Vec3::new(v[3], v[4], v[5]);
    let b1 = a1.try_normalize()?;
    let b2 = (a2 - b1 * b1.dot(a2)).try_normalize()?;
    Some(Mat3::from_cols(b1, b2, b1.cross(b2)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_identity_on_rotations() {
        for (i, axis) in [Vec3::X, Vec3::new(1.0, 2.0, 3.0), Vec3::new(-0.3, 0.1, -0.9)].iter().enumerate() {
            let r = Mat3::from_axis_angle(axis.normalize(), 0.4 + i as f32);
            let back = decode(&encode(&r)).unwrap();
            assert!((back - r).abs_diff_eq(Mat3::ZERO, 1e-5));
        }
    }

    #[test]
    fn decode_orthonormalises_noisy_input() {
        let r = decode(&[2.0, 0.1, 0.0, 0.3, 0.5, 0.0]).unwrap();
        assert!((r.transpose() * r).abs_diff_eq(Mat3::IDENTITY, 1e-5));
        assert!((r.determinant() - 1.0).abs() < 1e-5);
        assert!(r.x_axis.abs_diff_eq(Vec3::new(2.0, 0.1, 0.0).normalize(), 1e-6));
    }

    #[test]
    fn degenerate_input_is_refused() {
        assert!(decode(&[1.0, 0.0, 0.0, 2.0, 0.0, 0.0]).is_none());
        assert!(decode(&[f32::NAN, 0.0, 0.0, 0.0, 1.0, 0.0]).is_none());
    }
}
