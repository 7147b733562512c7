//! A trained KA-VAE loaded for inference: encode a complete cloud into Z, read the joints from
//! Z, and decode part SDFs, labels and joint states at any joint state (generation).
//!
//! Inputs and outputs of this API are in canonical metres (the dataset's canonical frame); the
//! normalisation by the category scale happens inside.

use crate::error::{ModelError, Result};
use crate::nn::kinematics::Kinematics;
use crate::nn::part_frames::JointParams;
use crate::shape_prior::config::MeshConfig;
use crate::shape_prior::ka_vae::KaVae;
use crate::shape_prior::meshing::{PartField, PartMeshes, mesh_parts};
use crate::shape_prior::size_frame::SizeFrame;
use crate::training::checkpoint::{CheckpointInfo, read_checkpoint_info, resolve_checkpoint};
use crate::training::device::DeviceChoice;
use crate::training::device::{host, inference_device};
use crate::training::host_adam::HostAdam;
use crate::training::model_kind::KA_VAE_KIND;
use burn::prelude::*;
use glam::Vec3;
use kinediff_data::dataset::derive_seed;
use kinediff_geom::{Joint, KinematicTree};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A KA-VAE checkpoint on the inference device, and on its autodiff twin for latent fits.
#[derive(Debug)]
pub struct TrainedVae {
    model: KaVae,
    fit_model: KaVae,
    /// The checkpoint's header and config.
    pub info: CheckpointInfo,
    device: Device,
    fit_device: Device,
}

/// Test-time refinement of an encoded latent against its own input cloud (the decoder fixed).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LatentFit {
    /// Adam iterations on Z (0: the encoder's latent as it is).
    pub iterations: usize,
    /// Adam learning rate.
    pub lr: f32,
    /// Cloud points drawn once for the fit.
    pub points: usize,
    /// Weight of the squared distance to the encoder's latent.
    pub pull: f32,
}

/// A fitted latent and how well it fits.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FittedLatent {
    /// The refined latent.
    pub z: Vec<f32>,
    /// Mean |object SDF| at the fit's points (metres), before and after.
    pub mean_abs_sdf_m: [f32; 2],
}

impl LatentFit {
    /// Whether the settings can run: a positive finite learning rate, a finite pull of at least 0
    /// and at least one point.
    pub fn is_usable(&self) -> bool {
        self.lr > 0.0 && self.lr.is_finite() && self.pull >= 0.0 && self.pull.is_finite() && self.points > 0
    }
}

impl Default for LatentFit {
    fn default() -> Self {
        // Measured on the laptop (docs/history/results-2026.md, "Fitting the latent to the input
        // cloud"): a weaker pull lets Z leave the training manifold (generation worsens), a
        // stronger one holds it at the start.
        Self { iterations: 0, lr: 0.02, points: 2048, pull: 0.001 }
    }
}

impl TrainedVae {
    /// Loads a run folder's latest checkpoint, or the checkpoint folder `path` itself.
    pub fn load(path: &Path) -> Result<Self> {
        let dir = resolve_checkpoint(path, "kinediff train vae")?;
        let probe = read_checkpoint_info(&dir, &[KA_VAE_KIND])?;
        // A model trained on the GPU still runs on the CPU when this build has no GPU backend.
        let device = inference_device(probe.config.train.device).or_else(|_| inference_device(DeviceChoice::Cpu))?;
        let (model, info) = KaVae::load_checkpoint(&dir, None, &device)?;
        let fit_device = device.clone().autodiff();
        let fit_model = KaVae::load_checkpoint(&dir, None, &fit_device)?.0.no_grad();
        Ok(Self { model, fit_model, info, device, fit_device })
    }

    /// Category the model was trained on.
    pub fn category(&self) -> &str {
        &self.info.header.category
    }

    /// Category scale `s_cat` (metres per normalised unit).
    pub fn scale(&self) -> f32 {
        self.info.header.scale
    }

    /// The category's kinematic structure and joint limits.
    pub fn kinematics(&self) -> &Kinematics {
        &self.info.header.kinematics
    }

