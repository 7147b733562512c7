//! KA-VAE: training, checkpoints, resumption, refusals and the part-frame mapping, on a tiny
//! generated laptop dataset and `configs/tiny.toml`.

use glam::Vec3;
use kinediff_data::ObjectInfo;
mod common;
use common::*;
use kinediff_data::dataset::Manifest;
use kinediff_data::files::read_json;
use kinediff_geom::{Joint, JointKind, KinematicTree};
use kinediff_model::burn::prelude::*;
use kinediff_model::nn::kinematics::Kinematics;
use kinediff_model::nn::part_frames::{JointParams, part_frames};
use kinediff_model::shape_prior::config::SdfClampMode;
use kinediff_model::shape_prior::data::{Selection, VaeDataset};
use kinediff_model::shape_prior::inference::LatentFit;
use kinediff_model::shape_prior::loss::clamp_prediction;
use kinediff_model::shape_prior::size_frame::MAX_LOG_ASPECT;
use kinediff_model::shape_prior::train::{VaeLogLine, run_identity};
use kinediff_model::training::checkpoint::{
    CheckpointHeader, RunIdentity, latest_checkpoint, read_checkpoint_info, write_checkpoint,
};
use kinediff_model::training::model_kind::{KA_VAE_KIND, LATENT_DIFFUSION_KIND};
use kinediff_model::{KaVae, ModelError, RunConfig, TrainOptions, train_vae};
use rand::{Rng, SeedableRng};
use std::path::{Path, PathBuf};

/// A 3-instance, 3-state laptop dataset in a fresh temporary folder (about 0.1 s).
fn dataset() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    small_dataset(dir.path(), "laptop", (3, 3, 1, 11), 3000, 2000);
    dir
}

fn options(data: &Path, out: &Path, config: RunConfig) -> TrainOptions {
    TrainOptions {
        data: data.to_path_buf(),
        out: out.to_path_buf(),
        config,
        resume: false,
        progress: false,
        stop_after: None,
    }
}

fn read_log(run: &Path) -> Vec<VaeLogLine> {
    std::fs::read_to_string(run.join("loss.jsonl")).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

/// Outputs of a model (posterior means, part SDFs, logits, heads) on a fixed batch, flattened.
fn outputs(data: &Path, model: &KaVae, device: &Device) -> Vec<f32> {
    let data = VaeDataset::load(data, Selection::All).unwrap();
    let b = data.batch(99, 0, 3, 200, 100).to_tensors(device);
    let out = model.forward(b.cloud, b.state_norm, b.query, &b.params, None, None);
    let mut v: Vec<f32> = out.mu.try_into_vec_as().unwrap();
    v.extend(out.logvar.try_into_vec_as::<f32>().unwrap());
    v.extend(out.decoded.part_sdf.try_into_vec_as::<f32>().unwrap());
    v.extend(out.decoded.seg_logits.try_into_vec_as::<f32>().unwrap());
    v.extend(out.state.try_into_vec_as::<f32>().unwrap());
    v.extend(out.joint_origin.try_into_vec_as::<f32>().unwrap());
    v.extend(out.joint_axis.try_into_vec_as::<f32>().unwrap());
    v
}

/// The last checkpoint of `run`, loaded, written again under `tmp` and re-loaded: its outputs are
/// finite and the same bit for bit.
fn reloads_exactly(
    data: &Path,
    run: &Path,
    tmp: &Path,
    device: &Device,
) -> (KaVae, kinediff_model::training::checkpoint::CheckpointInfo) {
    let (trained, info) = KaVae::load_checkpoint(&latest_checkpoint(run).unwrap().unwrap(), None, device).unwrap();
    let out = outputs(data, &trained, device);
    assert!(out.iter().all(|v| v.is_finite()));
    let dir = write_checkpoint(&tmp.join("again"), &info.header, &info.config, &serde_json::json!({}), &trained, None)
        .unwrap();
    let (back, _) = KaVae::load_checkpoint(&dir, None, device).unwrap();
    assert_eq!(out, outputs(data, &back, device));
    (trained, info)
}

fn max_abs_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max)
}

