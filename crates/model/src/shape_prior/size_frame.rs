//! The object's proportions taken out of the shape (docs/ka-vae.md "Size-normalised decoding").
//!
//! Each instance's rest-pose bounding box (every part in its own rest frame) gives a centre `c`
//! and half extents `h`; its aspect is `a = h / geomean(h)`, so that the box's volume is kept and
//! only its proportions are removed. With `model.size_normalised`, Omega decodes every part at
//! `(x_rest - c) / a` instead of `x_rest`: boxes of new proportions then map onto the ones seen in
//! training, where the plain decoder has to extrapolate (the box's held-out failure). `c` and
//! `ln a` come from Z through a head of their own; training decodes with the true box and
//! supervises the head beside it.

use burn::prelude::*;
use glam::Vec3;

/// `|ln a|` is clamped here: no axis is stretched or squeezed more than 4.5 times.
pub const MAX_LOG_ASPECT: f32 = 1.5;

/// Half extents below this (normalised units) count as this, so a flat part keeps a finite aspect.
const MIN_HALF_EXTENT: f32 = 1e-3;

/// The centres and log-aspects of a batch: `[B, 6]`, `(c_x, c_y, c_z, ln a_x, ln a_y, ln a_z)`.
#[derive(Clone, Debug)]
pub struct SizeFrame {
    /// Rest-frame box centres and log-aspects, `[B, 6]`.
    pub packed: Tensor<2>,
}

impl SizeFrame {
    /// Rest-frame points of every part, `[B, P, Q, 3]` -> the same in the aspect-free frame.
    ///
    /// # Shapes
    ///
    /// - x: `[batch, parts, n_queries, 3]`
    /// - output: `[batch, parts, n_queries, 3]`
    pub fn normalise(&self, x: Tensor<4>) -> Tensor<4> {
        let [b, p, q, _] = x.dims();
        let centre = self.packed.clone().narrow(1, 0, 3).reshape([b, 1, 1, 3]).expand([b, p, q, 3]);
        let inv_aspect = self
            .packed
            .clone()
            .narrow(1, 3, 3)
            .clamp(-MAX_LOG_ASPECT, MAX_LOG_ASPECT)
            .neg()
            .exp()
            .reshape([b, 1, 1, 3])
            .expand([b, p, q, 3]);
        (x - centre) * inv_aspect
    }
}

/// The centre and log-aspect of the bounding box of `points` (rest frames, normalised units);
/// `None` for no point.
pub fn rest_box(points: &[Vec3]) -> Option<[f32; 6]> {
    let first = *points.first()?;
    let (lo, hi) = points.iter().fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let c = (lo + hi) * 0.5;
    let ln_h = ((hi - lo) * 0.5).max(Vec3::splat(MIN_HALF_EXTENT)).to_array().map(f32::ln);
    let mean = ln_h.iter().sum::<f32>() / 3.0;
    let ln_a = ln_h.map(|v| (v - mean).clamp(-MAX_LOG_ASPECT, MAX_LOG_ASPECT));
    Some([c.x, c.y, c.z, ln_a[0], ln_a[1], ln_a[2]])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rest_box_keeps_the_volume_and_removes_the_proportions() {
        // A box 0.8 x 0.2 x 0.4 centred at (0.1, 0, -0.2).
        let c = Vec3::new(0.1, 0.0, -0.2);
        let h = Vec3::new(0.4, 0.1, 0.2);
        let corners: Vec<Vec3> = (0..8)
            .map(|i| c + h * Vec3::new([-1.0, 1.0][i & 1], [-1.0, 1.0][(i >> 1) & 1], [-1.0, 1.0][i >> 2]))
            .collect();
        let b = rest_box(&corners).unwrap();
        assert!((Vec3::new(b[0], b[1], b[2]) - c).length() < 1e-6);
        let a = Vec3::new(b[3], b[4], b[5]).to_array().map(f32::exp);
        assert!((a[0] * a[1] * a[2] - 1.0).abs() < 1e-5, "the aspect has unit geometric mean");
        assert!((a[0] / a[1] - 4.0).abs() < 1e-4 && (a[2] / a[1] - 2.0).abs() < 1e-4, "{a:?}");
        assert!(rest_box(&[]).is_none());
        // A flat plate: the clamp keeps the aspect finite.
        let flat = rest_box(&[Vec3::new(-0.5, 0.0, -0.5), Vec3::new(0.5, 0.0, 0.5)]).unwrap();
        assert!(flat[3..].iter().all(|v| v.is_finite() && v.abs() <= MAX_LOG_ASPECT));
    }

    #[test]
    fn normalise_maps_a_box_onto_the_cube_of_its_volume() {
        let device = Device::flex();
        let c = Vec3::new(0.1, 0.0, -0.2);
        let h = Vec3::new(0.4, 0.1, 0.2);
        let corners: Vec<Vec3> = (0..8)
            .map(|i| c + h * Vec3::new([-1.0, 1.0][i & 1], [-1.0, 1.0][(i >> 1) & 1], [-1.0, 1.0][i >> 2]))
            .collect();
        let packed = rest_box(&corners).unwrap();
        let (b, p, q) = (2, 3, 8);
        let frame =
            SizeFrame { packed: Tensor::from_data(TensorData::new([packed, packed].concat(), [b, 6]), &device) };
        let v: Vec<f32> = (0..b * p).flat_map(|_| corners.iter().flat_map(|x| x.to_array())).collect();
        let out = frame.normalise(Tensor::<4>::from_data(TensorData::new(v, [b, p, q, 3]), &device));
        assert_eq!(out.dims(), [b, p, q, 3]);
        let side = (h.x * h.y * h.z).cbrt();
        let got: Vec<f32> = out.try_into_vec_as().unwrap();
        assert!(got.iter().all(|x| (x.abs() - side).abs() < 1e-5), "every corner at +-{side}: {got:?}");
    }
}
