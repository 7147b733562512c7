//! Every input in `crates/fuzz/regressions/<reader>/` (a case that once crashed, hung or
//! over-allocated) is now accepted or refused, within its memory bound.

use kinediff_fuzz::run::{CountingAlloc, Outcome, quiet_panics, run_case};
use kinediff_fuzz::targets::Reader;
use std::path::Path;

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

#[test]
fn every_saved_crash_is_now_handled() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("regressions");
    quiet_panics();
    let mut n = 0;
    for r in Reader::ALL {
        let Ok(entries) = std::fs::read_dir(root.join(r.name())) else { continue };
        let dir = tempfile::tempdir().unwrap();
        r.setup(dir.path()).unwrap();
        for e in entries {
            let input = std::fs::read(e.unwrap().path()).unwrap();
            std::fs::write(dir.path().join(r.file_name()), &input).unwrap();
            let o = run_case(r, dir.path(), 0, input.len());
            assert!(!matches!(o, Outcome::Crashed(_)), "{}: {o:?}", r.name());
            n += 1;
        }
    }
    assert!(n > 0, "no regression input found under {}", root.display());
}