#[test]
fn configs_parse_and_typos_are_refused() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs");
    for name in ["tiny", "cpu", "gpu"] {
        RunConfig::load(&root.join(format!("{name}.toml"))).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    let text = std::fs::read_to_string(root.join("tiny.toml")).unwrap();
    let err =
        RunConfig::from_toml(&text.replace("latent_dim", "latnt_dim"), Path::new("x.toml")).unwrap_err().to_string();
    assert!(err.contains("x.toml") && err.contains("latnt_dim"), "{err}");
    let err = RunConfig::from_toml(&text.replace("batch_size = 4", "batch_size = 0"), Path::new("x.toml"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("train.batch_size"), "{err}");
    let err =
        RunConfig::from_toml(&text.replace("lr = 0.002", "lr = -1.0"), Path::new("x.toml")).unwrap_err().to_string();
    assert!(err.contains("train.lr"), "{err}");
    // The hash ignores run length and device, but not the model or the loss.
    let a = tiny_config();
    let mut b = a.clone();
    b.train.steps = 1000;
    assert_eq!(a.identity_hash(), b.identity_hash());
    b.train.beta = 0.01;
    assert_ne!(a.identity_hash(), b.identity_hash());
}

/// The latent run beside a set's `vae/`.
fn entry_latent(vae: &Path) -> PathBuf {
    vae.parent().unwrap().join("latent")
}

#[test]
fn the_cpu_config_names_every_committed_model_and_the_default_sdf_clamp_keeps_it() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let cpu = RunConfig::load(&root.join("configs/cpu.toml")).unwrap();
    // Each committed KA-VAE was trained with configs/cpu.toml resolved for its category, so
    // `models/make.sh` and the bench resume it rather than refuse it.
    let mut checked = Vec::new();
    for entry in std::fs::read_dir(root.join("models")).unwrap() {
        let dir = entry.unwrap().path().join("vae");
        if !dir.join("header.json").is_file() {
            continue;
        }
        let info = kinediff_model::training::checkpoint::read_checkpoint_info(&dir, &[KA_VAE_KIND]).unwrap();
        let cat = info.header.category.clone();
        assert_eq!(cpu.for_category(&cat).unwrap().identity_hash(), info.header.config_hash, "{}", dir.display());
        // Its latent model too, with the category's `[category.C.latent_train]` applied.
        let latent = entry_latent(&dir);
        let l = kinediff_model::training::checkpoint::read_checkpoint_info(&latent, &[LATENT_DIFFUSION_KIND]).unwrap();
        let want = kinediff_model::training::run_config::config_hash_for(LATENT_DIFFUSION_KIND, &cpu.for_category(&cat).unwrap());
        assert_eq!(want, l.header.config_hash, "{}", latent.display());
        checked.push(cat);
    }
    assert!(checked.iter().any(|c| c == "laptop") && checked.iter().any(|c| c == "stapler"), "{checked:?}");
    // The stapler is size-normalised through its category tables; the laptop trains with [model] as is.
    assert_ne!(cpu.for_category("stapler").unwrap().identity_hash(), cpu.identity_hash());
    assert_eq!(cpu.for_category("laptop").unwrap().identity_hash(), cpu.identity_hash());
    let text = std::fs::read_to_string(root.join("configs/cpu.toml")).unwrap();
    let with = |mode: &str| {
        let t = text.replacen("sign_weight = 1.0\n", &format!("sign_weight = 1.0\nsdf_clamp_mode = \"{mode}\"\n"), 1);
        RunConfig::from_toml(&t, Path::new("x.toml")).unwrap()
    };
    assert_eq!(with("deepsdf").identity_hash(), cpu.identity_hash());
    let one_sided = with("one_sided");
    assert_eq!(one_sided.train.sdf_clamp_mode, SdfClampMode::OneSided);
    assert_ne!(one_sided.identity_hash(), cpu.identity_hash());
    let err = RunConfig::from_toml(
        &text.replacen("sign_weight = 1.0\n", "sign_weight = 1.0\nsdf_clamp_mode = \"both\"\n", 1),
        Path::new("x.toml"),
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("x.toml") && err.contains("both"), "{err}");
}

