//! The whole inference (the paper's "Inference and Iterative Optimization"): the pose module
//! estimates the base pose and joints of the camera-frame cloud, the cloud is canonicalised by
//! that pose, the latent model completes the shape code Z, and refinement rounds alternate
//! (1) the joint-centric pose step ([`crate::refine`]) and (2) re-canonicalising with the
//! refined pose and regenerating Z. Every state met is scored by the same objective and the
//! best is kept, so a round never leaves the result worse than before it.

use crate::error::{ReconError, Result};
use crate::model_set::ModelSet;
use crate::refine::{ArticulatedField, RefineConfig, objective, refine};
use glam::Vec3;
use kinediff_data::dataset::derive_seed;
use kinediff_geom::{KinematicTree, Pose, TriMesh};
use kinediff_model::TrainedVae;
use kinediff_model::shape_prior::inference::LatentFit;
use kinediff_model::latent::inference::Sampler;
use kinediff_model::latent::preprocess::canonicalise;
use kinediff_model::pose::inference::PoseResult;
use kinediff_model::pose::preprocess::subsample;
use kinediff_model::shape_prior::meshing::PartMeshes;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Settings of one reconstruction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReconConfig {
    /// Refinement rounds (0: the modules' first answer).
    pub rounds: usize,
    /// Latent sampler.
    pub sampler: Sampler,
    /// Latent samples drawn per completion (their mean is decoded).
    pub samples: usize,
    /// Seed of every random choice (subsamples, hypotheses, latent noise).
    pub seed: u64,
    /// The pose step of each round.
    pub refine: RefineConfig,
    /// Rotation modes of the pose hypotheses reconstructed, densest first: each one holding at
    /// least [`MIN_MODE_FRACTION`] of the hypotheses is completed and refined, and after every
    /// refined round the one that fits the cloud best is kept (1: the densest mode only). A nearly
    /// symmetric object (a cutter, a stapler) seen end on puts its flip in a second mode.
    /// Reports written before this setting existed ran with 1.
    #[serde(default = "one")]
    pub pose_modes: usize,
    /// A further mode replaces the densest only where its objective is below this share of the
    /// densest's (1: whichever fits best). Below 1 it keeps the first answer where a nearly
    /// symmetric object's flip fits hardly better (docs/history/results-2026.md, "A margin for
    /// switching pose modes").
    #[serde(default = "unit_ratio")]
    pub mode_switch_ratio: f32,
    /// Fitting of Z to the observed points in each round, after the regeneration and from its
    /// sample, pulled back toward that sample ([`TrainedVae::fit_latent`]); its result is one
    /// more candidate, kept only where it lowers the objective. `iterations: 0` (the default,
    /// and that of reports written before this setting existed): no fit.
    #[serde(default)]
    pub latent_fit: LatentFit,
}

/// The least share of the pose hypotheses a further mode needs to be reconstructed (4 of 32).
pub const MIN_MODE_FRACTION: f32 = 0.125;


fn one() -> usize {
    1
}

fn unit_ratio() -> f32 {
    1.0
}

impl ReconConfig {
    /// The defaults for `models`: the rounds, pose modes, trust region, latent fit and sampler of
    /// the set's `inference.toml` (5 rounds, two pose modes, unbounded and no fit without one), the
    /// latent run's strided sampler and sample count where it does not say.
    pub fn for_models(models: &ModelSet) -> Self {
        let s = &models.latent.config().sample;
        let given = &models.inference.latent_sample;
        Self {
            rounds: models.inference.rounds,
            sampler: Sampler::Strided(given.strided_steps.unwrap_or(s.strided_steps).max(1)),
            samples: given.samples.unwrap_or(s.samples).max(1),
            seed: 0,
            refine: RefineConfig { max_rotation_deg: models.inference.max_rotation_deg, ..RefineConfig::default() },
            pose_modes: models.inference.pose_modes.max(1),
            mode_switch_ratio: 1.0,
            latent_fit: models.inference.latent_fit,
        }
    }

    /// Refuses settings the pipeline cannot use (the refinement's, and a switch ratio outside (0, 1]).
    pub fn validate(&self) -> Result<()> {
        self.refine.validate()?;
        if self.mode_switch_ratio > 0.0 && self.mode_switch_ratio <= 1.0 {
            Ok(())
        } else {
            Err(ReconError::Invalid(format!("mode_switch_ratio must be in (0, 1], not {}", self.mode_switch_ratio)))
        }
    }
}

