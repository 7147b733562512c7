//! The on-disk dataset: generation (`kinediff data generate`) and its manifest.
//!
//! Layout of a dataset folder (see docs/data-format.md):
//! `config.json` (resolved generation config, written first), `objects/iNNNN.json`,
//! `samples/iNNNN_sMM.{sdf.npz,surface.npz,state.json}`, `views/iNNNN_sMM_vKK.{npz,json,depth.png,label.png}`
//! and `manifest.json`, written last: a folder without it is an unfinished run.

use crate::camera::{Intrinsics, Viewpoint};
use crate::error::{DataError, Result};
use crate::files::{encode_png, read_json, write_depth_png, write_json, write_npz};
use crate::object::ArticulatedObject;
use crate::output_folder::{self, MARKER, OutputState, OwnerMarker};
use crate::sdf_samples::{SdfSampleConfig, sample_sdf};
use crate::surface::sample_surface;
use crate::templates::Category;
use crate::view::{JointInCamera, ViewConfig, render_view};
use glam::Vec3;
use kinediff_geom::{JointKind, Pose};
use ndarray::{Array1, Array2};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Version of the on-disk layout.
pub const FORMAT_VERSION: u32 = 1;

/// Everything that determines a dataset; saved as `config.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GenerateConfig {
    /// Category name (procedural template), or the name given to imported URDF objects.
    pub category: String,
    /// URDF files to import instead of procedural instances (one instance each).
    #[serde(default)]
    pub urdf: Vec<PathBuf>,
    /// Number of instances.
    pub instances: usize,
    /// Joint states per instance.
    pub states: usize,
    /// Views per (instance, state).
    pub views: usize,
    /// Master seed.
    pub seed: u64,
    /// Fraction of instances held out as the test split.
    pub test_fraction: f32,
    /// Fraction of each instance's states drawn from the held-out bands.
    pub heldout_fraction: f32,
    /// Held-out bands of the normalised joint range `[0, 1]` (generation is tested there).
    pub heldout_bands: Vec<[f32; 2]>,
    /// SDF sampling.
    pub sdf: SdfSampleConfig,
    /// Ground-truth surface samples per state (for evaluation and visibility).
    pub surface_samples: usize,
    /// Cameras, viewpoints and sensor noise.
    pub view: ViewConfig,
}

impl GenerateConfig {
    /// Defaults for a category with the given counts and seed.
    pub fn new(category: &str, instances: usize, states: usize, views: usize, seed: u64) -> Self {
        Self {
            category: category.to_string(),
            urdf: Vec::new(),
            instances,
            states,
            views,
            seed,
            test_fraction: 0.2,
            heldout_fraction: 0.25,
            heldout_bands: vec![[0.3, 0.4], [0.6, 0.7]],
            sdf: SdfSampleConfig::default(),
            surface_samples: 30_000,
            view: ViewConfig::default(),
        }
    }

    /// Checks counts and fractions; names the field at fault.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(DataError::Invalid(m));
        for (name, v) in [
            ("instances", self.instances),
            ("states", self.states),
            ("views", self.views),
            ("surface_samples", self.surface_samples),
        ] {
            if v == 0 {
                return bad(format!("{name} must be at least 1"));
            }
        }
        if !self.urdf.is_empty() && self.urdf.len() != self.instances {
            return bad(format!("{} URDF files given but instances = {}", self.urdf.len(), self.instances));
        }
        if !(0.0..1.0).contains(&self.test_fraction) {
            return bad(format!("test_fraction {} must be in [0, 1)", self.test_fraction));
        }
        if !(0.0..1.0).contains(&self.heldout_fraction) {
            return bad(format!("heldout_fraction {} must be in [0, 1)", self.heldout_fraction));
        }
        let width: f32 = self.heldout_bands.iter().map(|b| b[1] - b[0]).sum();
        if self.heldout_bands.iter().any(|b| !(0.0 <= b[0] && b[0] < b[1] && b[1] <= 1.0)) || width >= 1.0 {
            return bad(format!("held-out bands {:?} must be disjoint sub-ranges of [0, 1]", self.heldout_bands));
        }
        if self.heldout_fraction > 0.0 && self.heldout_bands.is_empty() {
            return bad("heldout_fraction > 0 needs at least one held-out band".into());
        }
        self.sdf.validate()?;
        self.view.intrinsics.validate()
    }

    /// Number of test instances: a share of the instances, at least one when there are two.
    pub fn test_instances(&self) -> usize {
        if self.instances < 2 {
            0
        } else {
            ((self.instances as f32 * self.test_fraction).round() as usize).clamp(1, self.instances - 1)
        }
    }

    /// Number of held-out states per instance.
    pub fn heldout_states(&self) -> usize {
        if self.states < 2 || self.heldout_fraction == 0.0 {
            0
        } else {
            ((self.states as f32 * self.heldout_fraction).round() as usize).clamp(1, self.states - 1)
        }
    }
}

