//! A trained pose and joint model loaded for inference: one camera-frame cloud in, the base
//! pose, the joints and every part's pose out (with the hypotheses' spread for the score model).
//!
//! The score model samples `hypotheses` states in one batch by the probability-flow ODE, with
//! the condition feature computed once per cloud, and aggregates them ([`crate::pose::aggregate`]);
//! the baseline regresses one state.

use crate::baselines::pose_regression::RegressionNet;
use crate::error::{ModelError, Result};
use crate::pose::aggregate::{PoseSpread, aggregate, modes};
use crate::pose::config::{PoseConfig, PoseSampleConfig};
use crate::pose::pf_ode::{PfOdeOptions, sample_pf_ode};
use crate::pose::preprocess::prepare_cloud;
use crate::pose::score_net::ScoreNet;
use crate::pose::state::{ArticulatedPose, PoseLayout};
use crate::pose::train::{PoseMethod, pose_section};
use crate::pose::ve_sde::VeSde;
use crate::training::checkpoint::{CheckpointInfo, load_weights, read_checkpoint_info, resolve_checkpoint};
use crate::training::device::DeviceChoice;
use crate::training::device::{host, inference_device};
use crate::training::model_kind::{POSE_REGRESSION_KIND, POSE_SCORE_KIND};
use burn::prelude::*;
use kinediff_geom::{Pose, Vec3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// The network of a pose checkpoint.
#[derive(Debug)]
enum PoseNet {
    Score(ScoreNet),
    Regression(RegressionNet),
}

/// A pose checkpoint on the inference device.
#[derive(Debug)]
pub struct TrainedPose {
    net: PoseNet,
    /// The checkpoint's header and config.
    pub info: CheckpointInfo,
    pose: PoseConfig,
    layout: PoseLayout,
    device: Device,
}

/// One cloud's estimate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseResult {
    /// Base pose, joints (canonical frame) and joint states.
    pub estimate: ArticulatedPose,
    /// Every part's pose in the camera (kinematic chaining).
    pub part_poses: Vec<Pose>,
    /// How far the hypotheses spread (score model only).
    pub spread: Option<PoseSpread>,
    /// The hypotheses' other rotation modes, densest first, each with its share of them (score
    /// model only; empty when every hypothesis is in the estimate's mode). A symmetric object
    /// seen end on gives its flip here.
    #[serde(default)]
    pub other_modes: Vec<PoseMode>,
    /// Score evaluations of the solve (0 for the baseline).
    pub nfe: usize,
    /// Time of the condition encoder (ms).
    pub encode_ms: f64,
    /// Time of sampling or regression and aggregation (ms).
    pub sample_ms: f64,
}

/// One further rotation mode of the pose hypotheses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseMode {
    /// The mode's estimate.
    pub estimate: ArticulatedPose,
    /// Its share of the hypotheses.
    pub fraction: f32,
}

impl TrainedPose {
    /// Loads a pose run folder's latest checkpoint, or the checkpoint folder `path` itself.
    pub fn load(path: &Path) -> Result<Self> {
        let dir = resolve_checkpoint(path, "kinediff train pose")?;
        let info = read_checkpoint_info(&dir, &[POSE_SCORE_KIND, POSE_REGRESSION_KIND])?;
        let pose = pose_section(&info.config)?.clone();
        let device = inference_device(pose.train.device).or_else(|_| inference_device(DeviceChoice::Cpu))?;
        let layout = PoseLayout::new(info.header.kinematics.clone(), info.header.scale);
        let jd = layout.joint_dim();
        let net = match PoseMethod::from_kind(&info.header.model) {
            Some(PoseMethod::Score) => PoseNet::Score(load_weights(&dir, ScoreNet::new(&pose.model, jd, pose.train.seed, &device))?),
            _ => PoseNet::Regression(load_weights(&dir, RegressionNet::new(&pose.model, jd, pose.train.seed, &device))?),
        };
        Ok(Self { net, info, pose, layout, device })
    }

    /// Category the model was trained on.
    pub fn category(&self) -> &str {
        &self.info.header.category
    }

    /// Score model or baseline.
    pub fn method(&self) -> PoseMethod {
        match self.net {
            PoseNet::Score(_) => PoseMethod::Score,
            PoseNet::Regression(_) => PoseMethod::Regression,
        }
    }

    /// The state layout (kinematics and scale).
    pub fn layout(&self) -> &PoseLayout {
        &self.layout
    }

