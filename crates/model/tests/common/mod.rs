//! Fixtures of the model crate's integration tests: the tiny config and tiny datasets.
#![allow(dead_code)] // each test file uses its own subset

use kinediff_data::dataset::{Existing, GenerateConfig, Silent, generate};
use kinediff_model::RunConfig;
use std::path::Path;

/// `configs/tiny.toml`.
pub fn tiny_config() -> RunConfig {
    RunConfig::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).expect("tiny config")
}

/// Generates a small dataset of `category` into `dir` with 160 x 120 views.
pub fn small_dataset(dir: &Path, category: &str, (instances, states, views, seed): (usize, usize, usize, u64), sdf: usize, surface: usize) {
    let mut cfg = GenerateConfig::new(category, instances, states, views, seed);
    cfg.sdf.count = sdf;
    cfg.surface_samples = surface;
    cfg.view.intrinsics.width = 160;
    cfg.view.intrinsics.height = 120;
    cfg.view.intrinsics.fx = 150.0;
    cfg.view.intrinsics.fy = 150.0;
    cfg.view.intrinsics.cx = 80.0;
    cfg.view.intrinsics.cy = 60.0;
    generate(&cfg, dir, Existing::Refuse, &Silent).expect("small dataset");
}
