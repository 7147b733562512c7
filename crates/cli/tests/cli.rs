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

/// `eval summary` on the committed models: a row per category in both tables, the figures read
/// from the reports (older report versions included), the paper's beside them; an empty folder
/// is refused by name.
#[test]
fn eval_summary_tables_every_committed_category_beside_the_paper() {
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("summary.md");
    let o = ok(&kinediff(&["eval", "summary", "--models", models.to_str().unwrap(), "--out", out.to_str().unwrap()]));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), o);
    let (shape, pose) = o.split_once("## Pose").expect("two tables");
    for cat in std::fs::read_dir(&models).unwrap().map(|e| e.unwrap().path()).filter(|p| p.join("eval").is_dir()) {
        let name = cat.file_name().unwrap().to_str().unwrap();
        let row = |table: &str| table.lines().find(|l| l.starts_with(&format!("| {name} |"))).map(str::to_string);
        let s = row(shape).unwrap_or_else(|| panic!("{name} missing from:\n{o}"));
        assert!(row(pose).is_some(), "{name} missing from:\n{o}");
        // The KA-VAE's reconstruction CD-w (L2) as its report has it.
        let vae: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(cat.join("eval/vae.json")).unwrap()).unwrap();
        let cd_w = vae["reconstruction"]["cd_w"]["l2"].as_f64().unwrap();
        assert!(s.starts_with(&format!("| {name} | {cd_w:.2} / ")), "{s}");
    }
    assert!(o.contains("| 1.81 / 2.21 / 1.34 | 2.36 / 2.13 / 2.58 | 4.28 / 6.17 |"), "the laptop's paper figures:\n{o}");
    let e = err(&kinediff(&["eval", "summary", "--models", tmp.path().to_str().unwrap()]));
    assert!(e.contains("no <category>/eval/ folder"), "{e}");
}

/// Finding 7 of issue 25: CI runs the README's test command under a per-test time limit (a
/// nextest profile), so one hung test fails instead of hanging the run.
#[test]
fn ci_runs_the_readmes_test_command_with_a_time_limit_per_test() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read = |f: &str| std::fs::read_to_string(root.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
    let command = "cargo nextest run --workspace";
    assert!(read("README.md").contains(&format!("{command}   ")), "the README's test command is not `{command}`");
    let ci = read(".ci/run");
    let line = ci.lines().find(|l| l.starts_with(command)).unwrap_or_else(|| panic!(".ci/run does not run `{command}`"));
    assert!(line.contains("--profile ci"), "{line}");
    let cfg: toml::Table = toml::from_str(&read(".config/nextest.toml")).unwrap();
    for profile in ["default", "ci"] {
        let slow = &cfg["profile"][profile]["slow-timeout"];
        assert!(slow["terminate-after"].as_integer().is_some_and(|n| n > 0), "{profile}: {slow}");
    }
}
