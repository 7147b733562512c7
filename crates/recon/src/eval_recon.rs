//! `kinediff eval recon`: end-to-end reconstruction of held-out views against their ground truth,
//! round by round (the paper's refinement ablation) and by visible ratio (its occlusion
//! ablation).
//!
//! Everything is compared in the camera frame: the reconstructed mesh posed by the estimate
//! against the ground-truth surface posed by the truth, both normalised by the truth's unit
//! sphere (A-SDF's protocol), so CD-w carries shape and pose errors together.

use crate::error::{ReconError, Result};
use crate::model_set::ModelSet;
use crate::pipeline::{Estimate, ModeLog, ReconConfig, StageTimes, mesh_estimate, reconstruct};
use glam::Vec3;
use kinediff_data::dataset::{Manifest, Progress, derive_seed};
use kinediff_geom::JointKind;
use kinediff_geom::mesh_topology::{Topology, TopologySummary};
use kinediff_geom::part_chamfer::{LabelledPoints, part_chamfer};
use kinediff_geom::transform::geodesic_angle;
use kinediff_model::eval::metrics::Stat;
use kinediff_model::eval::metrics::{Cd, Truth, labelled_samples, mean, mean_cd, read_truth};
use kinediff_model::pose::data::{PoseDataset, PoseSample, PoseSelection};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// What to evaluate.
#[derive(Clone, Debug)]
pub struct EvalReconOptions {
    /// Dataset folder (its test instances are used).
    pub data: PathBuf,
    /// At most this many views, evenly spread (`None`: all).
    pub max_views: Option<usize>,
    /// The reconstruction settings (rounds, sampler, refinement).
    pub recon: ReconConfig,
    /// Surface samples of each mesh for the Chamfer distances.
    pub mesh_samples: usize,
}

/// Errors of one view after some rounds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoundErrors {
    /// Rounds of refinement done (0: none).
    pub round: usize,
    /// Whole-object Chamfer (camera frame, x1000, unit sphere of the truth); `None`: empty mesh.
    pub cd_w: Option<Cd>,
    /// Static parts.
    pub cd_s: Option<Cd>,
    /// Movable parts.
    pub cd_m: Option<Cd>,
    /// Per-part rotation error averaged over parts (degrees).
    pub rotation_deg: f32,
    /// Per-part translation error averaged over parts (metres).
    pub translation_m: f32,
    /// Per joint: state error (degrees, or metres for prismatic joints).
    pub joint_state: Vec<f32>,
    /// Refinement objective (m^2).
    pub objective: f32,
}

/// One view's evaluation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewRecon {
    /// View id.
    pub id: String,
    /// Visible ratio of the view.
    pub visible_ratio: f32,
    /// Errors after 0..=rounds rounds.
    pub rounds: Vec<RoundErrors>,
    /// Stage times of the full run (meshing of the final estimate included).
    pub times: StageTimes,
    /// The pose modes reconstructed (`ReconConfig::pose_modes`) and their objectives.
    #[serde(default)]
    pub modes: Vec<ModeLog>,
    /// Topology of each part mesh of the final estimate.
    #[serde(default)]
    pub part_topology: Vec<Topology>,
    /// Part-SDF queries the final estimate's meshing cost.
    #[serde(default)]
    pub mesh_queries: usize,
}

/// The meshes of the final estimates: their topology and what they cost.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReconMeshSummary {
    /// Topology of the part meshes.
    pub parts: TopologySummary,
    /// Mean part-SDF queries per mesh.
    pub queries: f64,
    /// Part-SDF queries of a dense 256^3 lattice, for comparison.
    pub dense_256_queries: u64,
}

/// Mean figures over views at one round count (or in one bucket).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReconRow {
    /// Label: `round N` or a visible-ratio bucket.
    pub label: String,
    /// Views averaged.
    pub views: usize,
    /// Views whose mesh came out empty (no Chamfer for them).
    pub empty: usize,
    /// CD-w.
    pub cd_w: Option<Cd>,
    /// CD-s.
    pub cd_s: Option<Cd>,
    /// CD-m.
    pub cd_m: Option<Cd>,
    /// Per-part rotation error (degrees).
    pub rotation_deg: Option<Stat>,
    /// Per-part translation error (metres).
    pub translation_m: Option<Stat>,
    /// Revolute joint state error (degrees).
    pub joint_state_deg: Option<Stat>,
    /// Prismatic joint state error (metres).
    pub joint_state_m: Option<Stat>,
}

