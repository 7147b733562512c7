//! A trained A-SDF-style baseline loaded for inference: A-SDF's test-time protocol — a shape
//! code and a joint state optimised to fit one observation given in the (ground-truth)
//! canonical frame — and meshing of the fitted SDF at any joint state.
//!
//! The observation gives SDF samples the way DeepSDF's partial-view experiments do: the observed
//! points at 0, and free-space points moved from them toward the camera by `d`, at `+d` (an
//! upper bound of the true distance, exact for surfaces facing the camera).

use crate::baselines::asdf::config::AsdfConfig;
use crate::baselines::asdf::net::AsdfNet;
use crate::baselines::asdf::train::{CodeRows, asdf_section};
use crate::error::{ModelError, Result};
use crate::nn::kinematics::Kinematics;
use crate::pose::preprocess::subsample;
use crate::shape_prior::config::MeshConfig;
use crate::shape_prior::meshing::{PartField, PartMeshes, mesh_parts};
use crate::training::checkpoint::{CheckpointInfo, load_weights, read_checkpoint_info, resolve_checkpoint};
use crate::training::device::DeviceChoice;
use crate::training::device::{host, inference_device};
use crate::training::host_adam::HostAdam;
use crate::training::model_kind::ASDF_KIND;
use burn::prelude::*;
use kinediff_data::files::read_json;
use kinediff_geom::Vec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// An A-SDF checkpoint: the network on the plain device (meshing) and on the autodiff device
/// with its weights frozen (fitting).
#[derive(Debug)]
pub struct TrainedAsdf {
    net: AsdfNet,
    fit_net: AsdfNet,
    /// The checkpoint's header and config.
    pub info: CheckpointInfo,
    cfg: AsdfConfig,
    mean_code: Vec<f32>,
    /// Which instance each training code belongs to.
    pub rows: CodeRows,
    device: Device,
    fit_device: Device,
}

/// The result of fitting one observation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AsdfFit {
    /// The fitted shape code.
    pub code: Vec<f32>,
    /// The fitted joint states (radians / metres).
    pub q: Vec<f32>,
    /// The objective before and after the iterations.
    pub objective: [f32; 2],
    /// Wall time (ms).
    pub ms: f64,
}

impl TrainedAsdf {
    /// Loads an A-SDF run folder's latest checkpoint, or the checkpoint folder `path` itself.
    pub fn load(path: &Path) -> Result<Self> {
        let dir = resolve_checkpoint(path, "kinediff train asdf")?;
        let info = read_checkpoint_info(&dir, &[ASDF_KIND])?;
        let cfg = asdf_section(&info.config)?.clone();
        let rows: CodeRows = read_json(&dir.join("codes.json"))?;
        let device = inference_device(cfg.train.device).or_else(|_| inference_device(DeviceChoice::Cpu))?;
        let fit_device = device.clone().autodiff();
        let n_joints = info.header.n_joints;
        let fresh = |d: &Device| AsdfNet::new(&cfg.model, rows.instances.len(), n_joints, cfg.train.seed, d);
        let net = load_weights(&dir, fresh(&device))?;
        let fit_net = load_weights(&dir, fresh(&fit_device))?.no_grad();
        let codes = host(net.all_codes())?;
        let d = cfg.model.code_dim;
        let n = (codes.len() / d.max(1)).max(1) as f32;
        let mean_code = (0..d).map(|i| codes.iter().skip(i).step_by(d).sum::<f32>() / n).collect();
        Ok(Self { net, fit_net, info, cfg, mean_code, rows, device, fit_device })
    }

    /// Category the model was trained on.
    pub fn category(&self) -> &str {
        &self.info.header.category
    }

    /// The category scale (metres per normalised unit).
    pub fn scale(&self) -> f32 {
        self.info.header.scale
    }

    /// The category's joints and limits.
    pub fn kinematics(&self) -> &Kinematics {
        &self.info.header.kinematics
    }

    /// The A-SDF config of the run.
    pub fn config(&self) -> &AsdfConfig {
        &self.cfg
    }

    /// The run's meshing settings.
    pub fn mesh_config(&self) -> &MeshConfig {
        &self.info.config.mesh
    }

