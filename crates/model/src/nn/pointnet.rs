//! PointNet encoder Phi: a shared per-point MLP followed by a max-pool over the points
//! (Qi et al. 2017), `P [B, N, 3] -> F_g [B, d]`.

use crate::nn::mlp::Mlp;
use burn::prelude::*;
use rand_chacha::ChaCha8Rng;

/// PointNet Phi.
#[derive(Module, Debug)]
pub struct PointNet {
    mlp: Mlp,
    out_dim: usize,
}

impl PointNet {
    /// A PointNet whose shared MLP goes `3 -> widths[0] -> ... -> widths[last]` (= `d`).
    pub fn new(widths: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let mut all = vec![3];
        all.extend_from_slice(widths);
        Self { mlp: Mlp::new(&all, rng, device), out_dim: *all.last().unwrap_or(&3) }
    }

    /// Size `d` of the global feature.
    pub fn out_dim(&self) -> usize {
        self.out_dim
    }

    /// Points `[B, N, 3]` -> global feature `[B, d]` (max over the points).
    pub fn forward(&self, points: Tensor<3>) -> Tensor<2> {
        let [b, _, _] = points.dims();
        self.mlp.forward(points).max_dim(1).reshape([b, self.out_dim])
    }
}
