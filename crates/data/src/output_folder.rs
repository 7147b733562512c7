//! Output folders kinediff owns, and the only ones `--force` replaces.
//!
//! Every output folder kinediff writes (a reconstruction, a generation, a dataset, the demo)
//! holds a marker, [`MARKER`], listing the files it wrote. A folder may be replaced only when it
//! is empty or holds that marker and nothing but the files the marker lists (and kinediff's own
//! temporary files). The current folder, any folder holding it and the home folder are never
//! replaced, marker or not. Replacement is atomic: the new output is written into a sibling
//! `.NAME.partial` folder and exchanged with the old one in one step (Linux `renameat2`
//! `RENAME_EXCHANGE`; elsewhere two renames), and only then is the old output removed.
//! docs/reliability.md lists every refusal with its message.

use crate::error::{DataError, Result};
use serde::{Deserialize, Serialize};
use std::path::{Component, Path, PathBuf};

/// Name of the marker file in every output folder kinediff writes.
pub const MARKER: &str = ".kinediff-output.json";

/// The marker's content.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OwnerMarker {
    /// Program and version that wrote the folder.
    pub generator: String,
    /// The command that wrote it (`reconstruct`, `data generate`, ...).
    pub command: String,
    /// False while the folder is being written (an interrupted run leaves it false).
    pub complete: bool,
    /// Every file written, relative to the folder, `/`-separated, sorted.
    pub files: Vec<String>,
}

impl OwnerMarker {
    /// A marker for `command`'s folder holding `files`.
    pub fn new(command: &str, complete: bool, files: Vec<String>) -> Self {
        Self { generator: format!("kinediff {}", env!("CARGO_PKG_VERSION")), command: command.into(), complete, files }
    }

    /// Reads `dir`'s marker, `None` when it has none.
    pub fn read(dir: &Path) -> Result<Option<Self>> {
        let p = dir.join(MARKER);
        if !p.is_file() {
            return Ok(None);
        }
        crate::files::read_json(&p).map(Some)
    }

    /// Writes the marker into `dir` (atomically).
    pub fn write(&self, dir: &Path) -> Result<()> {
        crate::files::write_json(&dir.join(MARKER), self)
    }

    /// Writes a complete marker listing every file now under `dir`.
    pub fn seal(dir: &Path, command: &str) -> Result<()> {
        let files = list_files(dir)?.into_iter().filter(|f| f != MARKER).collect();
        Self::new(command, true, files).write(dir)
    }

    /// Adds `rel` (relative to the marker's folder, `/`-separated) to the files kinediff wrote,
    /// keeping the list sorted; false when it was listed already.
    pub fn add_file(&mut self, rel: &str) -> bool {
        match self.files.binary_search_by(|f| f.as_str().cmp(rel)) {
            Ok(_) => false,
            Err(i) => {
                self.files.insert(i, rel.to_string());
                true
            }
        }
    }
}

/// The folder that owns `file`: the nearest folder at or above it holding a marker, when that
/// marker lists `file` (so kinediff wrote it), with the marker and `file`'s path relative to it.
/// `None` for a file kinediff's nearest marker does not list or with no marker above it.
pub fn owner_of(file: &Path) -> Result<Option<(PathBuf, OwnerMarker, String)>> {
    let abs = absolute_file(file)?;
    let mut dir = abs.parent();
    while let Some(d) = dir {
        if d.join(MARKER).is_file() {
            // An unreadable marker owns nothing: the folder is then treated as a user's.
            let Ok(Some(marker)) = OwnerMarker::read(d) else { return Ok(None) };
            let rel = relative(&abs, d);
            return Ok(marker.files.contains(&rel).then_some((d.to_path_buf(), marker, rel)));
        }
        dir = d.parent();
    }
    Ok(None)
}

