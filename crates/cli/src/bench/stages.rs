//! The stages of one category of a bench run: which of our modules are taken pretrained, the
//! two datasets from fixed seeds, every training (each resumes; a finished one is a no-op) and
//! every evaluation (reused or resumed through [`super::report_cache`]).

use super::report_cache::{ReportsKey, report, resume_evaluation, saved_reports};
use super::CategoryReports;
use crate::progress::Bar;
use anyhow::{Context, Result};
use kinediff_data::dataset::{Existing, GenerateConfig, Split, generate};
use kinediff_data::files::write_json;
use kinediff_data::sensor_noise::SensorNoise;
use kinediff_model::TrainedVae;
use kinediff_model::baselines::asdf::eval::{EvalAsdfOptions, Ours, eval_asdf};
use kinediff_model::baselines::asdf::inference::TrainedAsdf;
use kinediff_model::baselines::asdf::train::{AsdfTrainOptions, train_asdf};
use kinediff_model::latent::eval::{EvalLatentOptions, EvalLatentReport, eval_latent};
use kinediff_model::latent::inference::{Sampler, TrainedLatent};
use kinediff_model::latent::train::{LatentMethod, LatentTrainOptions, train_latent};
use kinediff_model::pose::data::PoseSelection;
use kinediff_model::pose::eval::{EvalPoseOptions, eval_pose};
use kinediff_model::pose::inference::TrainedPose;
use kinediff_model::pose::train::{PoseMethod, PoseTrainOptions, train_pose};
use kinediff_model::shape_prior::eval::{EvalVaeOptions, EvalVaeReport, JointSource, eval_vae};
use kinediff_model::training::checkpoint::read_checkpoint_info;
use kinediff_model::training::model_kind::{KA_VAE_KIND, LATENT_DIFFUSION_KIND, POSE_SCORE_KIND};
use kinediff_model::training::run_config::config_hash_for;
use kinediff_model::{RunConfig, TrainOptions, train_vae};
use kinediff_recon::eval_recon::{EvalReconOptions, EvalReconReport, eval_recon};
use kinediff_recon::inference_settings::{INFERENCE_FILE, InferenceSettings};
use kinediff_recon::{ModelSet, ReconConfig};
use std::path::{Path, PathBuf};

/// Dataset sizes of one bench flavour.
pub struct Sizes {
    pub instances: usize,
    pub states: usize,
    pub views: usize,
    pub sdf: usize,
    pub surface: usize,
    pub pose_instances: usize,
    pub pose_states: usize,
    pub pose_views: usize,
}

impl Sizes {
    pub fn for_run(quick: bool) -> Self {
        if quick {
            Self { instances: 4, states: 3, views: 2, sdf: 3000, surface: 3000, pose_instances: 4, pose_states: 3, pose_views: 2 }
        } else {
            // The issue-3..6 datasets (docs/RESULTS.md, models/make.sh).
            Self { instances: 20, states: 6, views: 8, sdf: 50_000, surface: 30_000, pose_instances: 40, pose_states: 8, pose_views: 6 }
        }
    }
}

/// Where one category's three modules are: pretrained folders, or run folders to train.
pub struct OursDirs {
    pub vae: PathBuf,
    pub pose: PathBuf,
    pub latent: PathBuf,
    /// The modules taken pretrained, in the order KA-VAE, pose, latent.
    pub pretrained: Vec<PathBuf>,
    /// Those folders as the tables name them.
    pub labels: Vec<PathBuf>,
    /// The pretrained set's inference settings (its `inference.toml`) where its KA-VAE is
    /// taken, else none: both pipelines, ours and the baselines', reconstruct with them.
    pub inference: InferenceSettings,
}

impl OursDirs {
    /// `pretrained/<cat>/{vae,pose,latent}` where each matches `config`, else `dir`'s runs;
    /// `pretrained` is the folder and its name in the tables. With `noise` (views with the
    /// sensor noise) the pose and latent modules, which train on views, always train here.
    pub fn resolve(cat: &str, dir: &Path, pretrained: Option<&(PathBuf, PathBuf)>, config: &RunConfig, noise: bool) -> Self {
        let (dirs, lines) = Self::resolve_quietly(cat, dir, pretrained, config, noise);
        for l in lines {
            println!("{l}");
        }
        dirs
    }

