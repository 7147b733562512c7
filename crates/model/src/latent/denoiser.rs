//! The latent module's denoiser `eps_theta(Z_t, t, Gamma(C))`, which predicts Z0 (paper, as
//! unCLIP): `Z_t` (plus a sinusoidal timestep embedding) is one query token; Gamma's
//! set-abstraction tokens are the keys and values of cross-attention layers, each followed by a
//! residual MLP block (post-norm, as the Transformer).

use crate::nn::mlp::{Mlp, seeded_linear};
use burn::nn::attention::{MhaInput, MultiHeadAttention, MultiHeadAttentionConfig};
use burn::nn::{LayerNorm, LayerNormConfig, Linear};
use burn::prelude::*;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Sizes of the denoiser.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DenoiserConfig {
    /// Width of the query token and the attention.
    pub width: usize,
    /// Attention heads (must divide `width`).
    pub heads: usize,
    /// Cross-attention + MLP blocks.
    pub blocks: usize,
    /// Sinusoidal timestep features (even).
    pub time_features: usize,
}

/// One cross-attention block with its residual MLP.
#[derive(Module, Debug)]
pub struct CrossBlock {
    attn: MultiHeadAttention,
    norm1: LayerNorm,
    ff: Mlp,
    norm2: LayerNorm,
}

impl CrossBlock {
    fn new(width: usize, heads: usize, rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let mut attn = MultiHeadAttentionConfig::new(width, heads).with_dropout(0.0).init(device);
        // Burn initialises from its own generator: the projections are redrawn from the run seed.
        attn.query = seeded_linear(width, width, true, rng, device);
        attn.key = seeded_linear(width, width, true, rng, device);
        attn.value = seeded_linear(width, width, true, rng, device);
        attn.output = seeded_linear(width, width, true, rng, device);
        Self {
            attn,
            norm1: LayerNormConfig::new(width).init(device),
            ff: Mlp::new(&[width, 2 * width, width], rng, device),
            norm2: LayerNormConfig::new(width).init(device),
        }
    }

    /// Cross-attention of the queries to `kv`, then the residual MLP.
    ///
    /// # Shapes
    ///
    /// - q: `[batch, n_queries, width]`
    /// - kv: `[batch, n_tokens, width]`
    /// - output: `[batch, n_queries, width]`
    fn forward(&self, q: Tensor<3>, kv: Tensor<3>) -> Tensor<3> {
        let a = self.attn.forward(MhaInput::new(q.clone(), kv.clone(), kv)).context;
        let q = self.norm1.forward(q + a);
        self.norm2.forward(q.clone() + self.ff.forward(q))
    }
}

/// The Z0-predicting denoiser.
#[derive(Module, Debug)]
pub struct LatentDenoiser {
    z_in: Linear,
    time: Mlp,
    token_in: Linear,
    blocks: Vec<CrossBlock>,
    out: Linear,
    #[module(skip)]
    time_features: usize,
    #[module(skip)]
    width: usize,
}

impl LatentDenoiser {
    /// A denoiser for latents of `latent_dim` reading tokens of `token_dim`.
    pub fn new(cfg: &DenoiserConfig, latent_dim: usize, token_dim: usize, rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let w = cfg.width;
        Self {
            z_in: seeded_linear(latent_dim, w, true, rng, device),
            time: Mlp::new(&[cfg.time_features, w, w], rng, device),
            token_in: seeded_linear(token_dim, w, true, rng, device),
            blocks: (0..cfg.blocks).map(|_| CrossBlock::new(w, cfg.heads, rng, device)).collect(),
            out: seeded_linear(w, latent_dim, true, rng, device),
            time_features: cfg.time_features,
            width: w,
        }
    }

