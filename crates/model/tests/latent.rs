//! Latent module: a tiny run's loss falls for both methods, and resuming continues exactly.

mod common;
use common::*;
use kinediff_model::latent::train::{LatentLogLine, LatentMethod, LatentTrainOptions, train_latent};
use kinediff_model::{RunConfig, TrainOptions, train_vae};
use std::path::Path;

/// A tiny laptop dataset and a tiny KA-VAE trained on it.
fn setup() -> (tempfile::TempDir, std::path::PathBuf, std::path::PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("ds");
    small_dataset(&data, "laptop", (4, 3, 3, 8), 2000, 1000);
    let vae = tmp.path().join("vae");
    let opts = TrainOptions { data: data.clone(), out: vae.clone(), config: tiny_config(), resume: false, progress: false, stop_after: None };
    train_vae(&opts).unwrap();
    (tmp, data, vae)
}

fn options(vae: &Path, data: &Path, out: &Path, config: RunConfig, method: LatentMethod) -> LatentTrainOptions {
    LatentTrainOptions {
        vae: vae.to_path_buf(),
        data: data.to_path_buf(),
        out: out.to_path_buf(),
        config,
        method,
        resume: false,
        progress: false,
        stop_after: None,
    }
}

fn read_log(run: &Path) -> Vec<LatentLogLine> {
    std::fs::read_to_string(run.join("loss.jsonl")).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn tiny_runs_lose_loss_and_resume_exactly() {
    let (tmp, data, vae) = setup();
    for method in [LatentMethod::Diffusion, LatentMethod::Regression] {
        let mut cfg = tiny_config();
        let l = cfg.latent.as_mut().unwrap();
        l.train.steps = 150;
        l.train.checkpoint_every = 150;
        l.train.lr = 0.003;
        let out = tmp.path().join(method.kind());
        train_latent(&options(&vae, &data, &out, cfg, method)).unwrap();
        let log = read_log(&out);
        let mean = |v: &[LatentLogLine]| v.iter().map(|l| l.terms.total).sum::<f32>() / v.len() as f32;
        let (first, last) = (mean(&log[..15]), mean(&log[135..]));
        assert!(last < 0.7 * first, "{method:?}: loss {first} -> {last}");
    }
    // Killed after step 20 (last periodic checkpoint 15), resumed: the same log as straight through.
    let cfg = tiny_config();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    train_latent(&options(&vae, &data, &a, cfg.clone(), LatentMethod::Diffusion)).unwrap();
    let mut o = options(&vae, &data, &b, cfg.clone(), LatentMethod::Diffusion);
    o.stop_after = Some(20);
    train_latent(&o).unwrap();
    std::fs::remove_dir_all(b.join("checkpoints/step_00000020")).unwrap();
    let mut o = options(&vae, &data, &b, cfg, LatentMethod::Diffusion);
    o.resume = true;
    let s = train_latent(&o).unwrap();
    assert_eq!((s.start_step, s.end_step), (15, 30));
    let (la, lb) = (read_log(&a), read_log(&b));
    assert_eq!(la.len(), lb.len());
    for (x, y) in la.iter().zip(&lb) {
        assert!((x.terms.total - y.terms.total).abs() <= 1e-6 * x.terms.total.abs().max(1.0), "step {}", x.step);
    }
}
