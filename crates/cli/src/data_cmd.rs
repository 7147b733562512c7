//! `kinediff data ...`: dataset generation, inspection and previews.

use crate::progress::Bar;
use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use kinediff_data::dataset::{Existing, GenerateConfig, Manifest, ViewMeta, generate};
use kinediff_data::files::{npz_array, open_npz, read_depth_png, read_json};
use kinediff_data::preview::{depth_with_points, hstack, shaded, three_quarter_view};
use kinediff_data::sensor_noise::SensorNoise;
use kinediff_data::{Category, ObjectInfo};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Dataset commands.
#[derive(Subcommand)]
pub enum DataCommand {
    /// Generates a synthetic single-view dataset (SDF samples, surface samples, depth views).
    Generate(GenerateArgs),
    /// Summarises a dataset and checks every file it names.
    Inspect(InspectArgs),
    /// Draws a view's points over its depth image beside renderings of the complete object.
    Preview(PreviewArgs),
    /// Measures generation speed per (instance, state): surface, SDF and view phases, and the
    /// whole job with files, on one thread and on all cores.
    Bench(BenchArgs),
    /// Audits the SDF targets per part: the share of samples inside, stored signs near the walls
    /// against the winding number of the posed tessellation, and wall thickness against the
    /// meshing lattice's finest cell.
    Audit(crate::data_audit_cmd::AuditArgs),
}

/// Arguments of `data bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// Category to time.
    #[arg(long, default_value = "laptop")]
    category: String,
    /// Number of (instance, state) jobs timed.
    #[arg(long, default_value_t = 8)]
    jobs: usize,
    /// SDF samples per job.
    #[arg(long, default_value_t = 100_000)]
    sdf_samples: usize,
    /// Print the figures as JSON.
    #[arg(long)]
    json: bool,
}

