//! `kinediff data inspect`: a dataset summary, and a check of every file the manifest names.

use crate::dataset::{Manifest, Split, ViewMeta};
use crate::error::Result;
use crate::files::{npz_array, open_npz, read_depth_png, read_json};
use serde::Serialize;
use std::path::Path;

/// Min, mean and max of a quantity.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Mean value.
    pub mean: f64,
    /// Largest value.
    pub max: f64,
}

impl Range {
    fn of(values: impl IntoIterator<Item = f64>) -> Range {
        let (mut lo, mut hi, mut sum, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0usize);
        for v in values {
            lo = lo.min(v);
            hi = hi.max(v);
            sum += v;
            n += 1;
        }
        if n == 0 { Range::default() } else { Range { min: lo, mean: sum / n as f64, max: hi } }
    }
}

/// What `inspect` reports.
#[derive(Clone, Debug, Serialize)]
pub struct InspectReport {
    /// Category.
    pub category: String,
    /// Generator that wrote the dataset.
    pub generator: String,
    /// Parts.
    pub part_names: Vec<String>,
    /// Train / test instance counts.
    pub instances: [usize; 2],
    /// Training (not held-out) / held-out state counts over all instances.
    pub states: [usize; 2],
    /// Number of views.
    pub views: usize,
    /// Range of each joint's state over training states, then over held-out states.
    pub joint_ranges: Vec<(String, Range, Range)>,
    /// Visible-ratio histogram, ten bins over [0, 1].
    pub visible_ratio_histogram: [usize; 10],
    /// Points per view.
    pub points_per_view: Range,
    /// Positive / negative SDF samples per state (counted from the files).
    pub sdf_pos_neg: (Range, Range),
    /// Files checked.
    pub files_checked: usize,
    /// Problems found (empty = dataset is sound).
    pub problems: Vec<String>,
}

/// Summarises the dataset at `dir` and checks every file it names.
pub fn inspect(dir: &Path) -> Result<InspectReport> {
    let m = Manifest::load(dir)?;
    let k = m.part_names.len();
    let mut problems = Vec::new();
    let mut files = 0usize;
    let mut hist = [0usize; 10];
    let (mut pos_counts, mut neg_counts, mut points) = (Vec::new(), Vec::new(), Vec::new());
    for inst in &m.instances {
        files += 1;
        if let Err(e) = read_json::<crate::object::ObjectInfo>(&dir.join(&inst.object)) {
            problems.push(e.to_string());
        }
        for st in &inst.states {
            files += 2;
            match check_sdf(dir, &st.sdf, k) {
                Ok((p, n)) => {
                    pos_counts.push(p as f64);
                    neg_counts.push(n as f64);
                }
                Err(e) => problems.push(e),
            }
            if let Err(e) = check_points(dir, &st.surface, "points") {
                problems.push(e);
            }
            for v in &st.views {
                files += 4;
                hist[((v.visible_ratio * 10.0) as usize).min(9)] += 1;
                points.push(v.n_points as f64);
                match check_points(dir, &v.npz, "points") {
                    Ok(n) if n != v.n_points => {
                        problems.push(format!("{}: {n} points, manifest says {}", v.npz, v.n_points))
                    }
                    Ok(_) => {}
                    Err(e) => problems.push(e),
                }
                match read_json::<ViewMeta>(&dir.join(&v.meta)) {
                    Ok(meta) if meta.joints.len() != m.joints.len() => problems.push(format!(
                        "{}: {} joints, manifest has {}",
                        v.meta,
                        meta.joints.len(),
                        m.joints.len()
                    )),
                    Ok(_) => {}
                    Err(e) => problems.push(e.to_string()),
                }
                match read_depth_png(&dir.join(&v.depth_png)) {
                    Ok((_, w, h)) if (w, h) != (m.camera.width, m.camera.height) => problems
                        .push(format!("{}: {w}x{h}, camera is {}x{}", v.depth_png, m.camera.width, m.camera.height)),
                    Ok(_) => {}
                    Err(e) => problems.push(e.to_string()),
                }
                if let Err(e) = crate::files::open_png(&dir.join(&v.label_png)) {
                    problems.push(format!("{}: {e}", v.label_png));
                }
            }
        }
    }
    let joint_ranges = m
        .joints
        .iter()
        .enumerate()
        .map(|(j, spec)| {
            let vals = |held: bool| {
                Range::of(
                    m.instances
                        .iter()
                        .flat_map(|i| i.states.iter())
                        .filter(|s| s.heldout == held)
                        .filter_map(|s| s.q.get(j).map(|v| *v as f64)),
                )
            };
            (spec.name.clone(), vals(false), vals(true))
        })
        .collect();
    let count_split = |s: Split| m.instances.iter().filter(|i| i.split == s).count();
    let states = m.instances.iter().flat_map(|i| i.states.iter());
    Ok(InspectReport {
        category: m.category.clone(),
        generator: m.generator.clone(),
        part_names: m.part_names.clone(),
        instances: [count_split(Split::Train), count_split(Split::Test)],
        states: [states.clone().filter(|s| !s.heldout).count(), states.filter(|s| s.heldout).count()],
        views: m.views().count(),
        joint_ranges,
        visible_ratio_histogram: hist,
        points_per_view: Range::of(points),
        sdf_pos_neg: (Range::of(pos_counts), Range::of(neg_counts)),
        files_checked: files,
        problems,
    })
}

fn check_sdf(dir: &Path, rel: &str, k: usize) -> std::result::Result<(usize, usize), String> {
    let path = dir.join(rel);
    let mut npz = open_npz(&path).map_err(|e| e.to_string())?;
    let mut counts = [0usize; 2];
    for (i, (rows, parts)) in [("pos", "pos_parts"), ("neg", "neg_parts")].into_iter().enumerate() {
        let a = npz_array::<f32>(&mut npz, &path, rows).map_err(|e| e.to_string())?;
        let b = npz_array::<f32>(&mut npz, &path, parts).map_err(|e| e.to_string())?;
        let (sa, sb) = (a.shape().to_vec(), b.shape().to_vec());
        if sa.len() != 2 || sa[1] != 5 || sb.len() != 2 || sb[1] != k || sb[0] != sa[0] {
            return Err(format!("{rel}: '{rows}' has shape {sa:?} and '{parts}' {sb:?}; expected [N, 5] and [N, {k}]"));
        }
        if a.iter().any(|v| !v.is_finite()) {
            return Err(format!("{rel}: '{rows}' holds NaN or infinite values"));
        }
        let wrong_sign = a.outer_iter().filter(|r| if i == 0 { r[3] <= 0.0 } else { r[3] > 0.0 }).count();
        if wrong_sign > 0 {
            return Err(format!("{rel}: {wrong_sign} rows of '{rows}' have the wrong SDF sign"));
        }
        counts[i] = sa[0];
    }
    Ok((counts[0], counts[1]))
}

fn check_points(dir: &Path, rel: &str, name: &str) -> std::result::Result<usize, String> {
    let path = dir.join(rel);
    let mut npz = open_npz(&path).map_err(|e| e.to_string())?;
    let a = npz_array::<f32>(&mut npz, &path, name).map_err(|e| e.to_string())?;
    let labels = npz_array::<u8>(&mut npz, &path, "labels").map_err(|e| e.to_string())?;
    let s = a.shape();
    if s.len() != 2 || s[1] != 3 || labels.len() != s[0] {
        return Err(format!("{rel}: '{name}' has shape {s:?} with {} labels", labels.len()));
    }
    Ok(s[0])
}
