//! The object's size and proportions taken out of the shape (docs/ka-vae.md "Networks").
//!
//! Each instance's rest-pose bounding box (every part in its own rest frame) gives a centre `c`
//! and half extents `h`. With `model.size_normalised`, Omega decodes every part at
//! `rho (x_rest - c) / h` instead of `x_rest` and multiplies the decoded SDF by `geomean(h) / rho`:
//! every box is then the same cube of half side `rho` to the MLP, so boxes of new sizes and
//! proportions need no extrapolation (the box's held-out failure), and the SDF keeps its metric
//! scale (exact under uniform scaling). `c` and `ln h` come from Z through a head of their own;
//! training decodes with the true box and supervises the head beside it.

use burn::prelude::*;
use glam::Vec3;

/// Each `ln h` is clamped to within this of their mean: no axis is stretched or squeezed more
/// than 4.5 times against the box's mean half extent.
pub const MAX_LOG_ASPECT: f32 = 1.5;

/// The half side of the cube every box becomes (normalised units; about a training box's own, so
/// that the Fourier features see the frequencies they were chosen for).
pub const CUBE_HALF_SIDE: f32 = 0.25;

/// Half extents below this (normalised units) count as this, so a flat part keeps a finite aspect.
const MIN_HALF_EXTENT: f32 = 1e-3;

/// The rest-frame boxes of a batch: `[B, 6]`, `(c_x, c_y, c_z, ln h_x, ln h_y, ln h_z)`.
#[derive(Clone, Debug)]
pub struct SizeFrame {
    /// Rest-frame box centres and log half extents, `[B, 6]`.
    pub packed: Tensor<2>,
}

impl SizeFrame {
    /// Rest-frame points of every part, `[B, P, Q, 3]` -> the same in the cube's frame.
    ///
    /// # Shapes
    ///
    /// - x: `[batch, parts, n_queries, 3]`
    /// - output: `[batch, parts, n_queries, 3]`
    pub fn normalise(&self, x: Tensor<4>) -> Tensor<4> {
        let [b, p, q, _] = x.dims();
        let centre = self.packed.clone().narrow(1, 0, 3).reshape([b, 1, 1, 3]).expand([b, p, q, 3]);
        let inv_h =
            self.log_half_extents().neg().exp().mul_scalar(CUBE_HALF_SIDE).reshape([b, 1, 1, 3]).expand([b, p, q, 3]);
        (x - centre) * inv_h
    }

    /// What a distance in the cube's frame is in the object's: `geomean(h) / rho`, `[B, 1, 1]`.
    ///
    /// # Shapes
    ///
    /// - output: `[batch, 1, 1]`
    pub fn sdf_scale(&self) -> Tensor<3> {
        let [b, _] = self.packed.dims();
        self.log_half_extents().mean_dim(1).exp().div_scalar(CUBE_HALF_SIDE).reshape([b, 1, 1])
    }

    /// `ln h`, `[B, 3]`, kept finite (within [-8, 2]: from 0.3 mm to 7 unit spheres).
    fn log_half_extents(&self) -> Tensor<2> {
        self.packed.clone().narrow(1, 3, 3).clamp(-8.0, 2.0)
    }
}

/// The centre and log half extents of the bounding box of `points` (rest frames, normalised
/// units), each `ln h` within [`MAX_LOG_ASPECT`] of their mean; `None` for no point.
pub fn rest_box(points: &[Vec3]) -> Option<[f32; 6]> {
    let first = *points.first()?;
    let (lo, hi) = points.iter().fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let c = (lo + hi) * 0.5;
    let ln_h = ((hi - lo) * 0.5).max(Vec3::splat(MIN_HALF_EXTENT)).to_array().map(f32::ln);
    let mean = ln_h.iter().sum::<f32>() / 3.0;
    let ln_h = ln_h.map(|v| mean + (v - mean).clamp(-MAX_LOG_ASPECT, MAX_LOG_ASPECT));
    Some([c.x, c.y, c.z, ln_h[0], ln_h[1], ln_h[2]])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rest_box_gives_the_centre_and_half_extents() {
        // A box 0.8 x 0.2 x 0.4 centred at (0.1, 0, -0.2).
        let c = Vec3::new(0.1, 0.0, -0.2);
        let h = Vec3::new(0.4, 0.1, 0.2);
        let corners: Vec<Vec3> = (0..8)
            .map(|i| c + h * Vec3::new([-1.0, 1.0][i & 1], [-1.0, 1.0][(i >> 1) & 1], [-1.0, 1.0][i >> 2]))
            .collect();
        let b = rest_box(&corners).unwrap();
        assert!((Vec3::new(b[0], b[1], b[2]) - c).length() < 1e-6);
        let got = Vec3::new(b[3], b[4], b[5]).to_array().map(f32::exp);
        assert!((Vec3::from_array(got) - h).length() < 1e-5, "{got:?}");
        assert!(rest_box(&[]).is_none());
        // A flat plate: the clamp keeps every half extent within 4.5x of their geometric mean.
        let flat = rest_box(&[Vec3::new(-0.5, 0.0, -0.5), Vec3::new(0.5, 0.0, 0.5)]).unwrap();
        let mean = (2.0 * 0.5f32.ln() + MIN_HALF_EXTENT.ln()) / 3.0;
        assert!(flat[3..].iter().all(|v| (v - mean).abs() <= MAX_LOG_ASPECT + 1e-5), "{flat:?}");
        assert!((flat[4] - (mean - MAX_LOG_ASPECT)).abs() < 1e-5, "{flat:?}");
    }

    #[test]
    fn normalise_maps_a_box_onto_the_cube_and_the_sdf_back_to_its_scale() {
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
        let got: Vec<f32> = out.try_into_vec_as().unwrap();
        assert!(got.iter().all(|x| (x.abs() - CUBE_HALF_SIDE).abs() < 1e-5), "every corner at +-rho: {got:?}");
        let scale = frame.sdf_scale();
        assert_eq!(scale.dims(), [b, 1, 1]);
        let want = (h.x * h.y * h.z).cbrt() / CUBE_HALF_SIDE;
        assert!(scale.try_into_vec_as::<f32>().unwrap().iter().all(|v| (v - want).abs() < 1e-5));
    }
}