/// `kinediff eval recon`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalReconReport {
    /// Category.
    pub category: String,
    /// Model set folder.
    pub models: PathBuf,
    /// Dataset folder.
    pub data: PathBuf,
    /// Views evaluated.
    pub views: usize,
    /// Settings used.
    pub config: ReconConfig,
    /// Refinement ablation: one row per round count (0 = no refinement).
    pub by_round: Vec<ReconRow>,
    /// Occlusion ablation: the final estimate by visible-ratio bucket (0-40, 40-80, 80-100 %).
    pub by_visibility: Vec<ReconRow>,
    /// Mean stage times (ms).
    pub times: StageTimes,
    /// Topology and queries of the final meshes (absent from reports older than it).
    #[serde(default)]
    pub mesh: ReconMeshSummary,
    /// Peak resident memory of the evaluating process during this evaluation (MB; an upper
    /// bound for one reconstruction, the models and the dataset included). The peak is reset
    /// when the evaluation starts, so earlier work of the same process (the bench's trainings)
    /// does not count.
    pub peak_rss_mb: Option<f64>,
    /// Every view.
    pub per_view: Vec<ViewRecon>,
}

/// Runs the evaluation, ticking `progress` once per view.
pub fn eval_recon(models: &ModelSet, opts: &EvalReconOptions, progress: &dyn Progress) -> Result<EvalReconReport> {
    // Where it cannot be reset, the field's doc still holds as an upper bound.
    let _ = kinediff_model::training::peak_memory::reset_peak_rss();
    let data = PoseDataset::load(&opts.data, PoseSelection::Test, models.pose.min_points())?;
    models.check_category(&data.category).map_err(|_| {
        ReconError::Invalid(format!(
            "{}: the dataset is of category '{}' but the models in {} are for '{}'",
            opts.data.display(),
            data.category,
            models.dir.display(),
            models.category()
        ))
    })?;
    let manifest = Manifest::load(&opts.data)?;
    let picks = data.spread(opts.max_views);
    progress.start(picks.len(), 0);
    let kinds: Vec<JointKind> = models.vae.kinematics().joints.iter().map(|j| j.kind).collect();
    let mut per_view = Vec::with_capacity(picks.len());
    for (v, &i) in picks.iter().enumerate() {
        let s = &data.samples[i];
        let st = manifest
            .state(s.instance, s.state)
            .ok_or_else(|| ReconError::Invalid(format!("view {} has no state entry in the manifest", s.id)))?;
        let truth = read_truth(&opts.data, st)?;
        let cfg = ReconConfig { seed: derive_seed(opts.recon.seed, &[0xE7A, v as u64]), ..opts.recon.clone() };
        let mut rec = reconstruct(models, &s.points, &cfg)?;
        let mut rounds = Vec::with_capacity(rec.best_after.len());
        // Each distinct estimate is meshed once; the final estimate is the last one meshed, so
        // its meshing time is the one kept.
        let mut last = MeshCheck::default();
        for (r, est) in rec.best_after.iter().enumerate() {
            // Rounds that kept the previous estimate have its errors.
            if r > 0 && est == &rec.best_after[r - 1] {
                let mut prev: RoundErrors = rounds.last().cloned().expect("round 0 is measured first");
                prev.round = r;
                rounds.push(prev);
                continue;
            }
            let (e, check) = errors(models, est, s, &truth, &kinds, r, opts.mesh_samples, cfg.seed)?;
            rounds.push(e);
            last = check;
        }
        rec.times.mesh_ms = last.ms;
        per_view.push(ViewRecon {
            id: s.id.clone(),
            visible_ratio: s.visible_ratio,
            rounds,
            times: rec.times,
            modes: rec.modes,
            part_topology: last.parts,
            mesh_queries: last.queries,
        });
        progress.tick();
    }
    let rounds = opts.recon.rounds;
    let by_round = (0..=rounds)
        .map(|r| {
            let rows: Vec<&RoundErrors> = per_view.iter().map(|v| &v.rounds[r]).collect();
            row(format!("round {r}"), &rows, &kinds)
        })
        .collect();
    let buckets = [("0-40%", 0.0, 0.4), ("40-80%", 0.4, 0.8), ("80-100%", 0.8, 1.01)];
    let by_visibility = buckets
        .iter()
        .map(|(name, lo, hi)| {
            let rows: Vec<&RoundErrors> = per_view
                .iter()
                .filter(|v| v.visible_ratio >= *lo && v.visible_ratio < *hi)
                .map(|v| v.rounds.last().expect("round 0 at least"))
                .collect();
            row(name.to_string(), &rows, &kinds)
        })
        .collect();
    let avg = |f: &dyn Fn(&StageTimes) -> f64| mean(per_view.iter().map(|v| f(&v.times))).unwrap_or(0.0);
    let times = StageTimes {
        pose_ms: avg(&|t| t.pose_ms),
        latent_ms: avg(&|t| t.latent_ms),
        refine_ms: avg(&|t| t.refine_ms),
        mesh_ms: avg(&|t| t.mesh_ms),
    };
    let mesh = ReconMeshSummary {
        parts: TopologySummary::of(per_view.iter().flat_map(|v| &v.part_topology)),
        queries: mean(per_view.iter().map(|v| v.mesh_queries as f64)).unwrap_or(0.0),
        dense_256_queries: 256u64.pow(3) * models.vae.part_names().len() as u64,
    };
    Ok(EvalReconReport {
        category: data.category.clone(),
        models: models.dir.clone(),
        data: opts.data.clone(),
        views: per_view.len(),
        config: opts.recon.clone(),
        by_round,
        by_visibility,
        times,
        mesh,
        peak_rss_mb: kinediff_model::training::peak_memory::peak_rss_mb(),
        per_view,
    })
}

