//! What a killed training leaves in its run folder is cleaned on resume (finding 6 of issue 25):
//! checkpoint folders being written or replaced when the process died (named by its id), files
//! under temporary names, and a torn last line of `loss.jsonl`; the resumed run then logs every
//! step once and ends on the same weights as an uninterrupted one.

mod common;
use common::*;

use kinediff_model::shape_prior::train::VaeLogLine;
use kinediff_model::training::checkpoint::without_param_ids;
use kinediff_model::{TrainOptions, train_vae};
use std::io::Write;
use std::path::Path;

fn options(data: &Path, out: &Path, steps: usize) -> TrainOptions {
    let mut config = tiny_config();
    config.train.steps = steps;
    config.train.checkpoint_every = 4;
    TrainOptions { data: data.to_path_buf(), out: out.to_path_buf(), config, resume: false, progress: false, stop_after: None }
}

#[test]
fn a_killed_runs_temporaries_and_torn_log_line_are_cleaned_on_resume() {
    let ds = tempfile::tempdir().unwrap();
    small_dataset(ds.path(), "laptop", (3, 2, 1, 5), 1000, 1000);
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    train_vae(&options(ds.path(), &a, 10)).unwrap();
    let mut o = options(ds.path(), &b, 10);
    o.stop_after = Some(6);
    train_vae(&o).unwrap();
    // What a kill -9 during step 7 and the checkpoint of step 8 would leave.
    std::fs::remove_dir_all(b.join("checkpoints/step_00000006")).unwrap();
    let ck = b.join("checkpoints");
    for d in [".step_00000008.tmp4242", ".step_00000004.old4242"] {
        std::fs::create_dir_all(ck.join(d)).unwrap();
        std::fs::write(ck.join(d).join("model.bpk"), b"half").unwrap();
    }
    std::fs::write(b.join(".loss.png.tmp4242"), b"half").unwrap();
    let mut log = std::fs::OpenOptions::new().append(true).open(b.join("loss.jsonl")).unwrap();
    write!(log, "{{\"step\": 7, \"lr\": 0.00").unwrap();
    drop(log);

    let mut o = options(ds.path(), &b, 10);
    o.resume = true;
    let s = train_vae(&o).unwrap();
    assert_eq!((s.start_step, s.end_step), (4, 10));
    let left: Vec<String> = std::fs::read_dir(&ck).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert!(left.iter().all(|n| n.starts_with("step_")), "temporary checkpoint folders left: {left:?}");
    assert!(!b.join(".loss.png.tmp4242").exists());
    let steps: Vec<usize> = std::fs::read_to_string(b.join("loss.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<VaeLogLine>(l).expect("every line parses").step)
        .collect();
    assert_eq!(steps, (1..=10).collect::<Vec<_>>());
    let weights = |run: &Path| without_param_ids(&std::fs::read(run.join("checkpoints/step_00000010/model.bpk")).unwrap());
    assert!(weights(&a) == weights(&b), "the resumed run's weights differ from the uninterrupted run's");
}
