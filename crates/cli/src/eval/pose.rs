//! `kinediff eval pose`: the pose and joint models on single views, one row per model.

use super::without_per_view;
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::Args;
use kinediff_model::eval::metrics::Stat;
use kinediff_model::pose::data::PoseSelection;
use kinediff_model::pose::eval::{EvalPoseOptions, EvalPoseReport, eval_pose};
use kinediff_model::pose::inference::TrainedPose;
use std::path::PathBuf;

/// Arguments of `eval pose`.
#[derive(Args)]
pub struct PoseArgs {
    /// Pose run folder(s) (latest checkpoint) or checkpoint folder(s); repeat to compare.
    #[arg(long, required = true)]
    model: Vec<PathBuf>,
    /// Dataset folder; the single views of its test instances are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Print the figures as one JSON object on stdout (nothing else goes to stdout).
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every view) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Evaluate at most this many views (spread evenly over the list).
    #[arg(long)]
    views: Option<usize>,
    /// Hypotheses per cloud for the score model (default: the run config's).
    #[arg(long)]
    hypotheses: Option<usize>,
    /// Solver tolerance (rtol = atol) for the score model (default: the run config's).
    #[arg(long)]
    tol: Option<f64>,
    /// Seed of the point subsample and the hypotheses.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Evaluate the train instances (every state) instead of the test ones.
    #[arg(long)]
    train_split: bool,
}

/// The JSON object of `eval pose`: one report per model.
#[derive(serde::Serialize)]
struct PoseReports {
    data: PathBuf,
    split: &'static str,
    models: Vec<EvalPoseReport>,
}

/// Runs `kinediff eval pose`.
pub fn run(a: PoseArgs) -> Result<()> {
    let mut models = Vec::new();
    for path in &a.model {
        let mut m = TrainedPose::load(path).with_context(|| format!("loading the pose model {}", path.display()))?;
        let mut sample = m.sample_config().clone();
        if let Some(h) = a.hypotheses {
            anyhow::ensure!(h > 0, "--hypotheses must be at least 1");
            sample.hypotheses = h;
        }
        if let Some(t) = a.tol {
            anyhow::ensure!(t > 0.0 && t.is_finite(), "--tol must be a positive number");
            sample.rtol = t;
            sample.atol = t;
        }
        m.set_sample_config(sample);
        models.push(m);
    }
    let opts = EvalPoseOptions {
        data: a.data.clone(),
        max_views: a.views,
        seed: a.seed,
        selection: if a.train_split { PoseSelection::TrainInstances } else { PoseSelection::Test },
    };
    let mut reports = Vec::new();
    for m in &models {
        let bar = Bar::new(&format!("evaluating the {} pose model ({})", m.category(), m.method().kind()));
        let r = eval_pose(m, &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
        drop(bar);
        reports.push(r);
    }
    let all = PoseReports { data: a.data.clone(), split: if a.train_split { "train" } else { "test" }, models: reports };
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &all)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&without_per_view(serde_json::to_value(&all)?, "models"))?);
        return Ok(());
    }
    let first = &all.models[0];
    println!(
        "pose and joints, {} {} views of {} instances of {} ({}): mean / median",
        first.views, all.split, first.instances, first.category, a.data.display()
    );
    let st = |s: &Option<Stat>, p: usize| {
        s.map(|s| format!("{:.p$} / {:.p$}", s.mean, s.median, p = p)).unwrap_or_else(|| "-".into())
    };
    println!(
        "{:<16} {:>15} {:>17} {:>15} {:>17} {:>15} {:>17} {:>13} {:>9}",
        "method", "rot (deg)", "trans (m)", "state (deg)", "state (m)", "axis (deg)", "position (m)", "ms/cloud", "NFE"
    );
    for r in &all.models {
        let s = &r.summary;
        println!(
            "{:<16} {:>15} {:>17} {:>15} {:>17} {:>15} {:>17} {:>13} {:>9}",
            r.method.kind(),
            st(&s.rotation_deg, 2),
            st(&s.translation_m, 4),
            st(&s.joint_state_deg, 2),
            st(&s.joint_state_m, 4),
            st(&s.axis_deg, 2),
            st(&s.position_m, 4),
            st(&s.ms, 0),
            s.nfe.map(|n| format!("{:.0}", n.mean)).unwrap_or_else(|| "-".into()),
        );
    }
    for r in &all.models {
        if let (Some(f), Some(sp)) = (r.summary.mode_fraction, r.summary.spread_deg) {
            println!(
                "{}: {} hypotheses, {:.0} % in the chosen mode on average, median rotation spread {:.2} deg",
                r.method.kind(),
                r.hypotheses.unwrap_or(0),
                f.mean * 100.0,
                sp.median
            );
        }
    }
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

