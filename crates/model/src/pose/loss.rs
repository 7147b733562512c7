//! The pose module's training objective (paper Eq. 5, GenPose's denoising score matching on the
//! VE SDE): per cloud and noise draw, `t ~ U(eps, 1)`, `z ~ N(0, I)`, `x(t) = x(0) + sigma(t) z`
//! and the loss `|| sigma(t) s(x(t), t | O) + z ||^2` (the sigma^2-weighted DSM objective), or
//! EDM's `|| F - (x0 - c_skip x(t)) / c_out ||^2` (the same objective under EDM's weighting);
//! several draws share one condition feature. Every random draw is a function of (seed, step).

use crate::pose::config::{PoseConfig, Preconditioning};
use crate::pose::data::PoseBatch;
use crate::pose::score_net::{SIGMA_DATA, ScoreNet};
use crate::pose::state::{ROT_DIM, TRANS_DIM};
use crate::pose::ve_sde::VeSde;
use crate::training::train_loop::LossTerms;
use burn::prelude::*;
use kinediff_data::dataset::derive_seed;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// Loss of one step, per block of x.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseTerms {
    /// Mean over every value of x.
    pub total: f32,
    /// Mean over the rotation block.
    pub rotation: f32,
    /// Mean over the translation block.
    pub translation: f32,
    /// Mean over the joint block.
    pub joints: f32,
}

impl LossTerms for PoseTerms {
    fn total(&self) -> f32 {
        self.total
    }
    fn series() -> Vec<(&'static str, fn(&Self) -> f32)> {
        vec![("total", |t| t.total), ("rotation", |t| t.rotation), ("translation", |t| t.translation), ("joints", |t| t.joints)]
    }
    fn message(&self) -> String {
        format!("loss {:.4} rot {:.4} trans {:.4} joints {:.4}", self.total, self.rotation, self.translation, self.joints)
    }
}


/// A host batch as `(cloud [B, N, 3], target [B, dim])` tensors.
pub(crate) fn upload(b: &PoseBatch, device: &Device) -> (Tensor<3>, Tensor<2>) {
    let cloud = Tensor::<3>::from_data(TensorData::new(b.cloud.clone(), [b.batch, b.points, 3]), device);
    let target = Tensor::<2>::from_data(TensorData::new(b.target.clone(), [b.batch, b.dim]), device);
    (cloud, target)
}

/// Per-block means of a squared-error tensor `[M, dim]`, and the total as the loss.
pub(crate) fn block_terms(err: Tensor<2>, dim: usize) -> (Tensor<1>, PoseTerms) {
    let total = err.clone().mean();
    let parts = Tensor::cat(
        vec![
            total.clone(),
            err.clone().narrow(1, 0, ROT_DIM).mean(),
            err.clone().narrow(1, ROT_DIM, TRANS_DIM).mean(),
            err.narrow(1, ROT_DIM + TRANS_DIM, dim - ROT_DIM - TRANS_DIM).mean(),
        ],
        0,
    )
    .detach();
    let v: Vec<f32> = parts.try_into_vec_as().unwrap_or_else(|_| vec![f32::NAN; 4]);
    let at = |i: usize| v.get(i).copied().unwrap_or(f32::NAN);
    (total, PoseTerms { total: at(0), rotation: at(1), translation: at(2), joints: at(3) })
}

/// Denoising score matching with `noise_draws` draws of (t, z) per cloud.
pub fn score_loss(
    net: &ScoreNet,
    b: &PoseBatch,
    p: &PoseConfig,
    sde: VeSde,
    step: usize,
    device: &Device,
) -> (Tensor<1>, PoseTerms) {
    let (m, d) = (p.train.noise_draws, b.dim);
    let n = b.batch * m;
    let (cloud, x0) = upload(b, device);
    let cond = net.condition(cloud);
    let c = cond.dims()[1];
    let cond = cond.unsqueeze_dim::<3>(1).expand([b.batch, m, c]).reshape([n, c]);
    let x0 = x0.unsqueeze_dim::<3>(1).expand([b.batch, m, d]).reshape([n, d]);
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(p.train.seed, &[0x9055, step as u64]));
    let eps = p.train.eps as f64;
    let t: Vec<f32> = (0..n).map(|_| rng.random_range(eps..1.0) as f32).collect();
    let sigma: Vec<f32> = t.iter().map(|&t| sde.sigma(t as f64) as f32).collect();
    let z: Vec<f32> = (0..n * d).map(|_| rng.sample::<f32, _>(StandardNormal)).collect();
    let t = Tensor::<2>::from_data(TensorData::new(t, [n, 1]), device);
    let sigma = Tensor::<2>::from_data(TensorData::new(sigma, [n, 1]), device);
    let z = Tensor::<2>::from_data(TensorData::new(z, [n, d]), device);
    let xt = x0.clone() + z.clone() * sigma.clone();
    let out = net.raw(cond, xt.clone(), t, sigma.clone());
    let err = match net.preconditioning() {
        Preconditioning::Epsilon => out + z,
        Preconditioning::Edm => {
            let d2 = SIGMA_DATA * SIGMA_DATA;
            let s2 = sigma.clone().powf_scalar(2.0);
            let c_skip = (s2.clone() + d2).recip().mul_scalar(d2);
            let c_out = sigma.mul_scalar(SIGMA_DATA) / (s2 + d2).sqrt();
            out - (x0 - xt * c_skip) / c_out
        }
    };
    block_terms(err.powi_scalar(2), d)
}