#[test]
fn a_category_override_changes_that_category_alone_and_typos_are_refused() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs");
    let text = std::fs::read_to_string(root.join("tiny.toml")).unwrap();
    let plain = RunConfig::from_toml(&text, Path::new("x.toml")).unwrap();
    let with = RunConfig::from_toml(
        &format!(
            "{text}\n[category.box.model]\nfourier_sigma = 2.0\nlatent_every_layer = true\n\n[category.box.train]\nscale_augmentation = [0.7, 1.25]\n"
        ),
        Path::new("x.toml"),
    )
    .unwrap();
    let bx = with.for_category("box").unwrap();
    assert_eq!(bx.model.fourier_sigma, 2.0);
    assert!(bx.model.latent_every_layer && bx.category.is_empty());
    assert_eq!(bx.train.scale_augmentation, Some([0.7, 1.25]));
    assert_ne!(bx.identity_hash(), plain.identity_hash());
    // Another category trains with the config as written, fingerprint included.
    let laptop = with.for_category("laptop").unwrap();
    assert_eq!(laptop, plain.for_category("laptop").unwrap());
    assert_eq!(laptop.identity_hash(), plain.identity_hash());
    for (table, bad, named) in [
        ("model", "fourier_sigmaa = 2.0", "fourier_sigmaa"),
        ("model", "fourier_sigma = -1.0", "fourier_sigma"),
        ("train", "scale_augmentaton = [1.0, 1.0]", "scale_augmentaton"),
        ("train", "scale_augmentation = [1.2, 0.8]", "scale_augmentation"),
        ("train", "hard_sample_weight = 1.0", "hard_sample_weight"),
    ] {
        let err = RunConfig::from_toml(&format!("{text}\n[category.box.{table}]\n{bad}\n"), Path::new("x.toml"))
            .unwrap_err()
            .to_string();
        let at = format!("category.box.{table}");
        assert!(err.contains("x.toml") && err.contains(&at) && err.contains(named), "{err}");
    }
}

#[test]
fn scale_augmentation_scales_each_pair_exactly_and_keeps_the_pairs() {
    let ds = dataset();
    let mut data = VaeDataset::load(ds.path(), Selection::Training).unwrap();
    let plain = data.batch(7, 2, 6, 50, 40);
    data.scale_augmentation = Some([0.5, 2.0]);
    let scaled = data.batch(7, 2, 6, 50, 40);
    assert_eq!(plain.pairs, scaled.pairs);
    assert_eq!((&plain.labels, &plain.state_norm, &plain.axis), (&scaled.labels, &scaled.state_norm, &scaled.axis));
    let ratio = |a: &[f32], b: &[f32]| -> f32 {
        let (i, _) = a.iter().enumerate().max_by(|x, y| x.1.abs().total_cmp(&y.1.abs())).unwrap();
        b[i] / a[i]
    };
    let mut factors = Vec::new();
    for b in 0..6 {
        let span = |v: &Vec<f32>, n: usize| v[b * n..(b + 1) * n].to_vec();
        let (c0, c1) = (span(&plain.cloud, 150), span(&scaled.cloud, 150));
        let s = ratio(&c0, &c1);
        assert!((0.5..=2.0).contains(&s), "{s}");
        for (a, b2, n) in [
            (&plain.cloud, &scaled.cloud, 150),
            (&plain.query, &scaled.query, 120),
            (&plain.part_sdf, &scaled.part_sdf, 80),
            (&plain.origin, &scaled.origin, 3),
        ] {
            for (x, y) in span(a, n).iter().zip(span(b2, n)) {
                assert!((x * s - y).abs() <= 1e-5 * (1.0 + y.abs()), "pair {b}: {x} * {s} != {y}");
            }
        }
        let (z0, z1) = (span(&plain.size, 6), span(&scaled.size, 6));
        assert!((0..3).all(|i| (z0[i] * s - z1[i]).abs() < 1e-5), "the centre scales");
        assert!((3..6).all(|i| (z0[i] + s.ln() - z1[i]).abs() < 1e-5), "ln h shifts by ln s");
        factors.push(s);
    }
    assert!(factors.windows(2).any(|w| (w[0] - w[1]).abs() > 1e-3), "each pair draws its own factor: {factors:?}");
}

#[test]
fn latent_every_layer_decodes_differently_and_saves_and_loads_exactly() {
    let ds = dataset();
    let d = ds.path();
    let device = Device::flex();
    let kin = VaeDataset::load(d, Selection::All).unwrap().kinematics;
    let mut cfg = tiny_config();
    let first_only = KaVae::new(&cfg.model, &kin, cfg.train.seed, &device);
    cfg.model.latent_every_layer = true;
    let fresh = KaVae::new(&cfg.model, &kin, cfg.train.seed, &device);
    assert!(max_abs_diff(&outputs(d, &fresh, &device), &outputs(d, &first_only, &device)) > 1e-4);
    // Trained a few steps, written, re-loaded: the same numbers, bit for bit.
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let mut o = options(d, &run, cfg);
    o.stop_after = Some(2);
    train_vae(&o).unwrap();
    let (trained, info) = reloads_exactly(d, &run, tmp.path(), &device);
    assert!(info.config.model.latent_every_layer && !trained.omega().size_normalised());
}

