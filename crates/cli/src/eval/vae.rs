//! `kinediff eval vae`: the KA-VAE's reconstruction and generation figures.

use super::{cd, opt};
use crate::progress::Bar;
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use kinediff_data::dataset::Split;
use kinediff_model::TrainedVae;
use kinediff_model::shape_prior::eval::{EvalVaeOptions, JointSource, ShapeEval, Task, TaskSummary, eval_vae};
use kinediff_model::shape_prior::inference::LatentFit;
use std::path::PathBuf;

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
    #[command(flatten)]
    fit: crate::latent_fit_args::LatentFitArgs,
    #[command(flatten)]
    mesh: crate::mesh_args::MeshArgs,
}

/// Runs `kinediff eval vae`.
pub fn run(a: VaeArgs) -> Result<()> {
    // Refused before the model is loaded.
    let fit = a.fit.over(LatentFit::default())?;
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
        fit,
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
        println!(
            "latent fitted to the input cloud: {} Adam steps, lr {}, pull {}, {} points (in the encode time)",
            f.iterations, f.lr, f.pull, f.points
        );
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

/// Each instance's mean CD-w (L2) over its shapes of `task`: one instance outside the training
/// range can carry most of the mean.
fn print_per_instance(shapes: &[ShapeEval], task: Task) {
    let mut by: std::collections::BTreeMap<usize, Vec<f64>> = Default::default();
    for s in shapes.iter().filter(|s| s.task == task) {
        if let Some(c) = s.cd_w {
            by.entry(s.instance).or_default().push(c.l2);
        }
    }
    let rows: Vec<String> =
        by.iter().map(|(i, v)| format!("i{i:04} {:.3}", v.iter().sum::<f64>() / v.len() as f64)).collect();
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
    println!("  part meshes: {}", crate::eval::topology_line(&s.parts));
}
