//! What every trainer does with its run folder: refuse to overwrite, find the checkpoint to
//! resume from (checked against the run's identity), keep the JSONL loss log consistent with
//! that checkpoint, and write text files atomically.

use crate::error::{ModelError, Result};
use crate::training::checkpoint::{RunIdentity, latest_checkpoint, read_checkpoint_info};
use crate::training::run_config::RunConfig;
use crate::training::run_config::config_hash_for;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};

/// A log line that knows its step.
pub trait LogStep {
    /// Steps done when the line was written.
    fn step(&self) -> usize;
}

/// Checks the output folder of a `kind` run: refuses a non-empty one without `resume`; with
/// `resume`, returns the last checkpoint after checking it belongs to this run (nothing is
/// written here but the folder itself).
pub fn prepare_run_folder(out: &Path, resume: bool, identity: &RunIdentity, kind: &str) -> Result<Option<PathBuf>> {
    let non_empty = out.exists() && std::fs::read_dir(out).map_err(|e| ModelError::io(out, e))?.next().is_some();
    if !resume {
        if non_empty {
            return Err(ModelError::Invalid(format!(
                "{} is not empty; pass --resume to continue the run in it, or choose another --out",
                out.display()
            )));
        }
        std::fs::create_dir_all(out).map_err(|e| ModelError::io(out, e))?;
        return Ok(None);
    }
    if !non_empty {
        std::fs::create_dir_all(out).map_err(|e| ModelError::io(out, e))?;
        return Ok(None);
    }
    remove_temporaries(out)?;
    match latest_checkpoint(out)? {
        Some(dir) => {
            let info = read_checkpoint_info(&dir, &[kind])?;
            identity.check(&info.header, &dir)?;
            Ok(Some(dir))
        }
        None => {
            // A run that stopped before its first checkpoint: start over, but only with the same config.
            let saved = out.join("config.toml");
            if saved.exists() {
                let prev = config_hash_for(kind, &RunConfig::load(&saved)?);
                if Some(&prev) != identity.config_hash.as_ref() {
                    return Err(ModelError::Mismatch {
                        path: out.to_path_buf(),
                        field: "config hash".into(),
                        found: prev,
                        expected: identity.config_hash.clone().unwrap_or_default(),
                    });
                }
            }
            Ok(None)
        }
    }
}

/// Removes what a killed run left under temporary names: checkpoint folders being written
/// (`checkpoints/.step_N.tmpPID`) or replaced (`.step_N.oldPID`), and files being written
/// (`.NAME.tmpPID`). Only one run may use a run folder at a time, so none of them is live.
pub fn remove_temporaries(out: &Path) -> Result<usize> {
    let mut n = 0;
    for dir in [out.to_path_buf(), out.join("checkpoints")] {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        for entry in entries {
            let entry = entry.map_err(|e| ModelError::io(&dir, e))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            if !kinediff_data::output_folder::is_temporary(&name) || name.ends_with(".partial") {
                continue;
            }
            let p = entry.path();
            let is_dir = entry.file_type().map_err(|e| ModelError::io(&p, e))?.is_dir();
            let res = if is_dir { std::fs::remove_dir_all(&p) } else { std::fs::remove_file(&p) };
            res.map_err(|e| ModelError::io(&p, e))?;
            n += 1;
        }
    }
    Ok(n)
}

/// The log lines of a run up to `max_step` (a torn last line is dropped).
pub fn read_log<L: DeserializeOwned + LogStep>(path: &Path, max_step: usize) -> Result<Vec<L>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::io(path, e))?;
    Ok(text.lines().filter_map(|l| serde_json::from_str::<L>(l).ok()).filter(|l| l.step() <= max_step).collect())
}

/// Rewrites a log with exactly `log` (drops the lines of steps after the resumed checkpoint).
pub fn rewrite_log<L: Serialize>(path: &Path, log: &[L]) -> Result<()> {
    let mut text = String::new();
    for l in log {
        text.push_str(&serde_json::to_string(l).map_err(|e| ModelError::Invalid(e.to_string()))?);
        text.push('\n');
    }
    write_text(path, &text)
}

/// Writes a text file through a temporary sibling and a rename.
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp{}", std::process::id()));
    std::fs::write(&tmp, text).and_then(|_| std::fs::rename(&tmp, path)).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        ModelError::io(path, e)
    })
}