#[test]
fn a_size_normalised_model_learns_the_rest_box_and_saves_and_loads_exactly() {
    let ds = dataset();
    let d = ds.path();
    let device = Device::flex();
    let data = VaeDataset::load(d, Selection::All).unwrap();
    // The laptops' rest state is closed: a slab, thinnest across its thickness (clamped).
    let b = data.batch(3, 0, 3, 10, 10);
    for box_ in b.size.chunks(6) {
        let ln_h = &box_[3..];
        let thinnest = ln_h.iter().cloned().fold(f32::INFINITY, f32::min);
        let widest = ln_h.iter().cloned().fold(f32::NEG_INFINITY, f32::max);
        assert!(widest - thinnest <= 2.0 * MAX_LOG_ASPECT + 1e-5, "{ln_h:?}");
        assert!((thinnest - widest).exp() < 0.25, "a closed laptop is a slab: {ln_h:?}");
    }
    let kin = data.kinematics;
    let mut cfg = tiny_config();
    let plain = KaVae::new(&cfg.model, &kin, cfg.train.seed, &device);
    cfg.model.size_normalised = true;
    let fresh = KaVae::new(&cfg.model, &kin, cfg.train.seed, &device);
    assert!(max_abs_diff(&outputs(d, &fresh, &device), &outputs(d, &plain, &device)) > 1e-4);
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    cfg.train.log_every = 1;
    let mut o = options(d, &run, cfg);
    o.stop_after = Some(40);
    train_vae(&o).unwrap();
    let log = read_log(&run);
    let (first, last) = (log[0].terms.size, log[log.len() - 1].terms.size);
    assert!(first > 0.0 && last < 0.8 * first, "the size head learns the box: {first} -> {last}");
    let (trained, info) = reloads_exactly(d, &run, tmp.path(), &device);
    assert!(info.config.model.size_normalised && trained.omega().size_normalised());
}

#[test]
fn the_one_sided_clamp_counts_a_prediction_beyond_delta_where_the_truth_is_inside_the_band() {
    let device = Device::default();
    let t = |v: Vec<f32>| Tensor::<3>::from_data(TensorData::new(v, [1, 1, 4]), &device);
    // truth: inside the band, beyond +delta, beyond -delta, inside the band
    let target = t(vec![0.02, 0.3, -0.3, -0.02]);
    let pred = t(vec![0.5, 0.5, -0.5, -0.4]);
    let host = |x: Tensor<3>| x.try_into_vec_as::<f32>().unwrap();
    let deepsdf = host(clamp_prediction(pred.clone(), &target, 0.1, SdfClampMode::Deepsdf));
    let one_sided = host(clamp_prediction(pred, &target, 0.1, SdfClampMode::OneSided));
    assert_eq!(deepsdf, vec![0.1, 0.1, -0.1, -0.1]);
    assert_eq!(one_sided, vec![0.5, 0.1, -0.1, -0.4]);
}

#[cfg(not(feature = "gpu"))]
#[test]
fn gpu_device_without_the_feature_is_a_clear_error() {
    let err =
        kinediff_model::training::device::training_device(kinediff_model::DeviceChoice::Gpu).unwrap_err().to_string();
    assert!(err.contains("--features gpu"), "{err}");
}

#[test]
fn loader_keeps_training_pairs_and_batches_are_deterministic() {
    let ds = dataset();
    let d = ds.path();
    let m = Manifest::load(d).unwrap();
    let data = VaeDataset::load(d, Selection::Training).unwrap();
    let train: Vec<usize> =
        m.instances.iter().filter(|i| i.split == kinediff_data::dataset::Split::Train).map(|i| i.id).collect();
    assert_eq!(data.n_instances(), train.len());
    let kept: usize = m
        .instances
        .iter()
        .filter(|i| train.contains(&i.id))
        .map(|i| i.states.iter().filter(|s| !s.heldout).count())
        .sum();
    assert_eq!(data.n_states(), kept);
    assert_eq!(data.kinematics.n_parts, 2);
    let b1 = data.batch(5, 3, 4, 64, 50);
    assert_eq!(b1, data.batch(5, 3, 4, 64, 50));
    assert_ne!(b1.query, data.batch(5, 4, 4, 64, 50).query);
    assert_eq!(b1.cloud.len(), 4 * 64 * 3);
    for &(inst, s1, s2) in &b1.pairs {
        assert!(train.contains(&inst));
        let st = &m.instances[inst].states;
        assert!(!st[s1].heldout && !st[s2].heldout);
    }
    // Half the queries outside (every part's SDF > 0), half inside (some part's SDF <= 0).
    let (k, q) = (b1.n_parts, b1.queries);
    for b in 0..b1.batch {
        for qi in 0..q {
            let min = (0..k).map(|p| b1.part_sdf[(b * k + p) * q + qi]).fold(f32::INFINITY, f32::min);
            assert_eq!(min > 0.0, qi < q / 2, "query {qi} of pair {b}: min part SDF {min}");
            let label = (0..k).position(|p| b1.labels[(b * q + qi) * k + p] == 1.0).unwrap();
            assert_eq!(b1.part_sdf[(b * k + label) * q + qi], min);
        }
    }
    // Clouds are in the unit sphere (normalised by the scale).
    assert!(b1.cloud.chunks(3).all(|p| Vec3::from_slice(p).length() <= 1.0 + 1e-4));
    let test = VaeDataset::load(d, Selection::Test).unwrap();
    assert_eq!(test.n_instances(), m.instances.len() - train.len());
}

