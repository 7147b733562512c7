//! `kinediff demo`: the built-in demonstration on a synthetic default (no download, no training).
//!
//! Until the trained models land, the demo exercises the data pipeline end to end: one instance
//! of every category rendered from a tabletop depth camera (preview images), and a small laptop
//! dataset generated, written and checked.

use crate::progress::Bar;
use anyhow::Result;
use clap::Args;
use kinediff_data::Category;
use kinediff_data::dataset::{Existing, GenerateConfig, generate};
use kinediff_data::preview::{depth_with_points, hstack, shaded, three_quarter_view};
use kinediff_data::surface::sample_surface;
use kinediff_data::view::{ViewConfig, render_view};
use rand::SeedableRng;
use std::path::{Path, PathBuf};

/// Arguments of `demo`.
#[derive(Args)]
pub struct DemoArgs {
    /// Output folder (replaced if it holds an earlier demo).
    #[arg(long, default_value = "out/demo")]
    out: PathBuf,
    /// Seed of the synthetic objects and views.
    #[arg(long, default_value_t = 7)]
    seed: u64,
}

/// Runs the demo.
pub fn run(args: DemoArgs) -> Result<()> {
    let previews = args.out.join("previews");
    std::fs::create_dir_all(&previews)?;
    for cat in Category::ALL {
        let path = previews.join(format!("{cat}.png"));
        category_preview(cat, args.seed, &path)?;
        println!("preview of a {cat}: {}", path.display());
    }
    let data = args.out.join("laptop-data");
    let mut cfg = GenerateConfig::new("laptop", 3, 3, 1, args.seed);
    cfg.sdf.count = 20_000;
    cfg.surface_samples = 10_000;
    let bar = Bar::new("generating a small laptop dataset");
    let manifest = generate(&cfg, &data, Existing::Overwrite, &bar)?;
    drop(bar);
    let report = kinediff_data::inspect::inspect(&data)?;
    println!(
        "laptop dataset: {} ({} instances, {} views, {} files checked, {} problems)",
        data.display(),
        manifest.instances.len(),
        report.views,
        report.files_checked,
        report.problems.len()
    );
    println!("inspect it with: kinediff data inspect {}", data.display());
    Ok(())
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
