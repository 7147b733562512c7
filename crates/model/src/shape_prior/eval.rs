//! Evaluation of a trained KA-VAE on a dataset's test instances (`kinediff eval vae`).
//!
//! - Reconstruction: encode the complete surface cloud of (test instance, state s), decode at
//!   s, mesh, compare with the ground-truth surface of s.
//! - Generation: encode the instance at its first state outside the held-out bands, decode at
//!   each held-out state (never seen in training, for any instance), compare with that state.
//!
//! Figures per shape: CD-w / CD-s / CD-m in both conventions (x1000, A-SDF's unit sphere of the
//! ground truth, 30k area-weighted samples on the predicted mesh against the dataset's 30k
//! ground-truth surface samples), segmentation accuracy of the head on the ground-truth surface
//! samples, joint-state head error, joint axis and position errors of the joint-parameter head,
//! the sign errors of the decoded SDF at the state's SDF samples (floating surfaces in free
//! space, lost walls), and the time to encode, decode and mesh.

use crate::error::{ModelError, Result};
use crate::eval::metrics::{Cd, Truth, compare_mesh, mean, mean_cd, read_truth};
use crate::shape_prior::data::{SampleSet, read_sdf};
use crate::shape_prior::inference::{DecodedField, LatentFit, TrainedVae};
use crate::shape_prior::meshing::PartField;
use glam::Vec3;
use kinediff_data::ObjectInfo;
use kinediff_data::dataset::{InstanceEntry, Manifest, Progress, Split, StateEntry, derive_seed};
use kinediff_data::files::read_json;
use kinediff_geom::joint_error::{direction_angle_error_deg, line_distance};
use kinediff_geom::mesh_topology::{Topology, TopologySummary};
use kinediff_geom::{JointKind, KinematicTree};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Where the decoder's part frames come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointSource {
    /// The joint-parameter head's reading of Z (what generation from a latent alone uses).
    Predicted,
    /// The instance's true joint origins and axes.
    GroundTruth,
}

/// Settings of an evaluation.
#[derive(Clone, Debug)]
pub struct EvalVaeOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// Points sampled on each predicted mesh for the Chamfer distances.
    pub samples: usize,
    /// Seed of the mesh sampling and the encoder's input resampling.
    pub seed: u64,
    /// Joint origins and axes given to the decoder.
    pub joints: JointSource,
    /// Evaluate at most this many instances (`None`: all).
    pub max_instances: Option<usize>,
    /// Which instances: the test split (the figures to report) or the train split (to tell
    /// under-fitting from poor generalisation).
    pub split: Split,
    /// Test-time refinement of the encoded latent against the input cloud (off by default).
    pub fit: LatentFit,
}

/// The two evaluation tasks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Decode at the encoded state.
    Reconstruction,
    /// Decode at a held-out state.
    Generation,
}

/// Samples farther than this outside every part (unit-sphere units: 3 % of the radius) are
/// free space for [`SignErrors::false_inside`].
pub const FREE_SPACE_MIN: f32 = 0.03;

/// Samples per side (free space, inside) at which [`SignErrors`] are measured.
const SIGN_SAMPLES: usize = 4096;

/// Sign errors of a decoded object SDF at the SDF samples of the decoded state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SignErrors {
    /// Share of free-space samples (true SDF above [`FREE_SPACE_MIN`]) decoded inside: where
    /// the mesh grows floating surfaces.
    pub false_inside: f64,
    /// Share of the samples inside a part decoded outside: walls the mesh loses.
    pub missed_inside: f64,
}

