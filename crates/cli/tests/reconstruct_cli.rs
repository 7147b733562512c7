//! `kinediff reconstruct` and `eval recon` as a user runs them, on tiny models trained here:
//! every output, the URDF read back by both importers and matching the reconstruction, a depth
//! image input, and the refusals (which leave nothing behind).

mod common;
use common::*;

use glam::Vec3;
use kinediff_geom::Pose;
use std::path::Path;

/// A tiny laptop dataset and a model set (pose, vae, latent) trained on it with tiny.toml.
fn tiny_models(root: &Path) -> (String, String) {
    let data = root.join("ds");
    let d = data.to_str().unwrap().to_string();
    ok(&kinediff(&[
        "data", "generate", "--category", "laptop", "--instances", "4", "--states", "3", "--views", "2", "--seed", "3",
        "--sdf-samples", "3000", "--surface-samples", "3000", "--out", &d,
    ]));
    let tiny = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let tiny = tiny.to_str().unwrap();
    let m = root.join("models");
    let sub = |n: &str| m.join(n).to_str().unwrap().to_string();
    ok(&kinediff(&["train", "vae", "--data", &d, "--config", tiny, "--out", &sub("vae")]));
    ok(&kinediff(&["train", "pose", "--data", &d, "--config", tiny, "--out", &sub("pose")]));
    ok(&kinediff(&["train", "latent", "--vae", &sub("vae"), "--data", &d, "--config", tiny, "--out", &sub("latent")]));
    (d, m.to_str().unwrap().to_string())
}

fn pose_of(v: &serde_json::Value) -> Pose {
    let r: Vec<Vec<f32>> = serde_json::from_value(v["rotation"].clone()).unwrap();
    let t: Vec<f32> = serde_json::from_value(v["translation"].clone()).unwrap();
    let rows = glam::Mat3::from_cols_array(&[r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]]);
    Pose::new(rows, Vec3::from_slice(&t))
}

