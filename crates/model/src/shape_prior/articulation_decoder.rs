//! Articulation decoder Omega: the kinematics-constrained decoder of docs/design.md "Models".
//!
//! Each query is mapped into every part's own rest frame by undoing that part's joint transform
//! ([`crate::nn::part_frames`]); one SDF MLP shared by the parts (told apart by a one-hot part code
//! beside F_kg) decodes each part's own SDF from Gaussian Fourier features of the rest-frame
//! point; the object SDF is the minimum over parts and the part-segmentation logits are the
//! negated part SDFs over a learned temperature (their argmax is the argmin part). Two heads
//! read the latent side: the joint states `A_hat` (normalised) from F_kg, and every joint's
//! origin and axis (normalised canonical frame) from Z, so that a latent alone places the part
//! frames when no joint parameters are given.

use crate::nn::kinematics::Kinematics;
use crate::nn::mlp::{Mlp, seeded_linear};
use crate::nn::part_frames::{JointParams, part_frames};
use crate::shape_prior::config::ModelConfig;
use crate::shape_prior::size_frame::SizeFrame;
use burn::module::Param;
use burn::nn::Linear;
use burn::prelude::*;
use burn::tensor::activation::relu;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// What Omega decodes at a batch of query points.
#[derive(Clone, Debug)]
pub struct Decoded {
    /// Every part's own SDF, `[B, K, Q]` (unit-sphere units).
    pub part_sdf: Tensor<3>,
    /// Object SDF, the minimum over parts, `[B, Q]`.
    pub sdf: Tensor<2>,
    /// Part-segmentation logits, `[B, Q, K]`.
    pub seg_logits: Tensor<3>,
}

/// Omega: per-part SDF network, segmentation, joint-state and joint-parameter heads.
#[derive(Module, Debug)]
pub struct ArticulationDecoder {
    query_in: Linear,
    latent_in: Linear,
    hidden: Vec<Linear>,
    /// One latent bias per hidden layer (empty unless `latent_every_layer`).
    latent_hidden: Vec<Linear>,
    out: Linear,
    log_inv_temp: Param<Tensor<1>>,
    state_head: Mlp,
    joint_head: Mlp,
    /// Z -> the rest-frame box's centre and log-aspect (only with `size_normalised`).
    size_head: Option<Mlp>,
    fourier: Tensor<2>,
    #[module(skip)]
    kin: Kinematics,
    n_freq: usize,
    hidden_dim: usize,
}

impl ArticulationDecoder {
    /// A decoder for `kin`'s parts reading F_kg of `cfg.feature_dim` and Z of `cfg.latent_dim`.
    pub fn new(cfg: &ModelConfig, kin: &Kinematics, rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let (k, j, h, nf) = (kin.n_parts, kin.n_joints(), cfg.sdf_hidden, cfg.fourier_features);
        let normal =
            Normal::new(0.0f32, cfg.fourier_sigma).unwrap_or_else(|_| Normal::new(0.0, 1.0).expect("unit normal"));
        let freqs: Vec<f32> = (0..3 * nf.max(1)).map(|_| 2.0 * std::f32::consts::PI * normal.sample(rng)).collect();
        let fourier = Tensor::<2>::from_data(TensorData::new(freqs, [3, nf.max(1)]), device);
        let query_in = seeded_linear(3 + 2 * nf, h, true, rng, device);
        let latent_in = seeded_linear(cfg.feature_dim + k, h, false, rng, device);
        let hidden = (1..cfg.sdf_layers).map(|_| seeded_linear(h, h, true, rng, device)).collect();
        let out = seeded_linear(h, 1, true, rng, device);
        // Drawn after every other weight, so that a config without them initialises as before.
        let extra = if cfg.latent_every_layer { cfg.sdf_layers - 1 } else { 0 };
        let latent_hidden = (0..extra).map(|_| seeded_linear(cfg.feature_dim + k, h, false, rng, device)).collect();
        let size_head = cfg.size_normalised.then(|| Mlp::new(&[cfg.latent_dim, cfg.head_hidden, 6], rng, device));
        let log_inv_temp = Param::from_tensor(Tensor::<1>::from_data(
            TensorData::new(vec![(1.0 / cfg.seg_temperature).ln()], [1]),
            device,
        ));
        let state_head = Mlp::new(&[cfg.feature_dim, cfg.head_hidden, j.max(1)], rng, device);
        let joint_head = Mlp::new(&[cfg.latent_dim, cfg.head_hidden, 6 * j.max(1)], rng, device);
        Self {
            query_in,
            latent_in,
            hidden,
            latent_hidden,
            out,
            log_inv_temp,
            state_head,
            joint_head,
            size_head,
            fourier,
            kin: kin.clone(),
            n_freq: nf,
            hidden_dim: h,
        }
    }

