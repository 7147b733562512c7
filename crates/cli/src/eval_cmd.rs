//! `kinediff eval ...`: evaluation of trained models on a dataset's test instances.

use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::{Args, Subcommand, ValueEnum};
use kinediff_data::dataset::Split;
use kinediff_model::TrainedVae;
use kinediff_model::baselines::asdf::eval::{EvalAsdfOptions, Ours, eval_asdf};
use kinediff_model::baselines::asdf::inference::TrainedAsdf;
use kinediff_model::eval::metrics::Cd;
use kinediff_model::eval::metrics::Stat;
use kinediff_model::latent::eval::{BucketSummary, EvalLatentOptions, eval_latent};
use kinediff_model::latent::inference::{Sampler, TrainedLatent};
use kinediff_model::pose::data::PoseSelection;
use kinediff_model::pose::eval::{EvalPoseOptions, EvalPoseReport, eval_pose};
use kinediff_model::pose::inference::TrainedPose;
use kinediff_model::shape_prior::eval::{EvalVaeOptions, JointSource, ShapeEval, Task, TaskSummary, eval_vae};
use kinediff_model::shape_prior::inference::LatentFit;
use std::path::PathBuf;

/// Evaluation commands.
#[derive(Subcommand)]
pub enum EvalCommand {
    /// KA-VAE reconstruction (complete test cloud in, same state out) and generation (decode at
    /// joint states held out from training): CD-w/s/m in both conventions, segmentation
    /// accuracy, joint-head errors, time per shape.
    Vae(VaeArgs),
    /// Pose and joint estimation from single views of test instances: per-part rotation and
    /// translation error, joint state, axis and position errors, time and NFE per cloud, one
    /// row per model (pass --model several times to compare the score model and the baseline).
    Pose(PoseArgs),
    /// Latent completion from partial views with ground-truth pose: CD-w/s/m (both
    /// conventions) by visible-ratio bucket, for the KA-VAE encoder's latent (complete clouds), the
    /// diffusion model (full and strided sampling) and the regression baseline, with times.
    Latent(LatentArgs),
    /// End-to-end reconstruction of test views with a model set (pose, KA-VAE, latent): CD-w/s/m
    /// in the camera frame, per-part rotation and translation, joint state errors, round by
    /// round (refinement ablation) and by visible ratio (occlusion ablation), with stage times.
    Recon(ReconArgs),
    /// The A-SDF-style baseline under A-SDF's protocol (ground-truth pose; the code, and the
    /// joint state or not, fitted at test time) beside our latent diffusion given the same pose:
    /// reconstruction at the view's state and generation at a held-out state (CD-w for A-SDF,
    /// CD-w/s/m for ours), joint-state error and times.
    Asdf(AsdfArgs),
    /// One table across categories from the reports `models/make.sh` wrote
    /// (`<models>/<category>/eval/{vae,pose,recon}.json`), with the paper's published numbers
    /// beside ours; evaluates nothing.
    Summary(crate::eval_summary::SummaryArgs),
}

