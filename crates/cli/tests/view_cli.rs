//! `kinediff view` as a user runs it on the demo's reconstruction: the page inlines the joints,
//! the GLB and the observed points, joins the demo folder's owner marker (so `demo` still
//! replaces the folder), is not overwritten without --force, and a folder that is not a
//! reconstruction (or has a missing or broken file) is refused naming the file, writing nothing.
//! The page in a browser: tests/viewer (headless Chromium).

mod common;
use common::*;

use std::path::Path;

/// The JSON inlined in the page's `<script id="kinediff-data">`.
fn page_data(page: &str) -> serde_json::Value {
    let start = r#"<script id="kinediff-data" type="application/json">"#;
    let at = page.find(start).expect("the page has its data") + start.len();
    let len = page[at..].find("</script>").expect("the data ends");
    serde_json::from_str(&page[at..at + len]).expect("the data is JSON")
}

/// The page's base64 (standard alphabet, padded) decoded.
fn unbase64(s: &str) -> Vec<u8> {
    use base64::Engine as _;
    base64::engine::general_purpose::STANDARD.decode(s).expect("the page's data is base64")
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn view_writes_a_self_contained_page_and_refuses_what_is_not_a_reconstruction() {
    let tmp = tempfile::tempdir().unwrap();
    let demo = tmp.path().join("demo");
    ok(&kinediff(&["demo", "--out", demo.to_str().unwrap()]));
    let rec = demo.join("reconstruction");
    let r = rec.to_str().unwrap();
    let printed = ok(&kinediff(&["view", r]));
    let page_path = rec.join("viewer.html");
    assert_eq!(printed.trim(), page_path.to_str().unwrap());
    let page = std::fs::read_to_string(&page_path).unwrap();
    assert!(page.starts_with("<!doctype html>") && page.contains("SPDX-License-Identifier: MIT"));
    assert!(!page.contains("src=\"http") && !page.contains("@@"), "the page loads nothing and fills every slot");

    // The page carries result.json's joints, object.glb byte for byte and the observed points.
    let data = page_data(&page);
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(rec.join("result.json")).unwrap()).unwrap();
    let (joints, want) = (data["joints"].as_array().unwrap(), result["joints"].as_array().unwrap());
    assert_eq!(joints.len(), want.len());
    for (j, w) in joints.iter().zip(want) {
        for k in ["name", "type", "parent", "child", "state", "limits"] {
            assert_eq!(j[k], w[k], "joint field {k}");
        }
        assert_eq!(j["origin"], w["origin_canonical"]);
    }
    assert_eq!(data["base_pose"]["rotation"], result["base_pose"]["rotation"]);
    assert_eq!(unbase64(data["glb"].as_str().unwrap()), std::fs::read(rec.join("object.glb")).unwrap());
    let n = data["points"]["shown"].as_u64().unwrap();
    assert!(n > 1000 && n <= 50_000 && n <= data["points"]["total"].as_u64().unwrap(), "{}", data["points"]);
    assert_eq!(unbase64(data["points"]["positions"].as_str().unwrap()).len() as u64, 12 * n);
    assert_eq!(data["parts"].as_array().unwrap().len(), result["parts"].as_array().unwrap().len());

    // The page joins the demo folder's marker: the demo still replaces its folder.
    let marker: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(demo.join(".kinediff-output.json")).unwrap()).unwrap();
    assert!(marker["files"].as_array().unwrap().iter().any(|f| f == "reconstruction/viewer.html"), "{marker}");

    // Not overwritten without --force; replaced with it.
    std::fs::write(&page_path, "mine").unwrap();
    let e = err(&kinediff(&["view", r]));
    assert!(e.contains("viewer.html exists") && e.contains("--force"), "{e}");
    assert_eq!(std::fs::read_to_string(&page_path).unwrap(), "mine");
    ok(&kinediff(&["view", r, "--force"]));
    assert_eq!(std::fs::read_to_string(&page_path).unwrap(), page, "the same folder gives the same page");
    // --out elsewhere: written there, the folder's marker untouched.
    let elsewhere = tmp.path().join("laptop.html");
    ok(&kinediff(&["view", r, "--out", elsewhere.to_str().unwrap()]));
    assert_eq!(std::fs::read_to_string(&elsewhere).unwrap(), page);
    ok(&kinediff(&["demo", "--out", demo.to_str().unwrap()]));
    assert!(!page_path.exists(), "the demo replaced its folder, page included");

    // Refusals name the folder or file at fault and write no page.
    let e = err(&kinediff(&["view", r, "--out", tmp.path().join("no/such/page.html").to_str().unwrap()]));
    assert!(e.contains("its folder does not exist"), "{e}");
    let e = err(&kinediff(&["view", r, "--out", tmp.path().to_str().unwrap()]));
    assert!(e.contains("is a folder"), "{e}");
    let e = err(&kinediff(&["view", demo.to_str().unwrap()]));
    assert!(e.contains("not a reconstruction folder") && e.contains("result.json"), "{e}");
    let e = err(&kinediff(&["view", rec.join("result.json").to_str().unwrap()]));
    assert!(e.contains("not a folder"), "{e}");
    let broken = |name: &str, edit: &dyn Fn(&Path)| {
        let dir = tmp.path().join(name);
        copy_dir(&rec, &dir);
        edit(&dir);
        let e = err(&kinediff(&["view", dir.to_str().unwrap()]));
        assert!(!dir.join("viewer.html").exists(), "{name}: a refusal wrote a page");
        e
    };
    let e = broken("no-glb", &|d| std::fs::remove_file(d.join("object.glb")).unwrap());
    assert!(e.contains("has no object.glb"), "{e}");
    let e = broken("bad-child", &|d| {
        let text = std::fs::read_to_string(d.join("result.json")).unwrap();
        std::fs::write(d.join("result.json"), text.replacen("\"child\": \"lid\"", "\"child\": \"handle\"", 1)).unwrap();
    });
    assert!(e.contains("result.json") && e.contains("joints[0].child") && e.contains("'handle'"), "{e}");
    let e = broken("no-joints", &|d| std::fs::write(d.join("result.json"), r#"{"category": "laptop"}"#).unwrap());
    assert!(e.contains("result.json") && e.contains("base_pose"), "{e}");
    let e = broken("short-glb", &|d| {
        let glb = std::fs::read(d.join("object.glb")).unwrap();
        std::fs::write(d.join("object.glb"), &glb[..glb.len() / 2]).unwrap();
    });
    assert!(e.contains("object.glb") && e.contains("length"), "{e}");
    let e = broken("moved-lid", &|d| {
        let text = std::fs::read_to_string(d.join("result.json")).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["joints"][0]["state"] = serde_json::json!(0.1);
        std::fs::write(d.join("result.json"), v.to_string()).unwrap();
    });
    assert!(e.contains("object.glb") && e.contains("not placed at joint"), "{e}");
    let e = broken("bad-ply", &|d| std::fs::write(d.join("observed.ply"), "ply\nformat ascii 1.0\n").unwrap());
    assert!(e.contains("observed.ply"), "{e}");
}