    /// `resolve` with its lines (which module is taken, which trains and why) returned.
    pub fn resolve_quietly(cat: &str, dir: &Path, pretrained: Option<&(PathBuf, PathBuf)>, config: &RunConfig, noise: bool) -> (Self, Vec<String>) {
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
        let inference = match pretrained {
            Some((root, label)) if found.contains(&vae) => InferenceSettings::load(&root.join(cat)).unwrap_or_else(|e| {
                lines.push(format!("  {cat}: {} not used ({e})", label.join(cat).join(INFERENCE_FILE).display()));
                InferenceSettings::default()
            }),
            _ => InferenceSettings::default(),
        };
        (Self { vae, pose, latent, pretrained: found, labels, inference }, lines)
    }

    /// Every checkpoint folder a category's reports are computed from: ours, the two regression
    /// baselines and A-SDF (when the config has one), under the bench's run folder `dir`.
    pub fn evaluated(&self, dir: &Path, config: &RunConfig) -> Vec<PathBuf> {
        let mut d = vec![self.vae.clone(), self.pose.clone(), dir.join(PoseMethod::Regression.kind()), self.latent.clone(), dir.join(LatentMethod::Regression.kind())];
        if config.asdf.is_some() {
            d.push(dir.join("asdf"));
        }
        d
    }

    /// Whether the module in `dir` is trained by the bench (not taken pretrained).
    pub fn trains(&self, dir: &Path) -> bool {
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

/// One category of a bench run: where its runs go, which of our modules are pretrained, and the
/// config (with the category's changes) every stage uses.
pub struct Category<'a> {
    /// Category name.
    pub cat: &'a str,
    /// Its bench folder (`<runs>/<suite>/<category>`).
    pub dir: &'a Path,
    /// Where our three modules are.
    pub ours: &'a OursDirs,
    /// The run config, resolved for the category.
    pub config: &'a RunConfig,
    /// Whether the views carry the sensor noise.
    pub noise: bool,
}

impl Category<'_> {
    /// The KA-VAE's (and latent module's) dataset.
    fn data(&self) -> PathBuf {
        self.dir.join("data")
    }

    /// The pose module's dataset.
    fn pose_data(&self) -> PathBuf {
        self.dir.join("pose-data")
    }

    /// The run folder of a pose method: ours (perhaps pretrained) or the baseline's.
    fn pose_dir(&self, m: PoseMethod) -> PathBuf {
        if m == PoseMethod::Score { self.ours.pose.clone() } else { self.dir.join(m.kind()) }
    }

    /// The run folder of a latent method: ours (perhaps pretrained) or the baseline's.
    fn latent_dir(&self, m: LatentMethod) -> PathBuf {
        if m == LatentMethod::Diffusion { self.ours.latent.clone() } else { self.dir.join(m.kind()) }
    }

    /// Generates (or finishes) the two datasets from their fixed seeds.
    pub fn generate_data(&self, s: &Sizes) -> Result<()> {
        let cat = self.cat;
        let mut shape = GenerateConfig::new(cat, s.instances, s.states, s.views, 2);
        shape.sdf.count = s.sdf;
        shape.surface_samples = s.surface;
        let mut pose = GenerateConfig::new(cat, s.pose_instances, s.pose_states, s.pose_views, 4);
        pose.sdf.count = 1000;
        pose.surface_samples = 2000;
        for (cfg, out) in [(&mut shape, self.data()), (&mut pose, self.pose_data())] {
            if self.noise {
                cfg.view.noise = Some(SensorNoise::default());
            }
            let bar = Bar::new(&format!("  {cat}: data {}", out.file_name().unwrap_or_default().to_string_lossy()));
            generate(cfg, &out, Existing::Resume, &bar).with_context(|| format!("generating {}", out.display()))?;
        }
        Ok(())
    }

