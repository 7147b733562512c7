//! KA-VAE training data: cross-articulation pairs from a kinediff dataset folder.
//!
//! A pair encodes the complete surface cloud of (instance, state s1) and decodes the same
//! instance at state s2: queries and every part's own SDF from s2's SDF samples (balanced
//! outside/inside), the part labels, s2's normalised joint states `A` and the instance's joint
//! parameters. All coordinates are in the normalised canonical frame (canonical metres divided
//! by the manifest's scale; the SDF samples already are, surface points are divided on load).
//! Decoded NPZ arrays are cached in memory; batches are a pure function of (seed, step).

use crate::error::{ModelError, Result};
use crate::nn::kinematics::Kinematics;
use crate::nn::part_frames::JointParams;
use crate::shape_prior::size_frame::rest_box;
use burn::prelude::*;
use glam::Vec3;
use kinediff_data::ObjectInfo;
use kinediff_data::dataset::{Manifest, Split, derive_seed};
use kinediff_data::files::{npz_array, open_npz, read_json};
use kinediff_geom::{JointKind, KinematicTree};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// Which (instance, state) pairs a dataset view keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection {
    /// Train instances at states outside the held-out bands (what training uses).
    Training,
    /// Test instances at every state.
    Test,
    /// Every instance at every state.
    All,
}

/// SDF samples of one side (outside or inside) of one state.
#[derive(Clone, Debug, Default)]
pub(crate) struct SampleSet {
    /// Points `[N, 3]` (normalised canonical frame).
    pub(crate) xyz: Vec<f32>,
    /// Part label of every point.
    pub(crate) label: Vec<u8>,
    /// Every part's own SDF, `[N, K]`.
    pub(crate) parts: Vec<f32>,
}

impl SampleSet {
    pub(crate) fn len(&self) -> usize {
        self.label.len()
    }
}

/// One joint state of an instance, decoded.
#[derive(Clone, Debug)]
struct StateData {
    index: usize,
    q: Vec<f32>,
    a: Vec<f32>,
    surface: Vec<f32>,
    pos: SampleSet,
    neg: SampleSet,
}

/// One instance: its kinematic tree and kept states.
#[derive(Clone, Debug)]
struct InstanceData {
    id: usize,
    tree: KinematicTree,
    /// The rest-frame box of its inside samples ([`rest_box`]).
    size: [f32; 6],
    states: Vec<StateData>,
}

/// A dataset folder's pairs for the KA-VAE, in memory.
#[derive(Clone, Debug)]
pub struct VaeDataset {
    /// Category name.
    pub category: String,
    /// Normalisation scale `s_cat` (metres).
    pub scale: f32,
    /// Part names (index = label).
    pub part_names: Vec<String>,
    /// The category's kinematic structure and joint limits.
    pub kinematics: Kinematics,
    /// Scale every pair of a batch by a log-uniform factor in this range (`train.scale_augmentation`).
    pub scale_augmentation: Option<[f32; 2]>,
    instances: Vec<InstanceData>,
}

/// One batch of pairs as host arrays (row-major).
#[derive(Clone, Debug, PartialEq)]
pub struct VaeBatch {
    /// Pairs B.
    pub batch: usize,
    /// Points per input cloud P.
    pub points: usize,
    /// Queries per shape Q.
    pub queries: usize,
    /// Parts K.
    pub n_parts: usize,
    /// Joints J.
    pub n_joints: usize,
    /// `(instance id, encoded state index, decoded state index)` of every pair.
    pub pairs: Vec<(usize, usize, usize)>,
    /// Input clouds `[B, P, 3]` (state s1).
    pub cloud: Vec<f32>,
    /// Query points `[B, Q, 3]` (state s2).
    pub query: Vec<f32>,
    /// Every part's own SDF at the queries, `[B, K, Q]`.
    pub part_sdf: Vec<f32>,
    /// One-hot part labels of the queries, `[B, Q, K]`.
    pub labels: Vec<f32>,
    /// Normalised joint states of s2, `[B, J]`.
    pub state_norm: Vec<f32>,
    /// Joint origins / scale, `[B, J, 3]`.
    pub origin: Vec<f32>,
    /// Unit joint axes, `[B, J, 3]`.
    pub axis: Vec<f32>,
    /// Joint states of s2 in decoder units (radians, prismatic metres / scale), `[B, J]`.
    pub theta: Vec<f32>,
    /// 1 for revolute joints (their origin is supervised), 0 for prismatic, `[B, J]`.
    pub revolute: Vec<f32>,
    /// The instance's rest-frame box (centre, log half extents), `[B, 6]`.
    pub size: Vec<f32>,
}

