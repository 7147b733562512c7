//! `kill -9` at random moments (three seeds each) of a training, a data generation and a
//! reconstruction: the resumed or repeated run ends on the same bytes as an uninterrupted one,
//! and no file is left half-written (a killed run's temporary names are cleaned by the next
//! run; the reconstruction's output is always either the old one or the new one, whole).

mod common;
use common::*;

use kinediff_data::output_folder::{OwnerMarker, is_temporary, list_files};
use kinediff_model::training::checkpoint::without_param_ids;
use rand::{Rng, SeedableRng};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const SEEDS: [u64; 3] = [1, 2, 3];

/// Runs `kinediff args` to the end and returns how long it took.
fn timed(args: &[&str]) -> Duration {
    let t = Instant::now();
    ok(&kinediff(args));
    t.elapsed()
}

/// Starts `kinediff args` and SIGKILLs it after `after` (if it is still running).
fn kill_after(args: &[&str], after: Duration) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_kinediff"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("binary runs");
    let t = Instant::now();
    while t.elapsed() < after {
        if child.try_wait().unwrap().is_some() {
            return;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
}

fn refs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// A random moment within a run of `full`, from `seed`.
fn moment(seed: u64, full: Duration) -> Duration {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    full.mul_f64(rng.random_range(0.05..0.95))
}

/// Every file under `dir` with its bytes.
fn tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    list_files(dir).unwrap().into_iter().map(|f| (f.clone(), std::fs::read(dir.join(&f)).unwrap())).collect()
}

fn assert_no_temporaries(dir: &Path) {
    let left: Vec<String> = list_files(dir).unwrap().into_iter().filter(|f| is_temporary(f)).collect();
    assert!(left.is_empty(), "temporary files left in {}: {left:?}", dir.display());
    let parent = dir.parent().unwrap();
    let siblings: Vec<String> = std::fs::read_dir(parent)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| is_temporary(n))
        .collect();
    assert!(siblings.is_empty(), "temporary folders left beside {}: {siblings:?}", dir.display());
}

const DATA: [&str; 14] = [
    "--category", "laptop", "--instances", "4", "--states", "3", "--views", "2", "--sdf-samples", "3000",
    "--surface-samples", "3000", "--seed", "5",
];

/// The [`DATA`] dataset generated (uninterrupted) into `dir/ds`.
fn dataset(dir: &Path) -> std::path::PathBuf {
    let ds = dir.join("ds");
    let mut args: Vec<&str> = vec!["data", "generate"];
    args.extend(DATA);
    args.extend(["--out", ds.to_str().unwrap()]);
    ok(&kinediff(&args));
    ds
}

#[test]
fn a_killed_data_generation_resumes_to_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let a = tmp.path().join("a");
    let args = |out: &Path, resume: bool| {
        let mut v: Vec<String> = ["data", "generate"].iter().chain(DATA.iter()).map(|s| s.to_string()).collect();
        v.extend(["--out".into(), out.to_str().unwrap().into()]);
        if resume {
            v.push("--resume".into());
        }
        v
    };
    let full = timed(&refs(&args(&a, false)));
    let want = tree(&a);
    for seed in SEEDS {
        let b = tmp.path().join(format!("b{seed}"));
        kill_after(&refs(&args(&b, false)), moment(seed, full));
        ok(&kinediff(&refs(&args(&b, true))));
        assert_no_temporaries(&b);
        let got = tree(&b);
        assert_eq!(got.keys().collect::<Vec<_>>(), want.keys().collect::<Vec<_>>(), "seed {seed}: other files");
        for (f, bytes) in &want {
            assert!(got[f] == *bytes, "seed {seed}: {f} differs from the uninterrupted run's");
        }
    }
}

