//! The `kinediff` binary as a user runs it.

mod common;
use common::*;

#[test]
fn generate_inspect_preview_round_trip() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("ds");
    let o = kinediff(&[
        "data",
        "generate",
        "--category",
        "laptop",
        "--instances",
        "2",
        "--states",
        "2",
        "--views",
        "1",
        "--seed",
        "3",
        "--sdf-samples",
        "2000",
        "--sdf-near-fraction",
        "0.5",
        "--surface-samples",
        "2000",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["config"]["sdf"]["near_fraction"], 0.5);
    let o = kinediff(&["data", "inspect", out.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{text}{}", String::from_utf8_lossy(&o.stderr));
    assert!(text.contains("1 train, 1 test") && text.contains("all files present"), "{text}");
    let png = tmp.path().join("p.png");
    let o = kinediff(&[
        "data",
        "preview",
        out.to_str().unwrap(),
        "--sample",
        "i0001_s01_v00",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = image::open(&png).unwrap();
    assert!(img.width() > 3 * 640 && img.height() == 480);
    // A second generate into the same folder is refused without --force.
    let o = kinediff(&["data", "generate", "--category", "laptop", "--instances", "2", "--out", out.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--force"));
    // A broken file is reported by inspect.
    std::fs::write(out.join("views/i0000_s00_v00.npz"), b"truncated").unwrap();
    let o = kinediff(&["data", "inspect", out.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("i0000_s00_v00.npz"));
}

#[test]
fn unknown_category_lists_the_valid_ones_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("never");
    let o = kinediff(&["data", "generate", "--category", "toaster", "--out", out.to_str().unwrap()]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("toaster") && err.contains("eyeglasses") && err.contains("stapler"), "{err}");
    assert!(!out.exists());
    let o = kinediff(&["data", "generate", "--category", "laptop", "--instances", "0", "--out", out.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("instances"));
    assert!(!out.exists());
    let o = kinediff(&["data", "generate", "--category", "laptop", "--sdf-near-fraction", "1.5", "--out", out.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("near_fraction"), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!out.exists());
}

#[test]
fn missing_urdf_names_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("u");
    let o = kinediff(&[
        "data",
        "generate",
        "--category",
        "cabinet",
        "--urdf",
        "/nonexistent/mobility.urdf",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/mobility.urdf"));
    assert!(!out.exists());
}
