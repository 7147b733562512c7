//! The latent module's networks: Gamma + the Z0-predicting denoiser (the paper's), and the
//! direct-regression baseline (the same Gamma, max-pooled tokens, an MLP to Z0 in one shot).

use crate::latent::config::LatentModelConfig;
use crate::latent::denoiser::LatentDenoiser;
use crate::nn::mlp::Mlp;
use crate::nn::pointnet2::PointNet2;
use burn::prelude::*;
use kinediff_geom::Vec3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Gamma and the denoiser.
#[derive(Module, Debug)]
pub struct LatentDiffusionNet {
    gamma: PointNet2,
    denoiser: LatentDenoiser,
}

impl LatentDiffusionNet {
    /// A freshly initialised network for latents of `latent_dim`.
    pub fn new(cfg: &LatentModelConfig, latent_dim: usize, seed: u64, device: &Device) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let gamma = PointNet2::new(&cfg.sa, &mut rng, device);
        let denoiser = LatentDenoiser::new(&cfg.denoiser, latent_dim, gamma.out_dim(), &mut rng, device);
        Self { gamma, denoiser }
    }

    /// Gamma's tokens of canonicalised clouds (computed once per view).
    pub fn tokens(&self, clouds: &[Vec<Vec3>], device: &Device) -> Tensor<3> {
        self.gamma.forward(clouds, device)
    }

    /// Standardised Z0 predicted from `z_t [B, D]` at timesteps `t`, for `tokens [B, M, C]`.
    pub fn denoise(&self, z_t: Tensor<2>, t: &[usize], tokens: Tensor<3>) -> Tensor<2> {
        self.denoiser.forward(z_t, t, tokens)
    }
}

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
