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
    ///
    /// # Shapes
    ///
    /// - clouds: `batch` clouds of `n_points` each (normalised canonical frame)
    /// - output: `[batch, n_tokens, token_dim]` (Gamma's last layer: its centres and last width)
    pub fn tokens(&self, clouds: &[Vec<Vec3>], device: &Device) -> Tensor<3> {
        self.gamma.forward(clouds, device)
    }

    /// Standardised Z0 predicted from `z_t [B, D]` at timesteps `t`, for `tokens [B, M, C]`.
    ///
    /// # Shapes
    ///
    /// - z_t: `[batch, latent_dim]`
    /// - t: `batch` timesteps
    /// - tokens: `[batch, n_tokens, token_dim]`
    /// - output: `[batch, latent_dim]`
    pub fn denoise(&self, z_t: Tensor<2>, t: &[usize], tokens: Tensor<3>) -> Tensor<2> {
        self.denoiser.forward(z_t, t, tokens)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::run_config::RunConfig;
    use rand::Rng;
    use std::path::Path;

    #[test]
    fn latent_net_tokens_and_denoised_latents_have_the_configured_shape() {
        let device = Device::flex();
        let run = RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
        let cfg = run.latent.unwrap().model;
        let (b, d) = (2, 16);
        let net = LatentDiffusionNet::new(&cfg, d, 1, &device);
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        let clouds: Vec<Vec<Vec3>> = (0..b)
            .map(|_| {
                (0..40)
                    .map(|_| {
                        Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
                    })
                    .collect()
            })
            .collect();
        let tokens = net.tokens(&clouds, &device);
        let last = cfg.sa.last().unwrap();
        assert_eq!(tokens.dims(), [b, last.centres, *last.widths.last().unwrap()]);
        let z0 = net.denoise(Tensor::<2>::zeros([b, d], &device), &[1, 10], tokens);
        assert_eq!(z0.dims(), [b, d]);
        let v: Vec<f32> = z0.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
