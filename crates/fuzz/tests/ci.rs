//! A few thousand fuzz cases per reader, as CI runs them: no panic, no abort, and every case
//! within its memory bound (`KINEDIFF_FUZZ_CASES` sets the count, `KINEDIFF_FUZZ_SEED` the seed;
//! the long runs are `kinediff-fuzz`'s, docs/reliability.md).

use kinediff_fuzz::run::{CountingAlloc, run_cases};
use kinediff_fuzz::targets::Reader;

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

const CASES: u64 = 2_000;

fn fuzz(reader: Reader) {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let (cases, seed) = (env("KINEDIFF_FUZZ_CASES").unwrap_or(CASES), env("KINEDIFF_FUZZ_SEED").unwrap_or(1));
    let t = run_cases(reader, seed, 0, cases, |_, _| true).unwrap();
    eprintln!("{}: {} cases, {} accepted, {} refused", reader.name(), t.cases, t.accepted, t.refused);
    assert_eq!(t.cases, cases);
    assert!(t.accepted > 0 && t.refused > 0, "{t:?}");
    assert!(
        t.crashes.is_empty(),
        "{} crashes (rerun one with `cargo run -p kinediff-fuzz -- --reader {} --seed {seed} --start CASE --cases 1`): {:#?}",
        t.crashes.len(),
        reader.name(),
        t.crashes
    );
}

#[test]
fn ply() {
    fuzz(Reader::Ply);
}
#[test]
fn obj() {
    fuzz(Reader::Obj);
}
#[test]
fn npy() {
    fuzz(Reader::Npy);
}
#[test]
fn npz() {
    fuzz(Reader::Npz);
}
#[test]
fn xyz() {
    fuzz(Reader::Xyz);
}
#[test]
fn depth_png() {
    fuzz(Reader::DepthPng);
}
#[test]
fn mask_png() {
    fuzz(Reader::MaskPng);
}
#[test]
fn urdf() {
    fuzz(Reader::Urdf);
}
#[test]
fn toml_config() {
    fuzz(Reader::Toml);
}
#[test]
fn checkpoint_header() {
    fuzz(Reader::Checkpoint);
}
#[test]
fn dataset_manifest() {
    fuzz(Reader::Manifest);
}
