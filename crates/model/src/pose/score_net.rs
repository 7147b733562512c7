//! The pose and joint network: the GenPose-style score network `s(x(t), t | O)`, and the block
//! heads it shares with the direct-regression baseline ([`crate::baselines::pose_regression`]).
//!
//! Score network: condition feature `F = PointNet(O)` of the zero-centred, scale-normalised cloud;
//! the noisy state through an MLP; Gaussian Fourier features of t through a linear layer;
//! concatenation; one MLP head per block of x (rotation, translation, joints). With the default
//! (GenPose) parameterisation the heads predict `sigma(t) * s`, i.e. minus the unit noise, and
//! the score is that divided by sigma(t); the state enters divided by `sqrt(1 + sigma^2)` so
//! that its scale stays of order one at every noise level (GenPose feeds it raw). With `edm` the
//! heads predict the denoiser's residual of Karras et al. 2022 ([`Preconditioning::Edm`]).

use crate::nn::mlp::Mlp;
use crate::nn::pointnet::PointNet;
use crate::pose::config::{PoseModelConfig, Preconditioning};
use crate::pose::state::{ROT_DIM, TRANS_DIM};
use burn::prelude::*;
use burn::tensor::activation::relu;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// Output heads, one per block of x (rotation, translation, joints), over a shared feature.
#[derive(Module, Debug)]
pub struct BlockHeads {
    heads: Vec<Mlp>,
}

impl BlockHeads {
    /// Heads from a `d_in` feature to blocks of `[6, 3, joint_dim]` values.
    pub fn new(cfg: &PoseModelConfig, d_in: usize, joint_dim: usize, rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let heads = [ROT_DIM, TRANS_DIM, joint_dim]
            .iter()
            .map(|&out| {
                let mut w = vec![d_in];
                w.extend(std::iter::repeat_n(cfg.head_hidden, cfg.head_layers));
                w.push(out);
                Mlp::new(&w, rng, device)
            })
            .collect();
        Self { heads }
    }

    /// Feature `[M, d_in]` -> x-shaped output `[M, dim]`.
    ///
    /// # Shapes
    ///
    /// - h: `[rows, d_in]`
    /// - output: `[rows, 6 + 3 + joint_dim]` (rotation, translation, joint blocks in x's order)
    pub fn forward(&self, h: Tensor<2>) -> Tensor<2> {
        Tensor::cat(self.heads.iter().map(|m| m.forward(h.clone())).collect(), 1)
    }
}

/// Data standard deviation assumed by the EDM preconditioning (x's entries are of order 0.5).
pub const SIGMA_DATA: f32 = 0.5;

/// The score network of the VE SDE.
#[derive(Module, Debug)]
pub struct ScoreNet {
    cond: PointNet,
    state: Mlp,
    time_freq: Tensor<2>,
    time: Mlp,
    heads: BlockHeads,
    #[module(skip)]
    precond: Preconditioning,
}

