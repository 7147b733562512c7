//! Running cases in this process: each case's input follows from (master seed, reader, case
//! number); a panic is caught and recorded, an allocation above the hard limit aborts (the
//! supervisor of `kinediff-fuzz` records that case and goes on), and each case's peak memory
//! is checked against a bound proportional to its input.

use crate::mutate::mutate;
use crate::targets::Reader;
use rand::{Rng, SeedableRng};
use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Bytes live now, at most ever (since the last reset), and the allocation limit.
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

/// Above this many live bytes an allocation fails (and the process aborts), so that a reader
/// allocating from a lying header is caught instead of exhausting the machine.
pub const HARD_LIMIT: usize = 4 << 30;

/// The bound on the memory a case may use: a constant plus 1100 bytes per input byte (deflate
/// expands data at most about 1032 times, and an NPZ or PNG may legitimately hold that much).
pub fn case_memory_bound(input_len: usize) -> usize {
    (64 << 20) + 1100 * input_len
}

/// A global allocator counting live and peak bytes and refusing beyond [`HARD_LIMIT`]; install
/// it with `#[global_allocator]` in the binary or test that fuzzes.
pub struct CountingAlloc;

// SAFETY: every call is forwarded to the system allocator with the same layout; the counters
// are atomics and never allocate.
unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        if now > HARD_LIMIT {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            return std::ptr::null_mut();
        }
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: forwarded as is.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: forwarded as is.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let grow = new_size.saturating_sub(layout.size());
        let now = LIVE.fetch_add(grow, Ordering::Relaxed) + grow;
        if now > HARD_LIMIT {
            LIVE.fetch_sub(grow, Ordering::Relaxed);
            return std::ptr::null_mut();
        }
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: forwarded as is.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE.fetch_sub(layout.size().saturating_sub(new_size), Ordering::Relaxed);
        }
        p
    }
}

/// How one case ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The reader accepted the file.
    Accepted,
    /// The reader refused it with an error (the wanted answer to a bad file).
    Refused,
    /// A panic, or more memory than [`case_memory_bound`]: a bug.
    Crashed(String),
}

/// The input of case `case` for `reader` under `master` seed: a seed file, unmutated in one
/// case out of 20, else mutated.
pub fn case_input(reader: Reader, seeds: &[Vec<u8>], master: u64, case: u64) -> Vec<u8> {
    let stream = Reader::ALL.iter().position(|r| *r == reader).unwrap_or(0) as u64;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(master ^ stream.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    rng.set_stream(case);
    let seed = &seeds[rng.random_range(0..seeds.len())];
    if rng.random_ratio(1, 20) { seed.clone() } else { mutate(seed, seeds, &mut rng) }
}

static PANIC_MESSAGE: Mutex<String> = Mutex::new(String::new());

/// Replaces the panic hook by one that records the message (and the place) instead of
/// printing it; call once before running cases.
pub fn quiet_panics() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        if let Ok(mut m) = PANIC_MESSAGE.lock() {
            *m = format!("panic: {msg}{at}");
        }
    }));
}

/// Runs one case whose input is already written into `dir`.
pub fn run_case(reader: Reader, dir: &Path, case: u64, input_len: usize) -> Outcome {
    let before = LIVE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let res = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| reader.run(dir, case)));
    let used = PEAK.load(Ordering::Relaxed).saturating_sub(before);
    match res {
        Err(_) => Outcome::Crashed(PANIC_MESSAGE.lock().map(|m| m.clone()).unwrap_or_default()),
        Ok(_) if used > case_memory_bound(input_len) => Outcome::Crashed(format!(
            "memory: the case used {used} bytes, over the bound of {} for a {input_len}-byte input",
            case_memory_bound(input_len)
        )),
        Ok(Ok(())) => Outcome::Accepted,
        Ok(Err(_)) => Outcome::Refused,
    }
}

/// Cases tried and how they ended, per reader.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Tally {
    /// Cases run.
    pub cases: u64,
    /// Accepted inputs.
    pub accepted: u64,
    /// Refused inputs.
    pub refused: u64,
    /// Crashes: (case, what happened).
    pub crashes: Vec<(u64, String)>,
}

impl Tally {
    /// Counts one outcome.
    pub fn add(&mut self, case: u64, o: &Outcome) {
        self.cases += 1;
        match o {
            Outcome::Accepted => self.accepted += 1,
            Outcome::Refused => self.refused += 1,
            Outcome::Crashed(m) => self.crashes.push((case, m.clone())),
        }
    }
}

/// Runs cases `from..to` of `reader` in this process (on a thread with the main thread's 8 MiB
/// stack), calling `each` after every case.
pub fn run_cases(reader: Reader, master: u64, from: u64, to: u64, mut each: impl FnMut(u64, &Outcome) -> bool + Send) -> anyhow::Result<Tally> {
    let dir = tempfile::tempdir()?;
    let seeds = reader.setup(dir.path())?;
    quiet_panics();
    std::thread::scope(|s| {
        std::thread::Builder::new()
            .stack_size(8 << 20)
            .spawn_scoped(s, || -> anyhow::Result<Tally> {
                let mut tally = Tally::default();
                for case in from..to {
                    let input = case_input(reader, &seeds, master, case);
                    reader.write_case(dir.path(), &input, case)?;
                    let o = run_case(reader, dir.path(), case, input.len());
                    tally.add(case, &o);
                    if !each(case, &o) {
                        break;
                    }
                }
                Ok(tally)
            })?
            .join()
            .map_err(|_| anyhow::anyhow!("the fuzzing thread died"))?
    })
}