/// A batch on a device.
#[derive(Clone, Debug)]
pub struct BatchTensors {
    /// Input clouds `[B, P, 3]`.
    pub cloud: Tensor<3>,
    /// Query points `[B, Q, 3]`.
    pub query: Tensor<3>,
    /// Per-part SDF targets `[B, K, Q]`.
    pub part_sdf: Tensor<3>,
    /// One-hot labels `[B, Q, K]`.
    pub labels: Tensor<3>,
    /// Normalised joint states `[B, J]`.
    pub state_norm: Tensor<2>,
    /// Ground-truth joint parameters (origins, axes, states) in decoder units.
    pub params: JointParams,
    /// Revolute mask `[B, J]`.
    pub revolute: Tensor<2>,
    /// Rest-frame boxes `[B, 6]`.
    pub size: Tensor<2>,
}

impl VaeBatch {
    /// Uploads the batch to `device`.
    pub fn to_tensors(&self, device: &Device) -> BatchTensors {
        let (b, p, q, k, j) = (self.batch, self.points, self.queries, self.n_parts, self.n_joints);
        let t3 = |v: &Vec<f32>, s: [usize; 3]| Tensor::<3>::from_data(TensorData::new(v.clone(), s), device);
        let t2 = |v: &Vec<f32>, s: [usize; 2]| Tensor::<2>::from_data(TensorData::new(v.clone(), s), device);
        BatchTensors {
            cloud: t3(&self.cloud, [b, p, 3]),
            query: t3(&self.query, [b, q, 3]),
            part_sdf: t3(&self.part_sdf, [b, k, q]),
            labels: t3(&self.labels, [b, q, k]),
            state_norm: t2(&self.state_norm, [b, j]),
            params: JointParams {
                origin: t3(&self.origin, [b, j, 3]),
                axis: t3(&self.axis, [b, j, 3]),
                state: t2(&self.theta, [b, j]),
            },
            revolute: t2(&self.revolute, [b, j]),
            size: t2(&self.size, [b, 6]),
        }
    }
}

impl VaeDataset {
    /// Reads a dataset folder, keeping the (instance, state) pairs of `selection`; every file is
    /// checked (shapes, finite values, labels, kinematic structure) and named when at fault.
    pub fn load(dir: &Path, selection: Selection) -> Result<Self> {
        let manifest = Manifest::load(dir)?;
        if manifest.joints.is_empty() {
            return Err(ModelError::Invalid(format!(
                "{}: category '{}' has no joint; the KA-VAE needs an articulated category",
                dir.display(),
                manifest.category
            )));
        }
        if !(manifest.scale > 0.0 && manifest.scale.is_finite()) {
            return Err(ModelError::Invalid(format!(
                "{}: manifest scale {} must be positive",
                dir.display(),
                manifest.scale
            )));
        }
        let k = manifest.part_names.len();
        let mut kinematics: Option<Kinematics> = None;
        let mut instances = Vec::new();
        for inst in &manifest.instances {
            let keep_instance = match selection {
                Selection::Training => inst.split == Split::Train,
                Selection::Test => inst.split == Split::Test,
                Selection::All => true,
            };
            if !keep_instance {
                continue;
            }
            let info: ObjectInfo = read_json(&dir.join(&inst.object))?;
            let tree = info.tree.clone();
            let kin = kinematics.get_or_insert_with(|| {
                let mut kin = Kinematics::from_tree(&tree);
                // Category-level limits are the manifest's.
                for (slot, spec) in kin.joints.iter_mut().zip(&manifest.joints) {
                    slot.limits = spec.limits;
                }
                kin
            });
            kin.check_same_structure(&tree, &format!("{} (instance {})", inst.object, inst.id))?;
            if tree.n_parts != k {
                return Err(ModelError::Invalid(format!(
                    "{}: {} parts but the manifest names {k}",
                    inst.object, tree.n_parts
                )));
            }
            let mut states = Vec::new();
            for st in &inst.states {
                if selection == Selection::Training && st.heldout {
                    continue;
                }
                if st.q.len() != tree.n_joints() || st.q.iter().any(|v| !v.is_finite()) {
                    return Err(ModelError::Invalid(format!(
                        "{}: state {} has joint values {:?} for {} joints",
                        dir.display(),
                        st.index,
                        st.q,
                        tree.n_joints()
                    )));
                }
                let surface = read_surface(&dir.join(&st.surface), manifest.scale)?;
                let (pos, neg) = read_sdf(&dir.join(&st.sdf), k)?;
                states.push(StateData {
                    index: st.index,
                    q: st.q.clone(),
                    a: kin.normalise_state(&st.q),
                    surface,
                    pos,
                    neg,
                });
            }
            if !states.is_empty() {
                let size = instance_rest_box(&tree, &states, manifest.scale).ok_or_else(|| {
                    ModelError::Invalid(format!("{}: instance {} has no inside SDF sample", dir.display(), inst.id))
                })?;
                instances.push(InstanceData { id: inst.id, tree, size, states });
            }
        }
        let Some(kinematics) = kinematics.filter(|_| !instances.is_empty()) else {
            return Err(ModelError::Invalid(format!(
                "{}: no (instance, state) pair matches {selection:?}",
                dir.display()
            )));
        };
        Ok(Self {
            category: manifest.category.clone(),
            scale: manifest.scale,
            part_names: manifest.part_names.clone(),
            kinematics,
            scale_augmentation: None,
            instances,
        })
    }