/// Train or test.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    /// Used for training.
    Train,
    /// Unseen instances, for evaluation.
    Test,
}

/// A joint as the manifest lists it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointSpec {
    /// Name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// State limits of instance 0; limits can differ per instance (a drawer slides by a share
    /// of its own depth): each instance's own are in its object JSON.
    pub limits: [f32; 2],
}

/// One view as the manifest lists it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewEntry {
    /// Sample id, `iNNNN_sMM_vKK`.
    pub id: String,
    /// Points and labels (NPZ), relative path.
    pub npz: String,
    /// Ground truth (JSON), relative path.
    pub meta: String,
    /// 16-bit depth in millimetres (PNG), relative path.
    pub depth_png: String,
    /// 8-bit part label image (PNG, 255 = background), relative path.
    pub label_png: String,
    /// Visible surface over total surface.
    pub visible_ratio: f32,
    /// Number of back-projected points.
    pub n_points: usize,
}

/// One joint state of an instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StateEntry {
    /// State index within the instance.
    pub index: usize,
    /// Joint values (radians / metres), in the order of the manifest's joints.
    pub q: Vec<f32>,
    /// Drawn from the held-out bands (never used for training).
    pub heldout: bool,
    /// SDF samples (NPZ), relative path.
    pub sdf: String,
    /// Ground-truth surface samples (NPZ), relative path.
    pub surface: String,
    /// Views of this state.
    pub views: Vec<ViewEntry>,
}

/// One instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InstanceEntry {
    /// Instance index.
    pub id: usize,
    /// The seed its geometry was drawn from.
    pub seed: u64,
    /// Train or test.
    pub split: Split,
    /// Object description (JSON), relative path.
    pub object: String,
    /// Its joint states.
    pub states: Vec<StateEntry>,
}

/// `manifest.json`: what a dataset holds and where.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Layout version.
    pub format_version: u32,
    /// Program and version that wrote it.
    pub generator: String,
    /// The resolved configuration.
    pub config: GenerateConfig,
    /// Category name.
    pub category: String,
    /// Normalisation scale `s_cat` (metres) of SDF samples.
    pub scale: f32,
    /// Part names (index = label).
    pub part_names: Vec<String>,
    /// Joints.
    pub joints: Vec<JointSpec>,
    /// Camera intrinsics of the views.
    pub camera: Intrinsics,
    /// Instances.
    pub instances: Vec<InstanceEntry>,
}

impl Manifest {
    /// The entry of `instance`'s state `state`, if the manifest lists it.
    pub fn state(&self, instance: usize, state: usize) -> Option<&StateEntry> {
        self.instances.iter().find(|i| i.id == instance)?.states.iter().find(|st| st.index == state)
    }

