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

#[test]
fn scaled_views_carry_the_targets_of_their_scale_and_a_category_table_switches_it_on() {
    use kinediff_model::latent::config::scale_levels;
    use kinediff_model::latent::data::LatentDataset;
    use kinediff_model::pose::data::PoseSelection;
    use kinediff_model::shape_prior::inference::TrainedVae;
    let (tmp, data, vae_dir) = setup();
    let vae = TrainedVae::load(&vae_dir).unwrap();
    let plain = LatentDataset::load(&data, PoseSelection::Training, 16, &vae).unwrap();
    let levels = scale_levels([0.5, 2.0]);
    assert_eq!(levels.len(), kinediff_model::latent::config::SCALE_LEVELS);
    assert!((levels[0] - 0.5).abs() < 1e-6 && (levels[levels.len() - 1] - 2.0).abs() < 1e-5, "{levels:?}");
    let scaled = plain.clone().with_scales(&data, levels.clone(), &vae).unwrap();
    // Every (instance, state) has one target per level, each the encoding of the scaled cloud:
    // a larger object is another code.
    for (key, zs) in &scaled.scaled_targets {
        assert_eq!(zs.len(), levels.len());
        assert!(zs[0] != zs[levels.len() - 1] && zs[0] != plain.targets[key], "{key:?}");
    }
    // The same views and poses as the unscaled batch, each scaled by one of the levels, with
    // that level's target.
    let stats = scaled.stats();
    let (a, b) = (plain.batch(1, 3, 8, 64, (2.0, 0.01), &stats), scaled.batch(1, 3, 8, 64, (2.0, 0.01), &stats));
    let d = vae.latent_dim();
    let mut used = std::collections::BTreeSet::new();
    for (i, (ca, cb)) in a.clouds.iter().zip(&b.clouds).enumerate() {
        let k = (0..levels.len())
            .find(|&k| ca.iter().zip(cb).all(|(p, q)| (*p * levels[k] - *q).length() <= 1e-5 * (1.0 + q.length())))
            .unwrap_or_else(|| panic!("view {i} is at none of the levels"));
        used.insert(k);
        let zb = &b.target[i * d..(i + 1) * d];
        let found = scaled.scaled_targets.values().any(|zs| stats.normalise(&zs[k]).iter().zip(zb).all(|(x, y)| (x - y).abs() < 1e-6));
        assert!(found, "view {i}: its target is not a level-{k} target");
    }
    assert!(used.len() > 1, "one level for the whole batch: {used:?}");

    // `[category.laptop.latent_train]` reaches the laptop's latent run, and is refused without a [latent].
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
    let with = RunConfig::from_toml(&format!("{text}\n[category.laptop.latent_train]\nscale_augmentation = [0.8, 1.25]\n"), Path::new("x.toml")).unwrap();
    let resolved = with.for_category("laptop").unwrap();
    assert_eq!(resolved.latent.as_ref().unwrap().train.scale_augmentation, Some([0.8, 1.25]));
    assert_eq!(with.for_category("box").unwrap().latent, tiny_config().latent);
    let out = tmp.path().join("scaled-run");
    let mut cfg = with.clone();
    cfg.latent.as_mut().unwrap().train.steps = 5;
    train_latent(&options(&vae_dir, &data, &out, cfg, LatentMethod::Diffusion)).unwrap();
    let saved = RunConfig::load(&out.join("config.toml")).unwrap();
    assert_eq!(saved.latent.unwrap().train.scale_augmentation, Some([0.8, 1.25]));
    let e = RunConfig::from_toml(
        &format!("{}\n[category.laptop.latent_train]\nscale_augmentation = [1.25, 0.8]\n", text),
        Path::new("x.toml"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("x.toml") && e.contains("latent_train"), "{e}");
}
