//! Checkpoints of every trained model (the KA-VAE, the pose score model, the latent diffusion
//! model and the baselines; the header's `model` field names the kind): one folder per saved
//! step, written atomically (a temporary sibling folder renamed into place), holding
//!
//! ```text
//! RUN/checkpoints/step_00001000/header.json   what the model is for (category, parts, joints,
//!                                             scale, kinematics, config hash) and the step
//! RUN/checkpoints/step_00001000/config.toml   the resolved run config
//! RUN/checkpoints/step_00001000/model.bpk     module parameters (burnpack)
//! RUN/checkpoints/step_00001000/optim.bpk     Adam state (burnpack), for resuming
//! RUN/checkpoints/step_00001000/metrics.json  losses at that step
//! ```
//!
//! Loading checks the header against the caller's [`RunIdentity`] and refuses a checkpoint of
//! another category, kinematic structure, scale or config with a message naming the field.

use crate::error::{ModelError, Result};
use crate::nn::kinematics::Kinematics;
use crate::training::run_config::{RunConfig, config_hash_for};
use burn::optim::ModuleOptimizer;
use burn::prelude::*;
use burn::store::ModuleRecord;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Version of the checkpoint layout.
pub const CHECKPOINT_FORMAT: u32 = 1;
/// `header.json` of a checkpoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CheckpointHeader {
    /// Layout version.
    pub format_version: u32,
    /// Model kind (one of the `*_KIND` constants).
    pub model: String,
    /// Program and version that wrote it.
    pub generator: String,
    /// Category the model was trained on.
    pub category: String,
    /// Part names (index = label).
    pub part_names: Vec<String>,
    /// Number of parts K.
    pub n_parts: usize,
    /// Number of joints.
    pub n_joints: usize,
    /// The category scale `s_cat` (metres) of the normalised frame.
    pub scale: f32,
    /// The kinematic structure and category joint limits.
    pub kinematics: Kinematics,
    /// [`RunConfig::identity_hash`] of the config.
    pub config_hash: String,
    /// Optimiser steps done.
    pub step: usize,
}

impl CheckpointHeader {
    /// The header of a `kind` run's checkpoints (step 0; the loop sets it per checkpoint).
    pub fn for_run(kind: &str, category: &str, part_names: &[String], kinematics: &Kinematics, scale: f32, config: &RunConfig) -> Self {
        Self {
            format_version: CHECKPOINT_FORMAT,
            model: kind.into(),
            generator: format!("kinediff-model {}", env!("CARGO_PKG_VERSION")),
            category: category.into(),
            part_names: part_names.to_vec(),
            n_parts: kinematics.n_parts,
            n_joints: kinematics.n_joints(),
            scale,
            kinematics: kinematics.clone(),
            config_hash: config_hash_for(kind, config),
            step: 0,
        }
    }
}

impl CheckpointHeader {
    /// Refuses a header that contradicts itself (`path` names it in the error): the part
    /// count against the part names and the kinematics, the joint count, the joints' part
    /// indices, the scale.
    pub fn check_consistent(&self, path: &Path) -> Result<()> {
        let bad = |field: &str, what: String| Err(ModelError::inconsistent(path, field, what));
        if self.part_names.len() != self.n_parts {
            return bad("part_names", format!("lists {} names but 'n_parts' is {}", self.part_names.len(), self.n_parts));
        }
        if let Some(i) = self.part_names.iter().position(|n| n.trim().is_empty()) {
            return bad("part_names", format!("entry {i} is empty"));
        }
        if self.kinematics.n_parts != self.n_parts {
            return bad("kinematics.n_parts", format!("is {} but 'n_parts' is {}", self.kinematics.n_parts, self.n_parts));
        }
        if self.kinematics.n_joints() != self.n_joints {
            return bad("kinematics.joints", format!("lists {} joints but 'n_joints' is {}", self.kinematics.n_joints(), self.n_joints));
        }
        if let Err(what) = self.kinematics.check() {
            return bad("kinematics", what);
        }
        if !(self.scale.is_finite() && self.scale > 0.0) {
            return bad("scale", format!("is {}, not a positive length", self.scale));
        }
        Ok(())
    }
}

/// What a run or a caller expects of a checkpoint.
#[derive(Clone, Debug, PartialEq)]
pub struct RunIdentity {
    /// Category name.
    pub category: String,
    /// Number of parts.
    pub n_parts: usize,
    /// Number of joints.
    pub n_joints: usize,
    /// Category scale (metres).
    pub scale: f32,
    /// Config fingerprint; `None` accepts any config (loading for inference).
    pub config_hash: Option<String>,
}