/// Records `added`, a file written into a sealed output after the fact (`kinediff view`'s page
/// beside a reconstruction), in the marker of the folder owning `sealed` (a file that marker
/// lists), so that `--force` may still replace that folder. Does nothing when no kinediff folder
/// owns `sealed` or `added` lies outside the owner; returns the owner folder it updated.
/// Call it before writing `added`: a marker listing a file that is not there refuses nothing.
pub fn record_added_file(sealed: &Path, added: &Path) -> Result<Option<PathBuf>> {
    let Some((dir, mut marker, _)) = owner_of(sealed)? else { return Ok(None) };
    let added = absolute_file(added)?;
    if !added.starts_with(&dir) {
        return Ok(None);
    }
    if marker.add_file(&relative(&added, &dir)) {
        marker.write(&dir)?;
    }
    Ok(Some(dir))
}

/// `file` with its folder made canonical (the file itself need not exist yet).
fn absolute_file(file: &Path) -> Result<PathBuf> {
    let parent = file.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = file.file_name().ok_or_else(|| DataError::Invalid(format!("{} names no file", file.display())))?;
    Ok(std::fs::canonicalize(parent).map_err(|e| DataError::io(parent, e))?.join(name))
}

/// `path` below `dir`, `/`-separated.
fn relative(path: &Path, dir: &Path) -> String {
    let rel = path.strip_prefix(dir).unwrap_or(path);
    rel.components()
        .filter_map(|c| match c {
            Component::Normal(s) => Some(s.to_string_lossy().into_owned()),
            _ => None,
        })
        .collect::<Vec<_>>()
        .join("/")
}

/// What is at an output path that may be written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputState {
    /// Nothing: the folder will be created.
    Absent,
    /// An empty folder (or one holding only a marker).
    Empty,
    /// A folder kinediff wrote, replaceable with `--force`.
    Owned,
}

/// Checks that `out` may be written: refuses a file, a symbolic link, a non-empty folder unless
/// `force` and kinediff wrote everything in it, and with `force` the current folder, a folder
/// holding it and the home folder.
/// `unfinished` accepts a file of an interrupted run whose marker is not complete (the
/// command's own layout); files listed by a complete marker are always accepted.
pub fn check_writable(out: &Path, force: bool, unfinished: &dyn Fn(&str) -> bool) -> Result<OutputState> {
    let refuse = |why: String| Err(DataError::OutputRefused { path: out.to_path_buf(), why });
    if force && let Some(why) = protected(out) {
        return refuse(why);
    }
    let meta = match std::fs::symlink_metadata(out) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(OutputState::Absent),
        Err(e) => return Err(DataError::io(out, e)),
    };
    if meta.file_type().is_symlink() {
        return refuse("is a symbolic link; name the folder itself as the output".into());
    }
    if !meta.is_dir() {
        return refuse("exists and is not a folder".into());
    }
    let files = list_files(out)?;
    if files.iter().all(|f| f == MARKER) {
        return Ok(OutputState::Empty);
    }
    let Some(marker) = OwnerMarker::read(out).ok().flatten() else {
        return refuse(format!(
            "is not empty and kinediff did not write it (it has no {MARKER}); {}",
            "choose another output folder (--force only replaces a folder kinediff wrote)"
        ));
    };
    if !force {
        return refuse("is not empty; pass --force to replace it (it holds an earlier kinediff output)".into());
    }
    let listed: std::collections::HashSet<&str> = marker.files.iter().map(String::as_str).collect();
    let foreign = files.iter().find(|f| {
        f.as_str() != MARKER && !listed.contains(f.as_str()) && !is_temporary(f) && !(!marker.complete && unfinished(f))
    });
    if let Some(f) = foreign {
        return refuse(format!(
            "holds {f}, which kinediff did not write; --force will not delete it: move it away or choose another output folder"
        ));
    }
    Ok(OutputState::Owned)
}

/// [`check_writable`] for a folder written whole and renamed into place ([`write_folder`]):
/// the current folder, one holding it and the home folder are refused even without `force`.
/// Commands call it before their work, so that a refusal comes before a long computation.
pub fn check_output(out: &Path, force: bool) -> Result<OutputState> {
    if let Some(why) = protected(out) {
        return Err(DataError::OutputRefused { path: out.to_path_buf(), why });
    }
    check_writable(out, force, &|_| false)
}