    /// Reads `DIR/manifest.json`.
    pub fn load(dir: &Path) -> Result<Manifest> {
        let path = dir.join("manifest.json");
        if !path.exists() {
            let hint = if dir.join("config.json").exists() {
                " (the folder holds an unfinished generation run: re-run it with --resume)"
            } else {
                ""
            };
            return Err(DataError::Invalid(format!(
                "{} is not a kinediff dataset: no manifest.json{hint}",
                dir.display()
            )));
        }
        let m: Manifest = read_json(&path)?;
        if m.format_version != FORMAT_VERSION {
            return Err(DataError::format(
                &path,
                format!("format_version {} is not the supported {FORMAT_VERSION}", m.format_version),
            ));
        }
        m.check_consistent(&path)?;
        Ok(m)
    }

    /// Refuses a manifest that contradicts itself (`path` names it): the instance list against
    /// the config's count and URDF list, instance ids, joint counts of the part names and of
    /// every state, the camera, and file paths that leave the dataset folder.
    pub fn check_consistent(&self, path: &Path) -> Result<()> {
        let bad = |field: String, what: String| Err(DataError::inconsistent(path, field, what));
        let n = self.instances.len();
        if self.config.instances != n {
            return bad("instances".into(), format!("lists {n} instances but 'config.instances' is {}", self.config.instances));
        }
        if !self.config.urdf.is_empty() && self.config.urdf.len() != n {
            return bad("config.urdf".into(), format!("lists {} URDF files for {n} instances", self.config.urdf.len()));
        }
        if self.part_names.len() != self.joints.len() + 1 {
            return bad("part_names".into(), format!("lists {} parts for {} joints", self.part_names.len(), self.joints.len()));
        }
        if let Err(e) = self.camera.validate() {
            return bad("camera".into(), e.to_string());
        }
        if !(self.scale.is_finite() && self.scale > 0.0) {
            return bad("scale".into(), format!("is {}, not a positive length", self.scale));
        }
        let relative = |field: String, p: &str| {
            let q = Path::new(p);
            if q.is_absolute() || q.components().any(|c| !matches!(c, std::path::Component::Normal(_))) || p.is_empty() {
                return bad(field, format!("'{p}' is not a path inside the dataset folder"));
            }
            Ok(())
        };
        for (i, inst) in self.instances.iter().enumerate() {
            if inst.id != i {
                return bad(format!("instances[{i}].id"), format!("is {} (instances are listed in order)", inst.id));
            }
            relative(format!("instances[{i}].object"), &inst.object)?;
            for (s, st) in inst.states.iter().enumerate() {
                let f = |name: &str| format!("instances[{i}].states[{s}].{name}");
                if st.q.len() != self.joints.len() {
                    return bad(f("q"), format!("has {} values for {} joints", st.q.len(), self.joints.len()));
                }
                relative(f("sdf"), &st.sdf)?;
                relative(f("surface"), &st.surface)?;
                for (v, view) in st.views.iter().enumerate() {
                    for (name, p) in [("npz", &view.npz), ("meta", &view.meta), ("depth_png", &view.depth_png), ("label_png", &view.label_png)] {
                        relative(f(&format!("views[{v}].{name}")), p)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// The URDF file of instance `id` of an imported dataset (`None` for a procedural one); a
    /// relative path is relative to the dataset folder `dir`.
    pub fn urdf_of(&self, dir: &Path, id: usize) -> Option<PathBuf> {
        let p = self.config.urdf.get(id)?;
        Some(if p.is_relative() { dir.join(p) } else { p.clone() })
    }

    /// Every view with its instance and state, in manifest order.
    pub fn views(&self) -> impl Iterator<Item = (&InstanceEntry, &StateEntry, &ViewEntry)> {
        self.instances.iter().flat_map(|i| i.states.iter().flat_map(move |s| s.views.iter().map(move |v| (i, s, v))))
    }

    /// Finds a view by its id.
    pub fn find_view(&self, id: &str) -> Option<(&InstanceEntry, &StateEntry, &ViewEntry)> {
        self.views().find(|(_, _, v)| v.id == id)
    }
}

/// A view's ground truth, saved as `views/<id>.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewMeta {
    /// Sample id.
    pub id: String,
    /// Instance index.
    pub instance: usize,
    /// State index.
    pub state: usize,
    /// Camera intrinsics.
    pub intrinsics: Intrinsics,
    /// Viewpoint; `viewpoint.base_pose` maps canonical to camera.
    pub viewpoint: Viewpoint,
    /// Every part's pose in the camera.
    pub part_poses: Vec<Pose>,
    /// Joints in the camera frame.
    pub joints: Vec<JointInCamera>,
    /// Visible surface over total surface.
    pub visible_ratio: f32,
    /// Number of points.
    pub n_points: usize,
    /// Whether sensor noise was applied.
    pub noisy: bool,
}

/// Derives an independent seed from the master seed and a path of indices (SplitMix64).
pub fn derive_seed(seed: u64, path: &[u64]) -> u64 {
    let mut z = seed;
    for &p in path {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15).wrapping_add(p.wrapping_mul(0xD1B5_4A32_D192_ED03));
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
    }
    z
}

/// Builds the objects a config asks for (validating everything before any file is written).
pub fn build_objects(cfg: &GenerateConfig) -> Result<Vec<(u64, ArticulatedObject)>> {
    cfg.validate()?;
    if !cfg.urdf.is_empty() {
        return cfg
            .urdf
            .iter()
            .enumerate()
            .map(|(i, p)| Ok((i as u64, crate::urdf::load_urdf(p, Some(&cfg.category))?)))
            .collect();
    }
    let cat = Category::parse(&cfg.category)?;
    (0..cfg.instances)
        .map(|i| {
            let s = derive_seed(cfg.seed, &[1, i as u64]);
            Ok((s, cat.instance(s)?))
        })
        .collect()
}

/// Joint states of one instance: each joint's normalised value outside the held-out bands for
/// the first states, inside them for the last `heldout` states.
fn draw_states(obj: &ArticulatedObject, cfg: &GenerateConfig, rng: &mut impl Rng) -> Vec<(Vec<f32>, bool)> {
    let n_held = cfg.heldout_states();
    (0..cfg.states)
        .map(|s| {
            let heldout = s >= cfg.states - n_held;
            let q = obj.tree().joints.iter().map(|j| {
                let u = draw_normalised(&cfg.heldout_bands, heldout, rng);
                j.limits[0] + u * (j.limits[1] - j.limits[0])
            });
            (q.collect(), heldout)
        })
        .collect()
}

/// A value in [0, 1] inside (or outside) the union of `bands`, uniform over that set.
fn draw_normalised(bands: &[[f32; 2]], inside: bool, rng: &mut impl Rng) -> f32 {
    let width: f32 = bands.iter().map(|b| b[1] - b[0]).sum();
    if inside {
        let mut x = rng.random_range(0.0..width.max(f32::MIN_POSITIVE));
        for b in bands {
            if x < b[1] - b[0] {
                return b[0] + x;
            }
            x -= b[1] - b[0];
        }
        return bands.last().map_or(0.0, |b| b[1]);
    }
    let mut sorted = bands.to_vec();
    sorted.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut x = rng.random_range(0.0..=(1.0 - width));
    let mut start = 0.0;
    for b in &sorted {
        if x <= b[0] - start {
            return start + x;
        }
        x -= b[0] - start;
        start = b[1];
    }
    (start + x).min(1.0)
}

/// Progress events of a generation run.
pub trait Progress: Sync {
    /// The total number of (instance, state) jobs is known; `done` of them were already there.
    fn start(&self, total: usize, done: usize);
    /// One (instance, state) job finished.
    fn tick(&self);
}

/// No progress output.
pub struct Silent;
impl Progress for Silent {
    fn start(&self, _: usize, _: usize) {}
    fn tick(&self) {}
}

/// How an existing output folder is treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Existing {
    /// Refuse a non-empty folder.
    Refuse,
    /// Replace the folder if kinediff wrote it (atomically, once the new dataset is complete).
    Overwrite,
    /// Continue an unfinished run with the same config, keeping finished states.
    Resume,
}

/// Generates a dataset into `out`. Inputs are validated and objects built before anything is
/// written; each state's files are written atomically and the manifest last.
/// With [`Existing::Overwrite`], a dataset folder kinediff wrote is replaced only once the new
/// one is complete (see [`crate::output_folder`]); a folder with files kinediff did not write is
/// refused.
pub fn generate(cfg: &GenerateConfig, out: &Path, existing: Existing, progress: &dyn Progress) -> Result<Manifest> {
    let replace = match existing {
        Existing::Overwrite => output_folder::check_writable(out, true, &is_dataset_file)? == OutputState::Owned,
        _ => {
            check_folder(cfg, out, existing)?;
            false
        }
    };
    let objects = build_objects(cfg)?;
    if replace {
        let tmp = output_folder::start_partial(out, GENERATE_COMMAND)?;
        let res = generate_into(cfg, &objects, &tmp, Existing::Refuse, progress);
        if res.is_err() {
            let _ = std::fs::remove_dir_all(&tmp);
        }
        let manifest = res?;
        output_folder::swap_in(&tmp, out, OutputState::Owned)?;
        return Ok(manifest);
    }
    generate_into(cfg, &objects, out, existing, progress)
}

/// The command named in a dataset's [`output_folder::MARKER`].
pub const GENERATE_COMMAND: &str = "data generate";

/// A file of a dataset folder's layout (relative, `/`-separated): what an unfinished generation
/// run may leave, so that `--force` may replace it.
pub fn is_dataset_file(rel: &str) -> bool {
    match rel.split_once('/') {
        None => matches!(rel, "config.json" | "manifest.json"),
        Some((dir, name)) => matches!(dir, "objects" | "samples" | "views") && !name.contains('/') && name.starts_with('i'),
    }
}

fn generate_into(
    cfg: &GenerateConfig,
    objects: &[(u64, ArticulatedObject)],
    out: &Path,
    existing: Existing,
    progress: &dyn Progress,
) -> Result<Manifest> {
    prepare_folder(cfg, out, existing)?;
    let first = &objects[0].1;
    let n_test = cfg.test_instances();
    for (i, (_, obj)) in objects.iter().enumerate() {
        write_json(&out.join(format!("objects/i{i:04}.json")), &obj.info)?;
    }
    let mut jobs = Vec::new();
    for (i, (_, obj)) in objects.iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(cfg.seed, &[2, i as u64]));
        for (s, (q, heldout)) in draw_states(obj, cfg, &mut rng).into_iter().enumerate() {
            jobs.push((i, s, q, heldout));
        }
    }
    let done = jobs.iter().filter(|(i, s, ..)| out.join(state_file(*i, *s)).exists()).count();
    progress.start(jobs.len(), done);
    let states: Vec<StateEntry> = jobs
        .par_iter()
        .map(|(i, s, q, heldout)| {
            let marker = out.join(state_file(*i, *s));
            if existing == Existing::Resume
                && let Ok(entry) = read_json::<StateEntry>(&marker)
                && entry.q == *q
            {
                return Ok(entry);
            }
            let entry = generate_state(&objects[*i].1, cfg, out, *i, *s, q, *heldout)?;
            write_json(&marker, &entry)?;
            progress.tick();
            Ok(entry)
        })
        .collect::<Result<_>>()?;
    let mut instances: Vec<InstanceEntry> = objects
        .iter()
        .enumerate()
        .map(|(i, (seed, _))| InstanceEntry {
            id: i,
            seed: *seed,
            split: if i >= objects.len() - n_test { Split::Test } else { Split::Train },
            object: format!("objects/i{i:04}.json"),
            states: Vec::new(),
        })
        .collect();
    for ((i, ..), st) in jobs.iter().zip(states) {
        instances[*i].states.push(st);
    }
    let scale = objects.iter().map(|(_, o)| o.info.scale).fold(0.0, f32::max);
    let manifest = Manifest {
        format_version: FORMAT_VERSION,
        generator: format!("kinediff-data {}", env!("CARGO_PKG_VERSION")),
        config: cfg.clone(),
        category: cfg.category.clone(),
        scale,
        part_names: first.info.part_names.clone(),
        joints: first
            .tree()
            .joints
            .iter()
            .map(|j| JointSpec { name: j.name.clone(), kind: j.kind, limits: j.limits })
            .collect(),
        camera: cfg.view.intrinsics,
        instances,
    };
    write_json(&out.join("manifest.json"), &manifest)?;
    OwnerMarker::seal(out, GENERATE_COMMAND)?;
    Ok(manifest)
}

