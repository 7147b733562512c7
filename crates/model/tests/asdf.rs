//! A-SDF-style baseline: a tiny run's loss falls and resumes exactly, test-time fitting lowers
//! its objective and recovers a joint state, the fitted field meshes, the evaluation gives its
//! rows, and bad inputs are refused.

mod common;
use common::*;
use kinediff_data::dataset::Silent;
use kinediff_geom::Vec3;
use kinediff_model::RunConfig;
use kinediff_model::baselines::asdf::eval::{EvalAsdfOptions, eval_asdf};
use kinediff_model::baselines::asdf::inference::TrainedAsdf;
use kinediff_model::baselines::asdf::train::{AsdfLogLine, AsdfTrainOptions, train_asdf};
use std::path::Path;

fn options(data: &Path, out: &Path, config: RunConfig) -> AsdfTrainOptions {
    AsdfTrainOptions { data: data.to_path_buf(), out: out.to_path_buf(), config, resume: false, progress: false, stop_after: None }
}

fn read_log(run: &Path) -> Vec<AsdfLogLine> {
    std::fs::read_to_string(run.join("loss.jsonl")).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn tiny_run_learns_fits_meshes_and_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("ds");
    small_dataset(&data, "laptop", (4, 3, 3, 8), 3000, 1000);
    let mut cfg = tiny_config();
    let a = cfg.asdf.as_mut().unwrap();
    a.train.steps = 200;
    a.train.checkpoint_every = 200;
    a.train.lr = 0.003;
    let run = tmp.path().join("asdf");
    train_asdf(&options(&data, &run, cfg)).unwrap();
    let log = read_log(&run);
    let mean = |v: &[AsdfLogLine]| v.iter().map(|l| l.terms.sdf).sum::<f32>() / v.len() as f32;
    let (first, last) = (mean(&log[..20]), mean(&log[180..]));
    assert!(last < 0.7 * first, "SDF loss {first} -> {last}");

    // Fitting to a test view with the true pose lowers the objective; the mesh is not empty.
    let model = TrainedAsdf::load(&run).unwrap();
    let views = kinediff_model::pose::data::PoseDataset::load(&data, kinediff_model::pose::data::PoseSelection::Test, 16).unwrap();
    let s = &views.samples[0];
    let c = kinediff_model::latent::preprocess::canonicalise(&s.points, &s.truth.base, views.scale);
    let camera = s.truth.base.inverse().apply(Vec3::ZERO) / views.scale;
    let fit = model.fit(&c, camera, None, 1).unwrap();
    assert!(fit.objective[1] < fit.objective[0], "objective {:?}", fit.objective);
    let lim = model.kinematics().joints[0].limits;
    assert!(fit.q[0] >= lim[0] - 1e-5 && fit.q[0] <= lim[1] + 1e-5, "state {:?} outside {lim:?}", fit.q);
    let known = model.fit(&c, camera, Some(&s.truth.q), 1).unwrap();
    assert!((known.q[0] - s.truth.q[0]).abs() < 1e-5, "a given state must stay: {:?} vs {:?}", known.q, s.truth.q);
    let mesh = model.mesh(&model.field(&fit.code, &fit.q).unwrap()).unwrap();
    assert!(!mesh.object.is_empty());
    assert_eq!(mesh.parts.len(), 1);

    // Refusals: empty and non-finite observations, a wrong joint count.
    assert!(model.fit(&[], camera, None, 1).is_err());
    assert!(model.fit(&[Vec3::new(f32::NAN, 0.0, 0.0)], camera, None, 1).is_err());
    assert!(model.fit(&c, camera, Some(&[0.1, 0.2]), 1).is_err());
    assert!(model.field(&fit.code, &[]).is_err());

    // The evaluation: two A-SDF rows with reconstruction and generation, no parts.
    let opts = EvalAsdfOptions { data: data.clone(), max_views: Some(2), mesh_samples: 2000, seed: 0 };
    let report = eval_asdf(&model, None, &opts, &Silent).unwrap();
    assert_eq!(report.rows.len(), 2);
    for r in &report.rows {
        assert_eq!(r.views, 2);
        assert!(r.reconstruction[0].is_some() && r.reconstruction[1].is_none(), "{r:?}");
        assert!(r.generation_views > 0 && r.generation[0].is_some(), "{r:?}");
    }
    assert!(report.rows[0].joint_state_deg.is_none() && report.rows[1].joint_state_deg.is_some());

    // Killed after step 20 (last periodic checkpoint 15), resumed: the same log as straight through.
    let cfg = tiny_config();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    train_asdf(&options(&data, &a, cfg.clone())).unwrap();
    let mut o = options(&data, &b, cfg.clone());
    o.stop_after = Some(20);
    train_asdf(&o).unwrap();
    std::fs::remove_dir_all(b.join("checkpoints/step_00000020")).unwrap();
    let mut o = options(&data, &b, cfg.clone());
    o.resume = true;
    train_asdf(&o).unwrap();
    let (la, lb) = (read_log(&a), read_log(&b));
    assert_eq!(la.len(), lb.len());
    for (x, y) in la.iter().zip(&lb) {
        assert_eq!(x.step, y.step);
        assert!((x.terms.total - y.terms.total).abs() <= 1e-6 * x.terms.total.abs().max(1.0), "step {}", x.step);
    }
    // Another config is refused on resume.
    let mut other = cfg;
    other.asdf.as_mut().unwrap().model.hidden = 48;
    let mut o = options(&data, &b, other);
    o.resume = true;
    let e = train_asdf(&o).unwrap_err().to_string();
    assert!(e.contains("config"), "{e}");
}
