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

use crate::paired_views::PairedDifference;
use crate::paper_numbers;
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use kinediff_data::dataset::{Existing, GenerateConfig, Split, generate};
use kinediff_data::files::{read_json, write_json};
use kinediff_data::sensor_noise::SensorNoise;
use kinediff_model::RunConfig;
use kinediff_model::TrainedVae;
use kinediff_model::baselines::asdf::eval::{EvalAsdfOptions, EvalAsdfReport, Ours, eval_asdf};
use kinediff_model::baselines::asdf::inference::TrainedAsdf;
use kinediff_model::baselines::asdf::train::{AsdfTrainOptions, train_asdf};
use kinediff_model::eval::metrics::Cd;
use kinediff_model::latent::eval::{EvalLatentOptions, EvalLatentReport, eval_latent};
use kinediff_model::latent::inference::{Sampler, TrainedLatent};
use kinediff_model::latent::train::{LatentMethod, LatentTrainOptions, train_latent};
use kinediff_model::pose::data::PoseSelection;
use kinediff_model::pose::eval::{EvalPoseOptions, EvalPoseReport, eval_pose};
use kinediff_model::pose::inference::TrainedPose;
use kinediff_model::pose::train::{PoseMethod, PoseTrainOptions, train_pose};
use kinediff_model::shape_prior::eval::{EvalVaeOptions, EvalVaeReport, JointSource, eval_vae};
use kinediff_model::training::checkpoint::{read_checkpoint_info, resolve_checkpoint};
use kinediff_model::training::model_kind::{KA_VAE_KIND, LATENT_DIFFUSION_KIND, POSE_SCORE_KIND};
use kinediff_model::training::run_config::config_hash_for;
use kinediff_model::{TrainOptions, train_vae};
use kinediff_recon::eval_recon::{EvalReconOptions, EvalReconReport, ReconRow, eval_recon};
use kinediff_recon::{ModelSet, ReconConfig};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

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
    fn categories(self) -> &'static [&'static str] {
        match self {
            Suite::Artimage => &["laptop", "eyeglasses", "dishwasher", "scissors", "drawer"],
            Suite::Reartmix => &["box", "stapler", "cutter", "scissors", "drawer"],
        }
    }
    fn name(self) -> &'static str {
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

/// Dataset sizes of one bench flavour.
struct Sizes {
    instances: usize,
    states: usize,
    views: usize,
    sdf: usize,
    surface: usize,
    pose_instances: usize,
    pose_states: usize,
    pose_views: usize,
}

impl Sizes {
    fn for_run(quick: bool) -> Self {
        if quick {
            Self { instances: 4, states: 3, views: 2, sdf: 3000, surface: 3000, pose_instances: 4, pose_states: 3, pose_views: 2 }
        } else {
            // The issue-3..6 datasets (docs/RESULTS.md, models/make.sh).
            Self { instances: 20, states: 6, views: 8, sdf: 50_000, surface: 30_000, pose_instances: 40, pose_states: 8, pose_views: 6 }
        }
    }
}

/// Where one category's three modules are: pretrained folders, or run folders to train.
struct OursDirs {
    vae: PathBuf,
    pose: PathBuf,
    latent: PathBuf,
    /// The modules taken pretrained, in the order KA-VAE, pose, latent.
    pretrained: Vec<PathBuf>,
    /// Those folders as the tables name them.
    labels: Vec<PathBuf>,
}

impl OursDirs {
    /// `pretrained/<cat>/{vae,pose,latent}` where each matches `config`, else `dir`'s runs;
    /// `pretrained` is the folder and its name in the tables. With `noise` (views with the
    /// sensor noise) the pose and latent modules, which train on views, always train here.
    fn resolve(cat: &str, dir: &Path, pretrained: Option<&(PathBuf, PathBuf)>, config: &RunConfig, noise: bool) -> Self {
        let (dirs, lines) = Self::resolve_quietly(cat, dir, pretrained, config, noise);
        for l in lines {
            println!("{l}");
        }
        dirs
    }