#[test]
fn reconstruct_exports_a_urdf_that_matches_and_eval_recon_reports_rounds() {
    let tmp = tempfile::tempdir().unwrap();
    let (d, m) = tiny_models(tmp.path());
    let view = Path::new(&d).join("views/i0003_s01_v00.npz");
    let out = tmp.path().join("rec");
    let text = ok(&kinediff(&[
        "reconstruct", "--category", "laptop", "--models", &m, "--input", view.to_str().unwrap(), "--rounds", "2",
        "--joints", "0.3;1.2", "--out", out.to_str().unwrap(),
    ]));
    assert!(text.contains("reconstructed a laptop") && text.contains("URDF:"), "{text}");
    for f in [
        "result.json", "config.json", "observed.ply", "parts/base.ply", "parts/lid.ply", "object.glb", "preview.png",
        "urdf/laptop.urdf", "urdf/meshes/base.obj", "urdf/meshes/lid.obj", "articulated/state_01/lid.ply", "articulated/sweep.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap();
    let ran = r["rounds"].as_array().unwrap().len();
    assert!(ran == 2 || (ran >= 1 && r["converged_after_round"] == ran as u64), "{}", r["rounds"]);
    let mut prev = f64::INFINITY;
    for round in r["rounds"].as_array().unwrap() {
        let best = round["best"].as_f64().unwrap();
        assert!(best <= round["before"].as_f64().unwrap() && best <= prev, "a round made it worse: {round}");
        prev = best;
    }
    for key in ["pose", "latent", "refine", "mesh", "reconstruction"] {
        assert!(r["times_ms"][key].as_f64().unwrap() >= 0.0, "{key}");
    }
    assert!(r["initial"]["spread"]["hypotheses"].as_u64().unwrap() > 0);
    let q = r["joints"][0]["state"].as_f64().unwrap() as f32;
    let base = pose_of(&r["base_pose"]);

    // The URDF loads with urdf-rs and with our importer; posed by the estimated base pose at the
    // estimated joint state it is the reconstruction.
    let urdf = out.join("urdf/laptop.urdf");
    let robot = urdf_rs::read_file(&urdf).expect("urdf-rs reads the export");
    assert_eq!(robot.joints.iter().filter(|j| matches!(j.joint_type, urdf_rs::JointType::Revolute)).count(), 1);
    let obj = kinediff_data::urdf::load_urdf(&urdf, Some("laptop")).expect("our importer reads the export");
    let twin = obj.at_state(&[q]).unwrap().part_meshes();
    for (k, name) in ["base", "lid"].iter().enumerate() {
        let ours = kinediff_geom::mesh_io::read_ply(out.join(format!("parts/{name}.ply"))).unwrap();
        let (lo, hi) = ours.bounds().unwrap();
        let (tlo, thi) = twin[k].transformed(&base).bounds().unwrap();
        assert!((lo - tlo).length() < 2e-3 && (hi - thi).length() < 2e-3, "{name}: {lo} {hi} vs the URDF's {tlo} {thi}");
    }

    // A depth image of the same view (16-bit PNG, mm) with intrinsics goes the same way.
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(view.with_extension("json")).unwrap()).unwrap();
    let k = &meta["intrinsics"];
    let (fx, fy, cx, cy) = (k["fx"].as_f64().unwrap() as f32, k["fy"].as_f64().unwrap() as f32, k["cx"].as_f64().unwrap() as f32, k["cy"].as_f64().unwrap() as f32);
    let (w, h) = (k["width"].as_u64().unwrap() as u32, k["height"].as_u64().unwrap() as u32);
    let pts = kinediff_data::cloud_io::read_point_cloud(&view).unwrap();
    let mut depth = image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::new(w, h);
    for p in &pts {
        let (u, v) = ((fx * p.x / p.z + cx).round(), (fy * p.y / p.z + cy).round());
        if u >= 0.0 && v >= 0.0 && (u as u32) < w && (v as u32) < h {
            depth.put_pixel(u as u32, v as u32, image::Luma([(p.z * 1000.0).round() as u16]));
        }
    }
    let png = tmp.path().join("depth.png");
    depth.save(&png).unwrap();
    let intr = format!("{fx},{fy},{cx},{cy}");
    let dout = tmp.path().join("rec-depth");
    ok(&kinediff(&[
        "reconstruct", "--category", "laptop", "--models", &m, "--input", png.to_str().unwrap(), "--intrinsics", &intr,
        "--rounds", "1", "--out", dout.to_str().unwrap(),
    ]));
    assert!(dout.join("result.json").is_file());

    // eval recon: one row per round count and per visible-ratio bucket.
    let report = tmp.path().join("recon.json");
    let text = ok(&kinediff(&[
        "eval", "recon", "--models", &m, "--data", &d, "--views", "2", "--rounds", "2", "--mesh-samples", "2000", "--json",
        "--report", report.to_str().unwrap(),
    ]));
    let e: serde_json::Value = serde_json::from_str(&text).expect("one JSON object");
    assert_eq!(e["views"], 2);
    let rows = e["by_round"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0]["label"], "round 0");
    assert_eq!(e["by_visibility"].as_array().unwrap().len(), 3);
    let full: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    for v in full["per_view"].as_array().unwrap() {
        let obj: Vec<f64> = v["rounds"].as_array().unwrap().iter().map(|r| r["objective"].as_f64().unwrap()).collect();
        assert!(obj.windows(2).all(|w| w[1] <= w[0]), "the kept objective rose: {obj:?}");
        assert!((1..=2).contains(&v["modes"].as_array().unwrap().len()), "two pose modes at most by default");
    }

    // With every pose mode tried, each refined round keeps the mode that fits best, and round 0
    // the densest.
    let report = tmp.path().join("recon-modes.json");
    let text = ok(&kinediff(&[
        "eval", "recon", "--models", &m, "--data", &d, "--views", "2", "--rounds", "2", "--mesh-samples", "2000",
        "--pose-modes", "8", "--report", report.to_str().unwrap(),
    ]));
    assert!(text.contains("pose modes:"), "{text}");
    let full: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    for v in full["per_view"].as_array().unwrap() {
        let modes = v["modes"].as_array().unwrap();
        assert!(!modes.is_empty() && modes.len() <= 8, "{modes:?}");
        for (r, round) in v["rounds"].as_array().unwrap().iter().enumerate() {
            let each: Vec<f64> = modes.iter().map(|m| m["objective_after"][r].as_f64().unwrap()).collect();
            let min = if r == 0 { each[0] } else { each.iter().copied().fold(f64::INFINITY, f64::min) };
            assert!((round["objective"].as_f64().unwrap() - min).abs() <= 1e-9 * min.max(1.0), "round {r} kept {round} of {each:?}");
        }
    }

    // With a switch ratio, a further mode is kept only where it fits below that share of the densest.
    let report = tmp.path().join("recon-ratio.json");
    ok(&kinediff(&[
        "eval", "recon", "--models", &m, "--data", &d, "--views", "2", "--rounds", "2", "--mesh-samples", "2000",
        "--pose-modes", "8", "--mode-switch-ratio", "0.5", "--report", report.to_str().unwrap(),
    ]));
    let full: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    for v in full["per_view"].as_array().unwrap() {
        let modes = v["modes"].as_array().unwrap();
        for (r, round) in v["rounds"].as_array().unwrap().iter().enumerate() {
            let each: Vec<f64> = modes.iter().map(|m| m["objective_after"][r].as_f64().unwrap()).collect();
            let better = each[1..].iter().copied().filter(|&o| r > 0 && o < 0.5 * each[0]).fold(f64::INFINITY, f64::min);
            let want = if better.is_finite() { better } else { each[0] };
            assert!((round["objective"].as_f64().unwrap() - want).abs() <= 1e-6 * want.max(1e-12), "round {r} kept {round} of {each:?}");
        }
    }

    // With the latent fitted in every round, the fit is one more candidate: logged, and never
    // above the round's best.
    let fout = tmp.path().join("rec-fit");
    ok(&kinediff(&[
        "reconstruct", "--category", "laptop", "--models", &m, "--input", view.to_str().unwrap(), "--rounds", "2",
        "--fit-latent", "5", "--out", fout.to_str().unwrap(),
    ]));
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(fout.join("result.json")).unwrap()).unwrap();
    for round in r["rounds"].as_array().unwrap() {
        let fitted = round["fitted"].as_f64().unwrap_or_else(|| panic!("no fitted objective in {round}"));
        assert!(round["best"].as_f64().unwrap() <= fitted.min(round["before"].as_f64().unwrap()), "{round}");
    }
    assert!(!r["rounds"].as_array().unwrap().is_empty(), "no round ran");

    // The set's inference.toml gives the rounds and the fit where no flag does; flags win.
    let settings = Path::new(&m).join("inference.toml");
    std::fs::write(&settings, "rounds = 0\n[latent_fit]\niterations = 2\n").unwrap();
    let rounds_of = |extra: &[&str]| -> Vec<serde_json::Value> {
        let o = tmp.path().join("rec-set");
        let mut args = vec!["reconstruct", "--category", "laptop", "--models", &m, "--input", view.to_str().unwrap(), "--force", "--out", o.to_str().unwrap()];
        args.extend_from_slice(extra);
        ok(&kinediff(&args));
        let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(o.join("result.json")).unwrap()).unwrap();
        r["rounds"].as_array().unwrap().clone()
    };
    assert!(rounds_of(&[]).is_empty(), "rounds = 0 ran rounds");
    let fitted_by_set = rounds_of(&["--rounds", "1"]);
    assert!(fitted_by_set.len() == 1 && fitted_by_set[0]["fitted"].is_number(), "{fitted_by_set:?}");
    let by_flags = rounds_of(&["--rounds", "2", "--fit-latent", "0"]);
    assert!(!by_flags.is_empty() && by_flags.len() <= 2 && by_flags.iter().all(|r| r["fitted"].is_null()), "{by_flags:?}");
    // The config.json of a reconstruction with the set's settings and `extra` flags.
    let config_of = |extra: &[&str]| -> serde_json::Value {
        let o = tmp.path().join("rec-config");
        let mut args = vec!["reconstruct", "--category", "laptop", "--models", &m, "--input", view.to_str().unwrap(), "--force", "--out", o.to_str().unwrap()];
        args.extend_from_slice(extra);
        ok(&kinediff(&args));
        serde_json::from_str(&std::fs::read_to_string(o.join("config.json")).unwrap()).unwrap()
    };
    // The set's trust region reaches the refinement; `--max-rotation-deg none` lifts it.
    std::fs::write(&settings, "rounds = 1\nmax_rotation_deg = 0.5\n").unwrap();
    let bound_of = |extra: &[&str]| config_of(extra)["recon"]["refine"]["max_rotation_deg"].clone();
    assert_eq!(bound_of(&[]).as_f64(), Some(0.5));
    assert!(bound_of(&["--max-rotation-deg", "none"]).is_null());
    assert_eq!(bound_of(&["--max-rotation-deg", "3"]).as_f64(), Some(3.0));
    // The set's pose modes likewise; the flag wins (2 without a setting, as above).
    assert_eq!(config_of(&[])["recon"]["pose_modes"].as_u64(), Some(2));
    std::fs::write(&settings, "rounds = 0\npose_modes = 1\n").unwrap();
    assert_eq!(config_of(&[])["recon"]["pose_modes"].as_u64(), Some(1));
    assert_eq!(config_of(&["--pose-modes", "3"])["recon"]["pose_modes"].as_u64(), Some(3));
    // The set's latent sampler likewise (the latent run's without one).
    std::fs::write(&settings, "rounds = 0\n[latent_sample]\nsamples = 3\nstrided_steps = 5\n").unwrap();
    let set = config_of(&[])["recon"].clone();
    assert!(set["samples"] == 3 && set["sampler"]["strided"] == 5, "{set}");
    let flags = config_of(&["--samples", "2", "--steps", "7"])["recon"].clone();
    assert!(flags["samples"] == 2 && flags["sampler"]["strided"] == 7, "{flags}");
    // The set's mesh dilation reaches the mesher; the flag wins.
    std::fs::write(&settings, "rounds = 0\n[mesh]\nclosed_parts = true\ndilation = 0.25\n").unwrap();
    assert_eq!(config_of(&[])["mesh"]["dilation"].as_f64(), Some(0.25));
    assert!(config_of(&["--mesh-dilation", "0"])["mesh"].get("dilation").is_none(), "a zero dilation is left out");
    // The set's [mesh] reaches the mesher (closed parts, marching tetrahedra); the flag splits again.
    std::fs::write(&settings, "rounds = 0\n[mesh]\nclosed_parts = true\n").unwrap();
    let closed = config_of(&[])["mesh"].clone();
    assert!(closed["closed_parts"] == true && closed["extractor"] == "marching_tetrahedra", "{closed}");
    let split = config_of(&["--mesh-closed-parts", "false"])["mesh"].clone();
    assert!(split["closed_parts"] == false && split["extractor"] == "surface_nets", "{split}");
    std::fs::write(&settings, "rounds = -1\n").unwrap();
    let e = err(&kinediff(&["reconstruct", "--category", "laptop", "--models", &m, "--input", view.to_str().unwrap(), "--out", tmp.path().join("rec-bad").to_str().unwrap()]));
    assert!(e.contains("inference.toml"), "{e}");
    std::fs::remove_file(&settings).unwrap();

    // Refusals: clear errors, no output folder.
    let refuse = |input: &Path, extra: &[&str], want: &str| {
        let o = tmp.path().join("refused");
        let mut args = vec!["reconstruct", "--category", "laptop", "--models", &m, "--input", input.to_str().unwrap(), "--out", o.to_str().unwrap()];
        args.extend_from_slice(extra);
        let e = err(&kinediff(&args));
        assert!(e.contains(want), "expected '{want}' in: {e}");
        assert!(!o.exists(), "a refused run wrote {}", o.display());
    };
    let write = |name: &str, body: &str| {
        let p = tmp.path().join(name);
        std::fs::write(&p, body).unwrap();
        p
    };
    refuse(&write("empty.xyz", "# no points\n"), &[], "empty");
    refuse(&write("few.xyz", "0 0 1\n0.01 0 1\n0 0.01 1\n"), &[], "at least");
    refuse(&write("nan.xyz", "0 0 1\nnan 0 1\n"), &[], "not finite");
    refuse(&write("inf.xyz", "0 0 1\ninf 0 1\n"), &[], "not finite");
    refuse(&write("junk.ply", "this is not a ply file"), &[], "junk.ply");
    refuse(&png, &[], "intrinsics");
    refuse(&tmp.path().join("missing.ply"), &[], "no such file");
    refuse(&view, &["--max-rotation-deg", "nan"], "--max-rotation-deg");
    refuse(&view, &["--mode-switch-ratio", "1.5"], "--mode-switch-ratio");
    refuse(&view, &["--mode-switch-ratio", "0"], "--mode-switch-ratio");
    refuse(&view, &["--fit-latent", "5", "--fit-lr", "0"], "--fit-lr");
    let e = err(&kinediff(&[
        "reconstruct", "--category", "eyeglasses", "--models", &m, "--input", view.to_str().unwrap(), "--out",
        tmp.path().join("refused").to_str().unwrap(),
    ]));
    assert!(e.contains("'laptop'") && e.contains("eyeglasses"), "{e}");
    let e = err(&kinediff(&[
        "reconstruct", "--category", "laptop", "--models", &m, "--input", view.to_str().unwrap(), "--out", out.to_str().unwrap(),
    ]));
    assert!(e.contains("not empty"), "{e}");
}