/// Why `out` may never be an output folder: the current folder, a folder holding it, the home
/// folder (compared as canonical paths; `None` when none of these).
pub fn protected(out: &Path) -> Option<String> {
    let canon = std::fs::canonicalize(out).ok()?;
    if let Ok(cwd) = std::env::current_dir().and_then(std::fs::canonicalize) {
        if canon == cwd {
            return Some("is the current folder; name a new folder for the output".into());
        }
        if cwd.starts_with(&canon) {
            return Some(format!("holds the current folder ({}); name a new folder for the output", cwd.display()));
        }
    }
    let home = std::env::var_os("HOME").map(PathBuf::from).and_then(|h| std::fs::canonicalize(h).ok());
    if home.as_deref() == Some(canon.as_path()) {
        return Some("is the home folder; name a new folder for the output".into());
    }
    None
}

/// A temporary name kinediff's atomic writers use (`.NAME.tmpPID`, `.NAME.partial`, `.NAME.old`).
pub fn is_temporary(rel: &str) -> bool {
    let name = rel.rsplit('/').next().unwrap_or(rel);
    name.starts_with('.')
        && (name.ends_with(".partial")
            || name.ends_with(".old")
            || name.rsplit_once(".tmp").is_some_and(|(_, pid)| pid.chars().all(|c| c.is_ascii_digit()))
            || name.rsplit_once(".old").is_some_and(|(_, pid)| pid.chars().all(|c| c.is_ascii_digit())))
}

/// Every file (and symbolic link) under `dir`, relative and `/`-separated, sorted; empty
/// folders count as nothing. Links are not followed.
pub fn list_files(dir: &Path) -> Result<Vec<String>> {
    let mut out = Vec::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let abs = dir.join(&rel);
        for entry in std::fs::read_dir(&abs).map_err(|e| DataError::io(&abs, e))? {
            let entry = entry.map_err(|e| DataError::io(&abs, e))?;
            let r = rel.join(entry.file_name());
            let ty = entry.file_type().map_err(|e| DataError::io(entry.path(), e))?;
            if ty.is_dir() {
                stack.push(r);
            } else {
                let parts: Vec<String> =
                    r.components().filter_map(|c| match c {
                        Component::Normal(s) => Some(s.to_string_lossy().into_owned()),
                        _ => None,
                    }).collect();
                out.push(parts.join("/"));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// The sibling `.NAME.TAG` of `path`.
pub fn sibling(path: &Path, tag: &str) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
    path.with_file_name(format!(".{name}.{tag}"))
}

/// A fresh `.NAME.partial` sibling of `out` holding an unfinished `command` marker, after
/// removing the leftovers of an interrupted run (only those holding kinediff's marker).
pub fn start_partial(out: &Path, command: &str) -> Result<PathBuf> {
    let (tmp, old) = (sibling(out, "partial"), sibling(out, "old"));
    remove_leftover(&tmp)?;
    remove_leftover(&old)?;
    std::fs::create_dir_all(&tmp).map_err(|e| DataError::io(&tmp, e))?;
    OwnerMarker::new(command, false, Vec::new()).write(&tmp)?;
    Ok(tmp)
}

/// Removes kinediff's temporary files (`.NAME.tmpPID`) of interrupted writes under `dir`.
pub fn remove_temporaries(dir: &Path) -> Result<usize> {
    let mut n = 0;
    for f in list_files(dir)? {
        if is_temporary(&f) && f.rsplit('/').next().is_some_and(|n| n.contains(".tmp")) {
            let p = dir.join(&f);
            std::fs::remove_file(&p).map_err(|e| DataError::io(&p, e))?;
            n += 1;
        }
    }
    Ok(n)
}

/// Removes a leftover sibling (`.NAME.partial`, `.NAME.old`) of an interrupted run, but only when
/// it holds kinediff's marker.
fn remove_leftover(p: &Path) -> Result<()> {
    if std::fs::symlink_metadata(p).is_err() {
        return Ok(());
    }
    if !p.is_dir() || !p.join(MARKER).is_file() {
        return Err(DataError::OutputRefused {
            path: p.to_path_buf(),
            why: "is in the way of the output and kinediff did not write it; move it away".into(),
        });
    }
    std::fs::remove_dir_all(p).map_err(|e| DataError::io(p, e))
}

/// Writes the folder `out` as `command` (the `write` callback fills the folder it is given)
/// and puts it in place atomically: nothing is written to `out` if `write` fails or the
/// process dies, and an existing `out` is replaced (with `force`, when kinediff owns it, see
/// [`check_writable`]) only once the new output is complete.
pub fn write_folder<E: From<DataError>>(
    out: &Path,
    force: bool,
    command: &str,
    write: impl FnOnce(&Path) -> std::result::Result<(), E>,
) -> std::result::Result<(), E> {
    let existing = check_output(out, force)?;
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| DataError::io(parent, e))?;
    }
    let tmp = start_partial(out, command)?;
    let res = write(&tmp).and_then(|()| Ok(OwnerMarker::seal(&tmp, command)?));
    if let Err(e) = res {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    Ok(swap_in(&tmp, out, existing)?)
}

/// Moves the finished folder `tmp` to `out`; an `Owned` old output is exchanged with it first
/// and removed after.
pub fn swap_in(tmp: &Path, out: &Path, existing: OutputState) -> Result<()> {
    let moved = |e| DataError::io(out, e);
    match existing {
        OutputState::Absent => std::fs::rename(tmp, out).map_err(moved),
        OutputState::Empty => {
            // rename(2) replaces an empty folder; one holding only a stale marker is emptied first.
            let _ = std::fs::remove_file(out.join(MARKER));
            std::fs::rename(tmp, out).map_err(moved)
        }
        OutputState::Owned => {
            if exchange(tmp, out).is_ok() {
                // `tmp` now holds the old output.
                return std::fs::remove_dir_all(tmp).map_err(|e| DataError::io(tmp, e));
            }
            let old = sibling(out, "old");
            std::fs::rename(out, &old).map_err(moved)?;
            std::fs::rename(tmp, out).map_err(moved)?;
            std::fs::remove_dir_all(&old).map_err(|e| DataError::io(&old, e))
        }
    }
}

/// Exchanges two paths in one step.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE).map_err(std::io::Error::from)
}

