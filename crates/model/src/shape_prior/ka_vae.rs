//! The Kinematic-Aware VAE (paper Eq. 1):
//! `F_g = Phi(P)`, `[mu, log sigma^2] = Theta_enc(F_g)`, `Z = mu + sigma * eps`,
//! `alpha = Psi(A)`, `F_kg = Theta_dec(concat(Z, alpha))`, `[SDF_Q, S, A_hat] = Omega(Q | F_kg)`,
//! plus the joint-parameter head of Omega on Z.

use crate::error::Result;
use crate::nn::kinematics::Kinematics;
use crate::nn::mlp::Mlp;
use crate::nn::part_frames::JointParams;
use crate::nn::pointnet::PointNet;
use crate::shape_prior::articulation_decoder::{ArticulationDecoder, Decoded, unit_axes};
use crate::shape_prior::config::ModelConfig;
use crate::shape_prior::size_frame::SizeFrame;
use crate::training::checkpoint::{CheckpointInfo, RunIdentity, load_weights, read_checkpoint_info};
use crate::training::model_kind::KA_VAE_KIND;
use burn::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// Everything one forward pass produces.
#[derive(Clone, Debug)]
pub struct VaeOutput {
    /// Posterior means, `[B, D_z]`.
    pub mu: Tensor<2>,
    /// Posterior log-variances, `[B, D_z]`.
    pub logvar: Tensor<2>,
    /// The latent used for decoding (`mu` when no noise was given), `[B, D_z]`.
    pub z: Tensor<2>,
    /// Part SDFs, object SDF and segmentation logits at the queries.
    pub decoded: Decoded,
    /// Predicted normalised joint states `A_hat`, `[B, J]`.
    pub state: Tensor<2>,
    /// Predicted joint origins (normalised canonical), `[B, J, 3]`.
    pub joint_origin: Tensor<3>,
    /// Predicted unit joint axes, `[B, J, 3]`.
    pub joint_axis: Tensor<3>,
    /// The joint-axis head's output before normalisation, `[B, J, 3]` (what the loss supervises).
    pub joint_axis_raw: Tensor<3>,
    /// The size head's rest-frame box, `[B, 6]` (a size-normalised model only).
    pub size: Option<SizeFrame>,
}

/// The KA-VAE: PointNet Phi, Theta_enc, Psi, Theta_dec and the articulation decoder Omega.
#[derive(Module, Debug)]
pub struct KaVae {
    phi: PointNet,
    theta_enc: Mlp,
    psi: Mlp,
    theta_dec: Mlp,
    omega: ArticulationDecoder,
    latent_dim: usize,
}

