//! Pose and joint module: the tiny run's loss falls, resumption is exact, the run's config is
//! its category's, kinematic chaining reproduces the generator's part poses, and bad clouds and
//! foreign checkpoints are refused.

mod common;
use common::*;
use kinediff_data::dataset::Silent;
use kinediff_geom::Vec3;
use kinediff_model::RunConfig;
use kinediff_model::pose::eval::{EvalPoseOptions, eval_pose};
use kinediff_model::pose::data::{PoseDataset, PoseSelection};
use kinediff_model::pose::train::{PoseLogLine, PoseMethod, PoseTrainOptions, train_pose};
use kinediff_model::pose::inference::TrainedPose;
use std::path::Path;

/// A 4-instance, 3-state, 3-view dataset of `category` (small images; well under a second).
fn dataset(category: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    small_dataset(dir.path(), category, (4, 3, 3, 5), 500, 500);
    dir
}

fn options(data: &Path, out: &Path, config: RunConfig, method: PoseMethod) -> PoseTrainOptions {
    PoseTrainOptions {
        data: data.to_path_buf(),
        out: out.to_path_buf(),
        config,
        method,
        resume: false,
        progress: false,
        stop_after: None,
    }
}

fn read_log(run: &Path) -> Vec<PoseLogLine> {
    std::fs::read_to_string(run.join("loss.jsonl")).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

fn mean_total(lines: &[PoseLogLine]) -> f32 {
    lines.iter().map(|l| l.terms.total).sum::<f32>() / lines.len() as f32
}

#[test]
fn tiny_runs_lose_loss_for_both_methods() {
    let ds = dataset("laptop");
    let tmp = tempfile::tempdir().unwrap();
    for method in [PoseMethod::Score, PoseMethod::Regression] {
        let mut cfg = tiny_config();
        let p = cfg.pose.as_mut().unwrap();
        p.train.steps = 200;
        p.train.checkpoint_every = 200;
        p.train.lr = 0.003;
        let out = tmp.path().join(method.kind());
        let s = train_pose(&options(ds.path(), &out, cfg, method)).unwrap();
        assert_eq!((s.start_step, s.end_step), (0, 200));
        let log = read_log(&out);
        assert_eq!(log.len(), 200);
        let (first, last) = (mean_total(&log[..20]), mean_total(&log[180..]));
        // DSM keeps an irreducible part (the score of the data distribution), regression does not.
        let factor = if method == PoseMethod::Score { 0.8 } else { 0.5 };
        assert!(last < factor * first, "{method:?}: loss {first} -> {last}");
        assert!(out.join("loss.png").exists() && out.join("config.toml").exists());
    }
}

#[test]
fn resume_continues_exactly_like_an_uninterrupted_run() {
    let ds = dataset("laptop");
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let cfg = tiny_config();
    train_pose(&options(ds.path(), &a, cfg.clone(), PoseMethod::Score)).unwrap();
    let mut o = options(ds.path(), &b, cfg.clone(), PoseMethod::Score);
    o.stop_after = Some(20); // killed after step 20: the last periodic checkpoint is step 15
    train_pose(&o).unwrap();
    std::fs::remove_dir_all(b.join("checkpoints/step_00000020")).unwrap();
    let mut o = options(ds.path(), &b, cfg.clone(), PoseMethod::Score);
    o.resume = true;
    let s = train_pose(&o).unwrap();
    assert_eq!((s.start_step, s.end_step), (15, 30));
    let (ma, mb) = (TrainedPose::load(&a).unwrap(), TrainedPose::load(&b).unwrap());
    let data = PoseDataset::load(ds.path(), PoseSelection::Test, 16).unwrap();
    let (ra, rb) = (ma.estimate(&data.samples[0].points, 3).unwrap(), mb.estimate(&data.samples[0].points, 3).unwrap());
    assert_eq!(ra.nfe, rb.nfe);
    assert!(ra.estimate.base.rot.abs_diff_eq(rb.estimate.base.rot, 1e-5));
    assert!(ra.estimate.base.trans.abs_diff_eq(rb.estimate.base.trans, 1e-5));
    let (la, lb) = (read_log(&a), read_log(&b));
    assert_eq!(la.len(), lb.len());
    for (x, y) in la.iter().zip(&lb) {
        assert_eq!(x.step, y.step);
        assert!((x.terms.total - y.terms.total).abs() <= 1e-6 * x.terms.total.abs().max(1.0));
    }
    // The same folder with the other method is another run.
    let mut o = options(ds.path(), &b, cfg, PoseMethod::Regression);
    o.resume = true;
    let err = train_pose(&o).unwrap_err().to_string();
    assert!(err.contains("pose-score"), "{err}");
}

#[test]
fn a_pose_run_writes_its_categorys_resolved_config() {
    let ds = dataset("laptop");
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let tables = "[category.laptop.model]\nfourier_sigma = 2.5\n[category.box.model]\nfourier_sigma = 1.5\n";
    let cfg = RunConfig::from_toml(&format!("{text}\n{tables}"), &path).unwrap();
    let mut o = options(ds.path(), &run, cfg, PoseMethod::Regression);
    o.stop_after = Some(1);
    train_pose(&o).unwrap();
    let checkpoint = std::fs::read_dir(run.join("checkpoints")).unwrap().next().unwrap().unwrap().path();
    for written in [run.join("config.toml"), checkpoint.join("config.toml")] {
        let back = RunConfig::load(&written).unwrap();
        // The laptop's [model] as the KA-VAE beside it trains, and no other category's table.
        assert_eq!(back.model.fourier_sigma, 2.5, "{}", written.display());
        assert!(back.category.is_empty(), "{}", written.display());
    }
}

#[test]
fn kinematic_chaining_reproduces_the_generators_part_poses() {
    for category in ["eyeglasses", "drawer"] {
        let ds = dataset(category);
        let data = PoseDataset::load(ds.path(), PoseSelection::TrainInstances, 1).unwrap();
        let layout = data.layout();
        for s in &data.samples {
            let chained = s.truth.part_poses();
            let centroid = s.points.iter().copied().sum::<Vec3>() / s.points.len() as f32;
            let through_x = layout.decode(&layout.encode(&s.truth, centroid), centroid).part_poses();
            assert_eq!(chained.len(), s.part_poses.len());
            for ((c, x), g) in chained.iter().zip(&through_x).zip(&s.part_poses) {
                // Matrix entries, not acos angles: acos is ill-conditioned near zero in f32.
                assert!(c.rot.abs_diff_eq(g.rot, 1e-6) && c.trans.abs_diff_eq(g.trans, 1e-6), "{category} {}", s.id);
                assert!(x.rot.abs_diff_eq(g.rot, 1e-5) && x.trans.abs_diff_eq(g.trans, 1e-5), "{category} {}", s.id);
            }
        }
    }
}

#[test]
fn bad_clouds_and_foreign_data_are_refused() {
    let ds = dataset("laptop");
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    train_pose(&options(ds.path(), &run, tiny_config(), PoseMethod::Regression)).unwrap();
    let m = TrainedPose::load(&run).unwrap();
    assert_eq!(m.method(), PoseMethod::Regression);
    let empty = m.estimate(&[], 0).unwrap_err().to_string();
    assert!(empty.contains("needs at least"), "{empty}");
    let mut pts = vec![Vec3::new(0.0, 0.0, 1.0); 100];
    pts[7].y = f32::NAN;
    let nan = m.estimate(&pts, 0).unwrap_err().to_string();
    assert!(nan.contains("point 7") && nan.contains("not finite"), "{nan}");
    let few = m.estimate(&pts[..3], 0).unwrap_err().to_string();
    assert!(few.contains("3 points"), "{few}");
    let ok = m.estimate(&vec![Vec3::new(0.1, 0.0, 1.0); 50], 0).unwrap();
    assert!(ok.part_poses.len() == 2 && ok.estimate.q[0].is_finite());

    let other = dataset("scissors");
    let opts = EvalPoseOptions { data: other.path().to_path_buf(), max_views: Some(2), seed: 0, selection: PoseSelection::Test };
    let err = eval_pose(&m, &opts, &Silent).unwrap_err().to_string();
    assert!(err.contains("scissors") && err.contains("laptop"), "{err}");
    let missing = TrainedPose::load(&tmp.path().join("nothing")).unwrap_err().to_string();
    assert!(missing.contains("no such run"), "{missing}");
    let mut no_pose = tiny_config();
    no_pose.pose = None;
    let err = train_pose(&options(ds.path(), &tmp.path().join("x"), no_pose, PoseMethod::Score)).unwrap_err().to_string();
    assert!(err.contains("[pose"), "{err}");
}

#[test]
fn eval_reports_every_figure() {
    let ds = dataset("drawer");
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    train_pose(&options(ds.path(), &run, tiny_config(), PoseMethod::Score)).unwrap();
    let m = TrainedPose::load(&run).unwrap();
    let opts = EvalPoseOptions { data: ds.path().to_path_buf(), max_views: Some(3), seed: 0, selection: PoseSelection::Test };
    let r = eval_pose(&m, &opts, &Silent).unwrap();
    assert_eq!(r.views, 3);
    let s = &r.summary;
    assert!(s.rotation_deg.is_some() && s.translation_m.is_some() && s.axis_deg.is_some());
    assert!(s.joint_state_m.is_some(), "drawer joints are prismatic");
    assert!(s.joint_state_deg.is_none() && s.position_m.is_none(), "no revolute joint in a drawer");
    assert!(s.nfe.unwrap().mean >= 6.0, "RK45 makes at least one step of 6 evaluations");
    assert_eq!(r.per_view[0].joint_state.len(), 3);
}
