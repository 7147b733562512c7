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
    pub fn load_checkpoint(dir: &Path, expect: Option<&RunIdentity>, device: &Device) -> Result<(Self, CheckpointInfo)> {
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
    pub fn encode(&self, points: Tensor<3>) -> (Tensor<2>, Tensor<2>) {
        let h = self.theta_enc.forward(self.phi.forward(points));
        let mu = h.clone().narrow(1, 0, self.latent_dim);
        let logvar = h.narrow(1, self.latent_dim, self.latent_dim).clamp(-12.0, 6.0);
        (mu, logvar)
    }

    /// The reparameterisation trick: `Z = mu + exp(log sigma^2 / 2) * eps`.
    pub fn reparameterise(mu: Tensor<2>, logvar: Tensor<2>, eps: Tensor<2>) -> Tensor<2> {
        mu + logvar.mul_scalar(0.5).exp() * eps
    }

    /// `F_kg = Theta_dec(concat(Z, Psi(A)))` for latents `[B, D_z]` and normalised joint states
    /// `[B, J]`.
    pub fn fuse(&self, z: Tensor<2>, a: Tensor<2>) -> Tensor<2> {
        let alpha = self.psi.forward(a);
        self.theta_dec.forward(Tensor::cat(vec![z, alpha], 1))
    }

    /// Decodes latents at normalised joint states `a`: SDFs and segmentation at `queries`
    /// (placed by `params`), and the predicted joint states.
    pub fn decode(&self, z: Tensor<2>, a: Tensor<2>, queries: Tensor<3>, params: &JointParams) -> (Decoded, Tensor<2>) {
        let f_kg = self.fuse(z, a);
        let decoded = self.omega.decode_sdf(f_kg.clone(), queries, params);
        (decoded, self.omega.predict_state(f_kg))
    }

    /// The whole pass: encode `points`, sample `Z` with `eps` (or take `mu` when `None`), decode
    /// at `queries` for joint states `a` with joint parameters `params`.
    pub fn forward(
        &self,
        points: Tensor<3>,
        a: Tensor<2>,
        queries: Tensor<3>,
        params: &JointParams,
        eps: Option<Tensor<2>>,
    ) -> VaeOutput {
        let (mu, logvar) = self.encode(points);
        let z = match eps {
            Some(eps) => Self::reparameterise(mu.clone(), logvar.clone(), eps),
            None => mu.clone(),
        };
        let (decoded, state) = self.decode(z.clone(), a, queries, params);
        let (joint_origin, joint_axis_raw) = self.omega.predict_joints_raw(z.clone());
        let joint_axis = unit_axes(joint_axis_raw.clone());
        VaeOutput { mu, logvar, z, decoded, state, joint_origin, joint_axis, joint_axis_raw }
    }
}