/// The README's main command: an unseen synthetic laptop, rendered as a depth image and
/// reconstructed with the committed models, close to the truth it was rendered from.
#[test]
fn demo_reconstructs_an_unseen_laptop_with_the_committed_models() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("demo");
    let text = ok(&kinediff(&["demo", "--out", out.to_str().unwrap()]));
    for f in [
        "previews/laptop.png", "previews/drawer.png", "input/depth.png", "input/mask.png", "input/intrinsics.txt",
        "reconstruction/result.json", "reconstruction/preview.png", "reconstruction/object.glb", "reconstruction/urdf/laptop.urdf",
    ] {
        assert!(out.join(f).is_file(), "{f} missing:\n{text}");
    }
    // "against the truth: base rotation R deg, translation T mm, lid angle A deg (true B)"
    let line = text.lines().find(|l| l.starts_with("against the truth")).unwrap_or_else(|| panic!("{text}"));
    let nums: Vec<f32> = line
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
        .filter_map(|s| s.parse().ok())
        .collect();
    let (rot, trans_mm, lid, lid_true) = (nums[0], nums[1], nums[2], nums[3]);
    // About three times the errors measured on 2026-12-18 (0.58 deg, 8.3 mm, 0.21 deg).
    assert!(rot < 1.8, "base rotation error {rot} deg: {line}");
    assert!(trans_mm < 25.0, "translation error {trans_mm} mm: {line}");
    assert!((lid - lid_true).abs() < 0.9, "lid angle {lid} vs {lid_true}: {line}");
    // The committed laptop set closes its parts (models/laptop/inference.toml [mesh]): each part
    // is one watertight body, as trimesh counts it.
    let parts: Vec<_> = std::fs::read_dir(out.join("reconstruction/parts")).unwrap().map(|e| e.unwrap().path()).collect();
    assert_eq!(parts.len(), 2, "{parts:?}");
    for p in &parts {
        let t = kinediff_geom::mesh_topology::Topology::of(&kinediff_geom::mesh_io::read_ply(p).unwrap());
        assert!(t.faces > 0 && t.open_edges == 0 && t.non_manifold_edges == 0 && t.inconsistent_edges == 0 && t.bodies == 1, "{}: {t:?}", p.display());
    }
    // Run again: the earlier demo is replaced (it carries kinediff's marker).
    ok(&kinediff(&["demo", "--out", out.to_str().unwrap()]));
    assert!(out.join(".kinediff-output.json").is_file() && out.join("reconstruction/result.json").is_file());
}