/// The figures of one decoded shape.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ShapeEval {
    /// Reconstruction or generation.
    pub task: Task,
    /// Instance id.
    pub instance: usize,
    /// State index that was encoded.
    pub encoded_state: usize,
    /// State index that was decoded.
    pub decoded_state: usize,
    /// Decoded joint states (radians / metres).
    pub q: Vec<f32>,
    /// CD-w (`None`: the decoded mesh is empty).
    pub cd_w: Option<Cd>,
    /// CD-s (`None`: no predicted static surface).
    pub cd_s: Option<Cd>,
    /// CD-m (`None`: no predicted movable surface).
    pub cd_m: Option<Cd>,
    /// Share of ground-truth surface samples whose predicted part label is right.
    pub seg_accuracy: f64,
    /// Mean predicted object SDF at the ground-truth surface samples (mm; negative: the
    /// prediction is inflated, positive: shrunk).
    pub surface_sdf_bias_mm: f64,
    /// Mean |predicted object SDF| at the ground-truth surface samples (mm).
    pub surface_sdf_mae_mm: f64,
    /// Sign errors of the decoded SDF at the state's SDF samples.
    pub sign_errors: SignErrors,
    /// |A_hat - A| per joint, in degrees (revolute) or metres (prismatic).
    pub joint_state_error: Vec<f32>,
    /// Axis angle error per joint with the axis' sense (degrees; a flipped axis is 180).
    pub joint_axis_error_deg: Vec<f32>,
    /// Axis line distance per revolute joint (metres; `None` for prismatic joints).
    pub joint_position_error_m: Vec<Option<f32>>,
    /// Seconds to encode the cloud (and to fit the latent, when fitted).
    pub encode_s: f64,
    /// Seconds in the decoder while meshing.
    pub decode_s: f64,
    /// Seconds iso-surfacing, labelling and splitting.
    pub mesh_s: f64,
    /// Faces of the object mesh.
    pub faces: usize,
    /// Topology of each part mesh.
    #[serde(default)]
    pub part_topology: Vec<Topology>,
}

/// Means over the shapes of one task.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct TaskSummary {
    /// Shapes evaluated.
    pub shapes: usize,
    /// Mean CD-w over the shapes with a non-empty mesh.
    pub cd_w: Option<Cd>,
    /// Shapes whose decoded mesh is empty (left out of every Chamfer mean).
    pub empty_meshes: usize,
    /// Mean CD-s over the shapes that have a predicted static surface.
    pub cd_s: Option<Cd>,
    /// Mean CD-m over the shapes that have a predicted movable surface.
    pub cd_m: Option<Cd>,
    /// Shapes without any predicted static surface (left out of CD-s).
    pub missing_static: usize,
    /// Shapes without any predicted movable surface (left out of CD-m).
    pub missing_movable: usize,
    /// Mean segmentation accuracy.
    pub seg_accuracy: f64,
    /// Mean predicted SDF at the ground-truth surface (mm; negative: inflated).
    pub surface_sdf_bias_mm: f64,
    /// Mean |predicted SDF| at the ground-truth surface (mm).
    pub surface_sdf_mae_mm: f64,
    /// Mean share of free-space SDF samples decoded inside (floating surfaces).
    pub sdf_false_inside: f64,
    /// Mean share of inside SDF samples decoded outside (lost walls).
    pub sdf_missed_inside: f64,
    /// Mean joint-state error of revolute joints (degrees).
    pub joint_state_error_deg: Option<f64>,
    /// Mean joint-state error of prismatic joints (metres).
    pub joint_state_error_m: Option<f64>,
    /// Mean joint axis angle error with the axis' sense (degrees).
    pub joint_axis_error_deg: Option<f64>,
    /// Mean joint position error of revolute joints (metres).
    pub joint_position_error_m: Option<f64>,
    /// Mean encode (and latent fit) time per shape (ms).
    pub encode_ms: f64,
    /// Mean decoder time per shape while meshing (ms).
    pub decode_ms: f64,
    /// Mean iso-surfacing time per shape (ms).
    pub mesh_ms: f64,
    /// Topology of the part meshes (absent from reports older than it).
    #[serde(default)]
    pub parts: TopologySummary,
}