impl RunIdentity {
    /// Refuses a header that differs from this identity, naming the first field that differs.
    pub fn check(&self, header: &CheckpointHeader, dir: &Path) -> Result<()> {
        let mismatch = |field: &str, found: String, expected: String| {
            Err(ModelError::Mismatch { path: dir.to_path_buf(), field: field.into(), found, expected })
        };
        if header.category != self.category {
            return mismatch("category", header.category.clone(), self.category.clone());
        }
        if header.n_parts != self.n_parts {
            return mismatch("parts", header.n_parts.to_string(), self.n_parts.to_string());
        }
        if header.n_joints != self.n_joints {
            return mismatch("joints", header.n_joints.to_string(), self.n_joints.to_string());
        }
        if (header.scale - self.scale).abs() > 1e-6 * self.scale.abs().max(1.0) {
            return mismatch("scale", header.scale.to_string(), self.scale.to_string());
        }
        if let Some(h) = &self.config_hash
            && *h != header.config_hash
        {
            return mismatch("config hash", header.config_hash.clone(), h.clone());
        }
        Ok(())
    }
}

/// A checkpoint's header and config, read without loading any tensor.
#[derive(Clone, Debug)]
pub struct CheckpointInfo {
    /// The checkpoint folder.
    pub dir: PathBuf,
    /// Its header.
    pub header: CheckpointHeader,
    /// Its resolved config.
    pub config: RunConfig,
}

/// Folder of the checkpoint at `step` under `run_dir`.
pub fn checkpoint_dir(run_dir: &Path, step: usize) -> PathBuf {
    run_dir.join("checkpoints").join(format!("step_{step:08}"))
}

/// Writes a checkpoint atomically and returns its folder; an older checkpoint of the same step
/// is replaced.
pub fn write_checkpoint<M: Module>(
    run_dir: &Path,
    header: &CheckpointHeader,
    config: &RunConfig,
    metrics: &impl Serialize,
    model: &M,
    optim: Option<&ModuleOptimizer>,
) -> Result<PathBuf> {
    write_checkpoint_with(run_dir, header, config, metrics, model, optim, &[])
}

/// [`write_checkpoint`] with extra files `(name, bytes)` inside the checkpoint folder (written
/// with the rest, so a checkpoint is never without them).
pub fn write_checkpoint_with<M: Module>(
    run_dir: &Path,
    header: &CheckpointHeader,
    config: &RunConfig,
    metrics: &impl Serialize,
    model: &M,
    optim: Option<&ModuleOptimizer>,
    extra: &[(&str, Vec<u8>)],
) -> Result<PathBuf> {
    let final_dir = checkpoint_dir(run_dir, header.step);
    let parent = final_dir.parent().unwrap_or(run_dir).to_path_buf();
    std::fs::create_dir_all(&parent).map_err(|e| ModelError::io(&parent, e))?;
    let name = final_dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = parent.join(format!(".{name}.tmp{}", std::process::id()));
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp).map_err(|e| ModelError::io(&tmp, e))?;
    }
    let res = (|| -> Result<()> {
        std::fs::create_dir_all(&tmp).map_err(|e| ModelError::io(&tmp, e))?;
        write_file(&tmp.join("header.json"), json(header)?.as_bytes())?;
        write_file(&tmp.join("config.toml"), config.to_toml()?.as_bytes())?;
        write_file(&tmp.join("metrics.json"), json(metrics)?.as_bytes())?;
        for (name, bytes) in extra {
            write_file(&tmp.join(name), bytes)?;
        }
        let p = tmp.join("model.bpk");
        model.clone().into_record().save(&p).map_err(|e| ModelError::checkpoint(&p, e.to_string()))?;
        if let Some(o) = optim {
            let p = tmp.join("optim.bpk");
            o.save(&p).map_err(|e| ModelError::checkpoint(&p, e.to_string()))?;
        }
        let old = parent.join(format!(".{name}.old{}", std::process::id()));
        if final_dir.exists() {
            std::fs::rename(&final_dir, &old).map_err(|e| ModelError::io(&final_dir, e))?;
        }
        std::fs::rename(&tmp, &final_dir).map_err(|e| ModelError::io(&final_dir, e))?;
        if old.exists() {
            let _ = std::fs::remove_dir_all(&old);
        }
        Ok(())
    })();
    if let Err(e) = res {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    Ok(final_dir)
}

fn json(v: &impl Serialize) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map_err(|e| ModelError::Invalid(format!("cannot serialise checkpoint metadata: {e}")))
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    use std::io::Write;
    let mut f = std::fs::File::create(path).map_err(|e| ModelError::io(path, e))?;
    f.write_all(bytes).and_then(|_| f.sync_all()).map_err(|e| ModelError::io(path, e))
}