/// `bench --quick` on one category: every stage runs, the tables and the JSON are written, a
/// second run resumes the trainings instead of redoing them, a third on the same checkpoints
/// reuses the reports, an interrupted evaluation resumes, and another category keeps the first
/// one in the tables.
#[test]
fn bench_quick_writes_the_three_tables_and_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let (runs, out) = (tmp.path().join("runs"), tmp.path().join("bench"));
    let args = ["bench", "--suite", "artimage", "--quick", "--category", "laptop", "--runs", runs.to_str().unwrap(), "--out", out.to_str().unwrap()];
    let first = ok(&kinediff(&args));
    // The repository's laptop models were trained with configs/cpu.toml, not the quick config.
    assert!(first.contains("ka-vae trains here (models/laptop/vae: trained with another config)"), "{first}");
    let md = std::fs::read_to_string(out.join("artimage-quick.md")).unwrap();
    for want in [
        "## Table 1",
        "## Table 2",
        "## Table 3",
        "| laptop | pose-score |",
        "| laptop | pose-regression |",
        "round 5",
        "40-80%",
        "| laptop | A-SDF, code fitted (true pose and joint state) | generation |",
        "| laptop | ours: latent diffusion (strided",
        "| laptop | A-SDF, joint state fitted (true pose given) |",
        // The two end-to-end methods paired by view, before and after refinement.
        "## Ours against the baselines, view by view",
        "| laptop | 0 | 4 | ",
        "| laptop | 5 | 4 | ",
        // The paper's own numbers beside ours (its Tables 1 and 2).
        "| laptop | paper: KineDiff3D | reconstruction | its data | - | 1.81 | 2.21 | 1.34 |",
        "| laptop | paper: A-SDF | generation | its data | - | 6.17 | - | - |",
        "| laptop | paper: GenPose (its data) | 4.70 | 6.40 | 3.40 | 3.80 | 3.00 | - |",
    ] {
        assert!(md.contains(want), "'{want}' missing from:\n{md}");
    }
    let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("artimage-quick.json")).unwrap()).unwrap();
    assert_eq!(j["categories"][0]["category"], "laptop");
    assert_eq!(j["categories"][0]["recon"]["by_round"].as_array().unwrap().len(), 6);
    assert_eq!(j["categories"][0]["asdf"]["rows"].as_array().unwrap().len(), 3);
    // Rerun with the trained KA-VAE's last checkpoint offered as a pretrained model: it is taken
    // as it is, and the other trainings resume to a no-op.
    let ckpts = runs.join("artimage-quick/laptop/vae/checkpoints");
    let last = std::fs::read_dir(&ckpts).unwrap().map(|e| e.unwrap().path()).max().unwrap();
    let pre = tmp.path().join("pre");
    std::fs::create_dir_all(pre.join("laptop/vae")).unwrap();
    for f in std::fs::read_dir(&last).unwrap() {
        let f = f.unwrap().path();
        std::fs::copy(&f, pre.join("laptop/vae").join(f.file_name().unwrap())).unwrap();
    }
    let again = ok(&kinediff(&[&args[..], &["--pretrained", pre.to_str().unwrap()]].concat()));
    assert!(again.contains("ka-vae pretrained ("), "{again}");
    assert!(!again.contains("KA-VAE trained"), "{again}");
    assert!(again.contains("pose-score trains here"), "{again}");
    assert!(again.contains("asdf trained (0 s this run)"), "{again}");
    let md = std::fs::read_to_string(out.join("artimage-quick.md")).unwrap();
    assert!(md.contains("laptop: pretrained, not trained by this run:"), "{md}");
    assert!(!again.contains("reports reused"), "another KA-VAE must be evaluated again: {again}");
    // A third run on the same checkpoints takes the saved reports and writes the same tables.
    let third = ok(&kinediff(&[&args[..], &["--pretrained", pre.to_str().unwrap()]].concat()));
    assert!(third.contains("laptop: reports reused"), "{third}");
    assert_eq!(std::fs::read_to_string(out.join("artimage-quick.md")).unwrap(), md);
    // An evaluation interrupted before its last report: a rerun keeps the finished reports and
    // computes the missing one, with the same figures.
    let laptop = runs.join("artimage-quick/laptop");
    std::fs::remove_file(laptop.join("reports.json")).unwrap();
    std::fs::remove_file(laptop.join("eval/asdf.json")).unwrap();
    let resumed = ok(&kinediff(&[&args[..], &["--pretrained", pre.to_str().unwrap()]].concat()));
    for kept in ["vae.json", "pose-score.json", "latent.json", "recon-baselines.json"] {
        assert!(resumed.contains(&format!("{kept} kept from the interrupted evaluation")), "{kept}: {resumed}");
    }
    assert!(!resumed.contains("asdf.json kept") && laptop.join("eval/asdf.json").exists(), "{resumed}");
    // Tables 1 and 3 hold no timings.
    let timeless = |md: &str| {
        let (t1, rest) = md.split_once("## Table 2").unwrap();
        (t1.to_string(), rest.split_once("## Table 3").unwrap().1.split("## Time and memory").next().unwrap().to_string())
    };
    assert_eq!(timeless(&std::fs::read_to_string(out.join("artimage-quick.md")).unwrap()), timeless(&md));
    // Another category benched on its own: the tables keep the laptop's saved reports.
    let other: Vec<&str> = [&args[..], &["--pretrained", pre.to_str().unwrap()]].concat().into_iter().map(|a| if a == "laptop" { "eyeglasses" } else { a }).collect();
    let fourth = ok(&kinediff(&other));
    assert!(fourth.contains("laptop: earlier reports kept in the tables"), "{fourth}");
    let md = std::fs::read_to_string(out.join("artimage-quick.md")).unwrap();
    assert!(md.contains("| laptop | pose-score |") && md.contains("| eyeglasses | pose-score |"), "{md}");
    assert!(md.find("| laptop | pose-score |") < md.find("| eyeglasses | pose-score |"), "suite order: {md}");
    let e = err(&kinediff(&["bench", "--suite", "artimage", "--quick", "--category", "box", "--runs", runs.to_str().unwrap()]));
    assert!(e.contains("not in the artimage suite"), "{e}");
}

