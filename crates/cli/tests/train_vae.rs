//! `kinediff train vae` as a user runs it: a tiny dataset, the tiny config, progress lines in a
//! log, resume, refusals.

mod common;
use common::*;

use std::path::Path;

#[test]
fn train_vae_tiny_then_resume_and_refuse() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("ds");
    let o = kinediff(&[
        "data",
        "generate",
        "--category",
        "laptop",
        "--instances",
        "3",
        "--states",
        "3",
        "--views",
        "1",
        "--seed",
        "5",
        "--sdf-samples",
        "2000",
        "--surface-samples",
        "2000",
        "--out",
        data.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let tiny = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let run = tmp.path().join("run");
    let args = [
        "train",
        "vae",
        "--data",
        data.to_str().unwrap(),
        "--config",
        tiny.to_str().unwrap(),
        "--out",
        run.to_str().unwrap(),
    ];
    let o = kinediff(&args);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{text}{}", String::from_utf8_lossy(&o.stderr));
    assert!(text.contains("steps 0..40") && text.contains("step_00000040"), "{text}");
    // Stderr is not a terminal here: a line per checkpoint (tiny.toml: every 20 steps) says how far.
    let log = String::from_utf8_lossy(&o.stderr);
    assert!(log.contains("train vae: step 20/40, loss ") && log.contains("s left"), "{log}");
    assert!(log.contains("train vae: step 40/40, loss "), "{log}");
    for f in ["config.toml", "loss.jsonl", "loss.png", "checkpoints/step_00000040/model.bpk"] {
        assert!(run.join(f).exists(), "{f} missing");
    }
    // Again without --resume: refused.
    let o = kinediff(&args);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--resume"));
    // With --resume and nothing left to do: fine, nothing trained.
    let mut resume = args.to_vec();
    resume.push("--resume");
    let o = kinediff(&resume);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("already trained") && String::from_utf8_lossy(&o.stdout).contains("step 40"));
    // A config with other model sizes: refused with the reason.
    let other = tmp.path().join("other.toml");
    std::fs::write(&other, std::fs::read_to_string(&tiny).unwrap().replace("latent_dim = 16", "latent_dim = 8"))
        .unwrap();
    let mut bad = resume.clone();
    bad[5] = other.to_str().unwrap();
    let o = kinediff(&bad);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("config hash"), "{err}");
    // A config typo names the field.
    std::fs::write(&other, std::fs::read_to_string(&tiny).unwrap().replace("beta", "betta")).unwrap();
    let o = kinediff(&bad);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("other.toml") && err.contains("betta"), "{err}");
}