/// One state of the reconstruction: where the object is, how it is articulated, what it is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// Base pose: canonical frame -> camera.
    pub base: Pose,
    /// Joint states (radians / metres).
    pub q: Vec<f32>,
    /// KA-VAE latent.
    pub z: Vec<f32>,
    /// Joints in the canonical frame, read from `z` by the KA-VAE's joint head (the ones the
    /// decoder places the parts by).
    pub joints: KinematicTree,
    /// Refinement objective (m^2, [`crate::refine`]).
    pub objective: f32,
}

impl Estimate {
    /// Every part's pose in the camera (kinematic chaining at `q`).
    pub fn part_poses(&self) -> Vec<Pose> {
        self.joints.part_motions_unchecked(&self.q).iter().map(|m| self.base.compose(m)).collect()
    }

    /// The joints expressed in the camera frame.
    pub fn joints_in_camera(&self) -> Vec<kinediff_geom::Joint> {
        self.joints.joints.iter().map(|j| j.expressed_in(&self.base)).collect()
    }
}

/// What one refinement round did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoundLog {
    /// Round number (from 1).
    pub round: usize,
    /// Objective before the round (the best so far).
    pub before: f32,
    /// After the pose step.
    pub refined: f32,
    /// After regenerating Z from the re-canonicalised cloud.
    pub regenerated: f32,
    /// After fitting the regenerated Z to the observed points (`None`: no fit).
    #[serde(default)]
    pub fitted: Option<f32>,
    /// The best after the round.
    pub best: f32,
    /// Accepted Gauss-Newton steps.
    pub accepted: usize,
    /// Wall time of the round (ms).
    pub ms: f64,
}

/// Wall times of the stages (ms).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StageTimes {
    /// Pose and joint estimation (encoder and sampling).
    pub pose_ms: f64,
    /// First latent completion, with its decode of the joints.
    pub latent_ms: f64,
    /// All refinement rounds (pose steps and regenerations).
    pub refine_ms: f64,
    /// Meshing of the kept estimate.
    pub mesh_ms: f64,
}

impl StageTimes {
    /// Their sum.
    pub fn total_ms(&self) -> f64 {
        self.pose_ms + self.latent_ms + self.refine_ms + self.mesh_ms
    }
}

/// The outcome of [`reconstruct`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Reconstruction {
    /// The pose module's answer (with its hypotheses' spread).
    pub initial: PoseResult,
    /// `best_after[r]`: the kept estimate after `r` rounds (`[0]`: before refinement).
    pub best_after: Vec<Estimate>,
    /// Each round run's objectives.
    pub rounds: Vec<RoundLog>,
    /// The round after which nothing changed any more (the later rounds, identical, were not
    /// run); `None` when every round moved the pose.
    pub converged_after: Option<usize>,
    /// Stage times (meshing is filled by [`mesh_estimate`]'s caller), summed over the modes.
    pub times: StageTimes,
    /// Observed points given.
    pub n_points: usize,
    /// Per reconstructed pose mode (densest first), its share of the hypotheses and its
    /// objective after every round; `best_after[r]` is the mode [`kept_mode`] picks at round `r`.
    pub modes: Vec<ModeLog>,
}

/// One pose mode's reconstruction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeLog {
    /// Share of the pose hypotheses in the mode.
    pub fraction: f32,
    /// The best objective after 0..=rounds rounds.
    pub objective_after: Vec<f32>,
}

/// Which of `modes` is kept after `round` rounds: the densest, unless a further mode's objective
/// is below `switch_ratio` times its own, then the best-fitting such mode (ties to the denser).
/// Before any refinement the densest: unrefined, a flipped mode often fits a few-degree-off
/// densest one better (on the cutter, 5 of 48 views flipped against 3; docs/history/results-2026.md,
/// "Two pose modes"), so round 0 stays the modules' first answer.
pub fn kept_mode(modes: &[ModeLog], round: usize, switch_ratio: f32) -> usize {
    let obj = |m: &ModeLog| m.objective_after.get(round).copied().unwrap_or(f32::INFINITY);
    let Some(densest) = modes.first().filter(|_| round > 0) else { return 0 };
    let bar = obj(densest) * switch_ratio;
    (1..modes.len())
        .filter(|&i| obj(&modes[i]) < bar)
        .min_by(|&a, &b| obj(&modes[a]).total_cmp(&obj(&modes[b])).then(a.cmp(&b)))
        .unwrap_or(0)
}

