//! `kinediff bench`: a suite of categories from fixed seeds to tables. Per category it generates
//! the datasets, trains every model (our three modules, the regression baselines of the pose
//! and latent modules and the A-SDF-style auto-decoder), evaluates each and writes
//! `<out>/<suite>.md` and `.json`.
//!
//! The long stages resume: datasets continue, trainings resume from their last checkpoint (a
//! finished one is a no-op), and a category's reports are reused while every checkpoint they
//! were computed from is unchanged, so an interrupted bench continues where it stopped and a
//! suite run after its categories were benched one by one only writes the tables. A run on some
//! categories (`--category`) keeps the others' still-valid saved reports in the tables.
//!
//! - [`stages`]: a category's datasets, trainings and evaluations;
//! - [`report_cache`]: saved reports, their key, resumed evaluations;
//! - [`tables`]: the markdown tables, from rows of cells;
//! - [`paired_views`]: ours against the baselines, view by view.

mod paired_views;
mod report_cache;
mod stages;
mod tables;

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use kinediff_data::files::write_json;
use kinediff_model::RunConfig;
use kinediff_model::baselines::asdf::eval::EvalAsdfReport;
use kinediff_model::latent::eval::EvalLatentReport;
use kinediff_model::pose::eval::EvalPoseReport;
use kinediff_model::shape_prior::eval::EvalVaeReport;
use kinediff_recon::eval_recon::EvalReconReport;
use report_cache::earlier_reports;
use serde::{Deserialize, Serialize};
use stages::{Category, OursDirs, Sizes};
use std::path::{Path, PathBuf};
use tables::tables;

/// A benchmark suite: the paper's two synthetic datasets, rebuilt from our generator.
#[derive(Clone, Copy, Debug, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Suite {
    /// ArtImage's categories: laptop, eyeglasses, dishwasher, scissors, drawer (clean depth).
    Artimage,
    /// ReArtMix's: box, stapler, cutter, scissors, drawer, with the sensor-noise model.
    Reartmix,
}

impl Suite {
    pub fn categories(self) -> &'static [&'static str] {
        match self {
            Suite::Artimage => &["laptop", "eyeglasses", "dishwasher", "scissors", "drawer"],
            Suite::Reartmix => &["box", "stapler", "cutter", "scissors", "drawer"],
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Suite::Artimage => "artimage",
            Suite::Reartmix => "reartmix",
        }
    }
}

/// Arguments of `bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// Which suite.
    #[arg(long, value_enum)]
    suite: Suite,
    /// A smoke check in minutes: tiny datasets, configs/tiny.toml, few views (the numbers mean
    /// nothing; the tables are written to `<out>/<suite>-quick.*`).
    #[arg(long)]
    quick: bool,
    /// Only these categories of the suite (repeat the flag).
    #[arg(long)]
    category: Vec<String>,
    /// Run config (default: configs/cpu.toml, or configs/tiny.toml with --quick).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Where datasets, runs and reports go.
    #[arg(long, default_value = "runs/bench")]
    runs: PathBuf,
    /// Where the tables go.
    #[arg(long, default_value = "docs/bench")]
    out: PathBuf,
    /// Test views per evaluation (default 48, 4 with --quick).
    #[arg(long)]
    views: Option<usize>,
    /// Pretrained models to evaluate instead of training ours (a folder of
    /// `<category>/{vae,pose,latent}` as `models/make.sh` writes them, which trains on the
    /// bench's own datasets and seeds); default: the repository's `models/`. A model is taken
    /// only when its category, config fingerprint and steps match the run config. In the
    /// sensor-noise suite only the KA-VAE is taken: the noise changes the depth views the pose
    /// and latent modules train on, not the SDF samples and complete clouds the KA-VAE trains
    /// on. The baselines always train.
    #[arg(long)]
    pretrained: Option<PathBuf>,
    /// Train every model here, ignoring pretrained ones.
    #[arg(long, conflicts_with = "pretrained")]
    retrain: bool,
    /// Evaluate again even where a category's reports from the same checkpoints and views are
    /// saved (`<runs>/<suite>/<category>/reports.json`), and from scratch where an interrupted
    /// evaluation left some of its reports (`<category>/eval/`).
    #[arg(long)]
    reevaluate: bool,
}

/// Every report of one category.
#[derive(Serialize, Deserialize)]
pub struct CategoryReports {
    pub category: String,
    /// Our modules taken pretrained instead of trained by this bench (their folders).
    pub pretrained: Vec<PathBuf>,
    pub vae: EvalVaeReport,
    pub pose: Vec<EvalPoseReport>,
    pub latent: EvalLatentReport,
    pub recon: EvalReconReport,
    pub recon_baselines: EvalReconReport,
    /// A-SDF's protocol (true pose), A-SDF beside ours; `None` when the config has no [asdf].
    pub asdf: Option<EvalAsdfReport>,
}