/// Arguments of `data generate`.
#[derive(Args)]
pub struct GenerateArgs {
    /// Category: laptop, eyeglasses, dishwasher, scissors, drawer, box, stapler, cutter (with
    /// --urdf: any name for the imported object).
    #[arg(long)]
    category: String,
    /// Number of object instances (train/test split by instance).
    #[arg(long, default_value_t = 10)]
    instances: usize,
    /// Joint states per instance (a share are drawn from held-out bands).
    #[arg(long, default_value_t = 8)]
    states: usize,
    /// Single views per (instance, state).
    #[arg(long, default_value_t = 2)]
    views: usize,
    /// Master seed: the same seed gives a byte-identical dataset.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Import PartNet-Mobility URDF objects instead of procedural ones (repeat for several;
    /// each is one instance).
    #[arg(long)]
    urdf: Vec<PathBuf>,
    /// SDF samples per (instance, state).
    #[arg(long, default_value_t = 100_000)]
    sdf_samples: usize,
    /// Fraction of the SDF samples drawn near the surface; the rest are uniform in the unit
    /// sphere and are what keeps the learned field from floating surfaces in free space.
    #[arg(long, default_value_t = 0.95)]
    sdf_near_fraction: f32,
    /// Ground-truth surface samples per (instance, state).
    #[arg(long, default_value_t = 30_000)]
    surface_samples: usize,
    /// Fraction of instances held out for testing.
    #[arg(long, default_value_t = 0.2)]
    test_fraction: f32,
    /// Apply the Kinect-like depth noise model (axial noise, edge dropout, 1 mm quantisation).
    #[arg(long)]
    noise: bool,
    /// Replace a dataset kinediff generated (once the new one is complete; never a folder
    /// holding files kinediff did not write, the current folder, one holding it, or home).
    #[arg(long, conflicts_with = "resume")]
    force: bool,
    /// Finish an interrupted run with the same settings, keeping finished states.
    #[arg(long)]
    resume: bool,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Arguments of `data inspect`.
#[derive(Args)]
pub struct InspectArgs {
    /// Dataset folder.
    dir: PathBuf,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
}

/// Arguments of `data preview`.
#[derive(Args)]
pub struct PreviewArgs {
    /// Dataset folder.
    dir: PathBuf,
    /// View id, e.g. i0000_s00_v00 (default: the first view).
    #[arg(long)]
    sample: Option<String>,
    /// Output PNG.
    #[arg(long)]
    out: PathBuf,
}

/// Runs a data command.
pub fn run(cmd: DataCommand) -> Result<()> {
    match cmd {
        DataCommand::Generate(a) => run_generate(a),
        DataCommand::Inspect(a) => run_inspect(a),
        DataCommand::Preview(a) => run_preview(a),
        DataCommand::Bench(a) => run_bench(a),
        DataCommand::Audit(a) => crate::data_audit_cmd::run(a),
    }
}

fn run_generate(a: GenerateArgs) -> Result<()> {
    let instances = if a.urdf.is_empty() { a.instances } else { a.urdf.len() };
    if a.urdf.is_empty() {
        Category::parse(&a.category)?;
    }
    let mut cfg = GenerateConfig::new(&a.category, instances, a.states, a.views, a.seed);
    cfg.urdf = a.urdf.iter().map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone())).collect();
    cfg.sdf.count = a.sdf_samples;
    cfg.sdf.near_fraction = a.sdf_near_fraction;
    cfg.surface_samples = a.surface_samples;
    cfg.test_fraction = a.test_fraction;
    if a.noise {
        cfg.view.noise = Some(SensorNoise::default());
    }
    let existing = if a.force {
        Existing::Overwrite
    } else if a.resume {
        Existing::Resume
    } else {
        Existing::Refuse
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads.unwrap_or(0)).build()?;
    let t = Instant::now();
    let bar = Bar::new(&format!("generating {}", a.category));
    let manifest = pool.install(|| generate(&cfg, &a.out, existing, &bar))?;
    drop(bar);
    let views = manifest.views().count();
    println!(
        "wrote {} instances x {} states ({} views) to {} in {:.1} s",
        manifest.instances.len(),
        cfg.states,
        views,
        a.out.display(),
        t.elapsed().as_secs_f64()
    );
    println!("next: kinediff data inspect {}", a.out.display());
    Ok(())
}

fn run_inspect(a: InspectArgs) -> Result<()> {
    let r = kinediff_data::inspect::inspect(&a.dir)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        println!(
            "dataset {} — category {} ({}), parts: {}",
            a.dir.display(),
            r.category,
            r.generator,
            r.part_names.join(", ")
        );
        println!("instances: {} train, {} test", r.instances[0], r.instances[1]);
        println!("joint states: {} training, {} held out; views: {}", r.states[0], r.states[1], r.views);
        for (name, tr, ho) in &r.joint_ranges {
            println!(
                "  joint {name}: training [{:.3}, {:.3}] mean {:.3}; held-out [{:.3}, {:.3}]",
                tr.min, tr.max, tr.mean, ho.min, ho.max
            );
        }
        let p = &r.points_per_view;
        println!("points per view: min {:.0}, mean {:.0}, max {:.0}", p.min, p.mean, p.max);
        println!(
            "SDF samples per state: {:.0} outside / {:.0} inside (mean)",
            r.sdf_pos_neg.0.mean, r.sdf_pos_neg.1.mean
        );
        println!("visible ratio histogram (0.0 .. 1.0, 10 bins):");
        let max = r.visible_ratio_histogram.iter().copied().max().unwrap_or(1).max(1);
        for (i, c) in r.visible_ratio_histogram.iter().enumerate() {
            println!("  {:.1}-{:.1} {:>6} {}", i as f32 / 10.0, (i + 1) as f32 / 10.0, c, "#".repeat(c * 40 / max));
        }
        println!("files checked: {}", r.files_checked);
    }
    if !r.problems.is_empty() {
        for p in r.problems.iter().take(20) {
            eprintln!("problem: {p}");
        }
        bail!("{} problem(s) found in {}", r.problems.len(), a.dir.display());
    }
    if !a.json {
        println!("all files present and well-formed");
    }
    Ok(())
}

