//! Files that lie about themselves, fed to the `kinediff` binary: each is refused with exit
//! status 1 and the file named, never an abort (134) or a panic (101). Findings 3, 4 and 5 of
//! issue 25.

mod common;
use common::*;

use std::path::Path;
use std::process::{Command, Output};

/// The exit status of a refusal: 1, with the message on stderr.
fn refused(o: &Output) -> String {
    let e = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "expected a refusal (status 1), got {:?}:\n{e}", o.status);
    e
}

fn tiny_dataset(out: &Path, instances: &str, extra: &[&str]) {
    let mut args = vec![
        "data", "generate", "--category", "laptop", "--instances", instances, "--states", "1", "--views", "1",
        "--sdf-samples", "200", "--surface-samples", "500", "--out", out.to_str().unwrap(),
    ];
    args.extend(extra);
    ok(&kinediff(&args));
}

fn edit_json(path: &Path, edit: impl FnOnce(&mut serde_json::Value)) {
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    edit(&mut v);
    std::fs::write(path, serde_json::to_string_pretty(&v).unwrap()).unwrap();
}

/// Finding 3: a 100-byte `.npy` whose header claims shape (100000000000, 3) aborted the process
/// allocating 1.2 TB (status 134, no file named).
#[test]
fn a_tiny_npy_claiming_a_huge_shape_is_refused_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let npy = tmp.path().join("huge.npy");
    let mut b = kinediff_data::numpy::npy_file_bytes("<f4", false, "(100000000000, 3)", &[]);
    b.resize(100.max(b.len()), 0);
    std::fs::write(&npy, &b).unwrap();
    let out = tmp.path().join("rec");
    let e = refused(&kinediff(&["reconstruct", "--category", "laptop", "--input", npy.to_str().unwrap(), "--out", out.to_str().unwrap()]));
    assert!(e.contains("huge.npy") && e.contains("1200000000000 bytes"), "{e}");
    assert!(!out.exists());
}

/// Finding 4: a checkpoint header with one part name for a two-part model panicked in
/// `reconstruct` (status 101).
#[test]
fn a_checkpoint_header_with_too_few_part_names_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let models = tmp.path().join("models");
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/laptop");
    for module in ["pose", "vae", "latent"] {
        std::fs::create_dir_all(models.join(module)).unwrap();
        for e in std::fs::read_dir(committed.join(module)).unwrap() {
            let e = e.unwrap();
            std::fs::copy(e.path(), models.join(module).join(e.file_name())).unwrap();
        }
    }
    edit_json(&models.join("vae/header.json"), |v| v["part_names"] = serde_json::json!(["base"]));
    let cloud = tmp.path().join("view.xyz");
    let text: String = (0..400).map(|i| format!("{} {} 0.8\n", (i % 20) as f32 * 0.01 - 0.1, (i / 20) as f32 * 0.01 - 0.1)).collect();
    std::fs::write(&cloud, text).unwrap();
    let out = tmp.path().join("rec");
    let e = refused(&kinediff(&[
        "reconstruct", "--category", "laptop", "--models", models.to_str().unwrap(), "--input", cloud.to_str().unwrap(),
        "--rounds", "0", "--out", out.to_str().unwrap(),
    ]));
    assert!(e.contains("header.json") && e.contains("part_names"), "{e}");
}

/// Finding 5: `data preview` indexed the manifest's URDF list unchecked and drew a depth PNG
/// larger than the recorded camera out of bounds (both panics).
#[test]
fn data_preview_refuses_a_contradictory_manifest_and_an_oversized_depth_image() {
    let tmp = tempfile::tempdir().unwrap();
    let ds = tmp.path().join("ds");
    tiny_dataset(&ds, "2", &[]);
    let d = ds.to_str().unwrap();
    let png = tmp.path().join("p.png");
    let preview = |sample: &str| kinediff(&["data", "preview", d, "--sample", sample, "--out", png.to_str().unwrap()]);
    ok(&preview("i0001_s00_v00"));
    // A depth image larger than its view's camera.
    let depth = ds.join("views/i0000_s00_v00.depth.png");
    image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::from_pixel(700, 500, image::Luma([900])).save(&depth).unwrap();
    let e = refused(&preview("i0000_s00_v00"));
    assert!(e.contains("i0000_s00_v00.depth.png") && e.contains("700x500"), "{e}");
    // A URDF list shorter than the instance list.
    edit_json(&ds.join("manifest.json"), |v| v["config"]["urdf"] = serde_json::json!(["one.urdf"]));
    let e = refused(&preview("i0001_s00_v00"));
    assert!(e.contains("manifest.json") && e.contains("config.urdf"), "{e}");
    // Paths leaving the dataset folder, and a state with a joint too many.
    edit_json(&ds.join("manifest.json"), |v| {
        v["config"]["urdf"] = serde_json::json!([]);
        v["instances"][1]["object"] = "../../etc/passwd".into();
    });
    let e = refused(&preview("i0001_s00_v00"));
    assert!(e.contains("instances[1].object"), "{e}");
    edit_json(&ds.join("manifest.json"), |v| {
        v["instances"][1]["object"] = "objects/i0001.json".into();
        v["instances"][1]["states"][0]["q"] = serde_json::json!([0.1, 0.2]);
    });
    let e = refused(&preview("i0001_s00_v00"));
    assert!(e.contains("instances[1].states[0].q"), "{e}");
}

/// Finding 5: a relative URDF path in a manifest was resolved from the current folder, not the
/// dataset's.
#[test]
fn data_preview_resolves_a_relative_urdf_from_the_dataset_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let obj = tmp.path().join("objects_src");
    std::fs::create_dir_all(&obj).unwrap();
    std::fs::write(
        obj.join("toy.urdf"),
        r#"<robot name="toy">
  <link name="body"><visual><geometry><box size="0.4 0.1 0.3"/></geometry></visual></link>
  <link name="lid"><visual><origin xyz="0 0.06 0"/><geometry><box size="0.4 0.02 0.3"/></geometry></visual></link>
  <joint name="hinge" type="revolute"><parent link="body"/><child link="lid"/><origin xyz="0 0 -0.15"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/></joint>
</robot>"#,
    )
    .unwrap();
    let ds = tmp.path().join("ds");
    tiny_dataset(&ds, "1", &["--urdf", obj.join("toy.urdf").to_str().unwrap()]);
    edit_json(&ds.join("manifest.json"), |v| v["config"]["urdf"] = serde_json::json!(["../objects_src/toy.urdf"]));
    let elsewhere = tmp.path().join("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_kinediff"))
        .args(["data", "preview", ds.to_str().unwrap(), "--out", "p.png"])
        .current_dir(&elsewhere)
        .output()
        .unwrap();
    ok(&o);
    assert!(elsewhere.join("p.png").is_file());
}