/// Exchanges two paths in one step (not available here: the caller falls back to two renames).
#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> std::io::Result<()> {
    Err(std::io::Error::new(std::io::ErrorKind::Unsupported, "no atomic exchange"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok_write(dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir.join("parts")).map_err(|e| DataError::io(dir, e))?;
        std::fs::write(dir.join("parts/a.ply"), b"new").map_err(|e| DataError::io(dir, e))?;
        std::fs::write(dir.join("result.json"), b"{}").map_err(|e| DataError::io(dir, e))
    }

    fn err(r: Result<()>) -> String {
        r.unwrap_err().to_string()
    }

    #[test]
    fn force_replaces_only_what_kinediff_wrote() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("rec");
        write_folder(&out, false, "test", ok_write).unwrap();
        let marker = OwnerMarker::read(&out).unwrap().unwrap();
        assert_eq!(marker.files, vec!["parts/a.ply", "result.json"]);
        assert!(marker.complete);
        // Again without --force: refused, with it: replaced.
        assert!(err(write_folder(&out, false, "test", ok_write)).contains("pass --force"));
        write_folder(&out, true, "test", ok_write).unwrap();
        // A user's file inside: refused and kept, naming the file.
        std::fs::write(out.join("parts/notes.txt"), b"mine").unwrap();
        let e = err(write_folder(&out, true, "test", ok_write));
        assert!(e.contains("parts/notes.txt") && e.contains("did not write"), "{e}");
        assert!(out.join("parts/notes.txt").is_file());
        // A folder without the marker: refused whole.
        let user = tmp.path().join("user");
        std::fs::create_dir_all(&user).unwrap();
        std::fs::write(user.join("notes.txt"), b"mine").unwrap();
        assert!(err(write_folder(&user, true, "test", ok_write)).contains("did not write it"));
        assert!(user.join("notes.txt").is_file());
        // An empty folder is replaced; a file is refused.
        let empty = tmp.path().join("empty");
        std::fs::create_dir_all(&empty).unwrap();
        write_folder(&empty, false, "test", ok_write).unwrap();
        assert!(empty.join("result.json").is_file());
        std::fs::write(tmp.path().join("f"), b"x").unwrap();
        assert!(err(write_folder(&tmp.path().join("f"), true, "test", ok_write)).contains("not a folder"));
    }

    #[test]
    fn a_failed_write_leaves_the_old_output_and_no_partial_folder() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("rec");
        write_folder(&out, false, "test", ok_write).unwrap();
        let r: Result<()> = write_folder(&out, true, "test", |d| {
            std::fs::write(d.join("half"), b"x").unwrap();
            Err(DataError::Invalid("boom".into()))
        });
        assert!(r.is_err());
        assert_eq!(std::fs::read(out.join("parts/a.ply")).unwrap(), b"new");
        assert!(!sibling(&out, "partial").exists());
        // A stale partial folder of a killed run (it has the marker) is removed by the next run;
        // one kinediff did not write is refused.
        let p = sibling(&out, "partial");
        std::fs::create_dir_all(&p).unwrap();
        OwnerMarker::new("test", false, vec![]).write(&p).unwrap();
        std::fs::write(p.join("half"), b"x").unwrap();
        write_folder(&out, true, "test", ok_write).unwrap();
        assert!(!p.exists());
        std::fs::create_dir_all(&p).unwrap();
        std::fs::write(p.join("mine"), b"x").unwrap();
        assert!(err(write_folder(&out, true, "test", ok_write)).contains("in the way"));
        assert!(p.join("mine").is_file());
    }

    /// A file added to a sealed output (a viewer page) is recorded in the owner's marker, nested
    /// or not, so --force still replaces the folder; a folder kinediff did not write is left be.
    #[test]
    fn a_file_added_after_sealing_is_recorded_in_the_owners_marker() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("demo");
        write_folder(&out, false, "test", |d| {
            std::fs::create_dir_all(d.join("rec")).map_err(|e| DataError::io(d, e))?;
            std::fs::write(d.join("rec/result.json"), b"{}").map_err(|e| DataError::io(d, e))
        })
        .unwrap();
        let (sealed, page) = (out.join("rec/result.json"), out.join("rec/viewer.html"));
        assert_eq!(record_added_file(&sealed, &page).unwrap().as_deref(), Some(std::fs::canonicalize(&out).unwrap().as_path()));
        std::fs::write(&page, b"<html>").unwrap();
        let marker = OwnerMarker::read(&out).unwrap().unwrap();
        assert_eq!(marker.files, vec!["rec/result.json", "rec/viewer.html"]);
        // Twice: listed once.
        record_added_file(&sealed, &page).unwrap();
        assert_eq!(OwnerMarker::read(&out).unwrap().unwrap(), marker);
        write_folder(&out, true, "test", ok_write).unwrap();
        // A page written outside the owner, or beside files no marker lists: nothing recorded.
        assert_eq!(record_added_file(&out.join("result.json"), &tmp.path().join("page.html")).unwrap(), None);
        let user = tmp.path().join("user");
        std::fs::create_dir_all(&user).unwrap();
        std::fs::write(user.join("result.json"), b"{}").unwrap();
        assert_eq!(record_added_file(&user.join("result.json"), &user.join("viewer.html")).unwrap(), None);
        assert!(!user.join(MARKER).exists());
    }

    #[test]
    fn temporary_names_are_recognised() {
        for t in [".a.json.tmp123", "x/.model.ply.tmp9", ".rec.partial", ".rec.old", ".step_00000010.old77"] {
            assert!(is_temporary(t), "{t}");
        }
        for t in ["a.json", ".hidden", "notes.tmp", ".a.tmpx"] {
            assert!(!is_temporary(t), "{t}");
        }
    }
}