fn state_file(i: usize, s: usize) -> String {
    format!("samples/i{i:04}_s{s:02}.state.json")
}

/// Refuses an output folder that `existing` does not allow writing into.
fn check_folder(cfg: &GenerateConfig, out: &Path, existing: Existing) -> Result<()> {
    let state = match existing {
        Existing::Resume => None,
        _ => Some(output_folder::check_writable(out, false, &is_dataset_file)),
    };
    match state {
        Some(Ok(_)) => {}
        Some(Err(DataError::OutputRefused { why, .. })) if why.contains("pass --force") => {
            return Err(DataError::Invalid(format!(
                "{} is not empty; pass --force to overwrite it or --resume to finish an interrupted run",
                out.display()
            )));
        }
        Some(Err(e)) => return Err(e),
        None => {
            let saved = out.join("config.json");
            if saved.exists() {
                let saved: GenerateConfig = read_json(&saved)?;
                if saved != *cfg {
                    return Err(DataError::Invalid(format!(
                        "{} was generated with a different configuration (see its config.json); use --force to start over",
                        out.display()
                    )));
                }
            } else if out.exists()
                && output_folder::list_files(out)?.iter().any(|f| f != MARKER && !output_folder::is_temporary(f))
            {
                return Err(DataError::Invalid(format!(
                    "{} holds no config.json: it is not an interrupted kinediff dataset, so --resume cannot continue it",
                    out.display()
                )));
            }
        }
    }
    Ok(())
}