    /// Part names (index = label).
    pub fn part_names(&self) -> &[String] {
        &self.info.header.part_names
    }

    /// Latent size D_z.
    pub fn latent_dim(&self) -> usize {
        self.model.latent_dim()
    }

    /// The meshing settings of the run config.
    pub fn mesh_config(&self) -> &MeshConfig {
        &self.info.config.mesh
    }

    /// Replaces the meshing settings (e.g. a finer lattice), refusing invalid ones.
    pub fn set_mesh_config(&mut self, cfg: MeshConfig) -> Result<()> {
        cfg.validate().map_err(|what| ModelError::config("<mesh settings>", what))?;
        self.info.config.mesh = cfg;
        Ok(())
    }

    /// The posterior mean Z of a complete surface cloud (canonical metres). The cloud is
    /// resampled to the trained `points_per_cloud` with a generator seeded by `seed`.
    pub fn encode(&self, cloud: &[Vec3], seed: u64) -> Result<Vec<f32>> {
        check_cloud(cloud, "encode")?;
        let n = self.info.config.train.points_per_cloud;
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0xE4C]));
        let s = self.scale();
        let mut v = Vec::with_capacity(3 * n);
        for _ in 0..n {
            // Uniform with replacement, as the training batches draw their clouds.
            let p = cloud[rng.random_range(0..cloud.len())];
            v.extend_from_slice(&(p / s).to_array());
        }
        let pts = Tensor::<3>::from_data(TensorData::new(v, [1, n, 3]), &self.device);
        let (mu, _) = self.model.encode(pts);
        host(mu)
    }

    fn latent(&self, z: &[f32]) -> Result<Tensor<2>> {
        if z.len() != self.latent_dim() || z.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Invalid(format!(
                "latent has {} values (finite: {}), the model needs {} finite values",
                z.len(),
                z.iter().all(|v| v.is_finite()),
                self.latent_dim()
            )));
        }
        Ok(Tensor::from_data(TensorData::new(z.to_vec(), [1, z.len()]), &self.device))
    }

    /// The joints the joint-parameter head reads from Z, as a kinematic tree in canonical metres
    /// with the category's limits.
    pub fn joints_from_latent(&self, z: &[f32]) -> Result<KinematicTree> {
        let (origin, axis) = self.model.omega().predict_joints(self.latent(z)?);
        let (origin, axis) = (host(origin)?, host(axis)?);
        let kin = self.kinematics();
        let joints = kin
            .joints
            .iter()
            .enumerate()
            .map(|(j, s)| Joint {
                name: s.name.clone(),
                kind: s.kind,
                parent: s.parent,
                child: s.child,
                axis: Vec3::from_slice(&axis[3 * j..3 * j + 3]).normalize_or(Vec3::Y),
                origin: Vec3::from_slice(&origin[3 * j..3 * j + 3]) * self.scale(),
                limits: s.limits,
            })
            .collect();
        KinematicTree::new(kin.n_parts, joints)
            .map_err(|e| ModelError::Invalid(format!("the joints predicted from the latent are invalid: {e}")))
    }

    /// The decoded field of latent `z` at joint states `q` (radians / metres), the part frames
    /// placed by `joints` (e.g. [`Self::joints_from_latent`] or ground truth).
    pub fn field(&self, z: &[f32], q: &[f32], joints: &KinematicTree) -> Result<DecodedField<'_>> {
        let (a, params) = self.articulation(q, joints, &self.device)?;
        let z = self.latent(z)?;
        let size = self.model.omega().predict_size(z.clone());
        let f_kg = self.model.fuse(z, a);
        Ok(DecodedField { vae: self, f_kg, params, size })
    }

    /// The normalised joint states and part frames of `q` on `joints`, on `device`.
    fn articulation(&self, q: &[f32], joints: &KinematicTree, device: &Device) -> Result<(Tensor<2>, JointParams)> {
        self.kinematics().check_same_structure(joints, "the joint tree")?;
        if q.len() != joints.n_joints() || q.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Invalid(format!(
                "{} joint values {:?} given for {} joints",
                q.len(),
                q,
                joints.n_joints()
            )));
        }
        let a = self.kinematics().normalise_state(q);
        let a = Tensor::<2>::from_data(TensorData::new(a, [1, q.len().max(1)]), device);
        Ok((a, JointParams::from_trees(&[joints], &[q.to_vec()], self.scale(), device)?))
    }

    /// Refines the latent `z` of `cloud` (canonical metres, seen at joint states `q` with the
    /// part frames of `joints`) so that the decoded surface passes through the cloud: Adam on
    /// the mean |object SDF| at `fit.points` of its points plus `fit.pull` times the squared
    /// distance to `z`, the iterate with the lowest such objective returned (never above the
    /// start's). The decoder and the joints stay as they are.
    pub fn fit_latent(
        &self,
        z: &[f32],
        cloud: &[Vec3],
        q: &[f32],
        joints: &KinematicTree,
        fit: &LatentFit,
        seed: u64,
    ) -> Result<FittedLatent> {
        self.latent(z)?;
        check_cloud(cloud, "latent fit")?;
        let dev = &self.fit_device;
        let (a, params) = self.articulation(q, joints, dev)?;
        if fit.iterations == 0 {
            return Ok(FittedLatent { z: z.to_vec(), mean_abs_sdf_m: [f32::NAN; 2] });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0xF17]));
        let s = self.scale();
        let n = fit.points.max(1);
        let v: Vec<f32> = (0..n).flat_map(|_| (cloud[rng.random_range(0..cloud.len())] / s).to_array()).collect();
        // The points in two halves, decoded on two threads at once: one small batch leaves the
        // backend's own threads half idle (docs/RESULTS.md "Times and memory").
        let halves: Vec<Tensor<3>> = v
            .chunks(3 * n.div_ceil(2))
            .map(|h| Tensor::<3>::from_data(TensorData::new(h.to_vec(), [1, h.len() / 3, 3]), dev))
            .collect();
        // Mean |SDF| (normalised units) of one half at `cur`, and its gradient unless `last`.
        let half_fit = |x: &Tensor<3>, cur: &[f32], last: bool| -> Result<(f32, Vec<f32>)> {
            let zt = Tensor::<2>::from_data(TensorData::new(cur.to_vec(), [1, cur.len()]), dev).require_grad();
            let omega = self.fit_model.omega();
            let size = omega.predict_size(zt.clone());
            let m = omega
                .decode_sdf(self.fit_model.fuse(zt.clone(), a.clone()), x.clone(), &params, size.as_ref())
                .sdf
                .abs()
                .mean();
            let value = host(m.clone().detach())?[0];
            if last {
                return Ok((value, Vec::new()));
            }
            let g = zt.grad(&m.backward()).map(host).transpose()?.unwrap_or_else(|| vec![0.0; cur.len()]);
            Ok((value, g))
        };
        let mut cur = z.to_vec();
        // Adam can step uphill; the iterate with the lowest objective is returned, so the fit
        // never leaves Z worse than it started by its own measure. Each iterate's mean |SDF| is
        // read with its objective, so the figures before and after cost no decoding of their own.
        let (mut best, mut best_objective, mut best_mean_abs, mut before) =
            (cur.clone(), f32::INFINITY, f32::NAN, f32::NAN);
        let mut adam = HostAdam::new(cur.len(), fit.lr);
        for i in 0..=fit.iterations {
            let last = i == fit.iterations;
            let parts: Vec<(f32, Vec<f32>)> =
                halves.par_iter().map(|x| half_fit(x, &cur, last)).collect::<Result<_>>()?;
            // Each half's mean weighs by its share of the points; the pull is taken on the host.
            let (mut mean_abs, mut g) = (0f32, vec![0f32; cur.len()]);
            for ((m, gh), x) in parts.into_iter().zip(&halves) {
                let w = x.dims()[1] as f32 / n as f32;
                mean_abs += w * m;
                g.iter_mut().zip(&gh).for_each(|(g, gh)| *g += w * gh);
            }
            let pull: f32 = cur.iter().zip(z).map(|(c, z0)| (c - z0) * (c - z0)).sum::<f32>() * fit.pull;
            let (mean_abs_now, value) = (mean_abs * s, mean_abs + pull);
            if i == 0 {
                before = mean_abs_now;
            }
            if value < best_objective {
                (best, best_objective, best_mean_abs) = (cur.clone(), value, mean_abs_now);
            }
            if last {
                break;
            }
            g.iter_mut().zip(cur.iter().zip(z)).for_each(|(g, (c, z0))| *g += 2.0 * fit.pull * (c - z0));
            adam.step(&mut cur, &g);
            if cur.iter().any(|v| !v.is_finite()) {
                return Err(ModelError::Invalid(format!(
                    "latent fit: the latent became non-finite (learning rate {} too high?)",
                    fit.lr
                )));
            }
        }
        Ok(FittedLatent { z: best, mean_abs_sdf_m: [before, best_mean_abs] })
    }

    /// The joint-state head's reading of `z` at joint states `q` (radians / metres).
    pub fn predicted_state(&self, field: &DecodedField<'_>) -> Result<Vec<f32>> {
        let a = host(self.model.omega().predict_state(field.f_kg.clone()))?;
        Ok(self.kinematics().denormalise_state(&a))
    }

    /// Meshes a decoded field (canonical metres) with the run's meshing settings.
    pub fn mesh(&self, field: &DecodedField<'_>) -> Result<PartMeshes> {
        mesh_parts(field, self.mesh_config(), self.scale())
    }
}