impl KaVae {
    /// A freshly initialised model for a category's kinematics, deterministic in `seed`.
    pub fn new(cfg: &ModelConfig, kin: &Kinematics, seed: u64, device: &Device) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let phi = PointNet::new(&cfg.pointnet_widths, &mut rng, device);
        let theta_enc = Mlp::new(&[phi.out_dim(), cfg.enc_hidden, 2 * cfg.latent_dim], &mut rng, device)
            .shift_output_bias(cfg.latent_dim, 2 * cfg.latent_dim, cfg.logvar_init);
        let psi = Mlp::new(&[kin.n_joints().max(1), cfg.psi_hidden, cfg.latent_dim], &mut rng, device);
        let theta_dec = Mlp::new(&[2 * cfg.latent_dim, cfg.dec_hidden, cfg.feature_dim], &mut rng, device);
        let omega = ArticulationDecoder::new(cfg, kin, &mut rng, device);
        Self { phi, theta_enc, psi, theta_dec, omega, latent_dim: cfg.latent_dim }
    }

    /// Loads a KA-VAE checkpoint folder onto `device`, after checking its header against
    /// `expect` (when given).
    pub fn load_checkpoint(
        dir: &Path,
        expect: Option<&RunIdentity>,
        device: &Device,
    ) -> Result<(Self, CheckpointInfo)> {
        let info = read_checkpoint_info(dir, &[KA_VAE_KIND])?;
        if let Some(e) = expect {
            e.check(&info.header, dir)?;
        }
        let fresh = Self::new(&info.config.model, &info.header.kinematics, info.config.train.seed, device);
        Ok((load_weights(dir, fresh)?, info))
    }

    /// Latent size D_z.
    pub fn latent_dim(&self) -> usize {
        self.latent_dim
    }

    /// The kinematic structure the model was built for.
    pub fn kinematics(&self) -> &Kinematics {
        self.omega.kinematics()
    }

    /// The articulation decoder Omega.
    pub fn omega(&self) -> &ArticulationDecoder {
        &self.omega
    }

    /// Complete surface clouds `[B, N, 3]` (normalised canonical) -> `(mu, log sigma^2)`, each
    /// `[B, D_z]` (log-variances clamped to [-12, 6] for stability).
    ///
    /// # Shapes
    ///
    /// - points: `[batch, n_points, 3]`
    /// - output: `(mu [batch, latent_dim], logvar [batch, latent_dim])`
    pub fn encode(&self, points: Tensor<3>) -> (Tensor<2>, Tensor<2>) {
        let h = self.theta_enc.forward(self.phi.forward(points));
        let mu = h.clone().narrow(1, 0, self.latent_dim);
        let logvar = h.narrow(1, self.latent_dim, self.latent_dim).clamp(-12.0, 6.0);
        (mu, logvar)
    }

    /// The reparameterisation trick: `Z = mu + exp(log sigma^2 / 2) * eps`.
    ///
    /// # Shapes
    ///
    /// - mu, logvar, eps: `[batch, latent_dim]`
    /// - output: `[batch, latent_dim]`
    pub fn reparameterise(mu: Tensor<2>, logvar: Tensor<2>, eps: Tensor<2>) -> Tensor<2> {
        mu + logvar.mul_scalar(0.5).exp() * eps
    }

    /// `F_kg = Theta_dec(concat(Z, Psi(A)))` for latents `[B, D_z]` and normalised joint states
    /// `[B, J]`.
    ///
    /// # Shapes
    ///
    /// - z: `[batch, latent_dim]`
    /// - a: `[batch, n_joints]` (`n_joints` at least 1: a jointless category reads one state)
    /// - output: `[batch, feature_dim]`
    pub fn fuse(&self, z: Tensor<2>, a: Tensor<2>) -> Tensor<2> {
        let alpha = self.psi.forward(a);
        self.theta_dec.forward(Tensor::cat(vec![z, alpha], 1))
    }

    /// Decodes latents at normalised joint states `a`: SDFs and segmentation at `queries`
    /// (placed by `params`, normalised by `size` where the model is size-normalised), and the
    /// predicted joint states.
    ///
    /// # Shapes
    ///
    /// - z: `[batch, latent_dim]`
    /// - a: `[batch, n_joints]`
    /// - queries: `[batch, n_queries, 3]`
    /// - params: origin and axis `[batch, n_joints, 3]`, state `[batch, n_joints]`
    /// - size: packed `[batch, 6]`
    /// - output: `(decoded, state [batch, n_joints])`, decoded as [`ArticulationDecoder::decode_sdf`]
    pub fn decode(
        &self,
        z: Tensor<2>,
        a: Tensor<2>,
        queries: Tensor<3>,
        params: &JointParams,
        size: Option<&SizeFrame>,
    ) -> (Decoded, Tensor<2>) {
        let f_kg = self.fuse(z, a);
        let decoded = self.omega.decode_sdf(f_kg.clone(), queries, params, size);
        (decoded, self.omega.predict_state(f_kg))
    }

    /// The whole pass: encode `points`, sample `Z` with `eps` (or take `mu` when `None`), decode
    /// at `queries` for joint states `a` with joint parameters `params`. A size-normalised model
    /// decodes with the true box `size_truth` when given (training), else with its own head's.
    ///
    /// # Shapes
    ///
    /// - points: `[batch, n_points, 3]`
    /// - a: `[batch, n_joints]`
    /// - queries: `[batch, n_queries, 3]`
    /// - params: origin and axis `[batch, n_joints, 3]`, state `[batch, n_joints]`
    /// - eps: `[batch, latent_dim]`
    /// - size_truth: `[batch, 6]`
    /// - output: [`VaeOutput`]: mu, logvar and z `[batch, latent_dim]`; decoded part_sdf
    ///   `[batch, n_parts, n_queries]`, sdf `[batch, n_queries]`, seg_logits
    ///   `[batch, n_queries, n_parts]`; state `[batch, n_joints]`; joint_origin, joint_axis and
    ///   joint_axis_raw `[batch, n_joints, 3]`
    pub fn forward(
        &self,
        points: Tensor<3>,
        a: Tensor<2>,
        queries: Tensor<3>,
        params: &JointParams,
        eps: Option<Tensor<2>>,
        size_truth: Option<Tensor<2>>,
    ) -> VaeOutput {
        let (mu, logvar) = self.encode(points);
        let z = match eps {
            Some(eps) => Self::reparameterise(mu.clone(), logvar.clone(), eps),
            None => mu.clone(),
        };
        let size = self.omega.predict_size(z.clone());
        let decode_size = match (&size, size_truth) {
            (Some(_), Some(t)) => Some(SizeFrame { packed: t }),
            (s, _) => s.clone(),
        };
        let (decoded, state) = self.decode(z.clone(), a, queries, params, decode_size.as_ref());
        let (joint_origin, joint_axis_raw) = self.omega.predict_joints_raw(z.clone());
        let joint_axis = unit_axes(joint_axis_raw.clone());
        VaeOutput { mu, logvar, z, decoded, state, joint_origin, joint_axis, joint_axis_raw, size }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::kinematics::JointSlot;
    use crate::training::run_config::RunConfig;
    use burn::tensor::Distribution;
    use kinediff_geom::JointKind;

    fn finite<const D: usize>(t: Tensor<D>) -> bool {
        t.try_into_vec_as::<f32>().unwrap().iter().all(|x| x.is_finite())
    }

    #[test]
    fn ka_vae_outputs_have_the_documented_shapes() {
        let device = Device::flex();
        let cfg =
            RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap().model;
        let kin = Kinematics {
            n_parts: 3,
            joints: vec![
                JointSlot { name: "hinge".into(), kind: JointKind::Revolute, parent: 0, child: 1, limits: [0.0, 2.0] },
                JointSlot { name: "slide".into(), kind: JointKind::Prismatic, parent: 0, child: 2, limits: [0.0, 0.3] },
            ],
        };
        let vae = KaVae::new(&cfg, &kin, 1, &device);
        let (b, n, q, j, k, d) = (2, 5, 4, 2, 3, cfg.latent_dim);
        assert_eq!(vae.latent_dim(), d);
        let uniform = Distribution::Uniform(-1.0, 1.0);
        let points = Tensor::<3>::random([b, n, 3], uniform, &device);
        let a = Tensor::<2>::random([b, j], Distribution::Uniform(0.0, 1.0), &device);
        let queries = Tensor::<3>::random([b, q, 3], uniform, &device);
        let params = JointParams {
            origin: Tensor::random([b, j, 3], uniform, &device),
            axis: Tensor::random([b, j, 3], uniform, &device),
            state: Tensor::random([b, j], uniform, &device),
        };

        let (mu, logvar) = vae.encode(points.clone());
        assert_eq!((mu.dims(), logvar.dims()), ([b, d], [b, d]));
        let f_kg = vae.fuse(mu.clone(), a.clone());
        assert_eq!(f_kg.dims(), [b, cfg.feature_dim]);
        let (decoded, state) = vae.decode(mu, a.clone(), queries.clone(), &params, None);
        assert_eq!(decoded.part_sdf.dims(), [b, k, q]);
        assert_eq!(decoded.sdf.dims(), [b, q]);
        assert_eq!(decoded.seg_logits.dims(), [b, q, k]);
        assert_eq!(state.dims(), [b, j]);

        let eps = Tensor::<2>::random([b, d], Distribution::Normal(0.0, 1.0), &device);
        let out = vae.forward(points, a, queries, &params, Some(eps), None);
        for t in [&out.mu, &out.logvar, &out.z] {
            assert_eq!(t.dims(), [b, d]);
        }
        assert_eq!(out.decoded.part_sdf.dims(), [b, k, q]);
        assert_eq!(out.decoded.sdf.dims(), [b, q]);
        assert_eq!(out.decoded.seg_logits.dims(), [b, q, k]);
        assert_eq!(out.state.dims(), [b, j]);
        for t in [&out.joint_origin, &out.joint_axis, &out.joint_axis_raw] {
            assert_eq!(t.dims(), [b, j, 3]);
        }
        assert!(finite(out.z) && finite(out.decoded.part_sdf) && finite(out.state) && finite(out.joint_axis));
    }
}