/// The whole evaluation.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EvalVaeReport {
    /// Category.
    pub category: String,
    /// Checkpoint folder evaluated.
    pub checkpoint: PathBuf,
    /// Its training step.
    pub step: usize,
    /// Dataset folder.
    pub data: PathBuf,
    /// The split evaluated.
    pub split: Split,
    /// Instances evaluated.
    pub instances: usize,
    /// Joint origins and axes given to the decoder.
    pub joints: JointSource,
    /// Nodes per side of the fine meshing lattice.
    pub mesh_nodes: u64,
    /// Points sampled on each predicted mesh.
    pub samples: usize,
    /// The latent refinement applied after encoding (0 iterations: none).
    pub fit: LatentFit,
    /// Reconstruction figures.
    pub reconstruction: TaskSummary,
    /// Generation figures (`None` when the test instances have no held-out state).
    pub generation: Option<TaskSummary>,
    /// Every shape.
    pub shapes: Vec<ShapeEval>,
}

/// Evaluates `vae` on the test instances of `opts.data`, ticking `progress` once per shape.
pub fn eval_vae(vae: &TrainedVae, opts: &EvalVaeOptions, progress: &dyn Progress) -> Result<EvalVaeReport> {
    let manifest = Manifest::load(&opts.data)?;
    if manifest.category != vae.category() {
        return Err(ModelError::Mismatch {
            path: vae.info.dir.clone(),
            field: "category".into(),
            found: vae.category().into(),
            expected: manifest.category.clone(),
        });
    }
    if (manifest.scale - vae.scale()).abs() > 1e-6 * manifest.scale.abs().max(1.0) {
        return Err(ModelError::Mismatch {
            path: vae.info.dir.clone(),
            field: "scale".into(),
            found: vae.scale().to_string(),
            expected: manifest.scale.to_string(),
        });
    }
    if opts.samples == 0 {
        return Err(ModelError::Invalid("eval: samples must be at least 1".into()));
    }
    let tests: Vec<&InstanceEntry> = manifest
        .instances
        .iter()
        .filter(|i| i.split == opts.split)
        .take(opts.max_instances.unwrap_or(usize::MAX))
        .collect();
    if tests.is_empty() {
        return Err(ModelError::Invalid(format!(
            "{}: the dataset has no {:?} instance",
            opts.data.display(),
            opts.split
        )));
    }
    // (instance, encoded state, decoded state, task)
    let mut jobs: Vec<(&InstanceEntry, &StateEntry, &StateEntry, Task)> = Vec::new();
    for inst in &tests {
        let Some(first) = inst.states.iter().find(|s| !s.heldout) else { continue };
        for st in inst.states.iter().filter(|s| !s.heldout) {
            jobs.push((inst, st, st, Task::Reconstruction));
        }
        for st in inst.states.iter().filter(|s| s.heldout) {
            jobs.push((inst, first, st, Task::Generation));
        }
    }
    progress.start(jobs.len(), 0);
    let mut shapes = Vec::with_capacity(jobs.len());
    for (inst, s1, s2, task) in jobs {
        let info: ObjectInfo = read_json(&opts.data.join(&inst.object))?;
        vae.kinematics().check_same_structure(&info.tree, &format!("instance {}", inst.id))?;
        let input = read_truth(&opts.data, s1)?;
        let truth = if s1.index == s2.index { None } else { Some(read_truth(&opts.data, s2)?) };
        let truth = truth.as_ref().unwrap_or(&input);
        let seed = derive_seed(opts.seed, &[inst.id as u64, s1.index as u64, s2.index as u64]);
        shapes.push(eval_shape(vae, opts, &info.tree, (inst.id, s1, s2, task), &input, truth, seed)?);
        progress.tick();
    }
    let summarise = |t: Task| summarise(&shapes.iter().filter(|s| s.task == t).collect::<Vec<_>>(), vae);
    let reconstruction = summarise(Task::Reconstruction);
    let generation = shapes.iter().any(|s| s.task == Task::Generation).then(|| summarise(Task::Generation));
    Ok(EvalVaeReport {
        category: manifest.category.clone(),
        checkpoint: vae.info.dir.clone(),
        step: vae.info.header.step,
        data: opts.data.clone(),
        split: opts.split,
        instances: tests.len(),
        joints: opts.joints,
        mesh_nodes: vae.mesh_config().fine_nodes(),
        samples: opts.samples,
        fit: opts.fit,
        reconstruction,
        generation,
        shapes,
    })
}

