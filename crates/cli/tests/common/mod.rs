//! Running the `kinediff` binary from the integration tests.
#![allow(dead_code)] // each test file uses its own subset

use std::process::{Command, Output};

/// Runs `kinediff` with `args`.
pub fn kinediff(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kinediff")).args(args).output().expect("binary runs")
}

/// Stdout of a run that must succeed (its output in the failure message).
pub fn ok(o: &Output) -> String {
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(o.status.success(), "{out}{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// Stderr of a run that must be refused.
pub fn err(o: &Output) -> String {
    assert!(!o.status.success(), "expected a refusal: {}", String::from_utf8_lossy(&o.stdout));
    String::from_utf8_lossy(&o.stderr).into_owned()
}