    /// Number of instances kept.
    pub fn n_instances(&self) -> usize {
        self.instances.len()
    }

    /// Ids of the instances kept, in their order in the dataset.
    pub fn instance_ids(&self) -> Vec<usize> {
        self.instances.iter().map(|i| i.id).collect()
    }

    /// Number of (instance, state) pairs kept.
    pub fn n_states(&self) -> usize {
        self.instances.iter().map(|i| i.states.len()).sum()
    }

    /// Batch number `step` of a run seeded with `seed`: `batch` pairs (instance uniform, both
    /// states uniform over its kept states), `points` cloud points from s1's surface and
    /// `queries` queries from s2's SDF samples, half outside and half inside; with
    /// `scale_augmentation`, each pair is then scaled ([`scale_pair`]).
    pub fn batch(&self, seed: u64, step: u64, batch: usize, points: usize, queries: usize) -> VaeBatch {
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x7AE, step]));
        let (k, j) = (self.kinematics.n_parts, self.kinematics.n_joints());
        let mut out = VaeBatch {
            batch,
            points,
            queries,
            n_parts: k,
            n_joints: j,
            pairs: Vec::with_capacity(batch),
            cloud: Vec::with_capacity(batch * points * 3),
            query: Vec::with_capacity(batch * queries * 3),
            part_sdf: vec![0.0; batch * k * queries],
            labels: vec![0.0; batch * queries * k],
            state_norm: Vec::with_capacity(batch * j),
            origin: Vec::with_capacity(batch * j * 3),
            axis: Vec::with_capacity(batch * j * 3),
            theta: Vec::with_capacity(batch * j),
            revolute: Vec::with_capacity(batch * j),
            size: Vec::with_capacity(batch * 6),
        };
        for b in 0..batch {
            let inst = &self.instances[rng.random_range(0..self.instances.len())];
            let s1 = &inst.states[rng.random_range(0..inst.states.len())];
            let s2 = &inst.states[rng.random_range(0..inst.states.len())];
            out.pairs.push((inst.id, s1.index, s2.index));
            let n_surf = s1.surface.len() / 3;
            for _ in 0..points {
                let i = rng.random_range(0..n_surf);
                out.cloud.extend_from_slice(&s1.surface[3 * i..3 * i + 3]);
            }
            let n_pos = if s2.neg.len() == 0 {
                queries
            } else if s2.pos.len() == 0 {
                0
            } else {
                queries / 2
            };
            for qi in 0..queries {
                let set = if qi < n_pos { &s2.pos } else { &s2.neg };
                let i = rng.random_range(0..set.len());
                out.query.extend_from_slice(&set.xyz[3 * i..3 * i + 3]);
                for p in 0..k {
                    out.part_sdf[(b * k + p) * queries + qi] = set.parts[i * k + p];
                }
                out.labels[(b * queries + qi) * k + set.label[i] as usize] = 1.0;
            }
            out.state_norm.extend_from_slice(&s2.a);
            out.size.extend_from_slice(&inst.size);
            for (jt, &q) in inst.tree.joints.iter().zip(&s2.q) {
                out.origin.extend_from_slice(&(jt.origin / self.scale).to_array());
                out.axis.extend_from_slice(&jt.axis.to_array());
                let (theta, rev) = match jt.kind {
                    JointKind::Revolute => (q, 1.0),
                    JointKind::Prismatic => (q / self.scale, 0.0),
                };
                out.theta.push(theta);
                out.revolute.push(rev);
            }
        }
        if let Some([lo, hi]) = self.scale_augmentation {
            // Its own stream, so that the pairs are those of an unaugmented run.
            let mut srng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x5CA, step]));
            for b in 0..batch {
                let s = if hi > lo { srng.random_range(lo.ln()..hi.ln()).exp() } else { lo };
                scale_pair(&mut out, b, s);
            }
        }
        out
    }
}