    /// Fits a code and joint states to observed points in the normalised canonical frame, seen
    /// from `camera` (the camera centre in that frame): Adam on the code and the normalised
    /// joint states (kept within the limits), started from the mean training code and the best
    /// of five evenly spaced joint states; with `known_q` the joint states are given and only
    /// the code is fitted.
    pub fn fit(&self, observed: &[Vec3], camera: Vec3, known_q: Option<&[f32]>, seed: u64) -> Result<AsdfFit> {
        if observed.is_empty() {
            return Err(ModelError::Invalid("A-SDF fit: the observation has no point".into()));
        }
        if let Some(i) = observed.iter().position(|p| !p.is_finite()) {
            return Err(ModelError::Invalid(format!("A-SDF fit: point {i} is not finite ({})", observed[i])));
        }
        let t0 = Instant::now();
        let f = &self.cfg.fit;
        let clamp = self.cfg.train.sdf_clamp;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut pts = subsample(observed, f.surface_points, &mut rng);
        let mut target = vec![0.0f32; pts.len()];
        for _ in 0..f.free_points {
            let p = observed[rng.random_range(0..observed.len())];
            let dir = (camera - p).normalize_or_zero();
            let d = rng.random_range(0.0..f.free_max);
            pts.push(p + dir * d);
            target.push(d.min(clamp));
        }
        let n = pts.len();
        let dev = &self.fit_device;
        let x = Tensor::<3>::from_data(TensorData::new(pts.iter().flat_map(|p| p.to_array()).collect::<Vec<f32>>(), [1, n, 3]), dev);
        let tgt = Tensor::<2>::from_data(TensorData::new(target, [1, n]), dev);
        let j = self.fit_net.n_joints();
        let dz = self.cfg.model.code_dim;
        let objective = |code: &[f32], a: &[f32], grad: bool| -> Result<(f32, Vec<f32>, Vec<f32>)> {
            let mut c = Tensor::<2>::from_data(TensorData::new(code.to_vec(), [1, dz]), dev);
            let mut s = Tensor::<2>::from_data(TensorData::new(a.to_vec(), [1, j]), dev);
            if grad {
                c = c.require_grad();
                s = s.require_grad();
            }
            let pred = self.fit_net.forward(x.clone(), c.clone(), s.clone()).clamp(-clamp, clamp);
            let loss = (pred - tgt.clone()).abs().mean() + c.clone().powi_scalar(2).sum().mul_scalar(f.code_reg);
            let value = host(loss.clone().detach())?.first().copied().unwrap_or(f32::NAN);
            if !grad {
                return Ok((value, Vec::new(), Vec::new()));
            }
            let grads = loss.backward();
            let gc = c.grad(&grads).map(host).transpose()?.unwrap_or_else(|| vec![0.0; dz]);
            let gs = s.grad(&grads).map(host).transpose()?.unwrap_or_else(|| vec![0.0; j]);
            Ok((value, gc, gs))
        };
        let mut code = self.mean_code.clone();
        let known_a = match known_q {
            Some(q) if q.len() == self.kinematics().n_joints() && q.iter().all(|v| v.is_finite()) => {
                let a = self.kinematics().normalise_state(q);
                Some(if a.is_empty() { vec![0.0] } else { a })
            }
            Some(q) => {
                return Err(ModelError::Invalid(format!(
                    "A-SDF fit: {} joint values {q:?} given for {} joints",
                    q.len(),
                    self.kinematics().n_joints()
                )));
            }
            None => None,
        };
        // Otherwise the best of five joint states for every joint at once (A-SDF starts from a guess).
        let mut a = known_a.clone().unwrap_or_else(|| vec![0.5f32; j]);
        let mut best = objective(&code, &a, false)?.0;
        if known_a.is_none() {
            for guess in [0.1f32, 0.3, 0.7, 0.9] {
                let v = objective(&code, &vec![guess; j], false)?.0;
                if v < best {
                    best = v;
                    a = vec![guess; j];
                }
            }
        }
        let start = best;
        let mut params: Vec<f32> = code.iter().chain(&a).copied().collect();
        let mut adam = HostAdam::new(params.len(), f.lr as f32);
        for _ in 0..f.iterations {
            let (_, gc, gs) = objective(&params[..dz], &params[dz..], true)?;
            let gs = if known_a.is_some() { vec![0.0; gs.len()] } else { gs };
            let g: Vec<f32> = gc.into_iter().chain(gs).collect();
            adam.step(&mut params, &g);
            for v in &mut params[dz..] {
                *v = v.clamp(0.0, 1.0);
            }
        }
        let end = objective(&params[..dz], &params[dz..], false)?.0;
        code = params[..dz].to_vec();
        a = params[dz..].to_vec();
        let q = self.kinematics().denormalise_state(&a);
        Ok(AsdfFit { code, q, objective: [start, end], ms: t0.elapsed().as_secs_f64() * 1e3 })
    }

    /// The SDF of `code` at joint states `q` (radians / metres), as a one-part field.
    pub fn field(&self, code: &[f32], q: &[f32]) -> Result<AsdfField<'_>> {
        let j = self.kinematics().n_joints();
        if code.len() != self.cfg.model.code_dim || q.len() != j || q.iter().chain(code).any(|v| !v.is_finite()) {
            return Err(ModelError::Invalid(format!(
                "A-SDF field: a code of {} values and {} joint values given, {} and {j} expected (finite)",
                code.len(),
                q.len(),
                self.cfg.model.code_dim
            )));
        }
        let a = self.kinematics().normalise_state(q);
        let a = if a.is_empty() { vec![0.0] } else { a };
        let n = a.len();
        Ok(AsdfField {
            model: self,
            code: Tensor::<2>::from_data(TensorData::new(code.to_vec(), [1, code.len()]), &self.device),
            a: Tensor::<2>::from_data(TensorData::new(a, [1, n]), &self.device),
        })
    }

    /// Meshes a fitted field (canonical metres; one part).
    pub fn mesh(&self, field: &AsdfField<'_>) -> Result<PartMeshes> {
        mesh_parts(field, self.mesh_config(), self.scale())
    }
}

/// A code at one joint state: the object SDF at any point.
#[derive(Debug)]
pub struct AsdfField<'a> {
    model: &'a TrainedAsdf,
    code: Tensor<2>,
    a: Tensor<2>,
}

impl PartField for AsdfField<'_> {
    fn n_parts(&self) -> usize {
        1
    }

    fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
        let n = points.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let v: Vec<f32> = points.iter().flat_map(|p| p.to_array()).collect();
        let x = Tensor::<3>::from_data(TensorData::new(v, [1, n, 3]), &self.model.device);
        host(self.model.net.forward(x, self.code.clone(), self.a.clone()))
    }
}
