//! `kinediff train latent`, `eval latent` and `reconstruct-canonical` as a user runs them, on a
//! tiny KA-VAE and dataset.

mod common;
use common::*;

use std::path::Path;

#[test]
fn train_eval_and_reconstruct_with_both_latent_methods() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("ds");
    let d = data.to_str().unwrap();
    ok(&kinediff(&[
        "data", "generate", "--category", "laptop", "--instances", "4", "--states", "3", "--views", "2", "--seed", "3",
        "--sdf-samples", "3000", "--surface-samples", "3000", "--out", d,
    ]));
    let tiny = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let tiny = tiny.to_str().unwrap();
    let vae = tmp.path().join("vae");
    let v = vae.to_str().unwrap();
    ok(&kinediff(&["train", "vae", "--data", d, "--config", tiny, "--out", v]));
    let diff = tmp.path().join("diffusion");
    let base = tmp.path().join("regression");
    let out = ok(&kinediff(&["train", "latent", "--vae", v, "--data", d, "--config", tiny, "--out", diff.to_str().unwrap()]));
    assert!(out.contains("latent-diffusion steps 0..30"), "{out}");
    ok(&kinediff(&[
        "train", "latent", "--vae", v, "--data", d, "--config", tiny, "--method", "regression", "--out",
        base.to_str().unwrap(),
    ]));
    for f in ["config.toml", "loss.jsonl", "loss.png", "checkpoints/step_00000030/z_stats.json", "checkpoints/step_00000030/vae.json"] {
        assert!(diff.join(f).exists(), "{f}");
    }

    let out = ok(&kinediff(&[
        "eval", "latent", "--vae", v, "--latent", diff.to_str().unwrap(), "--latent", base.to_str().unwrap(), "--data", d,
        "--views", "2", "--json", "--mesh-samples", "2000",
    ]));
    let r: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    let rows = r["rows"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|x| x["method"].as_str().unwrap()).collect();
    assert_eq!(names.len(), 4, "{names:?}");
    assert!(names[0].starts_with("ka-vae encoder") && names[1].contains("full") && names[2].contains("strided") && names[3].starts_with("regression"));
    for row in rows {
        assert_eq!(row["all"]["views"], 2);
        assert_eq!(row["buckets"].as_array().unwrap().len(), 3);
        let in_buckets: u64 = row["buckets"].as_array().unwrap().iter().map(|b| b["views"].as_u64().unwrap()).sum();
        assert_eq!(in_buckets, 2, "every view falls in one bucket");
    }
    assert_eq!(rows[1]["nfe"], 20.0, "the full sampler visits every one of tiny's 20 steps");
    assert_eq!(rows[2]["nfe"], 5.0);

    let view = data.join("views/i0003_s00_v00.npz");
    let rc = tmp.path().join("rc");
    ok(&kinediff(&[
        "reconstruct-canonical", "--vae", v, "--latent", diff.to_str().unwrap(), "--input", view.to_str().unwrap(), "--out",
        rc.to_str().unwrap(),
    ]));
    for f in ["config.json", "result.json", "reconstruction.png", "samples.png", "frames/frame_00/object.glb", "frames/frame_00/base.ply", "samples/frame_01/lid.ply"] {
        assert!(rc.join(f).exists(), "{f}");
    }

    // Refusals leave nothing behind.
    let e = err(&kinediff(&[
        "reconstruct-canonical", "--vae", v, "--latent", diff.to_str().unwrap(), "--input", view.to_str().unwrap(), "--out",
        rc.to_str().unwrap(),
    ]));
    assert!(e.contains("not empty"), "{e}");
    let cloud = tmp.path().join("cloud.xyz");
    std::fs::write(&cloud, "0 0 1\n0.1 0 1\n").unwrap();
    let e = err(&kinediff(&[
        "reconstruct-canonical", "--vae", v, "--latent", diff.to_str().unwrap(), "--input", cloud.to_str().unwrap(), "--out",
        tmp.path().join("x").to_str().unwrap(),
    ]));
    assert!(e.contains("ground-truth") && !tmp.path().join("x").exists(), "{e}");
    let other_vae = tmp.path().join("vae2");
    let text = std::fs::read_to_string(tiny).unwrap().replace("seed = 1\ndevice = \"cpu\"\n\n[mesh]", "seed = 2\ndevice = \"cpu\"\n\n[mesh]");
    let cfg2 = tmp.path().join("tiny2.toml");
    std::fs::write(&cfg2, text).unwrap();
    ok(&kinediff(&["train", "vae", "--data", d, "--config", cfg2.to_str().unwrap(), "--out", other_vae.to_str().unwrap()]));
    let e = err(&kinediff(&[
        "eval", "latent", "--vae", other_vae.to_str().unwrap(), "--latent", diff.to_str().unwrap(), "--data", d,
    ]));
    assert!(e.contains("KA-VAE"), "{e}");
}
