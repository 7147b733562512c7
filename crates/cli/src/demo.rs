//! `kinediff demo`: the built-in demonstration on a synthetic default (no download, no training).
//!
//! It draws one procedural instance of every category (preview images), then renders an unseen
//! laptop from a tabletop depth camera, writes the depth image as a user would have it (16-bit
//! PNG in millimetres) and reconstructs it with the pretrained laptop models committed in
//! `models/laptop`, comparing the result with the truth it was rendered from.

use crate::reconstruct_cmd::load_models;
use anyhow::{Context, Result};
use clap::Args;
use kinediff_data::Category;
use kinediff_data::preview::{depth_with_points, hstack, shaded, three_quarter_view};
use kinediff_data::surface::sample_surface;
use kinediff_data::view::{ViewConfig, render_view};
use kinediff_geom::transform::geodesic_angle;
use kinediff_recon::ReconConfig;
use kinediff_recon::outputs::Outputs;
use kinediff_recon::observation::{PinholeParams, read_observation};
use rand::SeedableRng;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Arguments of `demo`.
#[derive(Args, Serialize)]
pub struct DemoArgs {
    /// Output folder (replaced if it holds an earlier demo; a folder holding files kinediff
    /// did not write is refused).
    #[arg(long, default_value = "out/demo")]
    out: PathBuf,
    /// Seed of the synthetic objects and views.
    #[arg(long, default_value_t = 7)]
    seed: u64,
    /// Model set for the reconstruction (default: the committed laptop models).
    #[arg(long)]
    models: Option<PathBuf>,
}

/// Runs the demo. The whole output folder is written beside `--out` and put in place at the
/// end; an earlier demo there is replaced, a folder with files kinediff did not write refused.
pub fn run(args: DemoArgs) -> Result<()> {
    kinediff_data::output_folder::check_output(&args.out, true)?;
    // Load first: a missing or broken model set fails before anything is written.
    let models = load_models("laptop", args.models.as_deref())?;
    let mut report = None;
    crate::generate_cmd::write_atomically(&args.out, true, "demo", |tmp| {
        report = Some(write_demo(&args, &models, tmp)?);
        Ok(())
    })?;
    let DemoReport { lines, intr_text } = report.context("the demo wrote no report")?;
    for cat in Category::ALL {
        println!("preview of a {cat}: {}", args.out.join("previews").join(format!("{cat}.png")).display());
    }
    for l in lines {
        println!("{l}");
    }
    let (depth_png, mask_png, recon) =
        (args.out.join("input/depth.png"), args.out.join("input/mask.png"), args.out.join("reconstruction"));
    println!("input: {} (with mask.png and intrinsics.txt)", depth_png.display());
    println!("preview: {}", recon.join("preview.png").display());
    println!("result, meshes, GLB, URDF: {}", recon.display());
    println!(
        "the same from the command line: kinediff reconstruct --category laptop --input {} --mask {} --intrinsics {intr_text} --out OUT",
        depth_png.display(),
        mask_png.display()
    );
    println!("a page with a slider per joint: kinediff view {}", recon.display());
    Ok(())
}

/// What the demo prints once its folder is in place.
struct DemoReport {
    lines: Vec<String>,
    intr_text: String,
}

/// Writes the previews, the rendered input and the reconstruction into `dir`.
fn write_demo(args: &DemoArgs, models: &kinediff_recon::ModelSet, dir: &Path) -> Result<DemoReport> {
    let previews = dir.join("previews");
    std::fs::create_dir_all(&previews)?;
    for cat in Category::ALL {
        category_preview(cat, args.seed, &previews.join(format!("{cat}.png")))?;
    }

    // An unseen laptop, rendered as a depth camera would see it.
    let obj = Category::Laptop.instance(args.seed + 1000)?;
    let q_true: Vec<f32> = obj.tree().joints.iter().map(|j| j.limits[0] + 0.45 * (j.limits[1] - j.limits[0])).collect();
    let st = obj.at_state(&q_true)?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(args.seed);
    let surface = sample_surface(&st, 20_000, &mut rng)?;
    let view = render_view(&st, &surface, Category::Laptop.view_range(), &ViewConfig::default(), &mut rng)?;
    let input = dir.join("input");
    std::fs::create_dir_all(&input)?;
    let depth_png = input.join("depth.png");
    kinediff_data::files::write_depth_png(&depth_png, &view.depth, view.intrinsics.width, view.intrinsics.height)?;
    let mask_png = input.join("mask.png");
    let mask: Vec<u8> = view.label_image.iter().map(|l| if *l == kinediff_data::render::NO_PART { 0 } else { 255 }).collect();
    let mask_img = image::GrayImage::from_raw(view.intrinsics.width, view.intrinsics.height, mask).context("mask size")?;
    kinediff_data::files::encode_png(&mask_png, &image::DynamicImage::ImageLuma8(mask_img))?;
    let i = view.intrinsics;
    let intr = PinholeParams { fx: i.fx, fy: i.fy, cx: i.cx, cy: i.cy };
    let intr_text = format!("{},{},{},{}", i.fx, i.fy, i.cx, i.cy);
    std::fs::write(input.join("intrinsics.txt"), format!("{intr_text}\n"))?;

    // The same path as `kinediff reconstruct --input depth.png --intrinsics ... --mask mask.png`.
    let (points, source) = read_observation(&depth_png, Some(intr), Some(&mask_png))?;
    let cfg = ReconConfig::for_models(models);
    let out = Outputs::compute(models, &points, &cfg)?;
    let recon = dir.join("reconstruction");
    std::fs::create_dir_all(&recon)?;
    out.write(models, args, &points, &source, &[], &cfg, &kinediff_recon::twin::TwinConfig::default(), 0.0, &recon)?;

    let best = out.rec.best();
    let rot = geodesic_angle(&best.base.rot, &view.viewpoint.base_pose.rot).to_degrees();
    let trans = (best.base.trans - view.viewpoint.base_pose.trans).length();
    let t = &out.rec.times;
    let lines = vec![
        format!(
            "reconstructed the laptop from {} depth points in {:.0} ms (pose {:.0}, latent {:.0}, refinement {:.0}, meshing {:.0})",
            points.len(),
            t.total_ms(),
            t.pose_ms,
            t.latent_ms,
            t.refine_ms,
            t.mesh_ms
        ),
        format!(
            "against the truth: base rotation {rot:.2} deg, translation {:.1} mm, lid angle {:.2} deg (true {:.2})",
            trans * 1e3,
            best.q[0].to_degrees(),
            q_true[0].to_degrees()
        ),
    ];
    Ok(DemoReport { lines, intr_text })
}

/// Renders one instance of `cat` at a mid-range joint state into a three-panel preview PNG.
pub fn category_preview(cat: Category, seed: u64, path: &Path) -> Result<()> {
    let obj = cat.instance(seed)?;
    let q: Vec<f32> = obj.tree().joints.iter().map(|j| j.limits[0] + 0.55 * (j.limits[1] - j.limits[0])).collect();
    let st = obj.at_state(&q)?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let surface = sample_surface(&st, 20_000, &mut rng)?;
    let cfg = ViewConfig::default();
    let view = render_view(&st, &surface, cat.view_range(), &cfg, &mut rng)?;
    let left = depth_with_points(&view.depth, &view.intrinsics, &view.pixels, &view.labels);
    let cam: Vec<_> = st.part_meshes().iter().map(|m| m.transformed(&view.viewpoint.base_pose)).collect();
    let img = hstack(&[left, shaded(&cam, &view.intrinsics), three_quarter_view(&st, &view.intrinsics)]);
    crate::data_cmd::write_png(path, &img)
}
