//! A Kinect-like depth noise model (Nguyen et al. 2012): axial Gaussian noise growing with depth,
//! dropout at depth edges and at random, and quantisation.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// Parameters of the depth noise model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorNoise {
    /// Axial sigma(z) = a + b (z - z0)^2, metres: `[a, b, z0]`.
    pub axial_sigma: [f32; 3],
    /// Probability of dropping a pixel next to a depth discontinuity.
    pub edge_dropout: f32,
    /// Depth jump (metres) between neighbours that counts as a discontinuity.
    pub edge_jump_m: f32,
    /// Probability of dropping any pixel.
    pub random_dropout: f32,
    /// Depth quantisation step, metres (0 = none).
    pub quantisation_m: f32,
}

impl Default for SensorNoise {
    fn default() -> Self {
        Self {
            axial_sigma: [0.0012, 0.0019, 0.4],
            edge_dropout: 0.5,
            edge_jump_m: 0.02,
            random_dropout: 0.002,
            quantisation_m: 0.001,
        }
    }
}

impl SensorNoise {
    /// Standard deviation of the axial noise at depth `z`.
    pub fn sigma(&self, z: f32) -> f32 {
        let [a, b, z0] = self.axial_sigma;
        a + b * (z - z0).powi(2)
    }

    /// Applies the model in place to a row-major depth image (0 = no measurement).
    pub fn apply(&self, depth: &mut [f32], width: u32, height: u32, rng: &mut impl Rng) {
        let (w, h) = (width as usize, height as usize);
        let clean = depth.to_vec();
        let is_edge = |i: usize| {
            let (x, y) = (i % w, i / w);
            let z = clean[i];
            let mut jump = false;
            for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    continue;
                }
                let n = clean[ny as usize * w + nx as usize];
                jump |= n == 0.0 || (n - z).abs() > self.edge_jump_m;
            }
            jump
        };
        for i in 0..depth.len() {
            let z = clean[i];
            if z <= 0.0 {
                continue;
            }
            // Draw the same random numbers for every valid pixel so that outputs stay aligned
            // whatever the dropout decisions are.
            let n: f32 = StandardNormal.sample(rng);
            let drop_r: f32 = rng.random();
            let drop_e: f32 = rng.random();
            if drop_r < self.random_dropout || (drop_e < self.edge_dropout && is_edge(i)) {
                depth[i] = 0.0;
                continue;
            }
            let mut d = z + n * self.sigma(z);
            if self.quantisation_m > 0.0 {
                d = (d / self.quantisation_m).round() * self.quantisation_m;
            }
            depth[i] = d.max(0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn noise_has_the_modelled_spread_and_quantisation() {
        let noise = SensorNoise { edge_dropout: 0.0, random_dropout: 0.0, quantisation_m: 0.0, ..Default::default() };
        let (w, h) = (100u32, 100u32);
        let mut d = vec![1.5f32; (w * h) as usize];
        noise.apply(&mut d, w, h, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
        let mean = d.iter().map(|x| *x as f64).sum::<f64>() / d.len() as f64;
        let sd = (d.iter().map(|x| (*x as f64 - mean).powi(2)).sum::<f64>() / d.len() as f64).sqrt();
        let expect = noise.sigma(1.5) as f64;
        assert!((sd / expect - 1.0).abs() < 0.05, "sd {sd} vs {expect}");
        let q = SensorNoise::default();
        let mut d = vec![0.8f32; (w * h) as usize];
        q.apply(&mut d, w, h, &mut rand_chacha::ChaCha8Rng::seed_from_u64(2));
        for z in d.iter().filter(|z| **z > 0.0) {
            assert!(((z / 0.001) - (z / 0.001).round()).abs() < 1e-2);
        }
    }

    #[test]
    fn edges_drop_out() {
        let noise = SensorNoise { edge_dropout: 1.0, random_dropout: 0.0, ..Default::default() };
        let (w, h) = (10u32, 10u32);
        let mut d: Vec<f32> = (0..100).map(|i| if i % 10 < 5 { 1.0 } else { 2.0 }).collect();
        noise.apply(&mut d, w, h, &mut rand_chacha::ChaCha8Rng::seed_from_u64(3));
        for y in 0..10 {
            assert_eq!(d[y * 10 + 4], 0.0);
            assert_eq!(d[y * 10 + 5], 0.0);
            assert!(d[y * 10 + 2] > 0.0);
        }
    }
}