/// Refuses an empty cloud or a non-finite point, naming `what` was given it.
fn check_cloud(cloud: &[Vec3], what: &str) -> Result<()> {
    if cloud.is_empty() {
        return Err(ModelError::Invalid(format!("{what}: the input cloud is empty")));
    }
    if let Some(i) = cloud.iter().position(|p| !p.is_finite()) {
        return Err(ModelError::Invalid(format!("{what}: point {i} of the input cloud is not finite ({})", cloud[i])));
    }
    Ok(())
}

/// A latent decoded at one joint state: part SDFs at any point.
#[derive(Debug)]
pub struct DecodedField<'a> {
    vae: &'a TrainedVae,
    f_kg: Tensor<2>,
    params: JointParams,
    size: Option<SizeFrame>,
}

impl DecodedField<'_> {
    /// Object SDF (metres) and part label (the segmentation head's argmax) of points in
    /// canonical metres.
    pub fn sdf_and_labels(&self, points: &[Vec3]) -> Result<(Vec<f32>, Vec<u32>)> {
        let s = self.vae.scale();
        let k = self.n_parts();
        let norm: Vec<Vec3> = points.iter().map(|p| *p / s).collect();
        let (mut sdf, mut labels) = (Vec::with_capacity(points.len()), Vec::with_capacity(points.len()));
        for chunk in norm.chunks(self.vae.mesh_config().chunk) {
            for r in self.part_sdf(chunk)?.chunks_exact(k) {
                let i = crate::shape_prior::meshing::argmin(r);
                labels.push(i as u32);
                sdf.push(r[i] * s);
            }
        }
        Ok((sdf, labels))
    }
}

impl PartField for DecodedField<'_> {
    fn n_parts(&self) -> usize {
        self.vae.kinematics().n_parts
    }

    fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
        let n = points.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let v: Vec<f32> = points.iter().flat_map(|p| p.to_array()).collect();
        let q = Tensor::<3>::from_data(TensorData::new(v, [1, n, 3]), &self.vae.device);
        let d = self.vae.model.omega().decode_sdf(self.f_kg.clone(), q, &self.params, self.size.as_ref());
        // [1, K, N] -> [N, K]
        host(d.part_sdf.reshape([self.n_parts(), n]).swap_dims(0, 1))
    }

    fn part_sdf_one(&self, points: &[Vec3], part: usize) -> Result<Vec<f32>> {
        let n = points.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let v: Vec<f32> = points.iter().flat_map(|p| p.to_array()).collect();
        let q = Tensor::<3>::from_data(TensorData::new(v, [1, n, 3]), &self.vae.device);
        host(self.vae.model.omega().decode_part_sdf(self.f_kg.clone(), q, &self.params, self.size.as_ref(), part))
    }
}
