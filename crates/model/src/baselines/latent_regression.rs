//! The latent module's direct-regression baseline: the same Gamma, its tokens max-pooled, an MLP
//! to the standardised Z0 in one shot, trained with a squared error.

use crate::latent::config::LatentModelConfig;
use crate::latent::data::LatentBatch;
use crate::latent::loss::{LatentTerms, mse};
use crate::nn::mlp::Mlp;
use crate::nn::pointnet2::PointNet2;
use burn::prelude::*;
use kinediff_geom::Vec3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The one-shot baseline.
#[derive(Module, Debug)]
pub struct LatentRegressionNet {
    gamma: PointNet2,
    head: Mlp,
}

impl LatentRegressionNet {
    /// A freshly initialised baseline for latents of `latent_dim`.
    pub fn new(cfg: &LatentModelConfig, latent_dim: usize, seed: u64, device: &Device) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let gamma = PointNet2::new(&cfg.sa, &mut rng, device);
        let c = gamma.out_dim();
        let w = cfg.denoiser.width;
        let head = Mlp::new(&[c, w, w, latent_dim], &mut rng, device);
        Self { gamma, head }
    }

    /// Standardised Z0 of canonicalised clouds, `[B, D]`.
    ///
    /// # Shapes
    ///
    /// - clouds: `batch` clouds of `n_points` each (normalised canonical frame)
    /// - output: `[batch, latent_dim]`
    pub fn forward(&self, clouds: &[Vec<Vec3>], device: &Device) -> Tensor<2> {
        let tokens = self.gamma.forward(clouds, device);
        let [b, _, c] = tokens.dims();
        self.head.forward(tokens.max_dim(1).reshape([b, c]))
    }
}

/// Squared error of the baseline's one-shot estimate.
pub fn regression_loss(net: &LatentRegressionNet, b: &LatentBatch, d: usize, device: &Device) -> (Tensor<1>, LatentTerms) {
    mse(net.forward(&b.clouds, device), b, d, device)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::run_config::RunConfig;
    use rand::Rng;
    use std::path::Path;

    #[test]
    fn latent_regression_gives_one_latent_per_cloud() {
        let device = Device::flex();
        let run = RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
        let net = LatentRegressionNet::new(&run.latent.unwrap().model, 16, 1, &device);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let clouds: Vec<Vec<Vec3>> = (0..2)
            .map(|_| {
                (0..40)
                    .map(|_| {
                        Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
                    })
                    .collect()
            })
            .collect();
        let z0 = net.forward(&clouds, &device);
        assert_eq!(z0.dims(), [2, 16]);
        let v: Vec<f32> = z0.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
