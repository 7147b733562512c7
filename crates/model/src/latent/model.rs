//! The latent module's network: Gamma (PointNet++) and the Z0-predicting denoiser. Its
//! direct-regression baseline is [`crate::baselines::latent_regression`].

use crate::latent::config::LatentModelConfig;
use crate::latent::denoiser::LatentDenoiser;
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