    /// Sinusoidal features of integer timesteps (Vaswani et al.), `[B, time_features]`.
    ///
    /// # Shapes
    ///
    /// - t: `batch` timesteps
    /// - output: `[batch, time_features]` (sines, then cosines)
    pub fn time_embedding(&self, t: &[usize], device: &Device) -> Tensor<2> {
        let half = self.time_features / 2;
        let mut v = Vec::with_capacity(t.len() * 2 * half);
        for &ti in t {
            for k in 0..half {
                let f = (ti as f32) * (-(10_000f32.ln()) * k as f32 / half.max(1) as f32).exp();
                v.push(f.sin());
            }
            for k in 0..half {
                let f = (ti as f32) * (-(10_000f32.ln()) * k as f32 / half.max(1) as f32).exp();
                v.push(f.cos());
            }
        }
        Tensor::from_data(TensorData::new(v, [t.len(), 2 * half]), device)
    }

    /// `Z0_hat [B, D]` from noisy latents `z_t [B, D]` at timesteps `t` and tokens `[B, M, C]`.
    ///
    /// # Shapes
    ///
    /// - z_t: `[batch, latent_dim]`
    /// - t: `batch` timesteps
    /// - tokens: `[batch, n_tokens, token_dim]`
    /// - output: `[batch, latent_dim]`
    pub fn forward(&self, z_t: Tensor<2>, t: &[usize], tokens: Tensor<3>) -> Tensor<2> {
        let [b, _] = z_t.dims();
        let device = z_t.device();
        let q = self.z_in.forward(z_t) + self.time.forward(self.time_embedding(t, &device));
        let mut q = q.reshape([b, 1, self.width]);
        let kv = self.token_in.forward(tokens);
        for blk in &self.blocks {
            q = blk.forward(q, kv.clone());
        }
        let d = self.out.weight.dims()[1];
        self.out.forward(q).reshape([b, d])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn predicts_a_latent_per_query_and_reads_the_tokens() {
        let device = Device::flex();
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let cfg = DenoiserConfig { width: 32, heads: 4, blocks: 2, time_features: 16 };
        let net = LatentDenoiser::new(&cfg, 12, 20, &mut rng, &device);
        let z = Tensor::<2>::zeros([3, 12], &device);
        let tok_a = Tensor::<3>::ones([3, 5, 20], &device);
        let tok_b = Tensor::<3>::ones([3, 5, 20], &device).mul_scalar(-2.0);
        let a: Vec<f32> = net.forward(z.clone(), &[1, 50, 100], tok_a).try_into_vec_as().unwrap();
        let b: Vec<f32> = net.forward(z, &[1, 50, 100], tok_b).try_into_vec_as().unwrap();
        assert_eq!(a.len(), 36);
        assert!(a.iter().zip(&b).any(|(x, y)| (x - y).abs() > 1e-4), "the condition changes the output");
        assert!(a[..12].iter().zip(&a[12..24]).any(|(x, y)| (x - y).abs() > 1e-5), "the timestep changes the output");
    }

    #[test]
    fn denoiser_shapes() {
        let device = Device::flex();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let cfg = DenoiserConfig { width: 8, heads: 2, blocks: 1, time_features: 6 };
        let net = LatentDenoiser::new(&cfg, 5, 7, &mut rng, &device);
        let emb = net.time_embedding(&[0, 3], &device);
        assert_eq!(emb.dims(), [2, 6]);
        let e: Vec<f32> = emb.try_into_vec_as().unwrap();
        assert_eq!(&e[..6], &[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], "t = 0: sines 0, cosines 1");
        let block = &net.blocks[0];
        let q = Tensor::<3>::ones([2, 1, 8], &device);
        assert_eq!(block.forward(q, Tensor::<3>::ones([2, 3, 8], &device)).dims(), [2, 1, 8]);
        let z0 = net.forward(Tensor::<2>::zeros([2, 5], &device), &[0, 3], Tensor::<3>::ones([2, 3, 7], &device));
        assert_eq!(z0.dims(), [2, 5]);
        let v: Vec<f32> = z0.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
