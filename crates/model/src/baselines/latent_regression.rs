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