/// `bench --quick` on the sensor-noise suite: its datasets have noisy views, the pose and latent
/// modules train on them whatever is pretrained, and the tables carry the paper's Table 4 rows.
#[test]
fn bench_quick_reartmix_trains_on_noisy_views_with_table_4_beside() {
    let tmp = tempfile::tempdir().unwrap();
    let (runs, out) = (tmp.path().join("runs"), tmp.path().join("bench"));
    let log = ok(&kinediff(&["bench", "--suite", "reartmix", "--quick", "--category", "stapler", "--runs", runs.to_str().unwrap(), "--out", out.to_str().unwrap()]));
    for want in ["pretrained models: the KA-VAE only", "pose-score trains here (on views with the sensor noise)", "latent-diffusion trains here (on views with the sensor noise)"] {
        assert!(log.contains(want), "'{want}' missing from:\n{log}");
    }
    let view: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(runs.join("reartmix-quick/stapler/data/views/i0000_s00_v00.json")).unwrap()).unwrap();
    assert_eq!(view["noisy"], true);
    let md = std::fs::read_to_string(out.join("reartmix-quick.md")).unwrap();
    for want in [
        "| stapler | paper: KineDiff3D | reconstruction | its data | - | 2.00 | 2.54 | 2.31 |",
        "| stapler | paper: KineDiff3D (its data) | 2.90 | 2.90 | - | - | - | - |",
        "| stapler | A-SDF, code fitted (true pose and joint state) | - |",
    ] {
        assert!(md.contains(want), "'{want}' missing from:\n{md}");
    }
}

