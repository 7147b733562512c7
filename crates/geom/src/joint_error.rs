//! Joint errors of A-NCSH (docs/design.md "Metrics"): axis angle `min(a, 180 - a)` and the distance
//! between two axis lines.

use glam::Vec3;

/// Angle in degrees between two axis directions, ignoring their sense: `min(a, 180 - a)`.
pub fn axis_angle_error_deg(a: Vec3, b: Vec3) -> f32 {
    let (a, b) = (a.normalize_or_zero(), b.normalize_or_zero());
    let c = a.dot(b).abs().clamp(0.0, 1.0);
    c.acos().to_degrees()
}

/// Angle in degrees between two axis directions with their sense (0 to 180): the KA-VAE places
/// a part by turning it about its axis, so a flipped axis turns it the wrong way.
pub fn direction_angle_error_deg(a: Vec3, b: Vec3) -> f32 {
    let (a, b) = (a.normalize_or_zero(), b.normalize_or_zero());
    a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
}

/// Shortest distance between the lines `p1 + s d1` and `p2 + t d2` (parallel lines: the
/// distance of `p2` from the first line).
pub fn line_distance(p1: Vec3, d1: Vec3, p2: Vec3, d2: Vec3) -> f32 {
    let (d1, d2) = (d1.normalize_or_zero(), d2.normalize_or_zero());
    let w = p2 - p1;
    let n = d1.cross(d2);
    if n.length() < 1e-6 { (w - d1 * w.dot(d1)).length() } else { w.dot(n).abs() / n.length() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_angle_ignores_the_sense_and_line_distance_matches_closed_forms() {
        assert!(axis_angle_error_deg(Vec3::X, -Vec3::X) < 1e-3);
        assert!((axis_angle_error_deg(Vec3::X, Vec3::new(1.0, 1.0, 0.0)) - 45.0).abs() < 1e-3);
        // Skew lines: x axis and the line through (0, 0, 2) along y are 2 apart.
        assert!((line_distance(Vec3::ZERO, Vec3::X, Vec3::new(5.0, 1.0, 2.0), Vec3::Y) - 2.0).abs() < 1e-5);
        // Parallel lines 3 apart; a shift along the axis changes nothing.
        assert!((line_distance(Vec3::ZERO, Vec3::Z, Vec3::new(3.0, 0.0, 7.0), -Vec3::Z) - 3.0).abs() < 1e-5);
        assert!(line_distance(Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 4.0, 0.0), Vec3::Y) < 1e-6);
    }

    #[test]
    fn direction_angle_counts_a_flipped_axis_as_180() {
        assert!((direction_angle_error_deg(Vec3::Y, -Vec3::Y) - 180.0).abs() < 1e-3);
        assert!(direction_angle_error_deg(Vec3::Y, 2.0 * Vec3::Y) < 1e-3);
        assert!((direction_angle_error_deg(Vec3::X, Vec3::new(-1.0, 1.0, 0.0)) - 135.0).abs() < 1e-3);
    }
}