#[test]
fn bad_datasets_are_refused_with_the_file_named() {
    let ds = dataset();
    let d = ds.path();
    let tmp = tempfile::tempdir().unwrap();
    let err = VaeDataset::load(tmp.path(), Selection::Training).unwrap_err().to_string();
    assert!(err.contains("manifest.json"), "{err}");
    // A truncated SDF file.
    let copy = tmp.path().join("ds");
    copy_dir(d, &copy);
    std::fs::write(copy.join("samples/i0000_s00.sdf.npz"), b"truncated").unwrap();
    let err = VaeDataset::load(&copy, Selection::Training).unwrap_err().to_string();
    assert!(err.contains("i0000_s00.sdf.npz"), "{err}");
    // A training run on it writes nothing.
    let out = tmp.path().join("run");
    let mut o = options(d, &out, tiny_config());
    o.data = copy;
    assert!(train_vae(&o).is_err());
    assert!(!out.exists());
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()))
        } else {
            std::fs::copy(&p, to.join(e.file_name())).map(|_| ()).unwrap()
        }
    }
}

#[test]
fn a_tiny_run_lowers_its_loss_and_writes_its_files() {
    let ds = dataset();
    let d = ds.path();
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let s = train_vae(&options(d, &run, tiny_config())).unwrap();
    assert_eq!((s.start_step, s.end_step), (0, 40));
    let log = read_log(&run);
    assert_eq!(log.len(), 40);
    for l in &log {
        eprintln!(
            "{} {:.4} sdf {:.4} seg {:.4} a {:.4} jp {:.4} kl {:.3} mu_std {:.4}",
            l.step,
            l.terms.total,
            l.terms.sdf,
            l.terms.seg,
            l.terms.joint_state,
            l.terms.joint_params,
            l.terms.kl,
            l.terms.mu_std
        );
    }
    let first: f32 = log[..5].iter().map(|l| l.terms.total).sum::<f32>() / 5.0;
    let last: f32 = log[35..].iter().map(|l| l.terms.total).sum::<f32>() / 5.0;
    assert!(last < 0.7 * first, "loss fell only from {first} to {last}");
    let sdf_first = log[..5].iter().map(|l| l.terms.sdf).sum::<f32>();
    let sdf_last = log[35..].iter().map(|l| l.terms.sdf).sum::<f32>();
    assert!(sdf_last < sdf_first, "SDF term {sdf_first} -> {sdf_last}");
    for l in &log {
        let t = l.terms;
        for v in [
            t.total,
            t.sdf,
            t.seg,
            t.joint_state,
            t.joint_params,
            t.kl,
            t.kl_objective,
            t.mu_std,
            t.sigma_mean,
            t.active_dims,
        ] {
            assert!(v.is_finite() && v >= 0.0, "{l:?}");
        }
    }
    // Checkpoints at 20 and 40, with the resolved config, metrics and the curve.
    for step in [20, 40] {
        let dir = run.join(format!("checkpoints/step_{step:08}"));
        for f in ["header.json", "config.toml", "model.bpk", "optim.bpk", "metrics.json"] {
            assert!(dir.join(f).exists(), "{} missing", dir.join(f).display());
        }
    }
    assert_eq!(latest_checkpoint(&run).unwrap().unwrap(), run.join("checkpoints/step_00000040"));
    let info = read_checkpoint_info(&run.join("checkpoints/step_00000040"), &[KA_VAE_KIND]).unwrap();
    assert_eq!(
        (info.header.category.as_str(), info.header.n_parts, info.header.n_joints, info.header.step),
        ("laptop", 2, 1, 40)
    );
    assert_eq!(info.config, tiny_config());
    let img = image::open(run.join("loss.png")).unwrap();
    assert_eq!((img.width(), img.height()), (960, 540));
    // No temporary files are left behind.
    let leftovers: Vec<PathBuf> = std::fs::read_dir(run.join("checkpoints"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // A second run into the same folder is refused without --resume.
    let err = train_vae(&options(d, &run, tiny_config())).unwrap_err().to_string();
    assert!(err.contains("--resume"), "{err}");
}

#[test]
fn save_and_load_give_identical_outputs() {
    let ds = dataset();
    let d = ds.path();
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let mut o = options(d, &run, tiny_config());
    o.stop_after = Some(5);
    train_vae(&o).unwrap();
    let device = Device::flex();
    let ckpt = latest_checkpoint(&run).unwrap().unwrap();
    let (m1, info) = KaVae::load_checkpoint(&ckpt, None, &device).unwrap();
    let out1 = outputs(d, &m1, &device);
    // Written again and re-loaded: the same numbers, bit for bit.
    let again = tmp.path().join("again");
    let header = CheckpointHeader { step: 99, ..info.header.clone() };
    let dir = write_checkpoint(&again, &header, &info.config, &serde_json::json!({}), &m1, None).unwrap();
    let (m2, _) = KaVae::load_checkpoint(&dir, None, &device).unwrap();
    assert_eq!(out1, outputs(d, &m2, &device));
    // Loading really replaced the initial parameters.
    let fresh = KaVae::new(&info.config.model, &info.header.kinematics, info.config.train.seed, &device);
    assert!(max_abs_diff(&out1, &outputs(d, &fresh, &device)) > 1e-4);
}

#[test]
fn resume_continues_exactly_like_an_uninterrupted_run() {
    let ds = dataset();
    let d = ds.path();
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let mut cfg = tiny_config();
    cfg.train.steps = 12;
    cfg.train.checkpoint_every = 4;
    train_vae(&options(d, &a, cfg.clone())).unwrap();
    let mut o = options(d, &b, cfg.clone());
    o.stop_after = Some(6); // killed after step 6: the last checkpoint is step 4
    train_vae(&o).unwrap();
    // Simulate the kill: drop the end-of-session checkpoint at 6, keep the one at 4.
    std::fs::remove_dir_all(b.join("checkpoints/step_00000006")).unwrap();
    let mut o = options(d, &b, cfg.clone());
    o.resume = true;
    let s = train_vae(&o).unwrap();
    assert_eq!((s.start_step, s.end_step), (4, 12));
    let device = Device::flex();
    let (ma, _) = KaVae::load_checkpoint(&a.join("checkpoints/step_00000012"), None, &device).unwrap();
    let (mb, _) = KaVae::load_checkpoint(&b.join("checkpoints/step_00000012"), None, &device).unwrap();
    let (oa, ob) = (outputs(d, &ma, &device), outputs(d, &mb, &device));
    assert!(max_abs_diff(&oa, &ob) <= 1e-6, "resumed outputs differ by {}", max_abs_diff(&oa, &ob));
    let (la, lb) = (read_log(&a), read_log(&b));
    assert_eq!(la.len(), lb.len());
    for (x, y) in la.iter().zip(&lb) {
        assert_eq!(x.step, y.step);
        assert!((x.terms.total - y.terms.total).abs() <= 1e-6 * x.terms.total.abs().max(1.0), "{x:?} vs {y:?}");
    }
}

#[test]
fn checkpoints_for_another_category_or_config_are_refused() {
    let ds = dataset();
    let d = ds.path();
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let mut o = options(d, &run, tiny_config());
    o.stop_after = Some(2);
    train_vae(&o).unwrap();
    let ckpt = latest_checkpoint(&run).unwrap().unwrap();
    let data = VaeDataset::load(d, Selection::Training).unwrap();
    let device = Device::flex();
    let ok = run_identity(&data, &tiny_config());
    KaVae::load_checkpoint(&ckpt, Some(&ok), &device).unwrap();
    let other = RunIdentity { category: "box".into(), ..ok.clone() };
    let err = KaVae::load_checkpoint(&ckpt, Some(&other), &device).unwrap_err();
    assert!(matches!(err, ModelError::Mismatch { .. }));
    let msg = err.to_string();
    assert!(msg.contains("category = laptop") && msg.contains("category = box"), "{msg}");
    let more_parts = RunIdentity { n_parts: 4, n_joints: 3, ..ok.clone() };
    assert!(KaVae::load_checkpoint(&ckpt, Some(&more_parts), &device).unwrap_err().to_string().contains("parts"));
    let mut cfg = tiny_config();
    cfg.model.latent_dim = 8;
    let err = KaVae::load_checkpoint(&ckpt, Some(&run_identity(&data, &cfg)), &device).unwrap_err().to_string();
    assert!(err.contains("config hash"), "{err}");
    // A truncated parameter file is an error naming it, not a panic.
    let broken = tmp.path().join("broken");
    copy_dir(&ckpt, &broken);
    std::fs::write(broken.join("model.bpk"), b"not a burnpack").unwrap();
    let err = KaVae::load_checkpoint(&broken, Some(&ok), &device).unwrap_err().to_string();
    assert!(err.contains("model.bpk"), "{err}");
    // Resuming under another config is refused and changes nothing on disk.
    let before = snapshot(&run);
    let mut o = options(d, &run, cfg);
    o.resume = true;
    let err = train_vae(&o).unwrap_err().to_string();
    assert!(err.contains("config hash"), "{err}");
    assert_eq!(before, snapshot(&run));
}

fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() { stack.push(p) } else { out.push((p.clone(), std::fs::read(&p).unwrap())) }
        }
    }
    out.sort();
    out
}