fn prepare_folder(cfg: &GenerateConfig, out: &Path, existing: Existing) -> Result<()> {
    check_folder(cfg, out, existing)?;
    for sub in ["objects", "samples", "views"] {
        let p = out.join(sub);
        std::fs::create_dir_all(&p).map_err(|e| DataError::io(&p, e))?;
    }
    // Temporary files of a killed run are never finished: remove them.
    output_folder::remove_temporaries(out)?;
    // The manifest goes last; remove a stale one so an interrupted run never looks finished,
    // and mark the folder unfinished (keeping the files an earlier marker listed).
    let _ = std::fs::remove_file(out.join("manifest.json"));
    let files = OwnerMarker::read(out).ok().flatten().map(|m| m.files).unwrap_or_default();
    OwnerMarker::new(GENERATE_COMMAND, false, files).write(out)?;
    write_json(&out.join("config.json"), cfg)
}

/// Everything for one (instance, state): surface samples, SDF samples, views.
fn generate_state(
    obj: &ArticulatedObject,
    cfg: &GenerateConfig,
    out: &Path,
    i: usize,
    s: usize,
    q: &[f32],
    heldout: bool,
) -> Result<StateEntry> {
    let state = obj.at_state(q)?;
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(cfg.seed, &[3, i as u64, s as u64]));
    let surface = sample_surface(&state, cfg.surface_samples, &mut rng)?;
    let sdf = sample_sdf(&state, &surface, obj.info.scale, &cfg.sdf, &mut rng)?;
    let stem = format!("i{i:04}_s{s:02}");
    let sdf_path = format!("samples/{stem}.sdf.npz");
    write_sdf_npz(&out.join(&sdf_path), &sdf)?;
    let surface_path = format!("samples/{stem}.surface.npz");
    write_npz(
        &out.join(&surface_path),
        vec![
            ("points", vec3_array(&surface.points).into()),
            ("normals", vec3_array(&surface.normals).into()),
            ("labels", Array1::from_iter(surface.labels.iter().map(|&l| l as u8)).into()),
        ],
    )?;
    let range = Category::parse(&cfg.category)
        .map(|c| c.view_range())
        .unwrap_or(crate::camera::ViewRange { azimuth_deg: [-70.0, 70.0], elevation_deg: [10.0, 60.0] });
    let mut views = Vec::with_capacity(cfg.views);
    for v in 0..cfg.views {
        let mut vrng = ChaCha8Rng::seed_from_u64(derive_seed(cfg.seed, &[4, i as u64, s as u64, v as u64]));
        let view = render_view(&state, &surface, range, &cfg.view, &mut vrng)?;
        let id = format!("{stem}_v{v:02}");
        let entry = ViewEntry {
            npz: format!("views/{id}.npz"),
            meta: format!("views/{id}.json"),
            depth_png: format!("views/{id}.depth.png"),
            label_png: format!("views/{id}.label.png"),
            visible_ratio: view.visible_ratio,
            n_points: view.points.len(),
            id: id.clone(),
        };
        write_npz(
            &out.join(&entry.npz),
            vec![
                ("points", vec3_array(&view.points).into()),
                ("labels", Array1::from_iter(view.labels.iter().map(|&l| l as u8)).into()),
            ],
        )?;
        let (w, h) = (view.intrinsics.width, view.intrinsics.height);
        write_depth_png(&out.join(&entry.depth_png), &view.depth, w, h)?;
        let labels: Vec<u8> = view
            .label_image
            .iter()
            .map(|&l| if l == crate::render::NO_PART { 255 } else { l.min(254) as u8 })
            .collect();
        let img =
            image::GrayImage::from_raw(w, h, labels).ok_or_else(|| DataError::Invalid("label image size".into()))?;
        encode_png(&out.join(&entry.label_png), &image::DynamicImage::ImageLuma8(img))?;
        let meta = ViewMeta {
            id,
            instance: i,
            state: s,
            intrinsics: view.intrinsics,
            viewpoint: view.viewpoint,
            part_poses: view.part_poses,
            joints: view.joints,
            visible_ratio: view.visible_ratio,
            n_points: view.points.len(),
            noisy: cfg.view.noise.is_some(),
        };
        write_json(&out.join(&entry.meta), &meta)?;
        views.push(entry);
    }
    Ok(StateEntry { index: s, q: q.to_vec(), heldout, sdf: sdf_path, surface: surface_path, views })
}

