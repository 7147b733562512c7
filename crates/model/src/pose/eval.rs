//! Evaluation of a trained pose model on a dataset's test views (`kinediff eval pose`), with
//! A-NCSH's definitions (docs/design.md "Metrics"):
//!
//! - per-part rotation error: geodesic angle of `R_pred R_gt^T` (degrees), averaged over parts;
//! - per-part translation error (metres), averaged over parts;
//! - joint state error: degrees for revolute joints, metres for prismatic ones;
//! - joint axis angle error `min(a, 180 - a)` (degrees) between the axes in the camera frame;
//! - joint position error: distance between the two axis lines (metres, revolute only);
//!
//! plus time per cloud, the solver's NFE and the hypotheses' spread. Ground-truth part poses
//! are the generator's own; predicted ones come from kinematic chaining.

use crate::error::Result;
use crate::eval::metrics::Stat;
use crate::pose::data::{PoseDataset, PoseSelection};
use crate::pose::inference::TrainedPose;
use crate::pose::train::PoseMethod;
use kinediff_data::dataset::{Progress, derive_seed};
use kinediff_geom::JointKind;
use kinediff_geom::joint_error::{axis_angle_error_deg, line_distance};
use kinediff_geom::transform::geodesic_angle;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Settings of an evaluation.
#[derive(Clone, Debug)]
pub struct EvalPoseOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// Evaluate at most this many views, evenly spread over the list (`None`: all).
    pub max_views: Option<usize>,
    /// Seed of the subsample and the hypotheses.
    pub seed: u64,
    /// Test instances (the figures to report) or train instances (to tell under-fitting from
    /// poor generalisation).
    pub selection: PoseSelection,
}

/// One view's errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewPoseErrors {
    /// View id.
    pub id: String,
    /// Visible ratio of the view.
    pub visible_ratio: f32,
    /// Per-part rotation error averaged over parts (degrees).
    pub rotation_deg: f32,
    /// Per-part translation error averaged over parts (metres).
    pub translation_m: f32,
    /// Rotation error of the base part alone (degrees).
    pub base_rotation_deg: f32,
    /// Per joint: state error (degrees for revolute, metres for prismatic).
    pub joint_state: Vec<f32>,
    /// Per joint: axis angle error (degrees).
    pub axis_deg: Vec<f32>,
    /// Per revolute joint: axis line distance (metres).
    pub position_m: Vec<f32>,
    /// Score evaluations (0 for the baseline).
    pub nfe: usize,
    /// Time for the cloud (ms).
    pub ms: f64,
    /// Share of the hypotheses in the chosen mode (score model).
    pub mode_fraction: Option<f32>,
    /// Median rotation spread of the hypotheses (degrees; score model).
    pub spread_deg: Option<f32>,
}

/// The figures of one model over the views.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseSummary {
    /// Per-part rotation error (degrees).
    pub rotation_deg: Option<Stat>,
    /// Per-part translation error (metres).
    pub translation_m: Option<Stat>,
    /// Base-part rotation error (degrees).
    pub base_rotation_deg: Option<Stat>,
    /// Revolute joint state error (degrees).
    pub joint_state_deg: Option<Stat>,
    /// Prismatic joint state error (metres).
    pub joint_state_m: Option<Stat>,
    /// Joint axis angle error (degrees).
    pub axis_deg: Option<Stat>,
    /// Revolute joint position error (metres).
    pub position_m: Option<Stat>,
    /// Time per cloud (ms).
    pub ms: Option<Stat>,
    /// Solver NFE per cloud (score model).
    pub nfe: Option<Stat>,
    /// Share of hypotheses in the chosen mode (score model).
    pub mode_fraction: Option<Stat>,
    /// Rotation spread of the hypotheses (degrees; score model).
    pub spread_deg: Option<Stat>,
}

/// `kinediff eval pose` for one model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalPoseReport {
    /// Category.
    pub category: String,
    /// Score model or baseline.
    pub method: PoseMethod,
    /// Checkpoint folder.
    pub checkpoint: PathBuf,
    /// Training steps of the checkpoint.
    pub step: usize,
    /// Dataset folder.
    pub data: PathBuf,
    /// Which instances.
    pub split: String,
    /// Views evaluated.
    pub views: usize,
    /// Instances they show.
    pub instances: usize,
    /// Hypotheses per cloud (score model).
    pub hypotheses: Option<usize>,
    /// The figures.
    pub summary: PoseSummary,
    /// Every view's figures.
    pub per_view: Vec<ViewPoseErrors>,
}