/// Arguments of `eval asdf`.
#[derive(Args)]
pub struct AsdfArgs {
    /// The A-SDF run (`kinediff train asdf`).
    #[arg(long)]
    model: PathBuf,
    /// Model set folder (vae/, latent/) of ours for the comparison rows; default: the committed
    /// models of the category, when they exist (`--no-ours` leaves ours out).
    #[arg(long)]
    models: Option<PathBuf>,
    /// Only the A-SDF rows.
    #[arg(long)]
    no_ours: bool,
    /// Dataset folder (the KA-VAE's, with held-out states); its test views are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Evaluate at most this many views (spread evenly).
    #[arg(long)]
    views: Option<usize>,
    /// Print the figures as one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every view) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Points sampled on each mesh.
    #[arg(long, default_value_t = 30_000)]
    mesh_samples: usize,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

/// Arguments of `eval recon`.
#[derive(Args)]
pub struct ReconArgs {
    /// Model set folder (pose/, vae/, latent/); default: the committed models of the dataset's
    /// category.
    #[arg(long)]
    models: Option<PathBuf>,
    /// Dataset folder; its test views are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Refinement rounds (rows 0..=N are reported).
    #[arg(long, default_value_t = 5)]
    rounds: usize,
    /// Pose modes reconstructed per view, the best fit kept (`kinediff reconstruct --pose-modes`).
    #[arg(long, default_value_t = 2)]
    pose_modes: usize,
    /// A further pose mode is kept only where it fits below this share of the densest mode's
    /// objective (`kinediff reconstruct --mode-switch-ratio`).
    #[arg(long, default_value_t = 1.0, value_parser = crate::reconstruct_cmd::parse_mode_switch_ratio)]
    mode_switch_ratio: f32,
    /// Trust region of the refinement in degrees (`kinediff reconstruct --max-rotation-deg`).
    #[arg(long, value_parser = crate::reconstruct_cmd::parse_max_rotation_deg)]
    max_rotation_deg: Option<f32>,
    /// Evaluate at most this many views (spread evenly).
    #[arg(long)]
    views: Option<usize>,
    /// Print the figures as one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every view) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Points sampled on each mesh.
    #[arg(long, default_value_t = 30_000)]
    mesh_samples: usize,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Arguments of `eval latent`.
#[derive(Args)]
pub struct LatentArgs {
    /// The KA-VAE run the latent models were trained against.
    #[arg(long)]
    vae: PathBuf,
    /// Latent run folder(s): the diffusion model and/or the regression baseline.
    #[arg(long, required = true)]
    latent: Vec<PathBuf>,
    /// Dataset folder; its test views are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Print the figures as one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every view) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Evaluate at most this many views (spread evenly).
    #[arg(long)]
    views: Option<usize>,
    /// Samples per view of the diffusion model (default: the run config's).
    #[arg(long)]
    samples: Option<usize>,
    /// Steps of the strided sampler (default: the run config's; 0 skips it).
    #[arg(long)]
    strided_steps: Option<usize>,
    /// Skip the full ancestral sampler.
    #[arg(long)]
    no_full: bool,
    /// Points sampled on each mesh.
    #[arg(long, default_value_t = 30_000)]
    mesh_samples: usize,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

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

/// Joint origins and axes given to the decoder.
#[derive(Clone, Copy, ValueEnum)]
enum Joints {
    /// Read from the latent by the joint-parameter head.
    Predicted,
    /// The instance's true joints.
    Gt,
}

/// Arguments of `eval vae`.
#[derive(Args)]
pub struct VaeArgs {
    /// Run folder (its latest checkpoint) or one checkpoint folder.
    #[arg(long)]
    model: PathBuf,
    /// Dataset folder; its test instances are evaluated.
    #[arg(long)]
    data: PathBuf,
    /// Print the figures as one JSON object on stdout (nothing else goes to stdout).
    #[arg(long)]
    json: bool,
    /// Also write the JSON report (with every shape) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Points sampled on each predicted mesh.
    #[arg(long, default_value_t = 30_000)]
    samples: usize,
    /// Seed of the mesh sampling and the encoder's input resampling.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Joint origins and axes the decoder places the parts with.
    #[arg(long, value_enum, default_value = "predicted")]
    joints: Joints,
    /// Evaluate at most this many instances.
    #[arg(long)]
    instances: Option<usize>,
    /// Evaluate the train instances instead of the test ones (under-fitting or generalisation?).
    #[arg(long)]
    train_split: bool,
    /// Refine each encoded latent with this many Adam steps so that the decoded surface passes
    /// through the input cloud (the decoder fixed; generation decodes the fitted latent). 0: the
    /// encoder's latent, the paper's protocol
    #[arg(long, default_value_t = 0)]
    fit_latent: usize,
    /// Learning rate of --fit-latent
    #[arg(long, default_value_t = LatentFit::default().lr)]
    fit_lr: f32,
    /// Weight of the pull of --fit-latent back to the encoder's latent (squared distance)
    #[arg(long, default_value_t = LatentFit::default().pull)]
    fit_pull: f32,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Runs an evaluation command.
pub fn run(cmd: EvalCommand) -> Result<()> {
    match cmd {
        EvalCommand::Vae(a) => run_vae(a),
        EvalCommand::Pose(a) => run_pose(a),
        EvalCommand::Latent(a) => run_latent(a),
        EvalCommand::Recon(a) => run_recon(a),
        EvalCommand::Asdf(a) => run_asdf(a),
        EvalCommand::Summary(a) => crate::eval_summary::run(a),
    }
}

fn run_vae(a: VaeArgs) -> Result<()> {
    // Refused before the model is loaded.
    if !(a.fit_lr > 0.0 && a.fit_lr.is_finite() && a.fit_pull >= 0.0 && a.fit_pull.is_finite()) {
        anyhow::bail!("--fit-lr must be positive and --fit-pull at least 0 (got {} and {})", a.fit_lr, a.fit_pull);
    }
    let mut vae = TrainedVae::load(&a.model).with_context(|| format!("loading the KA-VAE {}", a.model.display()))?;
    a.mesh.apply(&mut vae)?;
    let opts = EvalVaeOptions {
        data: a.data.clone(),
        samples: a.samples,
        seed: a.seed,
        joints: match a.joints {
            Joints::Predicted => JointSource::Predicted,
            Joints::Gt => JointSource::GroundTruth,
        },
        max_instances: a.instances,
        split: if a.train_split { Split::Train } else { Split::Test },
        fit: LatentFit { iterations: a.fit_latent, lr: a.fit_lr, pull: a.fit_pull, ..LatentFit::default() },
    };
    let bar = Bar::new(&format!("evaluating the {} KA-VAE", vae.category()));
    let report = eval_vae(&vae, &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &report)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "KA-VAE {} (step {}) on {} {} instances of {} ({} joints, mesh {}^3 coarse to fine, {} samples; x1000, unit sphere)",
        report.category,
        report.step,
        report.instances,
        if a.train_split { "train" } else { "test" },
        report.data.display(),
        match report.joints {
            JointSource::Predicted => "predicted",
            JointSource::GroundTruth => "ground-truth",
        },
        report.mesh_nodes,
        report.samples
    );
    if report.fit.iterations > 0 {
        let f = &report.fit;
        println!("latent fitted to the input cloud: {} Adam steps, lr {}, pull {}, {} points (in the encode time)", f.iterations, f.lr, f.pull, f.points);
    }
    print_task("reconstruction", &report.reconstruction);
    print_per_instance(&report.shapes, Task::Reconstruction);
    match &report.generation {
        Some(g) => {
            print_task("generation", g);
            print_per_instance(&report.shapes, Task::Generation);
        }
        None => println!("generation: the test instances have no held-out joint state"),
    }
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

fn cd(c: &Option<Cd>) -> String {
    c.map(|c| format!("{:.3} / {:.3}", c.l1, c.l2)).unwrap_or_else(|| "-".into())
}

fn opt(v: Option<f64>, unit: &str) -> String {
    v.map(|v| format!("{v:.3} {unit}")).unwrap_or_else(|| "-".into())
}

/// Each instance's mean CD-w (L2) over its shapes of `task`: one instance outside the training
/// range can carry most of the mean.
fn print_per_instance(shapes: &[ShapeEval], task: Task) {
    let mut by: std::collections::BTreeMap<usize, Vec<f64>> = Default::default();
    for s in shapes.iter().filter(|s| s.task == task) {
        if let Some(c) = s.cd_w {
            by.entry(s.instance).or_default().push(c.l2);
        }
    }
    let rows: Vec<String> = by.iter().map(|(i, v)| format!("i{i:04} {:.3}", v.iter().sum::<f64>() / v.len() as f64)).collect();
    if !rows.is_empty() {
        println!("  CD-w L2 per instance: {}", rows.join(", "));
    }
}

fn print_task(name: &str, s: &TaskSummary) {
    println!("{name}: {} shapes", s.shapes);
    println!("  CD-w  L1 / L2   {}", cd(&s.cd_w));
    println!("  CD-s  L1 / L2   {}", cd(&s.cd_s));
    println!("  CD-m  L1 / L2   {}", cd(&s.cd_m));
    if s.empty_meshes + s.missing_static + s.missing_movable > 0 {
        println!(
            "  left out: {} empty meshes, {} without a static part, {} without a movable part",
            s.empty_meshes, s.missing_static, s.missing_movable
        );
    }
    println!("  segmentation accuracy {:.2} %", s.seg_accuracy * 100.0);
    println!(
        "  predicted SDF on the true surface: mean {:+.2} mm (negative: inflated), mean |.| {:.2} mm",
        s.surface_sdf_bias_mm, s.surface_sdf_mae_mm
    );
    println!(
        "  SDF sign at the samples: free space decoded inside {:.2} % (floating or filled-in surfaces), inside decoded outside {:.2} % (lost or thinned walls)",
        s.sdf_false_inside * 100.0,
        s.sdf_missed_inside * 100.0
    );
    println!(
        "  joint state error {} / {} (revolute / prismatic), axis error (signed) {}, position error {}",
        opt(s.joint_state_error_deg, "deg"),
        opt(s.joint_state_error_m, "m"),
        opt(s.joint_axis_error_deg, "deg"),
        opt(s.joint_position_error_m, "m")
    );
    println!("  time per shape: encode {:.1} ms, decode {:.0} ms, mesh {:.0} ms", s.encode_ms, s.decode_ms, s.mesh_ms);
}

fn run_pose(a: PoseArgs) -> Result<()> {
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

fn run_latent(a: LatentArgs) -> Result<()> {
    let mut vae = TrainedVae::load(&a.vae).with_context(|| format!("loading the KA-VAE {}", a.vae.display()))?;
    a.mesh.apply(&mut vae)?;
    let models = a
        .latent
        .iter()
        .map(|p| TrainedLatent::load(p).with_context(|| format!("loading the latent model {}", p.display())))
        .collect::<Result<Vec<_>>>()?;
    let cfg = models[0].config().sample.clone();
    let strided = a.strided_steps.unwrap_or(cfg.strided_steps);
    let opts = EvalLatentOptions {
        data: a.data.clone(),
        max_views: a.views,
        samples: a.samples.unwrap_or(cfg.samples).max(1),
        strided_steps: (strided > 0).then_some(strided),
        full: !a.no_full,
        mesh_samples: a.mesh_samples,
        seed: a.seed,
    };
    let refs: Vec<&TrainedLatent> = models.iter().collect();
    let bar = Bar::new(&format!("evaluating the {} latent models", vae.category()));
    let report = eval_latent(&vae, &refs, &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &report)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&without_per_view(serde_json::to_value(&report)?, "rows"))?);
        return Ok(());
    }
    println!(
        "latent completion, {} {} test views of {} (ground-truth pose; mesh {}^3; CD x1000, unit sphere, L1 / L2)",
        report.views,
        report.category,
        report.data.display(),
        report.mesh_nodes
    );
    let b = |s: &BucketSummary| {
        format!(
            "{:>3} views  CD-w {}  CD-s {}  CD-m {}{}",
            s.views,
            cd(&s.cd_w),
            cd(&s.cd_s),
            cd(&s.cd_m),
            if s.empty > 0 { format!("  ({} empty)", s.empty) } else { String::new() }
        )
    };
    for r in &report.rows {
        println!("{}: latent {:.0} ms ({:.0} denoiser calls), decode + mesh {:.0} ms", r.method, r.latent_ms, r.nfe, r.mesh_ms);
        println!("  all        {}", b(&r.all));
        for s in &r.buckets {
            println!("  {:>3}-{:<3} %  {}", (s.range[0] * 100.0) as u32, (s.range[1] * 100.0) as u32, b(s));
        }
    }
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

fn run_asdf(a: AsdfArgs) -> Result<()> {
    let asdf = TrainedAsdf::load(&a.model).with_context(|| format!("loading the A-SDF model {}", a.model.display()))?;
    let ours_dir = match (&a.models, a.no_ours) {
        (_, true) => None,
        (Some(d), false) => Some(d.clone()),
        (None, false) => Some(kinediff_recon::model_set::default_models_dir(asdf.category())).filter(|d| d.join("vae").exists()),
    };
    let loaded = match &ours_dir {
        Some(d) => Some((
            TrainedVae::load(&d.join("vae")).with_context(|| format!("loading the KA-VAE {}", d.join("vae").display()))?,
            TrainedLatent::load(&d.join("latent")).with_context(|| format!("loading the latent model {}", d.join("latent").display()))?,
        )),
        None => None,
    };
    let ours = loaded.as_ref().map(|(vae, latent)| {
        let s = latent.config().sample.clone();
        Ours { vae, latent, sampler: Sampler::Strided(s.strided_steps.max(1)), samples: s.samples.max(1) }
    });
    let opts = EvalAsdfOptions { data: a.data.clone(), max_views: a.views, mesh_samples: a.mesh_samples, seed: a.seed };
    let bar = Bar::new(&format!("evaluating the {} A-SDF baseline", asdf.category()));
    let report = eval_asdf(&asdf, ours.as_ref(), &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &report)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&without_per_view(serde_json::to_value(&report)?, "rows"))?);
        return Ok(());
    }
    println!(
        "A-SDF protocol, {} {} test views of {} (ground-truth pose; CD x1000, unit sphere, L1 / L2)",
        report.views,
        report.category,
        report.data.display()
    );
    for r in &report.rows {
        let mem = r.peak_rss_mb.map(|m| format!(", peak memory {m:.0} MB")).unwrap_or_default();
        println!("{}: fit {:.0} ms, mesh {:.0} ms a shape{mem}", r.method, r.fit_ms, r.mesh_ms);
        let [w, s, m] = &r.reconstruction;
        println!("  reconstruction {:>3} views  CD-w {}  CD-s {}  CD-m {}{}", r.views, cd(w), cd(s), cd(m), if r.empty > 0 { format!("  ({} empty)", r.empty) } else { String::new() });
        let [w, s, m] = &r.generation;
        println!("  generation     {:>3} views  CD-w {}  CD-s {}  CD-m {}", r.generation_views, cd(w), cd(s), cd(m));
        if r.joint_state_deg.is_some() || r.joint_state_cm.is_some() {
            println!("  fitted joint state error: {} / {}", opt(r.joint_state_deg, "deg"), opt(r.joint_state_cm, "cm"));
        }
    }
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

fn run_recon(a: ReconArgs) -> Result<()> {
    use kinediff_recon::eval_recon::{EvalReconOptions, ReconRow, eval_recon};
    let manifest = kinediff_data::dataset::Manifest::load(&a.data).with_context(|| format!("reading {}", a.data.display()))?;
    let mut models = crate::reconstruct_cmd::load_models(&manifest.category, a.models.as_deref())?;
    a.mesh.apply(&mut models.vae)?;
    let mut recon = kinediff_recon::ReconConfig::for_models(&models);
    recon.rounds = a.rounds;
    recon.seed = a.seed;
    recon.pose_modes = a.pose_modes.max(1);
    recon.mode_switch_ratio = a.mode_switch_ratio;
    recon.refine.max_rotation_deg = a.max_rotation_deg;
    let opts = EvalReconOptions { data: a.data.clone(), max_views: a.views, recon, mesh_samples: a.mesh_samples };
    let bar = Bar::new(&format!("reconstructing {} test views", models.category()));
    let report = eval_recon(&models, &opts, &bar).with_context(|| format!("evaluating on {}", a.data.display()))?;
    drop(bar);
    if let Some(path) = &a.report {
        kinediff_data::files::write_json(path, &report)?;
    }
    if a.json {
        let mut v = serde_json::to_value(&report)?;
        if let Some(o) = v.as_object_mut() {
            o.remove("per_view");
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!(
        "end-to-end reconstruction, {} {} test views of {} (camera frame; CD x1000, unit sphere, L1 / L2)",
        report.views,
        report.category,
        report.data.display()
    );
    let line = |r: &ReconRow| {
        println!(
            "  {:<8} {:>3} views  CD-w {}  CD-s {}  CD-m {}  rot {}  trans {}  joint {}{}",
            r.label,
            r.views,
            cd(&r.cd_w),
            cd(&r.cd_s),
            cd(&r.cd_m),
            r.rotation_deg.map(|s| format!("{:.2} deg", s.mean)).unwrap_or_else(|| "-".into()),
            r.translation_m.map(|s| format!("{:.4} m", s.mean)).unwrap_or_else(|| "-".into()),
            match (r.joint_state_deg, r.joint_state_m) {
                (Some(d), Some(m)) => format!("{:.2} deg / {:.4} m", d.mean, m.mean),
                (Some(d), None) => format!("{:.2} deg", d.mean),
                (None, Some(m)) => format!("{:.4} m", m.mean),
                (None, None) => "-".into(),
            },
            if r.empty > 0 { format!("  ({} empty)", r.empty) } else { String::new() }
        )
    };
    println!("refinement rounds:");
    report.by_round.iter().for_each(line);
    println!("visible ratio (after {} rounds):", a.rounds);
    report.by_visibility.iter().for_each(line);
    if a.pose_modes > 1 {
        let tried = report.per_view.iter().filter(|v| v.modes.len() > 1).count();
        let kept = report.per_view.iter().filter(|v| kinediff_recon::kept_mode(&v.modes, a.rounds, a.mode_switch_ratio) > 0).count();
        println!("pose modes: {tried} of {} views had a further mode to try; {kept} kept one", report.per_view.len());
    }
    let t = &report.times;
    println!(
        "time per view: {:.0} ms (pose {:.0}, latent {:.0}, refinement {:.0}, meshing {:.0})",
        t.total_ms(),
        t.pose_ms,
        t.latent_ms,
        t.refine_ms,
        t.mesh_ms
    );
    if let Some(path) = &a.report {
        println!("report: {}", path.display());
    }
    Ok(())
}

/// The JSON report without the per-view records of each entry of `list` (what `--json` prints;
/// `--report` keeps them).
fn without_per_view(mut v: serde_json::Value, list: &str) -> serde_json::Value {
    if let Some(items) = v.get_mut(list).and_then(|m| m.as_array_mut()) {
        for item in items {
            if let Some(o) = item.as_object_mut() {
                o.remove("per_view");
            }
        }
    }
    v
}