impl Reconstruction {
    /// The final estimate.
    pub fn best(&self) -> &Estimate {
        self.best_after.last().expect("a reconstruction holds its initial estimate")
    }
}

/// The KA-VAE's field of one latent, its parts placed by the joints read from it.
pub struct LatentShape<'a> {
    vae: &'a TrainedVae,
    z: &'a [f32],
    tree: &'a KinematicTree,
}

impl<'a> LatentShape<'a> {
    /// The shape of `z` with joints `tree`.
    pub fn new(vae: &'a TrainedVae, z: &'a [f32], tree: &'a KinematicTree) -> Self {
        Self { vae, z, tree }
    }
}

impl ArticulatedField for LatentShape<'_> {
    fn n_parts(&self) -> usize {
        self.vae.kinematics().n_parts
    }

    fn sdf_labels(&self, q: &[f32], x: &[Vec3]) -> Result<(Vec<f32>, Vec<u32>)> {
        Ok(self.vae.field(self.z, q, self.tree)?.sdf_and_labels(x)?)
    }

    fn part_sdf(&self, q: &[f32], x: &[Vec3], k: usize) -> Result<Vec<f32>> {
        use kinediff_model::shape_prior::meshing::PartField;
        let s = self.vae.scale();
        let norm: Vec<Vec3> = x.iter().map(|p| *p / s).collect();
        let f = self.vae.field(self.z, q, self.tree)?;
        Ok(f.part_sdf_one(&norm, k)?.into_iter().map(|v| v * s).collect())
    }
}

/// Reconstructs the camera-frame cloud `points` (metres) with `models`.
pub fn reconstruct(models: &ModelSet, points: &[Vec3], cfg: &ReconConfig) -> Result<Reconstruction> {
    cfg.validate()?;
    if points.is_empty() {
        return Err(ReconError::Invalid("the observed cloud is empty".into()));
    }
    if let Some(i) = points.iter().position(|p| !p.is_finite()) {
        return Err(ReconError::Invalid(format!("observed point {i} is not finite ({})", points[i])));
    }
    let mut times = StageTimes::default();
    let t = Instant::now();
    let initial = models.pose.estimate(points, derive_seed(cfg.seed, &[0x9057]))?;
    times.pose_ms = ms(t);

    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(cfg.seed, &[0x5E1]));
    let fit_points = subsample(points, cfg.refine.points.min(points.len()), &mut rng);
    let share = initial.spread.as_ref().map_or(1.0, |s| s.mode_fraction);
    let mut starts = vec![(initial.estimate.base, initial.estimate.q.clone(), share)];
    let others = initial.other_modes.iter().filter(|m| m.fraction >= MIN_MODE_FRACTION);
    starts.extend(others.take(cfg.pose_modes.saturating_sub(1)).map(|m| (m.estimate.base, m.estimate.q.clone(), m.fraction)));
    let mut runs = Vec::with_capacity(starts.len());
    for (base, q, fraction) in starts {
        let run = refine_mode(models, points, &fit_points, base, &q, cfg)?;
        times.latent_ms += run.latent_ms;
        times.refine_ms += run.refine_ms;
        runs.push((run, fraction));
    }
    // Per round, the mode that fits best; the rounds' log and convergence are that of the mode
    // kept at the end.
    let modes: Vec<ModeLog> = runs
        .iter()
        .map(|(run, fraction)| ModeLog { fraction: *fraction, objective_after: run.best_after.iter().map(|e| e.objective).collect() })
        .collect();
    let best_after = (0..=cfg.rounds).map(|r| runs[kept_mode(&modes, r, cfg.mode_switch_ratio)].0.best_after[r].clone()).collect();
    let last = &runs[kept_mode(&modes, cfg.rounds, cfg.mode_switch_ratio)];
    Ok(Reconstruction {
        best_after,
        rounds: last.0.rounds.clone(),
        converged_after: last.0.converged_after,
        initial,
        times,
        n_points: points.len(),
        modes,
    })
}

/// One pose mode's completion and refinement rounds.
struct ModeRun {
    best_after: Vec<Estimate>,
    rounds: Vec<RoundLog>,
    converged_after: Option<usize>,
    latent_ms: f64,
    refine_ms: f64,
}