fn eval_shape(
    vae: &TrainedVae,
    opts: &EvalVaeOptions,
    gt_tree: &KinematicTree,
    (instance, s1, s2, task): (usize, &StateEntry, &StateEntry, Task),
    input: &Truth,
    truth: &Truth,
    seed: u64,
) -> Result<ShapeEval> {
    let t = Instant::now();
    let z = vae.encode(&input.points, seed)?;
    let predicted = vae.joints_from_latent(&z)?;
    let tree = match opts.joints {
        JointSource::Predicted => &predicted,
        JointSource::GroundTruth => gt_tree,
    };
    // Fitted at the encoded state; generation then decodes the fitted latent at another.
    let z = vae.fit_latent(&z, &input.points, &s1.q, tree, &opts.fit, seed)?.z;
    let encode_s = t.elapsed().as_secs_f64();
    let field = vae.field(&z, &s2.q, tree)?;
    let meshes = vae.mesh(&field)?;
    let (cd_w, cd_s, cd_m) = compare_mesh(&meshes, truth, opts.samples, seed)
        .map_err(|e| ModelError::Invalid(format!("instance {instance} state {}: {e}", s2.index)))?;
    let (sdf, labels) = field.sdf_and_labels(&truth.points)?;
    let n = sdf.len().max(1) as f64;
    let surface_sdf_bias_mm = sdf.iter().map(|&v| v as f64).sum::<f64>() / n * 1e3;
    let surface_sdf_mae_mm = sdf.iter().map(|&v| v.abs() as f64).sum::<f64>() / n * 1e3;
    let sign_errors = sign_errors(&field, &opts.data, s2, seed)?;
    let seg_accuracy =
        labels.iter().zip(&truth.labels).filter(|(a, b)| a == b).count() as f64 / truth.labels.len() as f64;
    let q_hat = vae.predicted_state(&field)?;
    let joint_state_error = gt_tree
        .joints
        .iter()
        .zip(q_hat.iter().zip(&s2.q))
        .map(|(j, (a, b))| match j.kind {
            JointKind::Revolute => (a - b).abs().to_degrees(),
            JointKind::Prismatic => (a - b).abs(),
        })
        .collect();
    let joint_axis_error_deg =
        gt_tree.joints.iter().zip(&predicted.joints).map(|(g, p)| direction_angle_error_deg(g.axis, p.axis)).collect();
    let joint_position_error_m = gt_tree
        .joints
        .iter()
        .zip(&predicted.joints)
        .map(|(g, p)| (g.kind == JointKind::Revolute).then(|| line_distance(g.origin, g.axis, p.origin, p.axis)))
        .collect();
    Ok(ShapeEval {
        task,
        instance,
        encoded_state: s1.index,
        decoded_state: s2.index,
        q: s2.q.clone(),
        cd_w,
        cd_s,
        cd_m,
        seg_accuracy,
        surface_sdf_bias_mm,
        surface_sdf_mae_mm,
        sign_errors,
        joint_state_error,
        joint_axis_error_deg,
        joint_position_error_m,
        encode_s,
        decode_s: meshes.stats.decode_s,
        mesh_s: meshes.stats.extract_s,
        faces: meshes.object.faces.len(),
        part_topology: meshes.parts.iter().map(Topology::of).collect(),
    })
}