/// Scales pair `b` of a batch by `s` about the canonical origin: cloud, queries, SDF values,
/// joint origins, slides and the rest box (centre times `s`, `ln h` plus `ln s`). An SDF scaled
/// with its points is the SDF of the scaled shape, so the targets stay exact.
pub fn scale_pair(batch: &mut VaeBatch, b: usize, s: f32) {
    let (p, q, k, j) = (batch.points, batch.queries, batch.n_parts, batch.n_joints);
    let spans: [(&mut Vec<f32>, usize); 4] = [
        (&mut batch.cloud, 3 * p),
        (&mut batch.query, 3 * q),
        (&mut batch.part_sdf, k * q),
        (&mut batch.origin, 3 * j),
    ];
    for (v, n) in spans {
        v[b * n..(b + 1) * n].iter_mut().for_each(|x| *x *= s);
    }
    for i in b * j..(b + 1) * j {
        if batch.revolute[i] == 0.0 {
            batch.theta[i] *= s;
        }
    }
    batch.size[6 * b..6 * b + 3].iter_mut().for_each(|x| *x *= s);
    batch.size[6 * b + 3..6 * b + 6].iter_mut().for_each(|x| *x += s.ln());
}

/// The rest-frame box of an instance: every inside SDF sample of every kept state moved into
/// its part's rest frame (normalised units); `None` when no state has an inside sample.
fn instance_rest_box(tree: &KinematicTree, states: &[StateData], scale: f32) -> Option<[f32; 6]> {
    let mut rest = Vec::new();
    for st in states {
        let inverse: Vec<_> = tree.part_motions_unchecked(&st.q).iter().map(|m| m.inverse()).collect();
        for (p, &label) in st.neg.xyz.chunks_exact(3).zip(&st.neg.label) {
            let x = Vec3::from_slice(p) * scale;
            rest.push(inverse[label as usize].apply(x) / scale);
        }
    }
    rest_box(&rest)
}

/// Surface points of a `surface.npz` (canonical metres) divided by `scale`.
fn read_surface(path: &Path, scale: f32) -> Result<Vec<f32>> {
    let mut npz = open_npz(path)?;
    let pts = npz_array::<f32>(&mut npz, path, "points")?;
    if pts.ndim() != 2 || pts.shape()[1] != 3 || pts.shape()[0] == 0 {
        return Err(ModelError::Invalid(format!(
            "{}: 'points' has shape {:?}, expected [N > 0, 3]",
            path.display(),
            pts.shape()
        )));
    }
    let v: Vec<f32> = pts.iter().map(|x| x / scale).collect();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(ModelError::Invalid(format!("{}: 'points' holds non-finite values", path.display())));
    }
    Ok(v)
}

/// The outside and inside samples of an `sdf.npz` with `k` parts.
pub(crate) fn read_sdf(path: &Path, k: usize) -> Result<(SampleSet, SampleSet)> {
    let mut npz = open_npz(path)?;
    let mut side = |rows: &str, parts: &str| -> Result<SampleSet> {
        let r = npz_array::<f32>(&mut npz, path, rows)?;
        let p = npz_array::<f32>(&mut npz, path, parts)?;
        let n = r.shape().first().copied().unwrap_or(0);
        if r.ndim() != 2 || r.shape()[1] != 5 {
            return Err(ModelError::Invalid(format!(
                "{}: '{rows}' has shape {:?}, expected [N, 5]",
                path.display(),
                r.shape()
            )));
        }
        if p.ndim() != 2 || p.shape() != [n, k] {
            return Err(ModelError::Invalid(format!(
                "{}: '{parts}' has shape {:?}, expected [{n}, {k}]",
                path.display(),
                p.shape()
            )));
        }
        let mut s = SampleSet {
            xyz: Vec::with_capacity(3 * n),
            label: Vec::with_capacity(n),
            parts: p.iter().copied().collect(),
        };
        let r: Vec<f32> = r.iter().copied().collect();
        for row in r.chunks_exact(5) {
            let label = row[4];
            if !(label >= 0.0 && (label as usize) < k && label.fract() == 0.0) {
                return Err(ModelError::Invalid(format!(
                    "{}: '{rows}' has part label {label} (the category has {k} parts)",
                    path.display()
                )));
            }
            s.xyz.extend_from_slice(&row[..3]);
            s.label.push(label as u8);
        }
        if s.xyz.iter().chain(&s.parts).any(|x| !x.is_finite()) {
            return Err(ModelError::Invalid(format!("{}: '{rows}'/'{parts}' hold non-finite values", path.display())));
        }
        Ok(s)
    };
    let pos = side("pos", "pos_parts")?;
    let neg = side("neg", "neg_parts")?;
    if pos.len() + neg.len() == 0 {
        return Err(ModelError::Invalid(format!("{}: no SDF samples", path.display())));
    }
    Ok((pos, neg))
}
