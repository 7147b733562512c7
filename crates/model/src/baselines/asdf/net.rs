//! The A-SDF-style auto-decoder (Mu et al. 2021, after DeepSDF): one SDF MLP of
//! `(x, shape code, normalised joint states)`, with the input concatenated again half way
//! (DeepSDF's skip), and a learned code for every training instance. It models the whole
//! object as one SDF: no parts, no segmentation, no kinematic structure.

use crate::baselines::asdf::config::AsdfModelConfig;
use crate::nn::mlp::seeded_linear;
use burn::module::Param;
use burn::nn::Linear;
use burn::prelude::*;
use burn::tensor::activation::relu;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// The SDF network and the training instances' codes.
#[derive(Module, Debug)]
pub struct AsdfNet {
    codes: Param<Tensor<2>>,
    layers: Vec<Linear>,
    out: Linear,
    skip_at: usize,
    code_dim: usize,
    n_joints: usize,
}

impl AsdfNet {
    /// A fresh network for `n_codes` training instances and `n_joints` joints, deterministic in
    /// `seed`; codes start at `N(0, 0.01^2)` as in DeepSDF.
    pub fn new(cfg: &AsdfModelConfig, n_codes: usize, n_joints: usize, seed: u64, device: &Device) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let input = 3 + cfg.code_dim + n_joints.max(1);
        let skip_at = cfg.layers / 2;
        let layers = (0..cfg.layers)
            .map(|i| {
                let d_in = match i {
                    0 => input,
                    i if i == skip_at && skip_at > 0 => cfg.hidden + input,
                    _ => cfg.hidden,
                };
                seeded_linear(d_in, cfg.hidden, true, &mut rng, device)
            })
            .collect();
        let out = seeded_linear(cfg.hidden, 1, true, &mut rng, device);
        let normal = Normal::new(0.0f32, 0.01).unwrap_or_else(|_| Normal::new(0.0, 1.0).expect("unit normal"));
        let c: Vec<f32> = (0..n_codes.max(1) * cfg.code_dim).map(|_| normal.sample(&mut rng)).collect();
        let codes = Param::from_tensor(Tensor::<2>::from_data(TensorData::new(c, [n_codes.max(1), cfg.code_dim]), device));
        Self { codes, layers, out, skip_at, code_dim: cfg.code_dim, n_joints: n_joints.max(1) }
    }

    /// Length of a shape code.
    pub fn code_dim(&self) -> usize {
        self.code_dim
    }

    /// The learned codes of training instances `rows`, `[B, D]`.
    ///
    /// # Shapes
    ///
    /// - rows: `batch` row indices below the number of codes
    /// - output: `[batch, code_dim]`
    pub fn codes_of(&self, rows: &[usize]) -> Tensor<2> {
        let device = self.codes.val().device();
        let idx: Vec<i64> = rows.iter().map(|&r| r as i64).collect();
        let idx = Tensor::<1, Int>::from_data(TensorData::new(idx, [rows.len()]), &device);
        self.codes.val().select(0, idx)
    }

    /// Every training code, `[N, D]`.
    ///
    /// # Shapes
    ///
    /// - output: `[n_codes, code_dim]` (`n_codes` at least 1)
    pub fn all_codes(&self) -> Tensor<2> {
        self.codes.val()
    }

    /// SDF `[B, Q]` (normalised units) at `x [B, Q, 3]` for codes `[B, D]` and normalised joint
    /// states `a [B, J]`.
    ///
    /// # Shapes
    ///
    /// - x: `[batch, n_queries, 3]`
    /// - code: `[batch, code_dim]`
    /// - a: `[batch, n_joints]` (`n_joints` as built, at least 1)
    /// - output: `[batch, n_queries]`
    pub fn forward(&self, x: Tensor<3>, code: Tensor<2>, a: Tensor<2>) -> Tensor<2> {
        let [b, q, _] = x.dims();
        let cond = Tensor::cat(vec![code, a], 1);
        let [_, c] = cond.dims();
        let input = Tensor::cat(vec![x, cond.unsqueeze_dim::<3>(1).expand([b, q, c])], 2);
        let mut h = input.clone();
        for (i, l) in self.layers.iter().enumerate() {
            if i == self.skip_at && i > 0 {
                h = Tensor::cat(vec![h, input.clone()], 2);
            }
            h = relu(l.forward(h));
        }
        self.out.forward(h).reshape([b, q])
    }

    /// Joints the network was built for (at least 1).
    pub fn n_joints(&self) -> usize {
        self.n_joints
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::training::run_config::RunConfig;
    use burn::tensor::Distribution;
    use std::path::Path;

    #[test]
    fn asdf_net_gives_one_sdf_per_query() {
        let device = Device::flex();
        let run = RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
        let cfg = run.asdf.unwrap().model;
        let net = AsdfNet::new(&cfg, 3, 2, 1, &device);
        assert_eq!((net.code_dim(), net.n_joints()), (cfg.code_dim, 2));
        assert_eq!(net.all_codes().dims(), [3, cfg.code_dim]);
        let code = net.codes_of(&[2, 0]);
        assert_eq!(code.dims(), [2, cfg.code_dim]);
        let x = Tensor::<3>::random([2, 4, 3], Distribution::Uniform(-1.0, 1.0), &device);
        let sdf = net.forward(x, code, Tensor::<2>::full([2, 2], 0.5, &device));
        assert_eq!(sdf.dims(), [2, 4]);
        let v: Vec<f32> = sdf.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