/// Sign errors of `field` at the SDF samples of state `st`: up to [`SIGN_SAMPLES`] of its
/// free-space samples and as many of its inside samples, drawn with `seed`.
fn sign_errors(field: &DecodedField<'_>, dir: &Path, st: &StateEntry, seed: u64) -> Result<SignErrors> {
    let k = field.n_parts();
    let (outside, inside) = read_sdf(&dir.join(&st.sdf), k)?;
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x5164]));
    // The share of `set`'s samples that `keep` accepts (by their true object SDF, the minimum
    // over parts) whose decoded object SDF is `wrong`.
    let mut share = |set: &SampleSet, keep: fn(f32) -> bool, wrong: fn(f32) -> bool| -> Result<f64> {
        let object = |i: usize| set.parts[i * k..(i + 1) * k].iter().copied().fold(f32::INFINITY, f32::min);
        let kept: Vec<usize> = (0..set.len()).filter(|&i| keep(object(i))).collect();
        let n = kept.len().min(SIGN_SAMPLES);
        if n == 0 {
            return Ok(0.0);
        }
        let pts: Vec<Vec3> = rand::seq::index::sample(&mut rng, kept.len(), n)
            .into_iter()
            .map(|j| Vec3::from_slice(&set.xyz[3 * kept[j]..3 * kept[j] + 3]))
            .collect();
        let decoded = field.part_sdf(&pts)?;
        let bad = decoded.chunks_exact(k).filter(|r| wrong(r.iter().copied().fold(f32::INFINITY, f32::min))).count();
        Ok(bad as f64 / n as f64)
    };
    Ok(SignErrors {
        false_inside: share(&outside, |d| d > FREE_SPACE_MIN, |v| v < 0.0)?,
        missed_inside: share(&inside, |d| d < 0.0, |v| v > 0.0)?,
    })
}

fn summarise(shapes: &[&ShapeEval], vae: &TrainedVae) -> TaskSummary {
    let kinds: Vec<JointKind> = vae.kinematics().joints.iter().map(|j| j.kind).collect();
    let per_joint = |kind: JointKind, f: &dyn Fn(&ShapeEval, usize) -> Option<f32>| {
        mean(
            shapes
                .iter()
                .flat_map(|s| (0..kinds.len()).filter(|&j| kinds[j] == kind).filter_map(move |j| f(s, j)))
                .map(|x| x as f64),
        )
    };
    let axis = mean(shapes.iter().flat_map(|s| s.joint_axis_error_deg.iter().map(|&x| x as f64)));
    TaskSummary {
        shapes: shapes.len(),
        cd_w: mean_cd(shapes.iter().filter_map(|s| s.cd_w.as_ref())),
        empty_meshes: shapes.iter().filter(|s| s.cd_w.is_none()).count(),
        cd_s: mean_cd(shapes.iter().filter_map(|s| s.cd_s.as_ref())),
        cd_m: mean_cd(shapes.iter().filter_map(|s| s.cd_m.as_ref())),
        missing_static: shapes.iter().filter(|s| s.cd_s.is_none()).count(),
        missing_movable: shapes.iter().filter(|s| s.cd_m.is_none()).count(),
        seg_accuracy: mean(shapes.iter().map(|s| s.seg_accuracy)).unwrap_or(0.0),
        surface_sdf_bias_mm: mean(shapes.iter().map(|s| s.surface_sdf_bias_mm)).unwrap_or(0.0),
        surface_sdf_mae_mm: mean(shapes.iter().map(|s| s.surface_sdf_mae_mm)).unwrap_or(0.0),
        sdf_false_inside: mean(shapes.iter().map(|s| s.sign_errors.false_inside)).unwrap_or(0.0),
        sdf_missed_inside: mean(shapes.iter().map(|s| s.sign_errors.missed_inside)).unwrap_or(0.0),
        joint_state_error_deg: per_joint(JointKind::Revolute, &|s, j| s.joint_state_error.get(j).copied()),
        joint_state_error_m: per_joint(JointKind::Prismatic, &|s, j| s.joint_state_error.get(j).copied()),
        joint_axis_error_deg: axis,
        joint_position_error_m: per_joint(JointKind::Revolute, &|s, j| {
            s.joint_position_error_m.get(j).copied().flatten()
        }),
        encode_ms: mean(shapes.iter().map(|s| s.encode_s * 1e3)).unwrap_or(0.0),
        decode_ms: mean(shapes.iter().map(|s| s.decode_s * 1e3)).unwrap_or(0.0),
        mesh_ms: mean(shapes.iter().map(|s| s.mesh_s * 1e3)).unwrap_or(0.0),
        parts: TopologySummary::of(shapes.iter().flat_map(|s| &s.part_topology)),
    }
}