    /// `resolve` with its lines (which module is taken, which trains and why) returned.
    fn resolve_quietly(cat: &str, dir: &Path, pretrained: Option<&(PathBuf, PathBuf)>, config: &RunConfig, noise: bool) -> (Self, Vec<String>) {
        // (checkpoint kind, pretrained sub-folder, bench run folder, configured steps, trains on views)
        let modules = [
            (KA_VAE_KIND, "vae", "vae", config.train.steps, false),
            (POSE_SCORE_KIND, "pose", POSE_SCORE_KIND, config.pose.as_ref().map_or(0, |p| p.train.steps), true),
            (LATENT_DIFFUSION_KIND, "latent", LATENT_DIFFUSION_KIND, config.latent.as_ref().map_or(0, |l| l.train.steps), true),
        ];
        let (mut found, mut labels, mut lines) = (Vec::new(), Vec::new(), Vec::new());
        let [vae, pose, latent] = modules.map(|(kind, sub, run, steps, reads_views)| {
            let run_dir = dir.join(run);
            let Some((root, label)) = pretrained else { return run_dir };
            if noise && reads_views {
                lines.push(format!("  {cat}: {kind} trains here (on views with the sensor noise)"));
                return run_dir;
            }
            let (pre, label) = (root.join(cat).join(sub), label.join(cat).join(sub));
            match pretrained_matches(&pre, cat, kind, steps, config) {
                Ok(()) => {
                    lines.push(format!("  {cat}: {kind} pretrained ({})", label.display()));
                    found.push(pre.clone());
                    labels.push(label);
                    pre
                }
                Err(why) => {
                    lines.push(format!("  {cat}: {kind} trains here ({}: {why})", label.display()));
                    run_dir
                }
            }
        });
        (Self { vae, pose, latent, pretrained: found, labels }, lines)
    }

    /// Every checkpoint folder a category's reports are computed from: ours, the two regression
    /// baselines and A-SDF (when the config has one), under the bench's run folder `dir`.
    fn evaluated(&self, dir: &Path, config: &RunConfig) -> Vec<PathBuf> {
        let mut d = vec![self.vae.clone(), self.pose.clone(), dir.join(PoseMethod::Regression.kind()), self.latent.clone(), dir.join(LatentMethod::Regression.kind())];
        if config.asdf.is_some() {
            d.push(dir.join("asdf"));
        }
        d
    }

    /// Whether the module in `dir` is trained by the bench (not taken pretrained).
    fn trains(&self, dir: &Path) -> bool {
        !self.pretrained.iter().any(|p| p == dir)
    }
}

/// Why the checkpoint folder `dir` cannot stand in for a `kind` run of `config`, if it cannot.
fn pretrained_matches(dir: &Path, cat: &str, kind: &str, steps: usize, config: &RunConfig) -> std::result::Result<(), String> {
    if !dir.join("header.json").exists() {
        return Err("none there".into());
    }
    let info = read_checkpoint_info(dir, &[kind]).map_err(|e| e.to_string())?;
    if info.header.category != cat {
        return Err(format!("trained on {}", info.header.category));
    }
    if info.header.config_hash != config_hash_for(kind, config) {
        return Err("trained with another config".into());
    }
    if info.header.step < steps {
        return Err(format!("{} of {steps} steps", info.header.step));
    }
    Ok(())
}