/// `train asdf` and `eval asdf`: the three rows (two A-SDF protocols and ours), and clear
/// refusals for a checkpoint of another kind and a config without an [asdf] section.
#[test]
fn train_and_eval_asdf_give_three_rows_and_refuse_bad_inputs() {
    let tmp = tempfile::tempdir().unwrap();
    let (d, m) = tiny_models(tmp.path());
    let tiny = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml");
    let run = tmp.path().join("asdf");
    let out = ok(&kinediff(&["train", "asdf", "--data", &d, "--config", tiny.to_str().unwrap(), "--out", run.to_str().unwrap()]));
    assert!(out.contains("trained asdf steps 0..30"), "{out}");
    let j = ok(&kinediff(&["eval", "asdf", "--model", run.to_str().unwrap(), "--models", &m, "--data", &d, "--views", "2", "--mesh-samples", "2000", "--json"]));
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3, "{j}");
    assert!(rows[2]["method"].as_str().unwrap().starts_with("ours"), "{j}");
    assert!(rows[2]["reconstruction"][1].is_object() && rows[0]["reconstruction"][1].is_null(), "{j}");
    // Each method's own peak memory (Linux's /proc, which the CI has).
    assert!(rows.iter().all(|r| r["peak_rss_mb"].as_f64().is_some_and(|m| m > 10.0)), "{j}");
    let e = err(&kinediff(&["eval", "asdf", "--model", &format!("{m}/vae"), "--data", &d]));
    assert!(e.contains("asdf"), "{e}");
    let text = std::fs::read_to_string(&tiny).unwrap();
    let no_asdf = tmp.path().join("no-asdf.toml");
    std::fs::write(&no_asdf, &text[..text.find("[asdf.model]").unwrap()]).unwrap();
    let e = err(&kinediff(&["train", "asdf", "--data", &d, "--config", no_asdf.to_str().unwrap(), "--out", tmp.path().join("x").to_str().unwrap()]));
    assert!(e.contains("[asdf.model]"), "{e}");
}