    /// The kinematic structure the decoder was built for.
    pub fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    /// Per-part SDFs, object SDF and segmentation logits of `queries [B, Q, 3]` (articulated
    /// object, normalised canonical frame) for features `f_kg [B, F]` and joint parameters; the
    /// rest-frame points are normalised by `size` where the model is size-normalised.
    ///
    /// # Shapes
    ///
    /// - f_kg: `[batch, feature_dim]`
    /// - queries: `[batch, n_queries, 3]`
    /// - params: origin and axis `[batch, n_joints, 3]`, state `[batch, n_joints]`
    /// - size: packed `[batch, 6]`
    /// - output: part_sdf `[batch, n_parts, n_queries]`, sdf `[batch, n_queries]`, seg_logits
    ///   `[batch, n_queries, n_parts]`
    pub fn decode_sdf(
        &self,
        f_kg: Tensor<2>,
        queries: Tensor<3>,
        params: &JointParams,
        size: Option<&SizeFrame>,
    ) -> Decoded {
        let [b, q, _] = queries.dims();
        let k = self.kin.n_parts;
        let device = queries.device();
        let x = Tensor::stack::<4>(part_frames(queries, params, &self.kin), 1); // [B, K, Q, 3]
        let part_code = Tensor::<2>::eye(k, &device).unsqueeze_dim::<3>(0).expand([b, k, k]);
        let part_sdf = self.part_mlp(f_kg, x, part_code, size);
        let inv_temp = self.log_inv_temp.val().exp().reshape([1, 1, 1]).expand([b, q, k]);
        let seg_logits = part_sdf.clone().swap_dims(1, 2).neg() * inv_temp;
        let sdf = part_sdf.clone().min_dim(1).reshape([b, q]);
        Decoded { part_sdf, sdf, seg_logits }
    }

    /// Part `part`'s own SDF alone at `queries [B, Q, 3]` -> `[B, Q]` (what meshing asks for
    /// where the other parts cannot be the nearest).
    ///
    /// # Shapes
    ///
    /// - f_kg: `[batch, feature_dim]`
    /// - queries: `[batch, n_queries, 3]`
    /// - params: origin and axis `[batch, n_joints, 3]`, state `[batch, n_joints]`
    /// - size: packed `[batch, 6]`
    /// - output: `[batch, n_queries]` (a `part` beyond the last is read as the last)
    pub fn decode_part_sdf(
        &self,
        f_kg: Tensor<2>,
        queries: Tensor<3>,
        params: &JointParams,
        size: Option<&SizeFrame>,
        part: usize,
    ) -> Tensor<2> {
        let [b, q, _] = queries.dims();
        let k = self.kin.n_parts;
        let device = queries.device();
        let frames = part_frames(queries, params, &self.kin);
        let x = frames[part.min(k - 1)].clone().unsqueeze_dim::<4>(1); // [B, 1, Q, 3]
        let code = Tensor::<2>::eye(k, &device).narrow(0, part.min(k - 1), 1).unsqueeze_dim::<3>(0).expand([b, 1, k]);
        self.part_mlp(f_kg, x, code, size).reshape([b, q])
    }