/// The final meshing of one view: its time, part topology and queries.
#[derive(Default)]
struct MeshCheck {
    ms: f64,
    parts: Vec<Topology>,
    queries: usize,
}

#[allow(clippy::too_many_arguments)]
fn errors(
    models: &ModelSet,
    est: &Estimate,
    s: &PoseSample,
    truth: &Truth,
    kinds: &[JointKind],
    round: usize,
    samples: usize,
    seed: u64,
) -> Result<(RoundErrors, MeshCheck)> {
    let t = std::time::Instant::now();
    let mesh = mesh_estimate(&models.vae, est)?;
    let check = MeshCheck {
        ms: t.elapsed().as_secs_f64() * 1e3,
        parts: mesh.canonical.parts.iter().map(Topology::of).collect(),
        queries: mesh.canonical.stats.part_evaluations,
    };
    let (pts, labels) = labelled_samples(&mesh.canonical, samples, seed)?;
    let (cd_w, cd_s, cd_m) = if pts.is_empty() {
        (None, None, None)
    } else {
        let pred: Vec<Vec3> = pts.iter().map(|p| est.base.apply(*p)).collect();
        let gt: Vec<Vec3> = truth.points.iter().map(|p| s.truth.base.apply(*p)).collect();
        let c = part_chamfer(
            LabelledPoints { points: &pred, labels: &labels },
            LabelledPoints { points: &gt, labels: &truth.labels },
            |l| l == 0,
        )?;
        (Some(c.whole.into()), c.static_parts.map(Cd::from), c.movable_parts.map(Cd::from))
    };
    let parts = est.part_poses();
    let k = s.part_poses.len().max(1) as f32;
    let rotation_deg =
        s.part_poses.iter().zip(&parts).map(|(g, p)| geodesic_angle(&p.rot, &g.rot).to_degrees()).sum::<f32>() / k;
    let translation_m = s.part_poses.iter().zip(&parts).map(|(g, p)| (p.trans - g.trans).length()).sum::<f32>() / k;
    let joint_state = kinds
        .iter()
        .enumerate()
        .map(|(j, kind)| {
            let d = (est.q[j] - s.truth.q[j]).abs();
            if *kind == JointKind::Revolute { d.to_degrees() } else { d }
        })
        .collect();
    Ok((
        RoundErrors { round, cd_w, cd_s, cd_m, rotation_deg, translation_m, joint_state, objective: est.objective },
        check,
    ))
}

fn row(label: String, rows: &[&RoundErrors], kinds: &[JointKind]) -> ReconRow {
    let joint = |want: JointKind| {
        let v: Vec<f32> = rows
            .iter()
            .flat_map(|r| r.joint_state.iter().zip(kinds).filter(|(_, k)| **k == want).map(|(v, _)| *v))
            .collect();
        Stat::of(&v)
    };
    ReconRow {
        label,
        views: rows.len(),
        empty: rows.iter().filter(|r| r.cd_w.is_none()).count(),
        cd_w: mean_cd(rows.iter().filter_map(|r| r.cd_w.as_ref())),
        cd_s: mean_cd(rows.iter().filter_map(|r| r.cd_s.as_ref())),
        cd_m: mean_cd(rows.iter().filter_map(|r| r.cd_m.as_ref())),
        rotation_deg: Stat::of(&rows.iter().map(|r| r.rotation_deg).collect::<Vec<_>>()),
        translation_m: Stat::of(&rows.iter().map(|r| r.translation_m).collect::<Vec<_>>()),
        joint_state_deg: joint(JointKind::Revolute),
        joint_state_m: joint(JointKind::Prismatic),
    }
}