    /// The sampling settings in use.
    pub fn sample_config(&self) -> &PoseSampleConfig {
        &self.pose.sample
    }

    /// Replaces the sampling settings (they change no weight).
    pub fn set_sample_config(&mut self, sample: PoseSampleConfig) {
        self.pose.sample = sample;
    }

    /// Fewest observed points accepted.
    pub fn min_points(&self) -> usize {
        self.pose.train.min_points.max(1)
    }

    /// Estimates the articulated pose of a camera-frame cloud (metres); `seed` fixes the
    /// subsample and the hypotheses. Empty, non-finite or too small clouds are refused.
    pub fn estimate(&self, points: &[Vec3], seed: u64) -> Result<PoseResult> {
        if let Some(i) = points.iter().position(|p| !p.is_finite()) {
            return Err(ModelError::Invalid(format!("point {i} of the cloud is not finite ({})", points[i])));
        }
        if points.len() < self.min_points() {
            return Err(ModelError::Invalid(format!(
                "the cloud has {} points; the pose model needs at least {}",
                points.len(),
                self.min_points()
            )));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = self.pose.model.points;
        let (cloud, centroid) = prepare_cloud(points, n, self.layout.scale, &mut rng);
        let cloud = Tensor::<3>::from_data(TensorData::new(cloud, [1, n, 3]), &self.device);
        let t0 = Instant::now();
        let (estimate, spread, other_modes, nfe, encode_ms) = match &self.net {
            PoseNet::Regression(net) => {
                let x: Vec<f32> = host(net.forward(cloud))?;
                (self.layout.decode(&x, centroid), None, Vec::new(), 0, 0.0)
            }
            PoseNet::Score(net) => {
                let cond = net.condition(cloud);
                // Read back so that the time measured is the encoder's, not queued work.
                host(cond.clone())?;
                let encode_ms = t0.elapsed().as_secs_f64() * 1e3;
                let (hyps, nfe) = self.sample_hypotheses(net, cond, &mut rng)?;
                let hyps: Vec<ArticulatedPose> =
                    hyps.chunks_exact(self.layout.dim()).map(|x| self.layout.decode(x, centroid)).collect();
                let (est, spread) = aggregate(&hyps, self.pose.sample.mode_angle_deg);
                let others = modes(&hyps, self.pose.sample.mode_angle_deg).into_iter().skip(1);
                let others = others.map(|(estimate, fraction)| PoseMode { estimate, fraction }).collect();
                (est, Some(spread), others, nfe, encode_ms)
            }
        };
        let total_ms = t0.elapsed().as_secs_f64() * 1e3;
        Ok(PoseResult {
            part_poses: estimate.part_poses(),
            estimate,
            spread,
            other_modes,
            nfe,
            encode_ms,
            sample_ms: total_ms - encode_ms,
        })
    }

    /// `hypotheses` states from the probability-flow ODE for one condition feature `[1, C]`.
    fn sample_hypotheses(&self, net: &ScoreNet, cond: Tensor<2>, rng: &mut ChaCha8Rng) -> Result<(Vec<f32>, usize)> {
        let s = &self.pose.sample;
        let (h, d) = (s.hypotheses, self.layout.dim());
        let sde = VeSde::new(self.pose.train.sigma_min as f64, self.pose.train.sigma_max as f64);
        let c = cond.dims()[1];
        let cond = cond.expand([h, c]);
        let x1: Vec<f32> =
            (0..h * d).map(|_| { let v: f32 = StandardNormal.sample(rng); v * self.pose.train.sigma_max }).collect();
        let score = |t: f64, x: &[f32]| -> Vec<f32> {
            let sigma = sde.sigma(t) as f32;
            let xt = Tensor::<2>::from_data(TensorData::new(x.to_vec(), [h, d]), &self.device);
            let tt = Tensor::<2>::full([h, 1], t as f32, &self.device);
            let st = Tensor::<2>::full([h, 1], sigma, &self.device);
            let out = net.score(cond.clone(), xt, tt, st);
            out.try_into_vec_as().unwrap_or_else(|_| vec![0.0; h * d])
        };
        let opts = PfOdeOptions { rtol: s.rtol, atol: s.atol, t_end: s.t_end, max_steps: s.max_steps };
        let out = sample_pf_ode(sde, &x1, &score, &opts)?;
        Ok((out.x, out.nfe))
    }
}

