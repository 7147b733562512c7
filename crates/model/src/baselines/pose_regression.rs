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
    ///
    /// # Shapes
    ///
    /// - cloud: `[batch, n_points, 3]`
    /// - output: `[batch, 6 + 3 + joint_dim]`
    pub fn forward(&self, cloud: Tensor<3>) -> Tensor<2> {
        self.heads.forward(self.cond.forward(cloud))
    }
}

/// Squared error of the baseline's direct estimate.
pub fn regression_loss(net: &RegressionNet, b: &PoseBatch, device: &Device) -> (Tensor<1>, PoseTerms) {
    let (cloud, x0) = upload(b, device);
    block_terms((net.forward(cloud) - x0).powi_scalar(2), b.dim)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::run_config::RunConfig;
    use burn::tensor::Distribution;
    use std::path::Path;

    #[test]
    fn regression_net_gives_one_state_per_cloud() {
        let device = Device::flex();
        let run = RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
        let cfg = run.pose.unwrap().model;
        let net = RegressionNet::new(&cfg, 4, 1, &device);
        let x = net.forward(Tensor::<3>::random([2, 5, 3], Distribution::Uniform(-1.0, 1.0), &device));
        assert_eq!(x.dims(), [2, 6 + 3 + 4]);
        let v: Vec<f32> = x.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