    /// The shared SDF MLP on rest-frame points `x [B, P, Q, 3]` of the parts with one-hot codes
    /// `codes [B, P, K]` -> `[B, P, Q]`; `size` is ignored by a model that is not size-normalised.
    fn part_mlp(&self, f_kg: Tensor<2>, x: Tensor<4>, codes: Tensor<3>, size: Option<&SizeFrame>) -> Tensor<3> {
        let [b, p, q, _] = x.dims();
        let size = size.filter(|_| self.size_head.is_some());
        let x = match size {
            Some(s) => s.normalise(x),
            None => x,
        };
        let feat = if self.n_freq > 0 {
            let proj = x.clone().reshape([b * p * q, 3]).matmul(self.fourier.clone()).reshape([b, p, q, self.n_freq]);
            Tensor::cat(vec![x, proj.clone().sin(), proj.cos()], 3)
        } else {
            x
        };
        let [_, f] = f_kg.dims();
        let lat = Tensor::cat(vec![f_kg.unsqueeze_dim::<3>(1).expand([b, p, f]), codes], 2);
        // Computed once per shape and part, broadcast over the queries.
        let bias =
            |l: &Linear| l.forward(lat.clone()).reshape([b, p, 1, self.hidden_dim]).expand([b, p, q, self.hidden_dim]);
        let mut h = relu(self.query_in.forward(feat) + bias(&self.latent_in));
        for (i, l) in self.hidden.iter().enumerate() {
            let pre = l.forward(h);
            h = relu(match self.latent_hidden.get(i) {
                Some(li) => pre + bias(li),
                None => pre,
            });
        }
        let sdf = self.out.forward(h).reshape([b, p, q]);
        match size {
            Some(s) => sdf * s.sdf_scale().expand([b, p, q]),
            None => sdf,
        }
    }

    /// The joint-state head: `F_kg [B, F]` -> normalised joint states `A_hat [B, J]`.
    ///
    /// # Shapes
    ///
    /// - f_kg: `[batch, feature_dim]`
    /// - output: `[batch, n_joints]` (`n_joints` at least 1: one output for a jointless category)
    pub fn predict_state(&self, f_kg: Tensor<2>) -> Tensor<2> {
        let [b, _] = f_kg.dims();
        self.state_head.forward(f_kg).narrow(1, 0, self.kin.n_joints().max(1)).reshape([b, self.kin.n_joints().max(1)])
    }

    /// The joint-parameter head: `Z [B, D_z]` -> origins `[B, J, 3]` (normalised canonical) and
    /// unit axes `[B, J, 3]`.
    ///
    /// # Shapes
    ///
    /// - z: `[batch, latent_dim]`
    /// - output: `(origin [batch, n_joints, 3], axis [batch, n_joints, 3])`
    pub fn predict_joints(&self, z: Tensor<2>) -> (Tensor<3>, Tensor<3>) {
        let (origin, raw) = self.predict_joints_raw(z);
        (origin, unit_axes(raw))
    }

    /// The joint-parameter head before the axes are normalised: origins `[B, J, 3]` and raw axis
    /// vectors `[B, J, 3]` (the training loss supervises these, see [`crate::shape_prior::loss`]).
    ///
    /// # Shapes
    ///
    /// - z: `[batch, latent_dim]`
    /// - output: `(origin [batch, n_joints, 3], raw_axis [batch, n_joints, 3])`
    pub fn predict_joints_raw(&self, z: Tensor<2>) -> (Tensor<3>, Tensor<3>) {
        let [b, _] = z.dims();
        let j = self.kin.n_joints().max(1);
        let out = self.joint_head.forward(z).reshape([b, j, 6]);
        (out.clone().narrow(2, 0, 3), out.narrow(2, 3, 3))
    }
}

impl ArticulationDecoder {
    /// Whether the decoder reads rest-frame points normalised by the object's box.
    pub fn size_normalised(&self) -> bool {
        self.size_head.is_some()
    }

    /// The size head: `Z [B, D_z]` -> the rest-frame box `[B, 6]`; `None` when the model is not
    /// size-normalised.
    ///
    /// # Shapes
    ///
    /// - z: `[batch, latent_dim]`
    /// - output: packed `[batch, 6]`
    pub fn predict_size(&self, z: Tensor<2>) -> Option<SizeFrame> {
        self.size_head.as_ref().map(|h| SizeFrame { packed: h.forward(z) })
    }
}

