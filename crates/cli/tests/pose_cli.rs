//! `kinediff train pose` and `kinediff eval pose` as a user runs them, on a tiny dataset.

mod common;
use common::*;

use std::path::Path;

#[test]
fn train_and_eval_both_pose_methods_and_refuse_bad_requests() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("ds");
    let d = data.to_str().unwrap();
    ok(&kinediff(&[
        "data", "generate", "--category", "laptop", "--instances", "4", "--states", "2", "--views", "2", "--seed", "3",
        "--sdf-samples", "500", "--surface-samples", "500", "--out", d,
    ]));
    let tiny = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let tiny = tiny.to_str().unwrap();
    let score = tmp.path().join("score");
    let base = tmp.path().join("regression");
    let o = kinediff(&["train", "pose", "--data", d, "--config", tiny, "--out", score.to_str().unwrap()]);
    let out = ok(&o);
    assert!(out.contains("pose-score steps 0..30"), "{out}");
    let log = String::from_utf8_lossy(&o.stderr);
    assert!(log.contains("train pose-score: step 30/30, loss "), "{log}");
    ok(&kinediff(&[
        "train", "pose", "--data", d, "--config", tiny, "--method", "regression", "--out", base.to_str().unwrap(),
    ]));
    for run in [&score, &base] {
        for f in ["config.toml", "loss.jsonl", "loss.png", "checkpoints/step_00000030/model.bpk"] {
            assert!(run.join(f).exists(), "{} lacks {f}", run.display());
        }
    }

    // --json: one object with a report per model, every figure named.
    let report = tmp.path().join("pose.json");
    let out = ok(&kinediff(&[
        "eval", "pose", "--model", score.to_str().unwrap(), "--model", base.to_str().unwrap(), "--data", d, "--json",
        "--views", "2", "--report", report.to_str().unwrap(),
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).expect("stdout is one JSON object");
    let models = v["models"].as_array().unwrap();
    assert_eq!(models.len(), 2);
    assert_eq!(models[0]["method"], "score");
    assert_eq!(models[1]["method"], "regression");
    for m in models {
        assert_eq!(m["views"], 2);
        for key in ["rotation_deg", "translation_m", "joint_state_deg", "axis_deg", "position_m", "ms"] {
            assert!(m["summary"][key]["mean"].as_f64().unwrap().is_finite(), "{key}");
        }
    }
    assert!(models[0]["summary"]["nfe"]["mean"].as_f64().unwrap() >= 6.0);
    assert!(models[1]["summary"]["nfe"].is_null());
    let full: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(full["models"][0]["per_view"].as_array().unwrap().len(), 2);

    // The table names both methods.
    let table = ok(&kinediff(&["eval", "pose", "--model", score.to_str().unwrap(), "--data", d, "--views", "1"]));
    assert!(table.contains("pose-score") && table.contains("rot (deg)"), "{table}");

    // Refusals: a KA-VAE-less folder, a non-empty --out, a config without [pose], bad sampling flags.
    let e = err(&kinediff(&["eval", "pose", "--model", tmp.path().join("none").to_str().unwrap(), "--data", d]));
    assert!(e.contains("no such run"), "{e}");
    let e = err(&kinediff(&["train", "pose", "--data", d, "--config", tiny, "--out", score.to_str().unwrap()]));
    assert!(e.contains("not empty") && e.contains("--resume"), "{e}");
    let no_pose = tmp.path().join("no_pose.toml");
    let text = std::fs::read_to_string(tiny).unwrap();
    std::fs::write(&no_pose, &text[..text.find("[pose.model]").unwrap()]).unwrap();
    let e = err(&kinediff(&[
        "train", "pose", "--data", d, "--config", no_pose.to_str().unwrap(), "--out", tmp.path().join("x").to_str().unwrap(),
    ]));
    assert!(e.contains("[pose"), "{e}");
    assert!(!tmp.path().join("x").join("config.toml").exists(), "a refused run writes nothing");
    let e = err(&kinediff(&["eval", "pose", "--model", score.to_str().unwrap(), "--data", d, "--hypotheses", "0"]));
    assert!(e.contains("--hypotheses"), "{e}");
}
