//! `kinediff eval vae` and `kinediff generate` as a user runs them, on a tiny trained KA-VAE.

mod common;
use common::*;

use std::path::{Path, PathBuf};

fn dataset(dir: &Path, category: &str, seed: &str) -> PathBuf {
    let data = dir.join(format!("ds-{category}"));
    ok(&kinediff(&[
        "data",
        "generate",
        "--category",
        category,
        "--instances",
        "4",
        "--states",
        "4",
        "--views",
        "1",
        "--seed",
        seed,
        "--sdf-samples",
        "3000",
        "--surface-samples",
        "3000",
        "--out",
        data.to_str().unwrap(),
    ]));
    data
}

#[test]
fn eval_and_generate_a_tiny_model_and_refuse_bad_requests() {
    let tmp = tempfile::tempdir().unwrap();
    let data = dataset(tmp.path(), "laptop", "5");
    let tiny = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let run = tmp.path().join("run");
    ok(&kinediff(&[
        "train",
        "vae",
        "--data",
        data.to_str().unwrap(),
        "--config",
        tiny.to_str().unwrap(),
        "--out",
        run.to_str().unwrap(),
    ]));

    // eval --json: one JSON object on stdout with both tasks.
    let report = tmp.path().join("report.json");
    let out = ok(&kinediff(&[
        "eval",
        "vae",
        "--model",
        run.to_str().unwrap(),
        "--data",
        data.to_str().unwrap(),
        "--json",
        "--samples",
        "2000",
        "--report",
        report.to_str().unwrap(),
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).expect("stdout is one JSON object");
    assert_eq!(v["category"], "laptop");
    assert_eq!(v["instances"], 1);
    let rec = &v["reconstruction"];
    assert_eq!(rec["shapes"], 3, "3 states outside the held-out band: {rec}");
    assert_eq!(v["generation"]["shapes"], 1, "one held-out state");
    let acc = rec["seg_accuracy"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&acc));
    assert!(rec["joint_axis_error_deg"].as_f64().unwrap().is_finite());
    for key in ["sdf_false_inside", "sdf_missed_inside"] {
        let share = rec[key].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&share), "{key} = {share}");
    }
    assert_eq!(v["shapes"].as_array().unwrap().len(), 4);
    assert_eq!(serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(&report).unwrap()).unwrap(), v);
    // The human-readable table.
    let text = ok(&kinediff(&[
        "eval",
        "vae",
        "--model",
        run.to_str().unwrap(),
        "--data",
        data.to_str().unwrap(),
        "--samples",
        "500",
    ]));
    assert!(
        text.contains("reconstruction: 3 shapes") && text.contains("CD-w") && text.contains("generation: 1 shapes"),
        "{text}"
    );
    // Each instance's mean CD-w, the one generation shape's figure as its own.
    let gen_shape = v["shapes"].as_array().unwrap().iter().find(|s| s["task"] == "generation").unwrap();
    let line = text.lines().skip_while(|l| !l.starts_with("generation:")).find(|l| l.contains("CD-w L2 per instance:")).expect(&text);
    assert!(line.starts_with(&format!("  CD-w L2 per instance: i{:04} ", gen_shape["instance"].as_u64().unwrap())), "{line}");
    // With the latent fitted to the input cloud: the report says so; a zero rate is refused.
    let (r, d) = (run.to_str().unwrap(), data.to_str().unwrap());
    let base = ["eval", "vae", "--model", r, "--data", d, "--samples", "500", "--instances", "1"];
    let text = ok(&kinediff(&[&base[..], &["--fit-latent", "3"]].concat()));
    assert!(text.contains("latent fitted to the input cloud: 3 Adam steps, lr 0.02, pull 0.001"), "{text}");
    let e = err(&kinediff(&[&base[..], &["--fit-latent", "3", "--fit-lr", "0"]].concat()));
    assert!(e.contains("--fit-lr"), "{e}");

    // generate: two states and an interpolation towards another instance.
    let gen_dir = tmp.path().join("gen");
    let from = data.join("samples/i0000_s00.surface.npz");
    let other = data.join("samples/i0001_s00.surface.npz");
    let args = [
        "generate",
        "--model",
        run.to_str().unwrap(),
        "--from",
        from.to_str().unwrap(),
        "--joints",
        "0.3;1.2",
        "--interpolate",
        other.to_str().unwrap(),
        "--steps",
        "3",
        "--out",
        gen_dir.to_str().unwrap(),
    ];
    ok(&kinediff(&args));
    for f in [
        "config.json",
        "result.json",
        "sweep.png",
        "interpolation.png",
        "sweep/frame_01/object.glb",
        "interpolation/frame_02/object.glb",
    ] {
        assert!(gen_dir.join(f).exists(), "{f} missing");
    }
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(gen_dir.join("result.json")).unwrap()).unwrap();
    assert_eq!(result["sweep"].as_array().unwrap().len(), 2);
    assert_eq!(result["interpolation"].as_array().unwrap().len(), 3);
    assert!((result["sweep"][1]["q"][0].as_f64().unwrap() - 1.2).abs() < 1e-6);
    let frame = gen_dir.join("sweep/frame_00");
    let plys: Vec<_> = std::fs::read_dir(&frame)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().extension().is_some_and(|x| x == "ply"))
        .collect();
    assert_eq!(plys.len(), 2, "one PLY per part");
    for p in plys {
        kinediff_geom::mesh_io::read_ply(p.path()).expect("part PLY reads back");
    }
    let strip = image::open(gen_dir.join("sweep.png")).unwrap();
    assert!(strip.width() > 2 * 320 && strip.height() == 240);

    // Refusals, with nothing written.
    let o = kinediff(&args);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--force"));
    let fresh = tmp.path().join("gen2");
    let o = kinediff(&[
        "generate",
        "--model",
        run.to_str().unwrap(),
        "--from",
        from.to_str().unwrap(),
        "--joints",
        "0.3,1.2",
        "--out",
        fresh.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("1 joints") && err.contains("';'"), "{err}");
    assert!(!fresh.exists(), "a refused run writes nothing");
    let nan = tmp.path().join("nan.xyz");
    std::fs::write(&nan, "0 0 0\nnan 1 2\n").unwrap();
    let o = kinediff(&[
        "generate",
        "--model",
        run.to_str().unwrap(),
        "--from",
        nan.to_str().unwrap(),
        "--out",
        fresh.to_str().unwrap(),
    ]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("not finite"));
    assert!(!fresh.exists());
    let glasses = dataset(tmp.path(), "eyeglasses", "6");
    let o = kinediff(&["eval", "vae", "--model", run.to_str().unwrap(), "--data", glasses.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("category"), "{err}");
    let o = kinediff(&[
        "eval",
        "vae",
        "--model",
        tmp.path().join("nope").to_str().unwrap(),
        "--data",
        data.to_str().unwrap(),
    ]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("no such run"));
}