/// The checkpoint with the highest step under `run_dir`, if any.
pub fn latest_checkpoint(run_dir: &Path) -> Result<Option<PathBuf>> {
    let dir = run_dir.join("checkpoints");
    if !dir.exists() {
        return Ok(None);
    }
    let mut best: Option<(usize, PathBuf)> = None;
    for entry in std::fs::read_dir(&dir).map_err(|e| ModelError::io(&dir, e))? {
        let entry = entry.map_err(|e| ModelError::io(&dir, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if let Some(step) = name.strip_prefix("step_").and_then(|s| s.parse::<usize>().ok())
            && entry.path().join("header.json").exists()
            && best.as_ref().is_none_or(|(b, _)| step > *b)
        {
            best = Some((step, entry.path()));
        }
    }
    Ok(best.map(|(_, p)| p))
}

/// The checkpoint folder `path` itself, or the latest checkpoint of the run folder `path`;
/// `train` names the command that makes one (for the message).
pub fn resolve_checkpoint(path: &Path, train: &str) -> Result<PathBuf> {
    if path.join("header.json").exists() {
        Ok(path.to_path_buf())
    } else if !path.exists() {
        Err(ModelError::Invalid(format!("{}: no such run or checkpoint folder", path.display())))
    } else {
        latest_checkpoint(path)?
            .ok_or_else(|| ModelError::checkpoint(path, format!("holds no checkpoint (train one with `{train}`)")))
    }
}

/// Reads the header and config of a checkpoint holding one of the model `kinds`.
pub fn read_checkpoint_info(dir: &Path, kinds: &[&str]) -> Result<CheckpointInfo> {
    let hp = dir.join("header.json");
    if !hp.exists() {
        return Err(ModelError::checkpoint(dir, "no header.json: not a kinediff checkpoint folder"));
    }
    let text = std::fs::read_to_string(&hp).map_err(|e| ModelError::io(&hp, e))?;
    let header: CheckpointHeader =
        serde_json::from_str(&text).map_err(|e| ModelError::checkpoint(&hp, e.to_string()))?;
    if header.format_version != CHECKPOINT_FORMAT {
        return Err(ModelError::checkpoint(
            &hp,
            format!("format_version {} is not the supported {CHECKPOINT_FORMAT}", header.format_version),
        ));
    }
    header.check_consistent(&hp)?;
    if let Some(step) = dir.file_name().and_then(|n| n.to_str()?.strip_prefix("step_")?.parse::<usize>().ok())
        && step != header.step
    {
        return Err(ModelError::inconsistent(&hp, "step", format!("is {} but the folder is {}", header.step, dir.display())));
    }
    if !kinds.contains(&header.model.as_str()) {
        return Err(ModelError::checkpoint(
            &hp,
            format!("holds a '{}' model, not a {}", header.model, kinds.join(" or ")),
        ));
    }
    let config = RunConfig::load(&dir.join("config.toml"))?;
    if config_hash_for(&header.model, &config) != header.config_hash {
        return Err(ModelError::checkpoint(
            dir,
            "config.toml does not match the header's config hash (edited by hand?)",
        ));
    }
    Ok(CheckpointInfo { dir: dir.to_path_buf(), header, config })
}

/// A burnpack parameter file's bytes with Burn's parameter ids zeroed: Burn draws them at random
/// in every process, so two files of equal weights differ only there (this is how a resumed
/// run is checked to end on the same bytes as an uninterrupted one).
pub fn without_param_ids(bytes: &[u8]) -> Vec<u8> {
    const KEY: &[u8] = b"hparam_id\x1b"; // CBOR: the text "param_id", then an 8-byte integer
    let mut out = bytes.to_vec();
    let mut i = 0;
    while i + KEY.len() + 8 <= out.len() {
        if &out[i..i + KEY.len()] == KEY {
            out[i + KEY.len()..i + KEY.len() + 8].fill(0);
            i += KEY.len() + 8;
        } else {
            i += 1;
        }
    }
    out
}

/// Loads the parameters saved in a checkpoint folder into a freshly built `model`.
pub fn load_weights<M: Module>(dir: &Path, model: M) -> Result<M> {
    let p = dir.join("model.bpk");
    let record = ModuleRecord::load(&p).map_err(|e| ModelError::checkpoint(&p, e.to_string()))?;
    model.try_load_record(record).map_err(|e| ModelError::checkpoint(&p, e.to_string()))
}

/// Restores the optimiser state saved beside a checkpoint into `optim`.
pub fn load_optimizer(dir: &Path, optim: ModuleOptimizer) -> Result<ModuleOptimizer> {
    let p = dir.join("optim.bpk");
    if !p.exists() {
        return Err(ModelError::checkpoint(&p, "no optimiser state: this checkpoint cannot be resumed"));
    }
    optim.load(&p).map_err(|e| ModelError::checkpoint(&p, e.to_string()))
}
