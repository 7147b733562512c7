//! `--force` as a user may misuse it: it never deletes what kinediff did not write, never
//! replaces the current folder, one holding it or the home folder, and says why
//! (docs/reliability.md).

mod common;
use common::*;

use std::path::Path;
use std::process::{Command, Output};

/// `kinediff args` run in `dir` with `HOME` set to `home`.
fn kinediff_in(dir: &Path, home: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kinediff")).args(args).current_dir(dir).env("HOME", home).output().expect("binary runs")
}

const TINY_DATA: [&str; 12] = [
    "--category", "laptop", "--instances", "1", "--states", "1", "--views", "1", "--sdf-samples", "200", "--surface-samples",
    "500",
];

#[test]
fn force_never_deletes_a_users_files() {
    let tmp = tempfile::tempdir().unwrap();
    let home = tmp.path().join("home");
    let work = home.join("work");
    std::fs::create_dir_all(&work).unwrap();
    std::fs::write(work.join("notes.txt"), b"a week of notes").unwrap();
    std::fs::write(work.join("view.xyz"), "0 0 1\n0.01 0 1\n0 0.01 1\n").unwrap();
    let rec = |out: &str| {
        kinediff_in(&work, &home, &["reconstruct", "--category", "laptop", "--input", "view.xyz", "--out", out, "--force"])
    };
    // The current folder, a folder holding it and the home folder are refused, naming the reason.
    let e = err(&rec("."));
    assert!(e.contains("is the current folder"), "{e}");
    let e = err(&rec(".."));
    assert!(e.contains("holds the current folder"), "{e}");
    let e = err(&rec(home.to_str().unwrap()));
    assert!(e.contains("holds the current folder") || e.contains("home folder"), "{e}");
    let other = tmp.path().join("elsewhere");
    std::fs::create_dir_all(&other).unwrap();
    let e = err(&kinediff_in(&other, &home, &["reconstruct", "--category", "laptop", "--input", "x.xyz", "--out", home.to_str().unwrap(), "--force"]));
    assert!(e.contains("home folder"), "{e}");
    // A folder holding files kinediff did not write is refused whole, marker or not.
    let e = err(&rec(work.to_str().unwrap()));
    assert!(e.contains("current folder"), "{e}");
    let user = tmp.path().join("user");
    std::fs::create_dir_all(user.join("reconstruction")).unwrap();
    std::fs::write(user.join("reconstruction/mine.txt"), b"mine").unwrap();
    let u = user.to_str().unwrap();
    let e = err(&rec(u));
    assert!(e.contains("kinediff did not write it"), "{e}");
    // `generate` and `reconstruct-canonical` share the rule, checked before any model loads.
    let e = err(&kinediff_in(&work, &home, &["generate", "--model", "m", "--from", "view.xyz", "--out", ".", "--force"]));
    assert!(e.contains("is the current folder"), "{e}");
    let args = ["reconstruct-canonical", "--vae", "v", "--latent", "l", "--input", "view.xyz", "--out", u, "--force"];
    let e = err(&kinediff_in(&work, &home, &args));
    assert!(e.contains("kinediff did not write it"), "{e}");
    // The demo replaces only an earlier demo.
    let e = err(&kinediff_in(&work, &home, &["demo", "--out", u]));
    assert!(e.contains("kinediff did not write it"), "{e}");
    // `data generate --force` replaces only a dataset it generated.
    std::fs::create_dir_all(user.join("samples")).unwrap();
    std::fs::write(user.join("samples/mine.npz"), b"mine").unwrap();
    let mut args = vec!["data", "generate"];
    args.extend(TINY_DATA);
    args.extend(["--force", "--out", u]);
    let e = err(&kinediff_in(&work, &home, &args));
    assert!(e.contains("kinediff did not write it"), "{e}");
    for f in ["reconstruction/mine.txt", "samples/mine.npz"] {
        assert!(user.join(f).is_file(), "{f} was deleted");
    }
    assert!(work.join("notes.txt").is_file() && work.join("view.xyz").is_file());
    assert_eq!(std::fs::read_dir(&work).unwrap().count(), 2, "something was written into the user's folder");
}

#[test]
fn data_generate_force_replaces_its_own_dataset_but_not_a_file_added_to_it() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("ds");
    let o = out.to_str().unwrap();
    let generate = |extra: &[&str]| {
        let mut args = vec!["data", "generate"];
        args.extend(TINY_DATA);
        args.extend(extra);
        args.extend(["--out", o]);
        kinediff(&args)
    };
    ok(&generate(&["--seed", "1"]));
    assert!(out.join(".kinediff-output.json").is_file());
    let first = std::fs::read(out.join("manifest.json")).unwrap();
    ok(&generate(&["--seed", "2", "--force"]));
    assert_ne!(std::fs::read(out.join("manifest.json")).unwrap(), first);
    assert!(!tmp.path().join(".ds.partial").exists());
    std::fs::write(out.join("samples/notes.txt"), b"mine").unwrap();
    let e = err(&generate(&["--seed", "3", "--force"]));
    assert!(e.contains("samples/notes.txt") && e.contains("did not write"), "{e}");
    assert!(out.join("samples/notes.txt").is_file());
}