fn run_preview(a: PreviewArgs) -> Result<()> {
    let m = Manifest::load(&a.dir)?;
    let (inst, state, view) = match &a.sample {
        Some(id) => m
            .find_view(id)
            .with_context(|| format!("no view '{id}' in {}; ids look like i0000_s00_v00", a.dir.display()))?,
        None => m.views().next().context("the dataset has no view")?,
    };
    let img = preview_view(&a.dir, &m, inst.object.as_str(), &state.q, &view.meta, &view.npz, &view.depth_png)?;
    write_png(&a.out, &img)?;
    println!(
        "wrote {} (left: depth with points coloured by part; middle: complete object from the same camera; right: three-quarter view)",
        a.out.display()
    );
    Ok(())
}

/// Builds the three-panel preview of one view.
pub fn preview_view(
    dir: &Path,
    m: &Manifest,
    object: &str,
    q: &[f32],
    meta: &str,
    npz: &str,
    depth_png: &str,
) -> Result<image::RgbImage> {
    let meta_path = dir.join(meta);
    let meta: ViewMeta = read_json(&meta_path)?;
    meta.intrinsics.validate().with_context(|| format!("{}: field 'intrinsics'", meta_path.display()))?;
    let depth_path = dir.join(depth_png);
    let (depth, w, h) = read_depth_png(&depth_path)?;
    if (w, h) != (meta.intrinsics.width, meta.intrinsics.height) {
        bail!(
            "{}: the depth image is {w}x{h} but {} records a {}x{} camera",
            depth_path.display(),
            meta_path.display(),
            meta.intrinsics.width,
            meta.intrinsics.height
        );
    }
    let npz_path = dir.join(npz);
    let mut f = open_npz(&npz_path)?;
    let points = npz_array::<f32>(&mut f, &npz_path, "points")?;
    let labels = npz_array::<u8>(&mut f, &npz_path, "labels")?;
    if points.ndim() != 2 || points.shape()[1] != 3 || labels.len() != points.shape()[0] {
        bail!(
            "{}: array 'points' has shape {:?} and 'labels' {} values; expected [N, 3] and N",
            npz_path.display(),
            points.shape(),
            labels.len()
        );
    }
    let intr = meta.intrinsics;
    let mut pixels = Vec::with_capacity(labels.len());
    let mut labs = Vec::with_capacity(labels.len());
    for (row, l) in points.outer_iter().zip(labels.iter()) {
        let p = glam::Vec3::new(row[0], row[1], row[2]);
        if let Some((u, v)) = intr.project(p) {
            let (u, v) = (u.round(), v.round());
            if u >= 0.0 && v >= 0.0 && (u as u32) < intr.width && (v as u32) < intr.height {
                pixels.push([u as u32, v as u32]);
                labs.push(*l as u32);
            }
        }
    }
    let left = depth_with_points(&depth, &intr, &pixels, &labs);
    let object = rebuild_object(dir, m, object)?;
    let st = object.at_state(q)?;
    let cam: Vec<_> = st.part_meshes().iter().map(|mm| mm.transformed(&meta.viewpoint.base_pose)).collect();
    let middle = shaded(&cam, &intr);
    let right = three_quarter_view(&st, &intr);
    Ok(hstack(&[left, middle, right]))
}

/// Rebuilds an instance's geometry from the dataset's config (procedural seed or URDF path).
fn rebuild_object(dir: &Path, m: &Manifest, object: &str) -> Result<kinediff_data::ArticulatedObject> {
    let info: ObjectInfo = read_json(&dir.join(object))?;
    let inst = m.instances.iter().find(|i| i.object == object).context("instance not in manifest")?;
    if let Some(path) = m.urdf_of(dir, inst.id) {
        return Ok(kinediff_data::urdf::load_urdf(&path, Some(&m.category))?);
    }
    let obj = Category::parse(&info.category)?.instance(inst.seed)?;
    Ok(obj)
}

