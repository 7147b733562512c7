//! The bench's markdown: Tables 1–3 of the paper, the view-by-view comparison and the times,
//! each built as rows of cells from the saved reports, then rendered.

use super::paired_views::PairedDifference;
use super::{CategoryReports, Suite};
use crate::paper_numbers::{self, JointStateError};
use kinediff_model::eval::metrics::{Cd, Stat};
use kinediff_recon::eval_recon::ReconRow;
use std::path::Path;

/// A markdown table: its column titles and rows of cells.
pub struct Table {
    header: Vec<&'static str>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table with these column titles.
    pub fn new(header: &[&'static str]) -> Self {
        Self { header: header.to_vec(), rows: Vec::new() }
    }

    /// Appends one row (as many cells as columns).
    pub fn row(&mut self, cells: Vec<String>) {
        debug_assert_eq!(cells.len(), self.header.len());
        self.rows.push(cells);
    }

    /// The table as markdown lines, each ending in a newline.
    pub fn render(&self) -> String {
        let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let mut out = line(&self.header.iter().map(|h| h.to_string()).collect::<Vec<_>>());
        out.push_str(&format!("|{}\n", "---|".repeat(self.header.len())));
        for r in &self.rows {
            out.push_str(&line(r));
        }
        out
    }
}

/// A Chamfer pair as `L1 / L2`.
fn cd(c: &Option<Cd>) -> String {
    c.map(|c| format!("{:.2} / {:.3}", c.l1, c.l2)).unwrap_or_else(|| "-".into())
}

/// One of the paper's figures, "-" where it reports none.
fn paper_figure(v: Option<f32>) -> String {
    v.map(|v| format!("{v:.2}")).unwrap_or_else(|| "-".into())
}

/// A statistic's mean times `scale`.
fn stat(s: &Option<Stat>, scale: f32, digits: usize) -> String {
    s.map(|s| format!("{:.*}", digits, s.mean * scale)).unwrap_or_else(|| "-".into())
}

/// A peak memory in MB, "-" where none was measured.
fn mb(m: Option<f64>) -> String {
    m.map(|m| format!("{m:.0}")).unwrap_or_else(|| "-".into())
}

/// A row's joint-state error.
fn joint(r: &ReconRow) -> String {
    match (&r.joint_state_deg, &r.joint_state_m) {
        (Some(d), Some(m)) => format!("{:.2} deg / {:.2} cm", d.mean, m.mean * 100.0),
        (Some(d), None) => format!("{:.2} deg", d.mean),
        (None, Some(m)) => format!("{:.2} cm", m.mean * 100.0),
        _ => "-".into(),
    }
}

/// A joint-state error given in degrees, centimetres or both.
fn deg_cm(deg: Option<f64>, cm: Option<f64>) -> String {
    match (deg, cm) {
        (Some(d), Some(m)) => format!("{d:.2} / {m:.2}"),
        (Some(d), None) => format!("{d:.2}"),
        (None, Some(m)) => format!("{m:.2} cm"),
        _ => "-".into(),
    }
}

/// Our end-to-end report and the baselines', with their names in the tables; `{rounds}` in a
/// name becomes the rounds its report ran (a model set's `inference.toml` sets them).
fn end_to_end<'a>(c: &'a CategoryReports, ours: &str, baselines: &str) -> [(String, &'a kinediff_recon::eval_recon::EvalReconReport); 2] {
    let named = |name: &str, r: &'a kinediff_recon::eval_recon::EvalReconReport| (name.replace("{rounds}", &r.by_round.len().saturating_sub(1).to_string()), r);
    [named(ours, &c.recon), named(baselines, &c.recon_baselines)]
}

/// Table 1: reconstruction and generation Chamfer distances.
fn shape_table(suite: Suite, all: &[CategoryReports]) -> Table {
    let mut t = Table::new(&["category", "method", "task", "input", "views", "CD-w", "CD-s", "CD-m"]);
    let mut row = |c: &str, method: &str, task: &str, input: &str, views: String, [w, s, m]: [String; 3]| {
        t.row(vec![c.into(), method.into(), task.into(), input.into(), views, w, s, m]);
    };
    for c in all {
        let cat = c.category.as_str();
        let ka = "KA-VAE autoencoding (encoder z)";
        let r = &c.vae.reconstruction;
        row(cat, ka, "reconstruction", "complete cloud", r.shapes.to_string(), [cd(&r.cd_w), cd(&r.cd_s), cd(&r.cd_m)]);
        if let Some(g) = &c.vae.generation {
            row(cat, ka, "generation", "complete cloud", g.shapes.to_string(), [cd(&g.cd_w), cd(&g.cd_s), cd(&g.cd_m)]);
        }
        for r in &c.latent.rows {
            let a = &r.all;
            row(cat, &r.method, "reconstruction", "partial view, true pose", a.views.to_string(), [cd(&a.cd_w), cd(&a.cd_s), cd(&a.cd_m)]);
        }
        for r in c.asdf.iter().flat_map(|a| &a.rows) {
            let input = "partial view, true pose";
            row(cat, &r.method, "reconstruction", input, r.views.to_string(), r.reconstruction.each_ref().map(cd));
            row(cat, &r.method, "generation", input, r.generation_views.to_string(), r.generation.each_ref().map(cd));
        }
        let names = end_to_end(c, "ours end to end (score pose, diffusion, {rounds} rounds)", "baselines end to end (regression pose and latent, {rounds} rounds)");
        for (name, r) in names {
            if let Some(last) = r.by_round.last() {
                let input = "partial view, estimated pose";
                row(cat, &name, "reconstruction", input, last.views.to_string(), [cd(&last.cd_w), cd(&last.cd_s), cd(&last.cd_m)]);
            }
        }
        for p in paper_numbers::shape_rows(suite.name(), cat) {
            for (task, figures) in [("reconstruction", p.reconstruction), ("generation", p.generation)] {
                row(cat, &format!("paper: {}", p.method), task, "its data", "-".into(), figures.map(paper_figure));
            }
        }
    }
    t
}

/// Table 2: pose and joint errors.
fn pose_table(suite: Suite, all: &[CategoryReports]) -> Table {
    let mut t = Table::new(&["category", "method", "rotation (deg)", "translation (cm)", "joint state (deg / cm)", "axis (deg)", "position (cm)", "ms / cloud"]);
    for c in all {
        let cat = || c.category.clone();
        for p in &c.pose {
            let s = &p.summary;
            let state = deg_cm(s.joint_state_deg.map(|d| d.mean as f64), s.joint_state_m.map(|m| (m.mean * 100.0) as f64));
            t.row(vec![
                cat(),
                p.method.kind().into(),
                stat(&s.rotation_deg, 1.0, 2),
                stat(&s.translation_m, 100.0, 2),
                state,
                stat(&s.axis_deg, 1.0, 2),
                stat(&s.position_m, 100.0, 2),
                stat(&s.ms, 1.0, 0),
            ]);
        }
        for (name, r) in end_to_end(c, "ours, end to end ({rounds} rounds)", "baselines, end to end ({rounds} rounds)") {
            if let Some(last) = r.by_round.last() {
                let (rot, trans) = (stat(&last.rotation_deg, 1.0, 2), stat(&last.translation_m, 100.0, 2));
                t.row(vec![cat(), name.into(), rot, trans, joint(last), "-".into(), "-".into(), format!("{:.0}", r.times.total_ms())]);
            }
        }
        let fitted = c.asdf.as_ref().and_then(|a| a.rows.iter().find(|r| r.joint_state_deg.is_some() || r.joint_state_cm.is_some()));
        if let Some(row) = fitted {
            let state = deg_cm(row.joint_state_deg, row.joint_state_cm);
            let dash = || "-".to_string();
            t.row(vec![cat(), "A-SDF, joint state fitted (true pose given)".into(), dash(), dash(), state, dash(), dash(), format!("{:.0}", row.fit_ms)]);
        }
        for p in paper_numbers::pose_rows(suite.name(), &c.category) {
            let state = match p.joint_state {
                Some(JointStateError::Deg(d)) => format!("{d:.2}"),
                Some(JointStateError::M(m)) => format!("{:.2} cm", m * 100.0),
                None => "-".into(),
            };
            let cm = |m: Option<f32>| m.map(|m| format!("{:.2}", m * 100.0)).unwrap_or_else(|| "-".into());
            t.row(vec![
                cat(),
                format!("paper: {} (its data)", p.method),
                format!("{:.2}", p.rotation_deg),
                cm(Some(p.translation_m)),
                state,
                paper_figure(p.axis_deg),
                cm(p.position_m),
                "-".into(),
            ]);
        }
    }
    t
}

/// Table 3: our end-to-end figures by refinement round and by visible ratio.
fn ablation_table(all: &[CategoryReports]) -> Table {
    let mut t = Table::new(&["category", "rows", "views", "CD-w", "CD-s", "CD-m", "rotation (deg)", "translation (cm)", "joint state"]);
    for c in all {
        for r in c.recon.by_round.iter().chain(&c.recon.by_visibility) {
            t.row(vec![
                c.category.clone(),
                r.label.clone(),
                r.views.to_string(),
                cd(&r.cd_w),
                cd(&r.cd_s),
                cd(&r.cd_m),
                stat(&r.rotation_deg, 1.0, 2),
                stat(&r.translation_m, 100.0, 2),
                joint(r),
            ]);
        }
    }
    t
}

/// Ours minus the regression baselines, view by view, at round 0 and after refinement.
fn paired_table(all: &[CategoryReports]) -> Table {
    let mut t = Table::new(&["category", "rounds", "views", "ours − baselines", "standard error", "views where ours is better"]);
    for c in all {
        let last = c.recon.by_round.len().saturating_sub(1);
        // Round 0 and the last; one row when there is no refinement.
        for round in (0..=last).filter(|&r| r == 0 || r == last) {
            if let Some(p) = PairedDifference::cd_w_l2(&c.recon, &c.recon_baselines, round) {
                let se = p.standard_error.map(|e| format!("{e:.2}")).unwrap_or_else(|| "-".into());
                let better = format!("{} of {}", p.a_better, p.views);
                t.row(vec![c.category.clone(), round.to_string(), p.views.to_string(), format!("{:+.2}", p.mean), se, better]);
            }
        }
    }
    t
}

/// Time and memory per reconstruction, ours, the baselines and A-SDF.
fn time_table(all: &[CategoryReports]) -> Table {
    let mut t = Table::new(&["category", "method", "pose", "latent", "refinement", "meshing", "total", "peak memory (MB)"]);
    for c in all {
        for (name, r) in end_to_end(c, "ours", "baselines") {
            let s = &r.times;
            let ms = [s.pose_ms, s.latent_ms, s.refine_ms, s.mesh_ms, s.total_ms()].map(|v| format!("{v:.0}"));
            t.row([vec![c.category.clone(), name.into()], ms.to_vec(), vec![mb(r.peak_rss_mb)]].concat());
        }
        // A-SDF is given the pose; its fit takes the latent's column, one mesh the meshing one.
        for row in c.asdf.iter().flat_map(|a| &a.rows).filter(|r| r.method.starts_with("A-SDF")) {
            let ms = |v: f64| format!("{v:.0}");
            let dash = || "-".to_string();
            t.row(vec![c.category.clone(), row.method.clone(), dash(), ms(row.fit_ms), dash(), ms(row.mesh_ms), ms(row.fit_ms + row.mesh_ms), mb(row.peak_rss_mb)]);
        }
    }
    t
}

/// The whole markdown page of a suite.
pub fn tables(suite: Suite, quick: bool, config: &Path, all: &[CategoryReports]) -> String {
    let mut t = format!("# Benchmark: {}{}\n\n", suite.name(), if quick { " (quick smoke check: the numbers mean nothing)" } else { "" });
    t += &format!(
        "Written by `kinediff bench --suite {}{}` with `{}`; every number is computed from the reports in the JSON beside this file. CD x1000 in the truth's unit sphere, L1 / L2. Measured on our generated data: the paper's numbers (other data) are not comparable one to one.\n\n",
        suite.name(),
        if quick { " --quick" } else { "" },
        config.display()
    );
    for c in all.iter().filter(|c| !c.pretrained.is_empty()) {
        let dirs: Vec<String> = c.pretrained.iter().map(|p| format!("`{}`", p.display())).collect();
        t += &format!("{}: pretrained, not trained by this run: {}.\n\n", c.category, dirs.join(", "));
    }
    let sections: [(&str, &[&str], Table); 5] = [
        (
            "Table 1: reconstruction and generation (CD-w, CD-s, CD-m)",
            &[
                "Generation decodes the input's shape at a joint state held out from training. A-SDF models one SDF without parts: it has no CD-s / CD-m.",
                "The `paper:` rows are the paper's published numbers on its own data, for reference (Table 1 for ArtImage, Table 4 for ReArtMix): one figure a cell, which its text calls Chamfer-L1 and whose scale is that of our L2.",
            ],
            shape_table(suite, all),
        ),
        (
            "Table 2: pose and joints (means)",
            &["The `paper:` rows: the paper's Table 2 (ArtImage) or Table 4 (ReArtMix, rotation and translation only), on its data."],
            pose_table(suite, all),
        ),
        ("Table 3: ablations (ours, end to end)", &[], ablation_table(all)),
        (
            "Ours against the baselines, view by view (end to end)",
            &["CD-w L2 of ours minus that of the regression baselines on the same views (negative: ours better), with the standard error of that mean; a gap within about two standard errors is within the spread of the views."],
            paired_table(all),
        ),
        (
            "Time and memory per reconstruction (ms, means; this machine)",
            &["Memory: the evaluating process's peak resident set during that evaluation (models and dataset included), an upper bound for one reconstruction."],
            time_table(all),
        ),
    ];
    for (i, (title, paragraphs, table)) in sections.iter().enumerate() {
        t += &format!("{}## {title}\n\n", if i == 0 { "" } else { "\n" });
        for p in paragraphs.iter() {
            t += &format!("{p}\n\n");
        }
        t += &table.render();
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_renders_its_header_rule_and_rows() {
        let mut t = Table::new(&["a", "b"]);
        t.row(vec!["1".into(), "x y".into()]);
        assert_eq!(t.render(), "| a | b |\n|---|---|\n| 1 | x y |\n");
    }
}