/// The twin settings reach the URDF: the demo's depth view reconstructed with a face budget, a
/// density and a piece limit gives links within them, masses at that density, and a URDF that
/// urdf-rs reads with one collision element per piece; bad settings are refused before anything
/// is written.
#[test]
fn reconstruct_builds_the_twin_it_is_asked_for() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = tmp.path().join("demo");
    ok(&kinediff(&["demo", "--out", demo.to_str().unwrap()]));
    let input = demo.join("input");
    let intr = std::fs::read_to_string(input.join("intrinsics.txt")).unwrap();
    let out = tmp.path().join("rec");
    let (depth, mask, o) = (input.join("depth.png"), input.join("mask.png"), out.to_str().unwrap().to_string());
    let base = ["reconstruct", "--category", "laptop", "--input", depth.to_str().unwrap(), "--mask", mask.to_str().unwrap(), "--intrinsics", intr.trim()];
    let with = |extra: &[&str]| kinediff(&[&base[..], extra].concat());
    let text = ok(&with(&["--max-faces", "400", "--density", "1000", "--collision-pieces", "4", "--out", &o]));
    assert!(text.contains("collision pieces"), "{text}");
    let r: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("result.json")).unwrap()).unwrap();
    assert_eq!(r["twin"]["density_kg_m3"], 1000.0);
    let links = r["twin"]["links"].as_array().unwrap();
    assert_eq!(links.len(), 2);
    let robot = urdf_rs::read_file(out.join("urdf/laptop.urdf")).unwrap();
    for l in links {
        let (pieces, faces, mass, vol) = (l["collision_pieces"].as_u64().unwrap(), l["visual_faces"].as_u64().unwrap(), l["mass_kg"].as_f64().unwrap(), l["volume_m3"].as_f64().unwrap());
        assert!((1..=4).contains(&pieces) && faces <= 400 && faces > 100, "{l}");
        assert!((mass - 1000.0 * vol).abs() < 1e-3 * mass, "{l}");
        let link = robot.links.iter().find(|k| k.name == l["link"].as_str().unwrap()).unwrap();
        assert_eq!(link.collision.len() as u64, pieces);
        assert!((link.inertial.mass.value - mass).abs() < 1e-4 * mass);
    }
    assert!(r["times_ms"]["twin"].as_f64().unwrap() > 0.0);
    let cfg: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("config.json")).unwrap()).unwrap();
    assert_eq!(cfg["twin"]["collision"]["max_pieces"], 4);

    let fresh = tmp.path().join("refused");
    let f = fresh.to_str().unwrap();
    for bad in [&["--density=-1"][..], &["--density", "abc"], &["--collision-pieces", "0"], &["--max-faces", "2"], &["--collision-resolution", "4"]] {
        let e = err(&with(&[bad, &["--out", f]].concat()));
        assert!(e.contains(bad[0].split('=').next().unwrap()), "{bad:?}: {e}");
        assert!(!fresh.exists(), "{bad:?} left {f}");
    }
}