/// Every report of one category.
#[derive(Serialize, Deserialize)]
struct CategoryReports {
    category: String,
    /// Our modules taken pretrained instead of trained by this bench (their folders).
    pretrained: Vec<PathBuf>,
    vae: EvalVaeReport,
    pose: Vec<EvalPoseReport>,
    latent: EvalLatentReport,
    recon: EvalReconReport,
    recon_baselines: EvalReconReport,
    /// A-SDF's protocol (true pose), A-SDF beside ours; `None` when the config has no [asdf].
    asdf: Option<EvalAsdfReport>,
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
        let r = category(cat, &runs.join(cat), &ours, &config, &sizes, noise, views, a.reevaluate)?;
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

/// One category end to end; every stage resumes.
#[allow(clippy::too_many_arguments)]
fn category(
    cat: &str,
    dir: &Path,
    ours: &OursDirs,
    config: &RunConfig,
    s: &Sizes,
    noise: bool,
    views: usize,
    reevaluate: bool,
) -> Result<CategoryReports> {
    let data = dir.join("data");
    let pose_data = dir.join("pose-data");
    let mut shape = GenerateConfig::new(cat, s.instances, s.states, s.views, 2);
    shape.sdf.count = s.sdf;
    shape.surface_samples = s.surface;
    let mut pose = GenerateConfig::new(cat, s.pose_instances, s.pose_states, s.pose_views, 4);
    pose.sdf.count = 1000;
    pose.surface_samples = 2000;
    for (cfg, out) in [(&mut shape, &data), (&mut pose, &pose_data)] {
        if noise {
            cfg.view.noise = Some(SensorNoise::default());
        }
        let bar = Bar::new(&format!("  {cat}: data {}", out.file_name().unwrap_or_default().to_string_lossy()));
        generate(cfg, out, Existing::Resume, &bar).with_context(|| format!("generating {}", out.display()))?;
    }
    // Bars on a terminal, a line per checkpoint in a log.
    let progress = true;
    let run = |name: &str| dir.join(name);
    let pose_dir = |m: PoseMethod| if m == PoseMethod::Score { ours.pose.clone() } else { run(m.kind()) };
    let latent_dir = |m: LatentMethod| if m == LatentMethod::Diffusion { ours.latent.clone() } else { run(m.kind()) };
    if ours.trains(&ours.vae) {
        stage(cat, "KA-VAE", || {
            train_vae(&TrainOptions { data: data.clone(), out: ours.vae.clone(), config: config.clone(), resume: true, progress, stop_after: None })
                .map(|_| ())
        })?;
    }
    for m in [PoseMethod::Score, PoseMethod::Regression] {
        if !ours.trains(&pose_dir(m)) {
            continue;
        }
        stage(cat, m.kind(), || {
            let out = pose_dir(m);
            train_pose(&PoseTrainOptions { data: pose_data.clone(), out, config: config.clone(), method: m, resume: true, progress, stop_after: None })
                .map(|_| ())
        })?;
    }
    for m in [LatentMethod::Diffusion, LatentMethod::Regression] {
        if !ours.trains(&latent_dir(m)) {
            continue;
        }
        stage(cat, m.kind(), || {
            train_latent(&LatentTrainOptions {
                vae: ours.vae.clone(),
                data: data.clone(),
                out: latent_dir(m),
                config: config.clone(),
                method: m,
                resume: true,
                progress,
                stop_after: None,
            })
            .map(|_| ())
        })?;
    }
    if config.asdf.is_some() {
        stage(cat, "asdf", || {
            train_asdf(&AsdfTrainOptions { data: data.clone(), out: run("asdf"), config: config.clone(), resume: true, progress, stop_after: None })
                .map(|_| ())
        })?;
    }

    let key = ReportsKey::of(&ours.evaluated(dir, config), views)?;
    let saved = dir.join("reports.json");
    if !reevaluate && let Some(r) = saved_reports(&saved, &key) {
        println!("  {cat}: reports reused ({}: same checkpoints and views; --reevaluate to redo)", saved.display());
        return Ok(r);
    }
    let eval_dir = dir.join("eval");
    let resume = resume_evaluation(&eval_dir, &key, reevaluate)?;
    let vae = TrainedVae::load(&ours.vae)?;
    let vae_report: EvalVaeReport = report(cat, &eval_dir.join("vae.json"), resume, || {
        let opts = EvalVaeOptions { data: data.clone(), samples: 30_000, seed: 0, joints: JointSource::Predicted, max_instances: None, split: Split::Test, fit: Default::default() };
        Ok(eval_vae(&vae, &opts, &Bar::new(&format!("  {cat}: eval vae")))?)
    })?;
    let mut pose_reports = Vec::new();
    for m in [PoseMethod::Score, PoseMethod::Regression] {
        pose_reports.push(report(cat, &eval_dir.join(format!("{}.json", m.kind())), resume, || {
            let model = TrainedPose::load(&pose_dir(m))?;
            let opts = EvalPoseOptions { data: pose_data.clone(), max_views: None, seed: 0, selection: PoseSelection::Test };
            Ok(eval_pose(&model, &opts, &Bar::new(&format!("  {cat}: eval {}", m.kind())))?)
        })?);
    }
    let latent_report: EvalLatentReport = report(cat, &eval_dir.join("latent.json"), resume, || {
        let diff = TrainedLatent::load(&ours.latent)?;
        let reg = TrainedLatent::load(&latent_dir(LatentMethod::Regression))?;
        let cfg = diff.config().sample.clone();
        let opts = EvalLatentOptions {
            data: data.clone(),
            max_views: Some(views),
            samples: cfg.samples.max(1),
            strided_steps: Some(cfg.strided_steps.max(1)),
            full: true,
            mesh_samples: 30_000,
            seed: 0,
        };
        Ok(eval_latent(&vae, &[&diff, &reg], &opts, &Bar::new(&format!("  {cat}: eval latent")))?)
    })?;
    let recon = |pose: PoseMethod, latent: LatentMethod, file: &str| -> Result<EvalReconReport> {
        report(cat, &eval_dir.join(file), resume, || {
            let set = ModelSet::from_dirs(&pose_dir(pose), &ours.vae, &latent_dir(latent))?;
            let opts = EvalReconOptions { data: data.clone(), max_views: Some(views), recon: ReconConfig::for_models(&set), mesh_samples: 30_000 };
            Ok(eval_recon(&set, &opts, &Bar::new(&format!("  {cat}: eval recon ({file})")))?)
        })
    };
    let recon_ours = recon(PoseMethod::Score, LatentMethod::Diffusion, "recon.json")?;
    let recon_base = recon(PoseMethod::Regression, LatentMethod::Regression, "recon-baselines.json")?;
    let asdf = match config.asdf {
        Some(_) => Some(report(cat, &eval_dir.join("asdf.json"), resume, || {
            let asdf = TrainedAsdf::load(&run("asdf"))?;
            let latent = TrainedLatent::load(&ours.latent)?;
            let cfg = latent.config().sample.clone();
            let ours = Ours { vae: &vae, latent: &latent, sampler: Sampler::Strided(cfg.strided_steps.max(1)), samples: cfg.samples.max(1) };
            let opts = EvalAsdfOptions { data: data.clone(), max_views: Some(views), mesh_samples: 30_000, seed: 0 };
            Ok(eval_asdf(&asdf, Some(&ours), &opts, &Bar::new(&format!("  {cat}: eval asdf")))?)
        })?),
        None => None,
    };
    let r = CategoryReports {
        category: cat.to_string(),
        pretrained: ours.labels.clone(),
        vae: vae_report,
        pose: pose_reports,
        latent: latent_report,
        recon: recon_ours,
        recon_baselines: recon_base,
        asdf,
    };
    write_json(&saved, &serde_json::json!({ "key": key, "reports": r }))?;
    Ok(r)
}

/// What a category's reports were computed from: the checkpoints evaluated and the views.
#[derive(Serialize, Deserialize, PartialEq, Debug)]
struct ReportsKey {
    generator: String,
    views: usize,
    /// Per checkpoint folder: its path and each file's name, length and modification time.
    checkpoints: Vec<(PathBuf, Vec<(String, u64, u64)>)>,
}

impl ReportsKey {
    /// The key of the checkpoints in (or latest under) `dirs`, evaluated on `views` views.
    fn of(dirs: &[PathBuf], views: usize) -> Result<Self> {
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
        Ok(Self { generator: concat!("kinediff ", env!("CARGO_PKG_VERSION")).into(), views, checkpoints })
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
fn earlier_reports(cat: &str, dir: &Path, pretrained: Option<&(PathBuf, PathBuf)>, config: &RunConfig, views: usize, noise: bool) -> Option<CategoryReports> {
    let config = config.for_category(cat).ok()?;
    let (ours, _) = OursDirs::resolve_quietly(cat, dir, pretrained, &config, noise);
    let key = ReportsKey::of(&ours.evaluated(dir, &config), views).ok()?;
    saved_reports(&dir.join("reports.json"), &key)
}

/// The reports saved at `path` if they were computed under `key`.
fn saved_reports(path: &Path, key: &ReportsKey) -> Option<CategoryReports> {
    let saved: SavedReports = read_json(path).ok()?;
    (saved.key == *key).then_some(saved.reports)
}

fn stage(cat: &str, what: &str, f: impl FnOnce() -> kinediff_model::Result<()>) -> Result<()> {
    let t = std::time::Instant::now();
    f().with_context(|| format!("{cat}: training {what}"))?;
    println!("  {cat}: {what} trained ({:.0} s this run)", t.elapsed().as_secs_f64());
    Ok(())
}

/// Whether the reports already in `eval_dir` were computed under `key` and can be kept, so that
/// an interrupted evaluation resumes after its last finished report. Otherwise the folder is
/// emptied and stamped with `key` before anything is evaluated into it.
fn resume_evaluation(eval_dir: &Path, key: &ReportsKey, reevaluate: bool) -> Result<bool> {
    let stamp = eval_dir.join("key.json");
    if !reevaluate && read_json::<ReportsKey>(&stamp).is_ok_and(|k| k == *key) {
        return Ok(true);
    }
    if eval_dir.exists() {
        std::fs::remove_dir_all(eval_dir).with_context(|| format!("emptying {}", eval_dir.display()))?;
    }
    std::fs::create_dir_all(eval_dir).with_context(|| format!("creating {}", eval_dir.display()))?;
    write_json(&stamp, key)?;
    Ok(false)
}

/// `f()`'s report, also written to `path`; with `resume`, the one already at `path` if it reads.
fn report<T: Serialize + DeserializeOwned>(cat: &str, path: &Path, resume: bool, f: impl FnOnce() -> Result<T>) -> Result<T> {
    if resume && let Ok(r) = read_json(path) {
        println!("  {cat}: {} kept from the interrupted evaluation", path.display());
        return Ok(r);
    }
    let r = f()?;
    write_json(path, &r)?;
    Ok(r)
}

fn cd(c: &Option<Cd>) -> String {
    c.map(|c| format!("{:.2} / {:.3}", c.l1, c.l2)).unwrap_or_else(|| "-".into())
}

/// One of the paper's figures, "-" where it reports none.
fn paper_figure(v: Option<f32>) -> String {
    v.map(|v| format!("{v:.2}")).unwrap_or_else(|| "-".into())
}

fn stat(s: &Option<kinediff_model::eval::metrics::Stat>, scale: f32, digits: usize) -> String {
    s.map(|s| format!("{:.*}", digits, s.mean * scale)).unwrap_or_else(|| "-".into())
}

/// The markdown tables.
fn tables(suite: Suite, quick: bool, config: &Path, all: &[CategoryReports]) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "# Benchmark: {}{}\n", suite.name(), if quick { " (quick smoke check: the numbers mean nothing)" } else { "" });
    let _ = writeln!(
        t,
        "Written by `kinediff bench --suite {}{}` with `{}`; every number is computed from the reports in the JSON beside this file. CD x1000 in the truth's unit sphere, L1 / L2. Measured on our generated data: the paper's numbers (other data) are not comparable one to one.\n",
        suite.name(),
        if quick { " --quick" } else { "" },
        config.display()
    );
    for c in all.iter().filter(|c| !c.pretrained.is_empty()) {
        let dirs: Vec<String> = c.pretrained.iter().map(|p| format!("`{}`", p.display())).collect();
        let _ = writeln!(t, "{}: pretrained, not trained by this run: {}.\n", c.category, dirs.join(", "));
    }
    let _ = writeln!(t, "## Table 1: reconstruction and generation (CD-w, CD-s, CD-m)\n");
    let _ = writeln!(t, "Generation decodes the input's shape at a joint state held out from training. A-SDF models one SDF without parts: it has no CD-s / CD-m.\n");
    let _ = writeln!(t, "The `paper:` rows are the paper's published numbers on its own data, for reference (Table 1 for ArtImage, Table 4 for ReArtMix): one figure a cell, which its text calls Chamfer-L1 and whose scale is that of our L2.\n");
    let _ = writeln!(t, "| category | method | task | input | views | CD-w | CD-s | CD-m |\n|---|---|---|---|---|---|---|---|");
    for c in all {
        let r = &c.vae.reconstruction;
        let _ = writeln!(t, "| {} | KA-VAE autoencoding (encoder z) | reconstruction | complete cloud | {} | {} | {} | {} |", c.category, r.shapes, cd(&r.cd_w), cd(&r.cd_s), cd(&r.cd_m));
        if let Some(g) = &c.vae.generation {
            let _ = writeln!(t, "| {} | KA-VAE autoencoding (encoder z) | generation | complete cloud | {} | {} | {} | {} |", c.category, g.shapes, cd(&g.cd_w), cd(&g.cd_s), cd(&g.cd_m));
        }
        for row in &c.latent.rows {
            let _ = writeln!(t, "| {} | {} | reconstruction | partial view, true pose | {} | {} | {} | {} |", c.category, row.method, row.all.views, cd(&row.all.cd_w), cd(&row.all.cd_s), cd(&row.all.cd_m));
        }
        if let Some(a) = &c.asdf {
            for row in &a.rows {
                let [w, s, m] = &row.reconstruction;
                let _ = writeln!(t, "| {} | {} | reconstruction | partial view, true pose | {} | {} | {} | {} |", c.category, row.method, row.views, cd(w), cd(s), cd(m));
                let [w, s, m] = &row.generation;
                let _ = writeln!(t, "| {} | {} | generation | partial view, true pose | {} | {} | {} | {} |", c.category, row.method, row.generation_views, cd(w), cd(s), cd(m));
            }
        }
        for (name, r) in [("ours end to end (score pose, diffusion, 5 rounds)", &c.recon), ("baselines end to end (regression pose and latent, 5 rounds)", &c.recon_baselines)] {
            if let Some(last) = r.by_round.last() {
                let _ = writeln!(t, "| {} | {name} | reconstruction | partial view, estimated pose | {} | {} | {} | {} |", c.category, last.views, cd(&last.cd_w), cd(&last.cd_s), cd(&last.cd_m));
            }
        }
        for p in paper_numbers::shape_rows(suite.name(), &c.category) {
            for (task, [w, s, m]) in [("reconstruction", p.reconstruction), ("generation", p.generation)] {
                let _ = writeln!(t, "| {} | paper: {} | {task} | its data | - | {} | {} | {} |", c.category, p.method, paper_figure(w), paper_figure(s), paper_figure(m));
            }
        }
    }
    let _ = writeln!(t, "\n## Table 2: pose and joints (means)\n");
    let _ = writeln!(t, "The `paper:` rows: the paper's Table 2 (ArtImage) or Table 4 (ReArtMix, rotation and translation only), on its data.\n");
    let _ = writeln!(t, "| category | method | rotation (deg) | translation (cm) | joint state (deg / cm) | axis (deg) | position (cm) | ms / cloud |\n|---|---|---|---|---|---|---|---|");
    for c in all {
        for p in &c.pose {
            let s = &p.summary;
            let state = match (&s.joint_state_deg, &s.joint_state_m) {
                (Some(d), Some(m)) => format!("{:.2} / {:.2}", d.mean, m.mean * 100.0),
                (Some(d), None) => format!("{:.2}", d.mean),
                (None, Some(m)) => format!("{:.2} cm", m.mean * 100.0),
                _ => "-".into(),
            };
            let _ = writeln!(
                t,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                c.category,
                p.method.kind(),
                stat(&s.rotation_deg, 1.0, 2),
                stat(&s.translation_m, 100.0, 2),
                state,
                stat(&s.axis_deg, 1.0, 2),
                stat(&s.position_m, 100.0, 2),
                stat(&s.ms, 1.0, 0)
            );
        }
        for (name, r) in [("ours, end to end (5 rounds)", &c.recon), ("baselines, end to end (5 rounds)", &c.recon_baselines)] {
            if let Some(last) = r.by_round.last() {
                let _ = writeln!(t, "| {} | {name} | {} | {} | {} | - | - | {:.0} |", c.category, stat(&last.rotation_deg, 1.0, 2), stat(&last.translation_m, 100.0, 2), joint(last), r.times.total_ms());
            }
        }
        if let Some(row) = c.asdf.as_ref().and_then(|a| a.rows.iter().find(|r| r.joint_state_deg.is_some() || r.joint_state_cm.is_some())) {
            let state = match (row.joint_state_deg, row.joint_state_cm) {
                (Some(d), Some(m)) => format!("{d:.2} / {m:.2}"),
                (Some(d), None) => format!("{d:.2}"),
                (None, Some(m)) => format!("{m:.2} cm"),
                _ => "-".into(),
            };
            let _ = writeln!(t, "| {} | A-SDF, joint state fitted (true pose given) | - | - | {state} | - | - | {:.0} |", c.category, row.fit_ms);
        }
        for p in paper_numbers::pose_rows(suite.name(), &c.category) {
            let state = match p.joint_state {
                Some(paper_numbers::JointStateError::Deg(d)) => format!("{d:.2}"),
                Some(paper_numbers::JointStateError::M(m)) => format!("{:.2} cm", m * 100.0),
                None => "-".into(),
            };
            let cm = |m: Option<f32>| m.map(|m| format!("{:.2}", m * 100.0)).unwrap_or_else(|| "-".into());
            let _ = writeln!(t, "| {} | paper: {} (its data) | {:.2} | {} | {state} | {} | {} | - |", c.category, p.method, p.rotation_deg, cm(Some(p.translation_m)), paper_figure(p.axis_deg), cm(p.position_m));
        }
    }
    let _ = writeln!(t, "\n## Table 3: ablations (ours, end to end)\n");
    let _ = writeln!(t, "| category | rows | views | CD-w | CD-s | CD-m | rotation (deg) | translation (cm) | joint state |\n|---|---|---|---|---|---|---|---|---|");
    for c in all {
        for r in c.recon.by_round.iter().chain(&c.recon.by_visibility) {
            let _ = writeln!(
                t,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                c.category,
                r.label,
                r.views,
                cd(&r.cd_w),
                cd(&r.cd_s),
                cd(&r.cd_m),
                stat(&r.rotation_deg, 1.0, 2),
                stat(&r.translation_m, 100.0, 2),
                joint(r)
            );
        }
    }
    let _ = writeln!(t, "\n## Ours against the baselines, view by view (end to end)\n");
    let _ = writeln!(t, "CD-w L2 of ours minus that of the regression baselines on the same views (negative: ours better), with the standard error of that mean; a gap within about two standard errors is within the spread of the views.\n");
    let _ = writeln!(t, "| category | rounds | views | ours − baselines | standard error | views where ours is better |\n|---|---|---|---|---|---|");
    for c in all {
        let last = c.recon.by_round.len().saturating_sub(1);
        // Round 0 and the last; one row when there is no refinement.
        for round in (0..=last).filter(|&r| r == 0 || r == last) {
            if let Some(p) = PairedDifference::cd_w_l2(&c.recon, &c.recon_baselines, round) {
                let se = p.standard_error.map(|e| format!("{e:.2}")).unwrap_or_else(|| "-".into());
                let _ = writeln!(t, "| {} | {round} | {} | {:+.2} | {se} | {} of {} |", c.category, p.views, p.mean, p.a_better, p.views);
            }
        }
    }
    let _ = writeln!(t, "\n## Time and memory per reconstruction (ms, means; this machine)\n");
    let _ = writeln!(t, "Memory: the evaluating process's peak resident set during that evaluation (models and dataset included), an upper bound for one reconstruction.\n");
    let _ = writeln!(t, "| category | method | pose | latent | refinement | meshing | total | peak memory (MB) |\n|---|---|---|---|---|---|---|---|");
    for c in all {
        for (name, r) in [("ours", &c.recon), ("baselines", &c.recon_baselines)] {
            let s = &r.times;
            let _ = writeln!(t, "| {} | {name} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {} |", c.category, s.pose_ms, s.latent_ms, s.refine_ms, s.mesh_ms, s.total_ms(), mb(r.peak_rss_mb));
        }
        // A-SDF is given the pose; its fit takes the latent's column, one mesh the meshing one.
        for row in c.asdf.iter().flat_map(|a| &a.rows).filter(|r| r.method.starts_with("A-SDF")) {
            let _ = writeln!(t, "| {} | {} | - | {:.0} | - | {:.0} | {:.0} | {} |", c.category, row.method, row.fit_ms, row.mesh_ms, row.fit_ms + row.mesh_ms, mb(row.peak_rss_mb));
        }
    }
    t
}

/// A peak memory in MB, "-" where none was measured.
fn mb(m: Option<f64>) -> String {
    m.map(|m| format!("{m:.0}")).unwrap_or_else(|| "-".into())
}

fn joint(r: &ReconRow) -> String {
    match (&r.joint_state_deg, &r.joint_state_m) {
        (Some(d), Some(m)) => format!("{:.2} deg / {:.2} cm", d.mean, m.mean * 100.0),
        (Some(d), None) => format!("{:.2} deg", d.mean),
        (None, Some(m)) => format!("{:.2} cm", m.mean * 100.0),
        _ => "-".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