/// Completes the shape at the pose `(base, q)` and runs the refinement rounds from there.
fn refine_mode(models: &ModelSet, points: &[Vec3], fit_points: &[Vec3], base: Pose, q: &[f32], cfg: &ReconConfig) -> Result<ModeRun> {
    let vae = &models.vae;
    let kin = vae.kinematics();
    let t = Instant::now();
    let q0: Vec<f32> = q.iter().zip(&kin.joints).map(|(v, j)| v.clamp(j.limits[0], j.limits[1])).collect();
    let latent_seed = derive_seed(cfg.seed, &[0x1A7]);
    let complete = |base: &Pose, q: Vec<f32>| -> Result<Estimate> {
        let c = canonicalise(points, base, vae.scale());
        let z = models.latent.complete(&c, cfg.sampler, cfg.samples, latent_seed)?.mean;
        let joints = vae.joints_from_latent(&z)?;
        let obj = objective(&LatentShape::new(vae, &z, &joints), fit_points, base, &q, cfg.refine.outlier_m)?;
        Ok(Estimate { base: *base, q, z, joints, objective: obj })
    };
    let start = complete(&base, q0)?;
    let latent_ms = ms(t);

    let t_all = Instant::now();
    let anchor = start.base;
    let mut best_after = vec![start];
    let mut rounds = Vec::with_capacity(cfg.rounds);
    let mut current = best_after[0].clone();
    let mut converged_after = None;
    for round in 1..=cfg.rounds {
        let t = Instant::now();
        let best = best_after.last().expect("non-empty").clone();
        let shape = LatentShape::new(vae, &current.z, &current.joints);
        let r = refine(&shape, kin, fit_points, current.base, &current.q, &anchor, &cfg.refine)?;
        let refined = Estimate { base: r.base, q: r.q.clone(), objective: r.objective, ..current.clone() };
        let regenerated = complete(&r.base, r.q)?;
        let fitted = match cfg.latent_fit.iterations {
            0 => None,
            _ => Some(fit_latent(models, points, fit_points, &regenerated, &cfg.latent_fit, derive_seed(cfg.seed, &[0xF17, round as u64]), cfg.refine.outlier_m)?),
        };
        let mut kept = best.clone();
        for cand in [Some(&refined), Some(&regenerated), fitted.as_ref()].into_iter().flatten() {
            if cand.objective < kept.objective {
                kept = cand.clone();
            }
        }
        rounds.push(RoundLog {
            round,
            before: best.objective,
            refined: refined.objective,
            regenerated: regenerated.objective,
            fitted: fitted.as_ref().map(|f| f.objective),
            best: kept.objective,
            accepted: r.accepted,
            ms: ms(t),
        });
        // The next round starts from the regenerated shape (the paper's alternation), or its fit,
        // unless it fits worse than the refined one.
        let regenerated = match fitted {
            Some(f) if f.objective < regenerated.objective => f,
            _ => regenerated,
        };
        current = if regenerated.objective <= refined.objective { regenerated } else { refined };
        best_after.push(kept);
        // No step taken: the next round would regenerate from the same pose with the same seed
        // and repeat this one exactly, so the remaining rounds are copies.
        if r.accepted == 0 {
            converged_after = Some(round);
            while best_after.len() <= cfg.rounds {
                best_after.push(best_after.last().expect("non-empty").clone());
            }
            break;
        }
    }
    Ok(ModeRun { best_after, rounds, converged_after, latent_ms, refine_ms: ms(t_all) })
}

/// `est` with its Z fitted to the observed `points` (camera metres) at its pose and joint states,
/// its joints read again from the fitted Z, and scored on `fit_points` like every candidate.
fn fit_latent(models: &ModelSet, points: &[Vec3], fit_points: &[Vec3], est: &Estimate, fit: &LatentFit, seed: u64, outlier_m: f32) -> Result<Estimate> {
    let vae = &models.vae;
    let inv = est.base.inverse();
    let canonical: Vec<Vec3> = points.iter().map(|p| inv.apply(*p)).collect();
    let z = vae.fit_latent(&est.z, &canonical, &est.q, &est.joints, fit, seed)?.z;
    let joints = vae.joints_from_latent(&z)?;
    let objective = objective(&LatentShape::new(vae, &z, &joints), fit_points, &est.base, &est.q, outlier_m)?;
    Ok(Estimate { z, joints, objective, ..est.clone() })
}

