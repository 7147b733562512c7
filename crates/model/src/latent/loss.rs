//! The latent module's training objective (paper Eq. 7): the Z0-predicting denoiser on DDPM
//! noised KA-VAE latents, `|| eps_theta(Z_t, t, Gamma(C)) - Z0 ||^2` with `t ~ U{1..T}`, on Z0
//! standardised by the training targets' statistics.

use crate::latent::data::LatentBatch;
use crate::latent::ddpm::Ddpm;
use crate::latent::model::LatentDiffusionNet;
use crate::training::train_loop::LossTerms;
use burn::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// Loss of one step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LatentTerms {
    /// Mean squared error of the standardised Z0.
    pub total: f32,
}

impl LossTerms for LatentTerms {
    fn total(&self) -> f32 {
        self.total
    }
    fn series() -> Vec<(&'static str, fn(&Self) -> f32)> {
        vec![("Z0 MSE", |t| t.total)]
    }
    fn message(&self) -> String {
        format!("loss {:.4}", self.total)
    }
}

/// Mean squared error of predicted standardised latents `[B, D]` against the batch's targets.
pub(crate) fn mse(pred: Tensor<2>, b: &LatentBatch, d: usize, device: &Device) -> (Tensor<1>, LatentTerms) {
    let n = b.clouds.len();
    let target = Tensor::<2>::from_data(TensorData::new(b.target.clone(), [n, d]), device);
    let loss = (pred - target).powi_scalar(2).mean();
    let v: Vec<f32> = loss.clone().detach().try_into_vec_as().unwrap_or_else(|_| vec![f32::NAN]);
    (loss, LatentTerms { total: v.first().copied().unwrap_or(f32::NAN) })
}

/// The paper's loss at uniformly drawn timesteps.
pub fn diffusion_loss(
    net: &LatentDiffusionNet,
    b: &LatentBatch,
    ddpm: &Ddpm,
    d: usize,
    seed: u64,
    device: &Device,
) -> (Tensor<1>, LatentTerms) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = b.clouds.len();
    let mut zt = Vec::with_capacity(n * d);
    let mut ts = Vec::with_capacity(n);
    for z0 in b.target.chunks_exact(d) {
        let t = rng.random_range(1..=ddpm.steps());
        let xi: Vec<f32> = (0..d).map(|_| rng.sample(StandardNormal)).collect();
        zt.extend(ddpm.noisy(z0, t, &xi));
        ts.push(t);
    }
    let zt = Tensor::<2>::from_data(TensorData::new(zt, [n, d]), device);
    let tokens = net.tokens(&b.clouds, device);
    mse(net.denoise(zt, &ts, tokens), b, d, device)
}