/// Evaluates `model` on the views of `opts`.
pub fn eval_pose(model: &TrainedPose, opts: &EvalPoseOptions, progress: &dyn Progress) -> Result<EvalPoseReport> {
    let data = PoseDataset::load(&opts.data, opts.selection, model.min_points())?;
    if data.category != model.category() {
        return Err(crate::error::ModelError::Invalid(format!(
            "{}: the dataset is of category '{}' but the model was trained on '{}'",
            opts.data.display(),
            data.category,
            model.category()
        )));
    }
    let picks = data.spread(opts.max_views);
    progress.start(picks.len(), 0);
    let mut per_view = Vec::with_capacity(picks.len());
    for (k, &i) in picks.iter().enumerate() {
        let s = &data.samples[i];
        let r = model.estimate(&s.points, derive_seed(opts.seed, &[0x9056, k as u64]))?;
        let n_parts = s.part_poses.len().max(1);
        let rot: f32 = s
            .part_poses
            .iter()
            .zip(&r.part_poses)
            .map(|(g, p)| geodesic_angle(&p.rot, &g.rot).to_degrees())
            .sum::<f32>()
            / n_parts as f32;
        let trans: f32 =
            s.part_poses.iter().zip(&r.part_poses).map(|(g, p)| (p.trans - g.trans).length()).sum::<f32>() / n_parts as f32;
        let gt_joints = s.truth.joints_in_camera();
        let est_joints = r.estimate.joints_in_camera();
        let mut joint_state = Vec::new();
        let mut axis_deg = Vec::new();
        let mut position_m = Vec::new();
        for (k, (g, e)) in gt_joints.iter().zip(&est_joints).enumerate() {
            let dq = (r.estimate.q[k] - s.truth.q[k]).abs();
            joint_state.push(if g.kind == JointKind::Revolute { dq.to_degrees() } else { dq });
            axis_deg.push(axis_angle_error_deg(e.axis, g.axis));
            if g.kind == JointKind::Revolute {
                position_m.push(line_distance(e.origin, e.axis, g.origin, g.axis));
            }
        }
        per_view.push(ViewPoseErrors {
            id: s.id.clone(),
            visible_ratio: s.visible_ratio,
            rotation_deg: rot,
            translation_m: trans,
            base_rotation_deg: geodesic_angle(&r.estimate.base.rot, &s.truth.base.rot).to_degrees(),
            joint_state,
            axis_deg,
            position_m,
            nfe: r.nfe,
            ms: r.encode_ms + r.sample_ms,
            mode_fraction: r.spread.as_ref().map(|s| s.mode_fraction),
            spread_deg: r.spread.as_ref().map(|s| s.rotation_deg),
        });
        progress.tick();
    }
    let kinds: Vec<JointKind> = data.kinematics.joints.iter().map(|j| j.kind).collect();
    let summary = summarise(&per_view, &kinds);
    let instances = {
        let mut ids: Vec<usize> = picks.iter().map(|&i| data.samples[i].instance).collect();
        ids.sort_unstable();
        ids.dedup();
        ids.len()
    };
    Ok(EvalPoseReport {
        category: data.category.clone(),
        method: model.method(),
        checkpoint: model.info.dir.clone(),
        step: model.info.header.step,
        data: opts.data.clone(),
        split: match opts.selection {
            PoseSelection::Test => "test".into(),
            _ => "train".into(),
        },
        views: per_view.len(),
        instances,
        hypotheses: (model.method() == PoseMethod::Score).then(|| model.sample_config().hypotheses),
        summary,
        per_view,
    })
}

/// The summary of per-view figures; `kinds` are the joints' kinds in order.
fn summarise(v: &[ViewPoseErrors], kinds: &[JointKind]) -> PoseSummary {
    let col = |f: &dyn Fn(&ViewPoseErrors) -> f32| Stat::of(&v.iter().map(f).collect::<Vec<_>>());
    let state_of = |kind: JointKind| {
        let vals: Vec<f32> = v
            .iter()
            .flat_map(|e| e.joint_state.iter().zip(kinds).filter(|(_, k)| **k == kind).map(|(x, _)| *x))
            .collect();
        Stat::of(&vals)
    };
    let opt = |f: &dyn Fn(&ViewPoseErrors) -> Option<f32>| Stat::of(&v.iter().filter_map(f).collect::<Vec<_>>());
    PoseSummary {
        rotation_deg: col(&|e| e.rotation_deg),
        translation_m: col(&|e| e.translation_m),
        base_rotation_deg: col(&|e| e.base_rotation_deg),
        joint_state_deg: state_of(JointKind::Revolute),
        joint_state_m: state_of(JointKind::Prismatic),
        axis_deg: Stat::of(&v.iter().flat_map(|e| e.axis_deg.iter().copied()).collect::<Vec<_>>()),
        position_m: Stat::of(&v.iter().flat_map(|e| e.position_m.iter().copied()).collect::<Vec<_>>()),
        ms: col(&|e| e.ms as f32),
        nfe: opt(&|e| (e.nfe > 0).then_some(e.nfe as f32)),
        mode_fraction: opt(&|e| e.mode_fraction),
        spread_deg: opt(&|e| e.spread_deg),
    }
}