/// A meshed estimate: the parts in the canonical frame at the estimate's state, and each part
/// in its own rest frame (the state-0 placement, for re-articulation and export).
#[derive(Clone, Debug)]
pub struct ReconMesh {
    /// The decoder's meshes (canonical metres, at `q`), with labels and stats.
    pub canonical: PartMeshes,
    /// Each part with its joint motion undone (canonical metres, state 0 of its joint).
    pub rest: Vec<TriMesh>,
}

impl ReconMesh {
    /// The parts in the camera frame at joint state `q` (rigid re-articulation, no decoding).
    pub fn camera_parts(&self, est: &Estimate, q: &[f32]) -> Result<Vec<TriMesh>> {
        let motions = est.joints.part_motions(q)?;
        Ok(self.rest.iter().zip(&motions).map(|(m, mo)| m.transformed(&est.base.compose(mo))).collect())
    }

    /// The parts in the canonical frame at joint state `q`.
    pub fn canonical_parts(&self, est: &Estimate, q: &[f32]) -> Result<Vec<TriMesh>> {
        let motions = est.joints.part_motions(q)?;
        Ok(self.rest.iter().zip(&motions).map(|(m, mo)| m.transformed(mo)).collect())
    }
}

/// Decodes and meshes `est` with the KA-VAE's meshing settings.
pub fn mesh_estimate(vae: &TrainedVae, est: &Estimate) -> Result<ReconMesh> {
    let field = vae.field(&est.z, &est.q, &est.joints)?;
    let canonical = vae.mesh(&field)?;
    let motions = est.joints.part_motions_unchecked(&est.q);
    let rest = canonical.parts.iter().zip(&motions).map(|(m, mo)| m.transformed(&mo.inverse())).collect();
    Ok(ReconMesh { canonical, rest })
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(fraction: f32, objective_after: &[f32]) -> ModeLog {
        ModeLog { fraction, objective_after: objective_after.to_vec() }
    }

    #[test]
    fn the_kept_mode_is_the_densest_unrefined_and_the_best_fit_after() {
        let modes = [mode(0.6, &[2.0, 1.5, 1.5]), mode(0.4, &[1.0, 1.8, 0.5])];
        assert_eq!(kept_mode(&modes, 0, 1.0), 0, "round 0 keeps the modules' first answer even where a flip fits better");
        assert_eq!(kept_mode(&modes, 1, 1.0), 0);
        assert_eq!(kept_mode(&modes, 2, 1.0), 1);
        let tied = [mode(0.6, &[1.0, 1.0]), mode(0.4, &[1.0, 1.0])];
        assert_eq!(kept_mode(&tied, 1, 1.0), 0, "ties go to the denser mode");
        assert_eq!(kept_mode(&modes[..1], 2, 1.0), 0);
        assert_eq!(kept_mode(&[], 2, 1.0), 0);
    }

    #[test]
    fn a_switch_ratio_outside_zero_to_one_is_refused() {
        let cfg = |r: f32| ReconConfig { rounds: 1, sampler: Sampler::Strided(20), samples: 1, seed: 0, refine: RefineConfig::default(), pose_modes: 2, mode_switch_ratio: r, latent_fit: LatentFit::default() };
        assert!(cfg(1.0).validate().is_ok() && cfg(0.9).validate().is_ok());
        for bad in [0.0, -0.5, 1.5, f32::NAN] {
            assert!(cfg(bad).validate().is_err(), "{bad} was accepted");
        }
    }

    #[test]
    fn a_further_mode_must_beat_the_densest_by_the_switch_ratio() {
        let modes = [mode(0.5, &[1.0, 1.0]), mode(0.3, &[1.0, 0.92]), mode(0.2, &[1.0, 0.95])];
        assert_eq!(kept_mode(&modes, 1, 1.0), 1, "without a margin the best fit is kept");
        assert_eq!(kept_mode(&modes, 1, 0.9), 0, "8 % better is not enough under a 10 % margin");
        assert_eq!(kept_mode(&modes, 1, 0.93), 1, "of the modes past the margin, the best fit");
        let flip_far_better = [mode(0.5, &[1.0, 1.0]), mode(0.5, &[1.0, 0.3])];
        assert_eq!(kept_mode(&flip_far_better, 1, 0.9), 1);
    }
}
