//! `kinediff eval summary`: one table across categories from the eval reports that
//! `models/make.sh` writes (`<models>/<category>/eval/{vae,pose,recon}.json`), with the paper's
//! published numbers beside ours. It evaluates nothing: it reads reports.

use crate::paper_numbers::{self, JointStateError};
use anyhow::{Context, Result};
use clap::Args;
use kinediff_data::files::read_json;
use kinediff_model::eval::metrics::Cd;
use kinediff_model::eval::metrics::Stat;
use kinediff_model::pose::train::PoseMethod;
use serde::Deserialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `eval summary`.
#[derive(Args)]
pub struct SummaryArgs {
    /// Folder of `<category>/eval/{vae,pose,recon}.json`; default: the repository's `models/`
    /// (or `$KINEDIFF_MODELS`).
    #[arg(long)]
    models: Option<PathBuf>,
    /// Also write the tables (markdown) to this file.
    #[arg(long)]
    out: Option<PathBuf>,
}

// Only the figures shown are read, by name, so that reports written by older versions (which
// lack fields added since) still read.

/// A task's Chamfer means (`eval vae`'s tasks, an `eval recon` round).
#[derive(Deserialize)]
struct ShapeFigures {
    cd_w: Option<Cd>,
    cd_s: Option<Cd>,
    cd_m: Option<Cd>,
}

/// `eval vae`'s report.
#[derive(Deserialize)]
struct VaeFigures {
    reconstruction: ShapeFigures,
    generation: Option<ShapeFigures>,
}

/// Pose means (`eval pose`'s summary, an `eval recon` round).
#[derive(Deserialize)]
struct PoseFigures {
    rotation_deg: Option<Stat>,
    translation_m: Option<Stat>,
    joint_state_deg: Option<Stat>,
    joint_state_m: Option<Stat>,
}

/// One model of `eval pose`'s report.
#[derive(Deserialize)]
struct PoseModel {
    method: PoseMethod,
    summary: PoseFigures,
}

/// `eval pose`'s report: one entry per model evaluated.
#[derive(Deserialize)]
struct PoseFile {
    models: Vec<PoseModel>,
}

/// One round of `eval recon`.
#[derive(Deserialize)]
struct ReconRound {
    #[serde(flatten)]
    shape: ShapeFigures,
    #[serde(flatten)]
    pose: PoseFigures,
}

/// `eval recon`'s report.
#[derive(Deserialize)]
struct ReconFigures {
    by_round: Vec<ReconRound>,
}

/// One category's figures.
struct CategoryEval {
    category: String,
    vae: VaeFigures,
    /// The score model's (`eval pose` writes one entry per model given).
    pose: PoseFigures,
    /// After the last refinement round.
    recon: Option<ReconRound>,
}

/// Runs the command.
pub fn run(a: SummaryArgs) -> Result<()> {
    // The tables name the default folder as the README does, not by this checkout's path.
    let (dir, label) = match &a.models {
        Some(d) => (d.clone(), d.clone()),
        None => (kinediff_recon::model_set::default_models_dir("").components().collect(), PathBuf::from("models")),
    };
    let md = tables(&label, &read_all(&dir)?);
    print!("{md}");
    if let Some(out) = &a.out {
        std::fs::write(out, &md).with_context(|| format!("writing {}", out.display()))?;
    }
    Ok(())
}

fn read<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T> {
    read_json(path).with_context(|| format!("reading {}", path.display()))
}

/// Every category folder under `dir` that has an `eval/` folder, in name order.
fn read_all(dir: &Path) -> Result<Vec<CategoryEval>> {
    let mut cats: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("eval").is_dir())
        .collect();
    cats.sort();
    if cats.is_empty() {
        anyhow::bail!("{}: no <category>/eval/ folder (models/make.sh writes them)", dir.display());
    }
    cats.iter()
        .map(|c| {
            let eval = c.join("eval");
            let pose_path = eval.join("pose.json");
            let pose = read::<PoseFile>(&pose_path)?
                .models
                .into_iter()
                .find(|m| m.method == PoseMethod::Score)
                .with_context(|| format!("{}: no score model's report", pose_path.display()))?;
            Ok(CategoryEval {
                category: c.file_name().unwrap_or_default().to_string_lossy().into_owned(),
                vae: read(&eval.join("vae.json"))?,
                pose: pose.summary,
                recon: read::<ReconFigures>(&eval.join("recon.json"))?.by_round.pop(),
            })
        })
        .collect()
}

/// The paper's suite for a category: ArtImage where it reports the category, else ReArtMix.
fn paper_suite(category: &str) -> &'static str {
    if paper_numbers::shape_rows("artimage", category).is_empty() { "reartmix" } else { "artimage" }
}