    /// Trains (or resumes) every model not taken pretrained: ours, the two regression baselines
    /// and A-SDF.
    pub fn train(&self) -> Result<()> {
        let (cat, ours, config) = (self.cat, self.ours, self.config);
        // Bars on a terminal, a line per checkpoint in a log.
        let progress = true;
        if ours.trains(&ours.vae) {
            stage(cat, "KA-VAE", || {
                let opts = TrainOptions { data: self.data(), out: ours.vae.clone(), config: config.clone(), resume: true, progress, stop_after: None };
                train_vae(&opts).map(|_| ())
            })?;
        }
        for m in [PoseMethod::Score, PoseMethod::Regression] {
            if ours.trains(&self.pose_dir(m)) {
                stage(cat, m.kind(), || {
                    let opts = PoseTrainOptions { data: self.pose_data(), out: self.pose_dir(m), config: config.clone(), method: m, resume: true, progress, stop_after: None };
                    train_pose(&opts).map(|_| ())
                })?;
            }
        }
        for m in [LatentMethod::Diffusion, LatentMethod::Regression] {
            if ours.trains(&self.latent_dir(m)) {
                stage(cat, m.kind(), || {
                    let opts = LatentTrainOptions {
                        vae: ours.vae.clone(),
                        data: self.data(),
                        out: self.latent_dir(m),
                        config: config.clone(),
                        method: m,
                        resume: true,
                        progress,
                        stop_after: None,
                    };
                    train_latent(&opts).map(|_| ())
                })?;
            }
        }
        if config.asdf.is_some() {
            stage(cat, "asdf", || {
                let opts = AsdfTrainOptions { data: self.data(), out: self.dir.join("asdf"), config: config.clone(), resume: true, progress, stop_after: None };
                train_asdf(&opts).map(|_| ())
            })?;
        }
        Ok(())
    }

    /// Every report of the category on `views` test views: reused whole while its checkpoints
    /// are unchanged, else evaluated, each finished report kept for a resumed evaluation.
    pub fn evaluate(&self, views: usize, reevaluate: bool) -> Result<CategoryReports> {
        let (cat, ours, config) = (self.cat, self.ours, self.config);
        let key = ReportsKey::of(&ours.evaluated(self.dir, config), views, ours.inference)?;
        let saved = self.dir.join("reports.json");
        if !reevaluate && let Some(r) = saved_reports(&saved, &key) {
            println!("  {cat}: reports reused ({}: same checkpoints and views; --reevaluate to redo)", saved.display());
            return Ok(r);
        }
        let eval_dir = self.dir.join("eval");
        let resume = resume_evaluation(&eval_dir, &key, reevaluate)?;
        let data = self.data();
        let vae = TrainedVae::load(&ours.vae)?;
        let vae_report: EvalVaeReport = report(cat, &eval_dir.join("vae.json"), resume, || {
            let opts = EvalVaeOptions { data: data.clone(), samples: 30_000, seed: 0, joints: JointSource::Predicted, max_instances: None, split: Split::Test, fit: Default::default() };
            Ok(eval_vae(&vae, &opts, &Bar::new(&format!("  {cat}: eval vae")))?)
        })?;
        let mut pose_reports = Vec::new();
        for m in [PoseMethod::Score, PoseMethod::Regression] {
            pose_reports.push(report(cat, &eval_dir.join(format!("{}.json", m.kind())), resume, || {
                let model = TrainedPose::load(&self.pose_dir(m))?;
                let opts = EvalPoseOptions { data: self.pose_data(), max_views: None, seed: 0, selection: PoseSelection::Test };
                Ok(eval_pose(&model, &opts, &Bar::new(&format!("  {cat}: eval {}", m.kind())))?)
            })?);
        }
        let latent_report: EvalLatentReport = report(cat, &eval_dir.join("latent.json"), resume, || {
            let diff = TrainedLatent::load(&ours.latent)?;
            let reg = TrainedLatent::load(&self.latent_dir(LatentMethod::Regression))?;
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
                let mut set = ModelSet::from_dirs(&self.pose_dir(pose), &ours.vae, &self.latent_dir(latent))?;
                set.set_inference(ours.inference)?;
                let opts = EvalReconOptions { data: data.clone(), max_views: Some(views), recon: ReconConfig::for_models(&set), mesh_samples: 30_000 };
                Ok(eval_recon(&set, &opts, &Bar::new(&format!("  {cat}: eval recon ({file})")))?)
            })
        };
        let recon_ours = recon(PoseMethod::Score, LatentMethod::Diffusion, "recon.json")?;
        let recon_base = recon(PoseMethod::Regression, LatentMethod::Regression, "recon-baselines.json")?;
        let asdf = match config.asdf {
            Some(_) => Some(report(cat, &eval_dir.join("asdf.json"), resume, || {
                let asdf = TrainedAsdf::load(&self.dir.join("asdf"))?;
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
}

/// Runs one training stage, naming the category and model in its error and timing it.
fn stage(cat: &str, what: &str, f: impl FnOnce() -> kinediff_model::Result<()>) -> Result<()> {
    let t = std::time::Instant::now();
    f().with_context(|| format!("{cat}: training {what}"))?;
    println!("  {cat}: {what} trained ({:.0} s this run)", t.elapsed().as_secs_f64());
    Ok(())
}

