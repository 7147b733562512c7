//! The pose module's direct-regression baseline: the score network's PointNet condition encoder
//! and block heads straight to the state x, trained with a squared error (no diffusion).

use crate::nn::pointnet::PointNet;
use crate::pose::config::PoseModelConfig;
use crate::pose::data::PoseBatch;
use crate::pose::loss::{PoseTerms, block_terms, upload};
use crate::pose::score_net::BlockHeads;
use burn::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The direct-regression baseline: the same PointNet encoder, heads straight to x.
#[derive(Module, Debug)]
pub struct RegressionNet {
    cond: PointNet,
    heads: BlockHeads,
}

impl RegressionNet {
    /// A freshly initialised baseline for states of length `6 + 3 + joint_dim`.
    pub fn new(cfg: &PoseModelConfig, joint_dim: usize, seed: u64, device: &Device) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let cond = PointNet::new(&cfg.pointnet_widths, &mut rng, device);
        let heads = BlockHeads::new(cfg, cond.out_dim(), joint_dim, &mut rng, device);
        Self { cond, heads }
    }

    /// Clouds `[B, N, 3]` -> estimated states `[B, dim]`.
    pub fn forward(&self, cloud: Tensor<3>) -> Tensor<2> {
        self.heads.forward(self.cond.forward(cloud))
    }
}

/// Squared error of the baseline's direct estimate.
pub fn regression_loss(net: &RegressionNet, b: &PoseBatch, device: &Device) -> (Tensor<1>, PoseTerms) {
    let (cloud, x0) = upload(b, device);
    block_terms((net.forward(cloud) - x0).powi_scalar(2), b.dim)
}