#[test]
fn a_killed_training_resumes_to_the_same_weights() {
    let tmp = tempfile::tempdir().unwrap();
    let ds = dataset(tmp.path());
    let tiny = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/tiny.toml")).unwrap();
    let cfg = tmp.path().join("kill.toml");
    std::fs::write(&cfg, tiny.replacen("steps = 40\n", "steps = 24\n", 1).replacen("checkpoint_every = 20\n", "checkpoint_every = 4\n", 1))
        .unwrap();
    let train = |out: &Path, resume: bool| {
        let mut v = vec!["train", "vae", "--data", ds.to_str().unwrap(), "--config", cfg.to_str().unwrap()];
        v.extend(["--out", out.to_str().unwrap()]);
        if resume {
            v.push("--resume");
        }
        v.into_iter().map(String::from).collect::<Vec<_>>()
    };
    let a = tmp.path().join("a");
    let full = timed(&refs(&train(&a, false)));
    let last = "checkpoints/step_00000024";
    let log = |run: &Path| -> Vec<serde_json::Value> {
        let text = std::fs::read_to_string(run.join("loss.jsonl")).unwrap();
        let lines = text.lines().map(|l| serde_json::from_str::<serde_json::Value>(l).expect("every line parses"));
        lines.map(|mut v| { v.as_object_mut().unwrap().remove("step_s"); v }).collect()
    };
    for seed in SEEDS {
        let b = tmp.path().join(format!("b{seed}"));
        kill_after(&refs(&train(&b, false)), moment(seed, full));
        ok(&kinediff(&refs(&train(&b, true))));
        assert_no_temporaries(&b);
        // The weights; the optimiser state is keyed by Burn's random parameter ids (its file's
        // tensor order follows them), so it is checked by its effect on the weights it trained.
        let weights = |run: &Path| without_param_ids(&std::fs::read(run.join(last).join("model.bpk")).unwrap());
        assert!(weights(&a) == weights(&b), "seed {seed}: model.bpk differs from the uninterrupted run's");
        for f in ["header.json", "config.toml"] {
            assert_eq!(std::fs::read(a.join(last).join(f)).unwrap(), std::fs::read(b.join(last).join(f)).unwrap(), "seed {seed}: {f}");
        }
        assert_eq!(log(&a), log(&b), "seed {seed}: loss.jsonl");
    }
}

#[test]
fn a_killed_reconstruction_leaves_the_old_output_or_the_new_one_whole() {
    let tmp = tempfile::tempdir().unwrap();
    let ds = dataset(tmp.path());
    let rec = |input: &str, out: &Path| {
        let input = ds.join("views").join(input);
        ["reconstruct", "--category", "laptop", "--rounds", "1", "--input", input.to_str().unwrap(), "--force", "--out", out.to_str().unwrap()]
            .into_iter()
            .map(String::from)
            .collect::<Vec<_>>()
    };
    let a = tmp.path().join("a");
    let full = timed(&refs(&rec("i0003_s01_v00.npz", &a)));
    // Timings and the output path are the only fields that may differ between runs.
    let comparable = |dir: &Path| -> BTreeMap<String, Vec<u8>> {
        let mut t = tree(dir);
        for f in ["result.json", "config.json"] {
            let mut v: serde_json::Value = serde_json::from_slice(&t[f]).unwrap();
            strip_timings(&mut v);
            if let Some(args) = v.get_mut("args").and_then(|a| a.as_object_mut()) {
                args.remove("out");
            }
            t.insert(f.into(), serde_json::to_vec(&v).unwrap());
        }
        t
    };
    let want = comparable(&a);
    let whole = |dir: &Path| {
        let m = OwnerMarker::read(dir).unwrap().expect("the output has its marker");
        assert!(m.complete);
        assert!(m.files.iter().all(|f| dir.join(f).is_file()), "{} lacks a listed file", dir.display());
        assert_eq!(m.files, list_files(dir).unwrap().into_iter().filter(|f| !f.starts_with(".kinediff")).collect::<Vec<_>>());
    };
    for seed in SEEDS {
        let b = tmp.path().join(format!("b{seed}"));
        ok(&kinediff(&refs(&rec("i0002_s00_v01.npz", &b))));
        let old = tree(&b);
        kill_after(&refs(&rec("i0003_s01_v00.npz", &b)), moment(seed, full));
        whole(&b);
        let now = tree(&b);
        assert!(now == old || comparable(&b) == want, "seed {seed}: the output is neither the old one nor the new one");
        ok(&kinediff(&refs(&rec("i0003_s01_v00.npz", &b))));
        assert_no_temporaries(&b);
        assert!(comparable(&b) == want, "seed {seed}: the repeated reconstruction differs from the uninterrupted one");
    }
}

/// Removes the wall times (`ms`, `*_ms`, `*_s`, `times_ms`) and the peak memory from a JSON value.
fn strip_timings(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            m.retain(|k, _| !(k == "ms" || k == "times_ms" || k.ends_with("_ms") || k.ends_with("_s") || k.starts_with("peak_rss")));
            m.values_mut().for_each(strip_timings);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_timings),
        _ => {}
    }
}
