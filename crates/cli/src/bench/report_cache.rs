//! The bench's report cache: a category's reports are saved with the key of the checkpoints and
//! views they came from, reused while that key holds, and an interrupted evaluation resumes
//! after its last finished report.

use super::stages::OursDirs;
use super::CategoryReports;
use anyhow::{Context, Result};
use kinediff_data::files::{read_json, write_json};
use kinediff_model::RunConfig;
use kinediff_recon::inference_settings::InferenceSettings;
use kinediff_model::training::checkpoint::resolve_checkpoint;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// What a category's reports were computed from: the checkpoints evaluated and the views.
#[derive(Serialize, Deserialize, PartialEq, Debug)]
pub struct ReportsKey {
    generator: String,
    views: usize,
    /// Per checkpoint folder: its path and each file's name, length and modification time.
    checkpoints: Vec<(PathBuf, Vec<(String, u64, u64)>)>,
    /// The reconstructions' inference settings (keys saved before them: none).
    #[serde(default)]
    inference: InferenceSettings,
}

impl ReportsKey {
    /// The key of the checkpoints in (or latest under) `dirs`, evaluated on `views` views with
    /// the inference settings `inference`.
    pub fn of(dirs: &[PathBuf], views: usize, inference: InferenceSettings) -> Result<Self> {
        let mut checkpoints = Vec::new();
        for d in dirs {
            let ckpt = resolve_checkpoint(d, "kinediff bench")?;
            let mut files = Vec::new();
            for e in std::fs::read_dir(&ckpt).with_context(|| format!("reading {}", ckpt.display()))? {
                let e = e?;
                let m = e.metadata()?;
                let mtime = m.modified()?.duration_since(std::time::UNIX_EPOCH).map_or(0, |t| t.as_secs());
                files.push((e.file_name().to_string_lossy().into_owned(), m.len(), mtime));
            }
            files.sort();
            checkpoints.push((ckpt, files));
        }
        Ok(Self { generator: concat!("kinediff ", env!("CARGO_PKG_VERSION")).into(), views, checkpoints, inference })
    }
}

/// A category's reports with the key they were computed under, as `category` writes them.
#[derive(Deserialize)]
struct SavedReports {
    key: ReportsKey,
    reports: CategoryReports,
}

/// A category's saved reports, if its checkpoints are where a bench with `config` takes them
/// and unchanged since; it trains and evaluates nothing.
pub fn earlier_reports(cat: &str, dir: &Path, pretrained: Option<&(PathBuf, PathBuf)>, config: &RunConfig, views: usize, noise: bool) -> Option<CategoryReports> {
    let config = config.for_category(cat).ok()?;
    let (ours, _) = OursDirs::resolve_quietly(cat, dir, pretrained, &config, noise);
    let key = ReportsKey::of(&ours.evaluated(dir, &config), views, ours.inference).ok()?;
    saved_reports(&dir.join("reports.json"), &key)
}

/// The reports saved at `path` if they were computed under `key`.
pub fn saved_reports(path: &Path, key: &ReportsKey) -> Option<CategoryReports> {
    let saved: SavedReports = read_json(path).ok()?;
    (saved.key == *key).then_some(saved.reports)
}

/// Whether the reports already in `eval_dir` were computed under `key` and can be kept, so that
/// an interrupted evaluation resumes after its last finished report. Otherwise the folder is
/// emptied and stamped with `key` before anything is evaluated into it.
pub fn resume_evaluation(eval_dir: &Path, key: &ReportsKey, reevaluate: bool) -> Result<bool> {
    let stamp = eval_dir.join("key.json");
    if !reevaluate && read_json::<ReportsKey>(&stamp).is_ok_and(|k| k == *key) {
        return Ok(true);
    }
    if eval_dir.exists() {
        // Only a folder of earlier reports (stamped with their key) is emptied: never delete
        // what kinediff did not write.
        let listing = std::fs::read_dir(eval_dir).with_context(|| format!("reading {}", eval_dir.display()))?;
        let foreign = listing.count() > 0 && !stamp.is_file();
        if foreign {
            anyhow::bail!("{} holds files but no key.json: kinediff did not write it; move it away", eval_dir.display());
        }
        std::fs::remove_dir_all(eval_dir).with_context(|| format!("emptying {}", eval_dir.display()))?;
    }
    std::fs::create_dir_all(eval_dir).with_context(|| format!("creating {}", eval_dir.display()))?;
    write_json(&stamp, key)?;
    Ok(false)
}

/// `f()`'s report, also written to `path`; with `resume`, the one already at `path` if it reads.
pub fn report<T: Serialize + DeserializeOwned>(cat: &str, path: &Path, resume: bool, f: impl FnOnce() -> Result<T>) -> Result<T> {
    if resume && let Ok(r) = read_json(path) {
        println!("  {cat}: {} kept from the interrupted evaluation", path.display());
        return Ok(r);
    }
    let r = f()?;
    write_json(path, &r)?;
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(views: usize) -> ReportsKey {
        ReportsKey { generator: "test".into(), views, checkpoints: Vec::new(), inference: InferenceSettings::default() }
    }

    #[test]
    fn a_folder_without_key_json_is_refused_not_emptied() {
        let dir = tempfile::tempdir().unwrap();
        let eval = dir.path().join("eval");
        std::fs::create_dir(&eval).unwrap();
        std::fs::write(eval.join("notes.txt"), "mine").unwrap();
        let err = resume_evaluation(&eval, &key(3), false).unwrap_err().to_string();
        assert!(err.contains("no key.json"), "{err}");
        assert!(eval.join("notes.txt").is_file());
    }

    #[test]
    fn reports_of_another_key_are_emptied_and_the_same_key_resumes() {
        let dir = tempfile::tempdir().unwrap();
        let eval = dir.path().join("eval");
        assert!(!resume_evaluation(&eval, &key(3), false).unwrap());
        std::fs::write(eval.join("vae.json"), "{}").unwrap();
        assert!(resume_evaluation(&eval, &key(3), false).unwrap());
        assert!(!resume_evaluation(&eval, &key(4), false).unwrap());
        assert!(!eval.join("vae.json").exists());
    }
}