/// Maps `p_rest` (rest frame of every part) through the tree's motions with kinediff_geom and
/// back through `part_frames`; returns the largest round-trip error (normalised units).
fn round_trip_error(tree: &KinematicTree, q: &[f32], scale: f32, rng: &mut impl Rng) -> f32 {
    let motions = tree.part_motions_unchecked(q);
    let kin = Kinematics::from_tree(tree);
    let device = Device::flex();
    let n = 64;
    let mut worst = 0.0f32;
    for (k, m) in motions.iter().enumerate() {
        let rest: Vec<Vec3> = (0..n)
            .map(|_| Vec3::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3)))
            .collect();
        let posed: Vec<f32> = rest.iter().flat_map(|p| (m.apply(*p) / scale).to_array()).collect();
        let x = Tensor::<3>::from_data(TensorData::new(posed, [1, n, 3]), &device);
        let params = JointParams::from_trees(&[tree], &[q.to_vec()], scale, &device).unwrap();
        let frames = part_frames(x, &params, &kin);
        let got: Vec<f32> = frames[k].clone().try_into_vec_as().unwrap();
        for (p, g) in rest.iter().zip(got.chunks(3)) {
            worst = worst.max((*p / scale - Vec3::from_slice(g)).length());
        }
    }
    worst
}