/// CD-w / CD-s / CD-m, L2 x1000.
fn l2(f: &ShapeFigures) -> String {
    figures([f.cd_w, f.cd_s, f.cd_m].map(|c| c.map(|c| c.l2 as f32)))
}

/// Figures with two decimals, " / " between them, "-" for a missing one.
fn figures<const N: usize>(v: [Option<f32>; N]) -> String {
    v.iter().map(|v| v.map(|v| format!("{v:.2}")).unwrap_or_else(|| "-".into())).collect::<Vec<_>>().join(" / ")
}

fn mean(s: &Option<Stat>, scale: f32) -> String {
    s.map(|s| format!("{:.1}", s.mean * scale)).unwrap_or_else(|| "-".into())
}

/// Rotation / translation / joint state.
fn pose(p: &PoseFigures) -> String {
    format!("{} / {} / {}", mean(&p.rotation_deg, 1.0), mean(&p.translation_m, 100.0), joint(&p.joint_state_deg, &p.joint_state_m))
}

/// Joint state error with its unit: degrees, or cm for prismatic joints.
fn joint(deg: &Option<Stat>, m: &Option<Stat>) -> String {
    match (deg, m) {
        (Some(d), _) => format!("{:.1}°", d.mean),
        (None, Some(m)) => format!("{:.1} cm", m.mean * 100.0),
        _ => "-".into(),
    }
}

/// The markdown tables.
fn tables(dir: &Path, evals: &[CategoryEval]) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "# Every category against the paper\n");
    let _ = writeln!(
        t,
        "Written by `kinediff eval summary` from `{}/<category>/eval/{{vae,pose,recon}}.json`: our figures are computed on our generated data (held-out instances), the paper's are its published ones on its data (ArtImage, Tables 1 and 2; ReArtMix, Table 4, for the box, stapler and cutter), for reference only. CD-L2 x1000 in the truth's unit sphere, CD-w / CD-s / CD-m; the paper's text calls its figure Chamfer-L1, its scale is our L2's.\n",
        dir.display()
    );
    let _ = writeln!(t, "## Shape\n");
    let _ = writeln!(t, "| category | KA-VAE reconstruction (complete cloud) | KA-VAE generation (complete cloud, held-out state) | ours end to end (one partial view) | paper: KineDiff3D reconstruction | paper: KineDiff3D generation | paper: A-SDF reconstruction / generation (CD-w) |\n|---|---|---|---|---|---|---|");
    for c in evals {
        let g = c.vae.generation.as_ref().map(l2).unwrap_or_else(|| "-".into());
        let e2e = c.recon.as_ref().map(|f| l2(&f.shape)).unwrap_or_else(|| "-".into());
        let paper = paper_numbers::shape_rows(paper_suite(&c.category), &c.category);
        let ours = paper.iter().find(|p| p.method == "KineDiff3D");
        let asdf = paper.iter().find(|p| p.method == "A-SDF").map(|p| figures([p.reconstruction[0], p.generation[0]]));
        let _ = writeln!(
            t,
            "| {} | {} | {g} | {e2e} | {} | {} | {} |",
            c.category,
            l2(&c.vae.reconstruction),
            ours.map(|p| figures(p.reconstruction)).unwrap_or_else(|| "-".into()),
            ours.map(|p| figures(p.generation)).unwrap_or_else(|| "-".into()),
            asdf.unwrap_or_else(|| "-".into())
        );
    }
    let _ = writeln!(t, "\n## Pose (means: rotation °, translation cm, joint state)\n");
    let _ = writeln!(t, "| category | pose module alone | ours end to end (after refinement) | paper: KineDiff3D |\n|---|---|---|---|");
    for c in evals {
        let module = pose(&c.pose);
        let e2e = c.recon.as_ref().map(|f| pose(&f.pose)).unwrap_or_else(|| "-".into());
        let paper = paper_numbers::pose_rows(paper_suite(&c.category), &c.category)
            .into_iter()
            .find(|p| p.method == "KineDiff3D")
            .map(|p| {
                let state = match p.joint_state {
                    Some(JointStateError::Deg(d)) => format!("{d:.1}°"),
                    Some(JointStateError::M(m)) => format!("{:.1} cm", m * 100.0),
                    None => "-".into(),
                };
                format!("{:.1} / {:.1} / {state}", p.rotation_deg, p.translation_m * 100.0)
            })
            .unwrap_or_else(|| "-".into());
        let _ = writeln!(t, "| {} | {module} | {e2e} | {paper} |", c.category);
    }
    t
}
