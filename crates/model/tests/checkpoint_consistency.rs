//! Checkpoints that contradict themselves are refused on load with a typed error naming the
//! file and the field (finding 4 of issue 25: one part name for a two-part model panicked the
//! reconstruction), using copies of the committed laptop models.

use kinediff_model::ModelError;
use kinediff_model::TrainedVae;
use kinediff_model::latent::inference::TrainedLatent;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn committed(module: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/laptop").join(module)
}

/// A copy of the committed laptop checkpoint `module` with `edit` applied to `file` (JSON).
fn edited(tmp: &Path, module: &str, file: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let dir = tmp.join(module);
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(committed(module)).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), dir.join(e.file_name())).unwrap();
    }
    let p = dir.join(file);
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    edit(&mut v);
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    dir
}

fn field_of(e: ModelError) -> (String, String) {
    let text = e.to_string();
    match e {
        ModelError::Inconsistent { path, field, .. } => (field, format!("{} | {text}", path.display())),
        other => panic!("expected an inconsistency error, got {other:?}"),
    }
}

#[test]
fn checkpoint_headers_that_contradict_themselves_are_refused_naming_the_field() {
    let tmp = tempfile::tempdir().unwrap();
    let cases: [(&str, Box<dyn FnOnce(&mut Value)>); 5] = [
        ("part_names", Box::new(|v| v["part_names"] = serde_json::json!(["base"]))),
        ("kinematics.n_parts", Box::new(|v| v["kinematics"]["n_parts"] = 3.into())),
        ("kinematics.joints", Box::new(|v| v["n_joints"] = 2.into())),
        ("kinematics", Box::new(|v| v["kinematics"]["joints"][0]["child"] = 7.into())),
        ("scale", Box::new(|v| v["scale"] = (-1.0).into())),
    ];
    for (i, (field, edit)) in cases.into_iter().enumerate() {
        let dir = edited(&tmp.path().join(i.to_string()), "vae", "header.json", edit);
        let (got, text) = field_of(TrainedVae::load(&dir).unwrap_err());
        assert_eq!(got, field, "{text}");
        assert!(text.contains("header.json"), "{text}");
    }
}

#[test]
fn latent_statistics_of_the_wrong_length_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = edited(&tmp.path().join("a"), "latent", "z_stats.json", |v| {
        v["std"].as_array_mut().unwrap().pop();
    });
    let (field, text) = field_of(TrainedLatent::load(&dir).unwrap_err());
    assert!(field == "std" && text.contains("z_stats.json") && text.contains("63 values, 'mean' 64"), "{text}");
    let dir = edited(&tmp.path().join("b"), "latent", "z_stats.json", |v| v["std"][3] = 0.0.into());
    assert_eq!(field_of(TrainedLatent::load(&dir).unwrap_err()).0, "std");
    // Both shortened: the statistics disagree with the saved network, refused without a panic.
    let dir = edited(&tmp.path().join("c"), "latent", "z_stats.json", |v| {
        v["std"].as_array_mut().unwrap().pop();
        v["mean"].as_array_mut().unwrap().pop();
    });
    let e = TrainedLatent::load(&dir).unwrap_err().to_string();
    assert!(e.contains("z_stats.json") || e.contains("model.bpk"), "{e}");
}