#[test]
fn part_frames_invert_the_joint_transforms() {
    let ds = dataset();
    let d = ds.path();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    // The dataset's laptops (revolute lid), at each state.
    let m = Manifest::load(d).unwrap();
    for inst in &m.instances {
        let info: ObjectInfo = read_json(&d.join(&inst.object)).unwrap();
        for st in &inst.states {
            let e = round_trip_error(&info.tree, &st.q, m.scale, &mut rng);
            assert!(e < 2e-6, "instance {} state {}: {e}", inst.id, st.index);
        }
    }
    // A chain: revolute 0 -> 1, prismatic 1 -> 2, revolute 2 -> 3 (off-axis origins, tilted axes),
    // given child-first to exercise the parent-first ordering.
    let j = |kind, parent, child, axis: Vec3, origin| Joint {
        name: format!("j{child}"),
        kind,
        parent,
        child,
        axis: axis.normalize(),
        origin,
        limits: [-3.0, 3.0],
    };
    let tree = KinematicTree::new(
        4,
        vec![
            j(JointKind::Revolute, 2, 3, Vec3::new(0.2, 1.0, -0.3), Vec3::new(0.1, -0.05, 0.2)),
            j(JointKind::Prismatic, 1, 2, Vec3::new(1.0, 0.3, 0.1), Vec3::ZERO),
            j(JointKind::Revolute, 0, 1, Vec3::new(0.0, 0.4, 1.0), Vec3::new(-0.1, 0.15, 0.05)),
        ],
    )
    .unwrap();
    for _ in 0..5 {
        let q: Vec<f32> = (0..3).map(|_| rng.random_range(-2.0..2.0)).collect();
        let e = round_trip_error(&tree, &q, 0.37, &mut rng);
        assert!(e < 5e-6, "chain at {q:?}: {e}");
    }
    // Gradients flow to the joint parameters (needed by refinement and generation).
    let device = Device::flex().autodiff();
    let kin = Kinematics::from_tree(&tree);
    let params = JointParams::from_trees(&[&tree], &[vec![0.3, 0.1, -0.4]], 1.0, &device).unwrap();
    let params = JointParams {
        origin: params.origin.require_grad(),
        axis: params.axis.require_grad(),
        state: params.state.require_grad(),
    };
    let x = Tensor::<3>::ones([1, 4, 3], &device);
    let loss = part_frames(x, &params, &kin).into_iter().map(|t| t.sum()).reduce(|a, b| a + b).unwrap();
    let grads = loss.backward();
    let g: Vec<f32> = params.state.grad(&grads).unwrap().try_into_vec_as().unwrap();
    assert!(g.iter().all(|v| v.is_finite()) && g.iter().any(|v| v.abs() > 1e-4), "{g:?}");
}

