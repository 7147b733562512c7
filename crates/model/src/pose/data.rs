//! Pose and joint training and test data: the single views of a kinediff dataset folder, each
//! an observed camera-frame cloud with its ground-truth articulated pose.
//!
//! Every view keeps at most [`KEEP_POINTS`] of its points (a seeded subsample; a view holds
//! 15–50 k) so that a category fits in memory; batches draw the model's `points` from those.
//! Batches are a pure function of (seed, step).

use crate::error::{ModelError, Result};
use crate::nn::kinematics::Kinematics;
use crate::pose::preprocess::prepare_cloud;
use crate::pose::state::{ArticulatedPose, PoseLayout};
use kinediff_data::ObjectInfo;
use kinediff_data::dataset::{Manifest, Split, ViewMeta, derive_seed};
use kinediff_data::files::{npz_array, open_npz, read_json};
use kinediff_geom::{KinematicTree, Pose, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// Points kept per view in memory.
pub const KEEP_POINTS: usize = 4096;

/// Which views a dataset view keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseSelection {
    /// Train instances at states outside the held-out bands.
    Training,
    /// Test instances at every state.
    Test,
    /// Train instances at every state (to compare train and test error).
    TrainInstances,
}

/// One single view and its ground truth.
#[derive(Clone, Debug)]
pub struct PoseSample {
    /// View id (`iNNNN_sMM_vKK`).
    pub id: String,
    /// Instance id.
    pub instance: usize,
    /// State index within the instance.
    pub state: usize,
    /// Whether the state lies in a held-out band.
    pub heldout: bool,
    /// Observed points, camera frame (metres), at most [`KEEP_POINTS`].
    pub points: Vec<Vec3>,
    /// Points the view had before subsampling.
    pub n_points: usize,
    /// Visible ratio of the view.
    pub visible_ratio: f32,
    /// Ground-truth base pose, canonical joints (category limits) and joint states.
    pub truth: ArticulatedPose,
    /// Every part's ground-truth pose in the camera, as the generator wrote it.
    pub part_poses: Vec<Pose>,
}

/// The views of a dataset folder for the pose module, in memory.
#[derive(Clone, Debug)]
pub struct PoseDataset {
    /// Category name.
    pub category: String,
    /// Category scale (metres).
    pub scale: f32,
    /// Part names.
    pub part_names: Vec<String>,
    /// The kinematic structure and the category's limits.
    pub kinematics: Kinematics,
    /// The views kept.
    pub samples: Vec<PoseSample>,
}

/// A batch as host arrays.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseBatch {
    /// Clouds B.
    pub batch: usize,
    /// Points per cloud N.
    pub points: usize,
    /// Length of x.
    pub dim: usize,
    /// Zero-centred clouds divided by the scale, `[B, N, 3]`.
    pub cloud: Vec<f32>,
    /// Ground-truth states x(0), `[B, dim]`.
    pub target: Vec<f32>,
}

impl PoseDataset {
    /// Indices of at most `max` samples spread evenly over the list (`None`: all of them).
    pub fn spread(&self, max: Option<usize>) -> Vec<usize> {
        let n = self.samples.len();
        match max {
            Some(m) if m < n => (0..m).map(|i| i * n / m).collect(),
            _ => (0..n).collect(),
        }
    }