/// Rows `[x, y, z]` as an `N x 3` array.
pub fn vec3_array(points: &[Vec3]) -> Array2<f32> {
    Array2::from_shape_fn((points.len(), 3), |(r, c)| points[r][c])
}

/// Writes SDF samples in A-SDF's layout: `pos`/`neg` rows `[x, y, z, sdf, part]`, plus
/// `pos_parts`/`neg_parts` with every part's own SDF at the same rows.
pub fn write_sdf_npz(path: &Path, s: &crate::sdf_samples::SdfSamples) -> Result<()> {
    let k = s.n_parts;
    let (pos, neg): (Vec<usize>, Vec<usize>) = (0..s.sdf.len()).partition(|&i| s.sdf[i] > 0.0);
    let rows = |idx: &[usize]| {
        Array2::from_shape_fn((idx.len(), 5), |(r, c)| {
            let i = idx[r];
            match c {
                0..=2 => s.points[i][c],
                3 => s.sdf[i],
                _ => s.labels[i] as f32,
            }
        })
    };
    let parts = |idx: &[usize]| Array2::from_shape_fn((idx.len(), k), |(r, c)| s.part_sdf[idx[r] * k + c]);
    write_npz(
        path,
        vec![
            ("pos", rows(&pos).into()),
            ("neg", rows(&neg).into()),
            ("pos_parts", parts(&pos).into()),
            ("neg_parts", parts(&neg).into()),
        ],
    )
}