/// Gradient descent on a raw axis that starts nearly opposite its target: the KA-VAE's axis
/// loss turns it around. Through the normalisation (the old loss) it stayed at the antipode,
/// which is how the scissors' pivot axis ended at -y.
#[test]
fn axis_loss_turns_an_opposite_axis_around() {
    use kinediff_model::shape_prior::articulation_decoder::unit_axes;
    use kinediff_model::shape_prior::loss::joint_axis_l1;
    let device = Device::flex().autodiff();
    let target = Tensor::<3>::from_data(TensorData::new(vec![0.0f32, 1.0, 0.0], [1, 1, 3]), &device);
    let descend = |through_unit: bool| -> Vec<f32> {
        let mut raw = vec![0.05f32, -0.9, 0.03];
        for _ in 0..400 {
            let r = Tensor::<3>::from_data(TensorData::new(raw.clone(), [1, 1, 3]), &device).require_grad();
            let pred = if through_unit { unit_axes(r.clone()) } else { r.clone() };
            let grads = joint_axis_l1(pred, target.clone()).backward();
            let g: Vec<f32> = r.grad(&grads).unwrap().try_into_vec_as().unwrap();
            raw.iter_mut().zip(&g).for_each(|(v, g)| *v -= 0.01 * g);
        }
        let n = raw.iter().map(|v| v * v).sum::<f32>().sqrt();
        raw.iter().map(|v| v / n).collect()
    };
    let fixed = descend(false);
    assert!(fixed[1] > 0.99, "the raw-output loss should reach +y, got {fixed:?}");
    let old = descend(true);
    assert!(old[1] < -0.9, "the normalised L1 was expected to stay near -y, got {old:?}");
}

#[test]
fn fitting_the_latent_brings_the_decoded_surface_to_the_cloud() {
    let ds = dataset();
    let d = ds.path();
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    train_vae(&options(d, &run, tiny_config())).unwrap();
    let vae = kinediff_model::TrainedVae::load(&run).unwrap();
    let manifest = Manifest::load(d).unwrap();
    let st = &manifest.instances[0].states[0];
    let cloud = kinediff_model::eval::metrics::read_truth(d, st).unwrap().points;
    let z = vae.encode(&cloud, 0).unwrap();
    let joints = vae.joints_from_latent(&z).unwrap();
    let fit = LatentFit { iterations: 30, lr: 0.02, pull: 0.0, ..LatentFit::default() };
    let fitted = vae.fit_latent(&z, &cloud, &st.q, &joints, &fit, 0).unwrap();
    let [before, after] = fitted.mean_abs_sdf_m;
    assert!(after < 0.9 * before, "mean |SDF| at the cloud {before} -> {after}");
    // The fit decodes its points in two halves; its mean |SDF| before any step is the mean over
    // all of them, each half weighed by its share (5 points: halves of 3 and 2).
    let five = LatentFit { iterations: 1, points: 5, ..fit };
    let [before, _] = vae.fit_latent(&z, &cloud, &st.q, &joints, &five, 7).unwrap().mean_abs_sdf_m;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(kinediff_data::dataset::derive_seed(7, &[0xF17]));
    let drawn: Vec<Vec3> = (0..5).map(|_| cloud[rng.random_range(0..cloud.len())]).collect();
    let (sdf, _) = vae.field(&z, &st.q, &joints).unwrap().sdf_and_labels(&drawn).unwrap();
    let direct = sdf.iter().map(|v| v.abs()).sum::<f32>() / 5.0;
    assert!(
        (before - direct).abs() <= 1e-4 * direct.max(1e-6),
        "the fit's mean |SDF| {before} against {direct} decoded at once"
    );
    // Far too large a step throws Z about; the best iterate, at worst the start, comes back.
    let wild = LatentFit { iterations: 8, lr: 5.0, pull: 0.0, ..LatentFit::default() };
    let [before, after] = vae.fit_latent(&z, &cloud, &st.q, &joints, &wild, 0).unwrap().mean_abs_sdf_m;
    assert!(after <= before, "the fit raised its objective: {before} -> {after}");
    // No iterations: the encoder's latent as it is. An empty cloud is refused.
    assert_eq!(vae.fit_latent(&z, &cloud, &st.q, &joints, &LatentFit::default(), 0).unwrap().z, z);
    let err = vae.fit_latent(&z, &[], &st.q, &joints, &fit, 0).unwrap_err().to_string();
    assert!(err.contains("latent fit") && err.contains("empty"), "{err}");
}