impl ScoreNet {
    /// A freshly initialised network for states of length `6 + 3 + joint_dim`.
    pub fn new(cfg: &PoseModelConfig, joint_dim: usize, seed: u64, device: &Device) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let cond = PointNet::new(&cfg.pointnet_widths, &mut rng, device);
        let dim = ROT_DIM + TRANS_DIM + joint_dim;
        let state = Mlp::new(&[dim, cfg.state_hidden, cfg.state_hidden], &mut rng, device);
        let half = cfg.time_features / 2;
        let normal = Normal::new(0.0f32, cfg.time_scale).unwrap_or_else(|_| Normal::new(0.0, 1.0).expect("unit normal"));
        let freqs: Vec<f32> =
            (0..half).map(|_| normal.sample(&mut rng) * std::f32::consts::TAU).collect();
        let time_freq = Tensor::<2>::from_data(TensorData::new(freqs, [1, half]), device);
        let time = Mlp::new(&[cfg.time_features, cfg.state_hidden], &mut rng, device);
        let d_in = cond.out_dim() + 2 * cfg.state_hidden;
        let heads = BlockHeads::new(cfg, d_in, joint_dim, &mut rng, device);
        Self { cond, state, time_freq, time, heads, precond: cfg.preconditioning }
    }

    /// The output parameterisation.
    pub fn preconditioning(&self) -> Preconditioning {
        self.precond
    }

    /// Condition features of clouds `[B, N, 3]` -> `[B, C]` (computed once per cloud).
    ///
    /// # Shapes
    ///
    /// - cloud: `[batch, n_points, 3]`
    /// - output: `[batch, cond_dim]` (`cond_dim = pointnet_widths[last]`)
    pub fn condition(&self, cloud: Tensor<3>) -> Tensor<2> {
        self.cond.forward(cloud)
    }

    /// The raw head output at noisy states `x [M, dim]`, times `t [M, 1]` with noise levels
    /// `sigma [M, 1]`, for condition features `cond [M, C]`: `sigma * score` (epsilon) or the
    /// denoiser's `F` (EDM).
    ///
    /// # Shapes
    ///
    /// - cond: `[rows, cond_dim]` (a cloud's feature repeated for each of its noise draws or
    ///   hypotheses)
    /// - x: `[rows, dim]`, `dim = 6 + 3 + joint_dim`
    /// - t, sigma: `[rows, 1]`
    /// - output: `[rows, dim]`
    pub fn raw(&self, cond: Tensor<2>, x: Tensor<2>, t: Tensor<2>, sigma: Tensor<2>) -> Tensor<2> {
        let x_in = match self.precond {
            Preconditioning::Epsilon => x / (sigma.powf_scalar(2.0) + 1.0).sqrt(),
            Preconditioning::Edm => x / (sigma.powf_scalar(2.0) + SIGMA_DATA * SIGMA_DATA).sqrt(),
        };
        let hx = relu(self.state.forward(x_in));
        let phase = t.matmul(self.time_freq.clone());
        let ht = relu(self.time.forward(Tensor::cat(vec![phase.clone().sin(), phase.cos()], 1)));
        self.heads.forward(Tensor::cat(vec![cond, hx, ht], 1))
    }

    /// The score `grad log p_t(x | O)` at `x [M, dim]` (same arguments as [`ScoreNet::raw`]).
    ///
    /// # Shapes
    ///
    /// - cond: `[rows, cond_dim]`
    /// - x: `[rows, dim]`, `dim = 6 + 3 + joint_dim`
    /// - t, sigma: `[rows, 1]`
    /// - output: `[rows, dim]`
    pub fn score(&self, cond: Tensor<2>, x: Tensor<2>, t: Tensor<2>, sigma: Tensor<2>) -> Tensor<2> {
        let out = self.raw(cond, x.clone(), t, sigma.clone());
        match self.precond {
            Preconditioning::Epsilon => out / sigma,
            Preconditioning::Edm => {
                let s2 = sigma.clone().powf_scalar(2.0);
                let d2 = SIGMA_DATA * SIGMA_DATA;
                let c_skip = (s2.clone() + d2).recip().mul_scalar(d2);
                let c_out = sigma.clone().mul_scalar(SIGMA_DATA) / (s2.clone() + d2).sqrt();
                let denoised = x.clone() * c_skip + out * c_out;
                (denoised - x) / s2
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::run_config::RunConfig;
    use burn::tensor::Distribution;
    use std::path::Path;

    fn values<const D: usize>(t: Tensor<D>) -> Vec<f32> {
        let v: Vec<f32> = t.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
        v
    }

    #[test]
    fn score_net_and_heads_give_x_shaped_outputs() {
        let device = Device::flex();
        let run = RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
        let mut cfg = run.pose.unwrap().model;
        // One revolute (7) and one prismatic (4) joint.
        let (b, n, joint_dim) = (2, 5, 11);
        let dim = ROT_DIM + TRANS_DIM + joint_dim;
        let c = *cfg.pointnet_widths.last().unwrap();
        let uniform = Distribution::Uniform(-1.0, 1.0);
        let cloud = Tensor::<3>::random([b, n, 3], uniform, &device);
        let x = Tensor::<2>::random([b, dim], uniform, &device);
        let t = Tensor::<2>::from_data(TensorData::new(vec![0.1f32, 0.7], [b, 1]), &device);
        let sigma = Tensor::<2>::from_data(TensorData::new(vec![0.02f32, 3.0], [b, 1]), &device);

        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let heads = BlockHeads::new(&cfg, 10, joint_dim, &mut rng, &device);
        assert_eq!(heads.forward(Tensor::<2>::ones([b, 10], &device)).dims(), [b, dim]);

        for precond in [Preconditioning::Epsilon, Preconditioning::Edm] {
            cfg.preconditioning = precond;
            let net = ScoreNet::new(&cfg, joint_dim, 1, &device);
            assert_eq!(net.preconditioning(), precond);
            let cond = net.condition(cloud.clone());
            assert_eq!(cond.dims(), [b, c]);
            let raw = net.raw(cond.clone(), x.clone(), t.clone(), sigma.clone());
            assert_eq!(raw.dims(), [b, dim]);
            let score = net.score(cond, x.clone(), t.clone(), sigma.clone());
            assert_eq!(score.dims(), [b, dim]);
            let (raw, score) = (values(raw), values(score));
            if precond == Preconditioning::Epsilon {
                for (row, (r, s)) in raw.chunks(dim).zip(score.chunks(dim)).enumerate() {
                    let sg = [0.02f32, 3.0][row];
                    assert!(r.iter().zip(s).all(|(r, s)| (r / sg - s).abs() <= 1e-4 * s.abs().max(1.0)));
                }
            }
        }
    }
}