    /// Reads the views of `selection` from a dataset folder (views with fewer than `min_points`
    /// points are left out); every file is checked and named when at fault.
    pub fn load(dir: &Path, selection: PoseSelection, min_points: usize) -> Result<Self> {
        let manifest = Manifest::load(dir)?;
        if manifest.joints.is_empty() {
            return Err(ModelError::Invalid(format!(
                "{}: category '{}' has no joint; the pose module needs an articulated category",
                dir.display(),
                manifest.category
            )));
        }
        if !(manifest.scale > 0.0 && manifest.scale.is_finite()) {
            return Err(ModelError::Invalid(format!("{}: manifest scale {} must be positive", dir.display(), manifest.scale)));
        }
        let mut kinematics: Option<Kinematics> = None;
        let mut samples = Vec::new();
        for inst in &manifest.instances {
            let keep = match selection {
                PoseSelection::Training | PoseSelection::TrainInstances => inst.split == Split::Train,
                PoseSelection::Test => inst.split == Split::Test,
            };
            if !keep {
                continue;
            }
            let info: ObjectInfo = read_json(&dir.join(&inst.object))?;
            let kin = kinematics.get_or_insert_with(|| {
                let mut kin = Kinematics::from_tree(&info.tree);
                for (slot, spec) in kin.joints.iter_mut().zip(&manifest.joints) {
                    slot.limits = spec.limits;
                }
                kin
            });
            kin.check_same_structure(&info.tree, &format!("{} (instance {})", inst.object, inst.id))?;
            let mut tree: KinematicTree = info.tree.clone();
            for (j, slot) in tree.joints.iter_mut().zip(&kin.joints) {
                j.limits = slot.limits;
            }
            for st in &inst.states {
                if selection == PoseSelection::Training && st.heldout {
                    continue;
                }
                for v in &st.views {
                    if v.n_points < min_points.max(1) {
                        continue;
                    }
                    let meta: ViewMeta = read_json(&dir.join(&v.meta))?;
                    let seed = derive_seed(manifest.config.seed, &[0x9053, crate::training::fingerprint::fnv1a(v.id.as_bytes())]);
                    let (points, n_points) = read_view_points(&dir.join(&v.npz), seed)?;
                    if meta.part_poses.len() != tree.n_parts || st.q.len() != tree.n_joints() {
                        return Err(ModelError::Invalid(format!(
                            "{}: {} part poses and {} joint values for {} parts",
                            v.meta,
                            meta.part_poses.len(),
                            st.q.len(),
                            tree.n_parts
                        )));
                    }
                    samples.push(PoseSample {
                        id: v.id.clone(),
                        instance: inst.id,
                        state: st.index,
                        heldout: st.heldout,
                        points,
                        n_points,
                        visible_ratio: v.visible_ratio,
                        truth: ArticulatedPose { base: meta.viewpoint.base_pose, tree: tree.clone(), q: st.q.clone() },
                        part_poses: meta.part_poses.clone(),
                    });
                }
            }
        }
        let Some(kinematics) = kinematics.filter(|_| !samples.is_empty()) else {
            return Err(ModelError::Invalid(format!(
                "{}: no view matches {selection:?} (with at least {min_points} points)",
                dir.display()
            )));
        };
        Ok(Self {
            category: manifest.category.clone(),
            scale: manifest.scale,
            part_names: manifest.part_names.clone(),
            kinematics,
            samples,
        })
    }

    /// The state layout of this category.
    pub fn layout(&self) -> PoseLayout {
        PoseLayout::new(self.kinematics.clone(), self.scale)
    }

    /// Number of distinct instances.
    pub fn n_instances(&self) -> usize {
        let mut ids: Vec<usize> = self.samples.iter().map(|s| s.instance).collect();
        ids.sort_unstable();
        ids.dedup();
        ids.len()
    }

    /// Batch `step` of a run: `batch` views drawn with replacement, `points` points each.
    pub fn batch(&self, seed: u64, step: u64, batch: usize, points: usize) -> PoseBatch {
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &[0x9054, step]));
        let layout = self.layout();
        let mut cloud = Vec::with_capacity(batch * points * 3);
        let mut target = Vec::with_capacity(batch * layout.dim());
        for _ in 0..batch {
            let s = &self.samples[rng.random_range(0..self.samples.len())];
            let (c, centroid) = prepare_cloud(&s.points, points, self.scale, &mut rng);
            cloud.extend(c);
            target.extend(layout.encode(&s.truth, centroid));
        }
        PoseBatch { batch, points, dim: layout.dim(), cloud, target }
    }
}

/// A view's points (at most [`KEEP_POINTS`], a seeded subsample) and how many it had.
fn read_view_points(path: &Path, seed: u64) -> Result<(Vec<Vec3>, usize)> {
    let mut npz = open_npz(path)?;
    let a = npz_array::<f32>(&mut npz, path, "points")?;
    if a.ndim() != 2 || a.shape()[1] != 3 {
        return Err(ModelError::Invalid(format!("{}: 'points' has shape {:?}, expected [N, 3]", path.display(), a.shape())));
    }
    let v: Vec<f32> = a.iter().copied().collect();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(ModelError::Invalid(format!("{}: 'points' holds non-finite values", path.display())));
    }
    let pts: Vec<Vec3> = v.chunks_exact(3).map(Vec3::from_slice).collect();
    let n = pts.len();
    if n <= KEEP_POINTS {
        return Ok((pts, n));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let keep = rand::seq::index::sample(&mut rng, n, KEEP_POINTS).into_iter().map(|i| pts[i]).collect();
    Ok((keep, n))
}