/// Runs the bench.
pub fn run(a: BenchArgs) -> Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let default_config = if a.quick { "configs/tiny.toml" } else { "configs/cpu.toml" };
    let config_path = a.config.clone().unwrap_or_else(|| root.join(default_config));
    // The tables name the default config as the README does, not by this checkout's path.
    let config_label = a.config.clone().unwrap_or_else(|| PathBuf::from(default_config));
    let config = RunConfig::load(&config_path).with_context(|| format!("reading {}", config_path.display()))?;
    let cats: Vec<&str> = if a.category.is_empty() {
        a.suite.categories().to_vec()
    } else {
        for c in &a.category {
            if !a.suite.categories().contains(&c.as_str()) {
                anyhow::bail!("--category {c} is not in the {} suite ({})", a.suite.name(), a.suite.categories().join(", "));
            }
        }
        a.category.iter().map(String::as_str).collect()
    };
    let tag = if a.quick { format!("{}-quick", a.suite.name()) } else { a.suite.name().to_string() };
    let runs = a.runs.join(&tag);
    let sizes = Sizes::for_run(a.quick);
    let views = a.views.unwrap_or(if a.quick { 4 } else { 48 });
    let noise = matches!(a.suite, Suite::Reartmix);
    if noise && !a.retrain {
        println!("pretrained models: the KA-VAE only (the pose and latent modules train on depth views, which this suite's sensor noise changes)");
    }
    // Named in the tables as given, or as `models` for the repository's own.
    let pretrained = (!a.retrain).then(|| match &a.pretrained {
        Some(p) => (p.clone(), p.clone()),
        None => (root.join("models"), PathBuf::from("models")),
    });
    let mut benched = Vec::new();
    for (i, cat) in cats.iter().enumerate() {
        println!("[{}/{}] {cat}", i + 1, cats.len());
        // With its `[category.<cat>]` changes, which the pretrained models' fingerprints carry.
        let config = config.for_category(cat)?;
        let ours = OursDirs::resolve(cat, &runs.join(cat), pretrained.as_ref(), &config, noise);
        let dir = runs.join(cat);
        let stages = Category { cat, dir: &dir, ours: &ours, config: &config, noise };
        stages.generate_data(&sizes)?;
        stages.train()?;
        let r = stages.evaluate(views, a.reevaluate)?;
        benched.push(r);
    }
    // The tables hold the suite's other categories benched before, so that benching one at a
    // time does not drop the others from them.
    let mut all = Vec::new();
    for cat in a.suite.categories() {
        if let Some(i) = benched.iter().position(|r| r.category == *cat) {
            all.push(benched.swap_remove(i));
        } else if let Some(r) = earlier_reports(cat, &runs.join(cat), pretrained.as_ref(), &config, views, noise) {
            println!("{cat}: earlier reports kept in the tables ({})", runs.join(cat).join("reports.json").display());
            all.push(r);
        }
    }
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let json = a.out.join(format!("{tag}.json"));
    write_json(
        &json,
        &serde_json::json!({
            "suite": a.suite,
            "quick": a.quick,
            "config": config_label,
            "runs": runs,
            "views": views,
            "generator": concat!("kinediff ", env!("CARGO_PKG_VERSION")),
            "categories": all,
        }),
    )?;
    let md = a.out.join(format!("{tag}.md"));
    std::fs::write(&md, tables(a.suite, a.quick, &config_label, &all)).with_context(|| format!("writing {}", md.display()))?;
    println!("tables: {}", md.display());
    println!("reports: {} (every view: {})", json.display(), runs.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinediff_data::files::read_json;
    use kinediff_model::training::model_kind::{LATENT_DIFFUSION_KIND, POSE_SCORE_KIND};

    /// The committed tables are what `tables` writes from the committed reports beside them, so
    /// that a bench run on saved reports rewrites them unchanged.
    #[test]
    fn the_committed_tables_are_rebuilt_from_their_reports() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        for suite in [Suite::Artimage, Suite::Reartmix] {
            #[derive(Deserialize)]
            struct Saved {
                config: PathBuf,
                categories: Vec<CategoryReports>,
            }
            let json = root.join(format!("docs/bench/{}.json", suite.name()));
            let saved: Saved = read_json(&json).unwrap();
            let md = std::fs::read_to_string(root.join(format!("docs/bench/{}.md", suite.name()))).unwrap();
            let rebuilt = tables(suite, false, &saved.config, &saved.categories);
            for (i, (a, b)) in rebuilt.lines().zip(md.lines()).enumerate() {
                assert_eq!(a, b, "{} line {}", suite.name(), i + 1);
            }
            assert_eq!(rebuilt.lines().count(), md.lines().count(), "{}", suite.name());
        }
    }

    /// With the sensor noise the committed KA-VAE is still taken; the pose and latent modules,
    /// which train on the noisy views, train in the bench's folder instead.
    #[test]
    fn the_noise_suite_takes_the_pretrained_ka_vae_only() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let config = RunConfig::load(&root.join("configs/cpu.toml")).unwrap().for_category("stapler").unwrap();
        let pre = (root.join("models"), PathBuf::from("models"));
        let dir = Path::new("runs/bench/reartmix/stapler");
        let (clean, _) = OursDirs::resolve_quietly("stapler", dir, Some(&pre), &config, false);
        assert_eq!(clean.labels, ["vae", "pose", "latent"].map(|m| PathBuf::from("models/stapler").join(m)));
        let (noisy, lines) = OursDirs::resolve_quietly("stapler", dir, Some(&pre), &config, true);
        assert_eq!(lines[0], "  stapler: ka-vae pretrained (models/stapler/vae)");
        for (l, kind) in lines[1..].iter().zip([POSE_SCORE_KIND, LATENT_DIFFUSION_KIND]) {
            assert_eq!(l, &format!("  stapler: {kind} trains here (on views with the sensor noise)"));
        }
        assert_eq!(noisy.vae, root.join("models/stapler/vae"));
        assert_eq!((&noisy.pose, &noisy.latent), (&dir.join(POSE_SCORE_KIND), &dir.join(LATENT_DIFFUSION_KIND)));
        assert!(noisy.trains(&noisy.pose) && !noisy.trains(&noisy.vae));
    }
}