/// Normalises `[B, J, 3]` axis vectors to unit length.
///
/// # Shapes
///
/// - raw: `[batch, n_joints, 3]`
/// - output: `[batch, n_joints, 3]`
pub fn unit_axes(raw: Tensor<3>) -> Tensor<3> {
    raw.clone() / raw.powi_scalar(2).sum_dim(2).add_scalar(1e-12).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::kinematics::JointSlot;
    use crate::training::run_config::RunConfig;
    use burn::tensor::Distribution;
    use kinediff_geom::JointKind;
    use rand::SeedableRng;
    use std::path::Path;

    fn values<const D: usize>(t: Tensor<D>) -> Vec<f32> {
        let v: Vec<f32> = t.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
        v
    }

    #[test]
    fn decoder_outputs_have_the_documented_shapes() {
        let device = Device::flex();
        let mut cfg =
            RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap().model;
        let kin = Kinematics {
            n_parts: 3,
            joints: vec![
                JointSlot { name: "hinge".into(), kind: JointKind::Revolute, parent: 0, child: 1, limits: [0.0, 2.0] },
                JointSlot { name: "slide".into(), kind: JointKind::Prismatic, parent: 0, child: 2, limits: [0.0, 0.3] },
            ],
        };
        let (b, q, j, k) = (2, 4, 2, 3);
        let uniform = Distribution::Uniform(-1.0, 1.0);
        let queries = Tensor::<3>::random([b, q, 3], uniform, &device);
        let params = JointParams {
            origin: Tensor::random([b, j, 3], uniform, &device),
            axis: Tensor::random([b, j, 3], uniform, &device),
            state: Tensor::random([b, j], uniform, &device),
        };
        for (every_layer, sized) in [(false, false), (true, false), (false, true)] {
            cfg.latent_every_layer = every_layer;
            cfg.size_normalised = sized;
            let omega = ArticulationDecoder::new(&cfg, &kin, &mut ChaCha8Rng::seed_from_u64(2), &device);
            let f_kg = Tensor::<2>::random([b, cfg.feature_dim], uniform, &device);
            let z = Tensor::<2>::random([b, cfg.latent_dim], uniform, &device);
            let size = omega.predict_size(z.clone());
            assert_eq!(size.is_some(), sized);
            assert_eq!(omega.size_normalised(), sized);
            if let Some(s) = &size {
                assert_eq!(s.packed.dims(), [b, 6]);
            }
            let size = size.as_ref();

            let dec = omega.decode_sdf(f_kg.clone(), queries.clone(), &params, size);
            assert_eq!(dec.part_sdf.dims(), [b, k, q]);
            assert_eq!(dec.sdf.dims(), [b, q]);
            assert_eq!(dec.seg_logits.dims(), [b, q, k]);
            let part_sdf = values(dec.part_sdf);
            let sdf = values(dec.sdf);
            values(dec.seg_logits);
            for (bi, s) in sdf.chunks(q).enumerate() {
                for (qi, &v) in s.iter().enumerate() {
                    let min = (0..k).map(|p| part_sdf[(bi * k + p) * q + qi]).fold(f32::INFINITY, f32::min);
                    assert!((v - min).abs() < 1e-6, "the object SDF is the minimum over parts");
                }
            }
            let part1 = omega.decode_part_sdf(f_kg.clone(), queries.clone(), &params, size, 1);
            assert_eq!(part1.dims(), [b, q]);
            let part1 = values(part1);
            for bi in 0..b {
                for qi in 0..q {
                    assert!(
                        (part1[bi * q + qi] - part_sdf[(bi * k + 1) * q + qi]).abs() < 1e-5,
                        "one part alone as among all"
                    );
                }
            }

            assert_eq!(omega.predict_state(f_kg).dims(), [b, j]);
            let (origin, raw) = omega.predict_joints_raw(z.clone());
            assert_eq!((origin.dims(), raw.dims()), ([b, j, 3], [b, j, 3]));
            let (origin, axis) = omega.predict_joints(z);
            assert_eq!((origin.dims(), axis.dims()), ([b, j, 3], [b, j, 3]));
            assert!(values(axis).chunks(3).all(|a| (a.iter().map(|x| x * x).sum::<f32>() - 1.0).abs() < 1e-4));
        }
    }
}