/// Writes a PNG atomically.
pub fn write_png(path: &Path, img: &image::RgbImage) -> Result<()> {
    kinediff_data::files::encode_png(path, &image::DynamicImage::ImageRgb8(img.clone()))?;
    Ok(())
}

fn run_bench(a: BenchArgs) -> Result<()> {
    use kinediff_data::sdf_samples::sample_sdf;
    use kinediff_data::surface::sample_surface;
    use kinediff_data::view::render_view;
    use rand::SeedableRng;
    let cat = Category::parse(&a.category)?;
    if a.jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    let mut cfg = GenerateConfig::new(cat.name(), a.jobs, 1, 1, 0);
    cfg.sdf.count = a.sdf_samples;
    cfg.heldout_fraction = 0.0;
    cfg.test_fraction = 0.0;
    let objects = kinediff_data::dataset::build_objects(&cfg)?;
    // Phase timings, one thread, in memory.
    let (mut t_surface, mut t_sdf, mut t_view) = (0.0, 0.0, 0.0);
    for (seed, obj) in &objects {
        let q: Vec<f32> = obj.tree().joints.iter().map(|j| 0.5 * (j.limits[0] + j.limits[1])).collect();
        let st = obj.at_state(&q)?;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(*seed);
        let t = Instant::now();
        let surface = sample_surface(&st, cfg.surface_samples, &mut rng)?;
        t_surface += t.elapsed().as_secs_f64();
        let t = Instant::now();
        std::hint::black_box(sample_sdf(&st, &surface, obj.info.scale, &cfg.sdf, &mut rng)?);
        t_sdf += t.elapsed().as_secs_f64();
        let t = Instant::now();
        std::hint::black_box(render_view(&st, &surface, cat.view_range(), &cfg.view, &mut rng)?);
        t_view += t.elapsed().as_secs_f64();
    }
    let n = a.jobs as f64;
    // Whole jobs with files written, one thread and all cores.
    let mut whole = Vec::new();
    for threads in [1, 0] {
        let tmp = tempfile::tempdir()?;
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
        let t = Instant::now();
        pool.install(|| generate(&cfg, &tmp.path().join("ds"), Existing::Refuse, &kinediff_data::dataset::Silent))?;
        whole.push((pool.current_num_threads(), t.elapsed().as_secs_f64() / n));
    }
    let report = serde_json::json!({
        "category": cat.name(),
        "jobs": a.jobs,
        "sdf_samples": a.sdf_samples,
        "surface_samples": cfg.surface_samples,
        "image": [cfg.view.intrinsics.width, cfg.view.intrinsics.height],
        "seconds_per_job_single_thread": {
            "surface_samples": t_surface / n, "sdf_samples": t_sdf / n, "view": t_view / n,
            "total_in_memory": (t_surface + t_sdf + t_view) / n,
            "with_files": whole[0].1,
        },
        "seconds_per_job_all_cores": whole[1].1,
        "threads_all_cores": whole[1].0,
    });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "{} jobs of {} ({} SDF samples, {} surface samples, one {}x{} view each):",
            a.jobs, cat, a.sdf_samples, cfg.surface_samples, cfg.view.intrinsics.width, cfg.view.intrinsics.height
        );
        println!(
            "  single thread: surface {:.3} s + SDF {:.3} s + view {:.3} s = {:.3} s per job in memory; {:.3} s with files",
            t_surface / n,
            t_sdf / n,
            t_view / n,
            (t_surface + t_sdf + t_view) / n,
            whole[0].1
        );
        println!("  all cores ({} threads): {:.3} s per job with files", whole[1].0, whole[1].1);
    }
    Ok(())
}
