//! `kinediff-fuzz`: seeded fuzzing of kinediff's readers (docs/reliability.md).
//!
//! ```sh
//! cargo run --release -p kinediff-fuzz -- --reader npy --cases 100000
//! nice -n 10 cargo run --release -p kinediff-fuzz -- --minutes 60 --report fuzz.json   # every reader, an hour
//! ```
//!
//! Cases run in a child process that reports each outcome on its stdout; when the child aborts
//! (an allocation over the limit, a stack overflow) or hangs, the case it was on is recorded as
//! a crash, its input saved under `--crashes`, and a new child goes on from the next case.

use anyhow::{Context, Result};
use clap::Parser;
use kinediff_fuzz::run::{CountingAlloc, Outcome, Tally, case_input, run_cases};
use kinediff_fuzz::targets::Reader;
use std::io::{BufRead, BufReader, Read, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

/// A case that takes longer than this is a hang.
const HANG: Duration = Duration::from_secs(60);

/// Seeded fuzzing of every file kinediff reads.
#[derive(Parser)]
#[command(name = "kinediff-fuzz", about)]
struct Args {
    /// Readers to fuzz (repeat the flag; default: all).
    #[arg(long, value_enum)]
    reader: Vec<Reader>,
    /// Cases per reader (default: 10000, or no limit with --minutes).
    #[arg(long)]
    cases: Option<u64>,
    /// Stop after this many minutes in all, split evenly between the readers (default: no limit).
    #[arg(long)]
    minutes: Option<f64>,
    /// Master seed: the same seed and case numbers give the same inputs.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Number of the first case.
    #[arg(long, default_value_t = 0)]
    start: u64,
    /// Folder for the inputs of crashing cases (`<reader>/seed<S>-case<N>.<ext>` and `.txt`).
    #[arg(long, default_value = "target/fuzz-crashes")]
    crashes: PathBuf,
    /// Also write the results as JSON to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Internal: run the cases in this process, one line per case on stdout.
    #[arg(long, hide = true)]
    worker: bool,
    /// Internal: the worker stops at this time (milliseconds since the epoch).
    #[arg(long, hide = true)]
    deadline_ms: Option<u128>,
}

impl Args {
    /// Cases per reader: as given, else 10000 without a time limit and no limit with one.
    fn cases(&self) -> u64 {
        self.cases.unwrap_or(if self.minutes.is_some() { u64::MAX } else { 10_000 })
    }
}

fn now_ms() -> u128 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_millis()).unwrap_or(0)
}

fn main() -> Result<()> {
    let a = Args::parse();
    let readers = if a.reader.is_empty() { Reader::ALL.to_vec() } else { a.reader.clone() };
    if a.worker {
        return worker(readers[0], &a);
    }
    let budget = a.minutes.map(|m| Duration::from_secs_f64(m * 60.0 / readers.len() as f64));
    let mut rows = Vec::new();
    for r in readers {
        let t = Instant::now();
        let tally = supervise(r, &a, budget)?;
        let secs = t.elapsed().as_secs_f64();
        eprintln!(
            "{}: {} cases ({} accepted, {} refused), {} crashes, {:.0} s",
            r.name(),
            tally.cases,
            tally.accepted,
            tally.refused,
            tally.crashes.len(),
            secs
        );
        rows.push((r, tally, secs));
    }
    println!("| reader | cases | accepted | refused | crashes | seconds |");
    println!("|---|---:|---:|---:|---:|---:|");
    for (r, t, s) in &rows {
        println!("| {} | {} | {} | {} | {} | {:.0} |", r.name(), t.cases, t.accepted, t.refused, t.crashes.len(), s);
    }
    for (r, t, _) in &rows {
        for (case, what) in &t.crashes {
            println!("crash: {} case {case}: {what}", r.name());
        }
    }
    if let Some(p) = &a.report {
        let json: Vec<_> = rows
            .iter()
            .map(|(r, t, s)| serde_json::json!({ "reader": r.name(), "seed": a.seed, "seconds": s, "tally": t }))
            .collect();
        std::fs::write(p, serde_json::to_string_pretty(&json)?).with_context(|| format!("writing {}", p.display()))?;
    }
    Ok(())
}

/// Runs the cases in this process and reports each as `<case> ok|refused|crash [message]`.
fn worker(reader: Reader, a: &Args) -> Result<()> {
    let deadline = a.deadline_ms.unwrap_or(u128::MAX);
    run_cases(reader, a.seed, a.start, a.start.saturating_add(a.cases()), |case, o| {
        let line = match o {
            Outcome::Accepted => format!("{case} ok"),
            Outcome::Refused => format!("{case} refused"),
            Outcome::Crashed(m) => format!("{case} crash {}", m.replace('\n', " ")),
        };
        // Flushed at once: when the process aborts, the last line names the case before.
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "{line}").and_then(|_| out.flush());
        now_ms() < deadline
    })?;
    Ok(())
}

/// Runs `reader`'s cases in child processes, restarting after a crash, within `budget`.
fn supervise(reader: Reader, a: &Args, budget: Option<Duration>) -> Result<Tally> {
    let seeds_dir = tempfile::tempdir()?;
    let seeds = reader.setup(seeds_dir.path())?;
    let deadline = budget.map(|b| now_ms() + b.as_millis());
    let (mut next, end) = (a.start, a.start.saturating_add(a.cases()));
    let mut tally = Tally::default();
    while next < end && deadline.is_none_or(|d| now_ms() < d) {
        let mut cmd = Command::new(std::env::current_exe()?);
        cmd.args(["--worker", "--reader", reader.name(), "--seed", &a.seed.to_string()])
            .args(["--start", &next.to_string(), "--cases", &(end - next).to_string()])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        if let Some(d) = deadline {
            cmd.args(["--deadline-ms", &d.to_string()]);
        }
        let mut child = cmd.spawn().context("starting a fuzzing worker")?;
        let (tx, rx) = mpsc::channel();
        let stdout = child.stdout.take().context("worker stdout")?;
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        let mut stderr = child.stderr.take().context("worker stderr")?;
        let err_text = std::thread::spawn(move || {
            let mut s = String::new();
            let _ = stderr.read_to_string(&mut s);
            s
        });
        let mut last: Option<u64> = None;
        let mut hung = false;
        loop {
            match rx.recv_timeout(HANG) {
                Ok(line) => {
                    let mut it = line.splitn(3, ' ');
                    let (Some(case), Some(kind)) = (it.next().and_then(|c| c.parse::<u64>().ok()), it.next()) else { continue };
                    let o = match kind {
                        "ok" => Outcome::Accepted,
                        "refused" => Outcome::Refused,
                        _ => Outcome::Crashed(it.next().unwrap_or("").to_string()),
                    };
                    if let Outcome::Crashed(m) = &o {
                        save_crash(a, reader, &seeds, case, m)?;
                    }
                    tally.add(case, &o);
                    last = Some(case);
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    hung = true;
                    let _ = child.kill();
                    break;
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        let status = child.wait()?;
        let stderr = err_text.join().unwrap_or_default();
        let resume_at = last.map_or(next, |c| c + 1);
        if status.success() && !hung {
            break;
        }
        if resume_at >= end {
            break;
        }
        let tail: String = stderr.lines().rev().take(3).collect::<Vec<_>>().into_iter().rev().collect::<Vec<_>>().join(" | ");
        let what = if hung { format!("hang: no answer in {} s", HANG.as_secs()) } else { format!("abort ({status}): {tail}") };
        save_crash(a, reader, &seeds, resume_at, &what)?;
        tally.add(resume_at, &Outcome::Crashed(what));
        next = resume_at + 1;
    }
    Ok(tally)
}

/// Saves a crashing case's input and what happened.
fn save_crash(a: &Args, reader: Reader, seeds: &[Vec<u8>], case: u64, what: &str) -> Result<()> {
    let dir = a.crashes.join(reader.name());
    std::fs::create_dir_all(&dir)?;
    let ext = reader.file_name().rsplit('.').next().unwrap_or("bin");
    let stem = format!("seed{}-case{case}", a.seed);
    let bytes = reader.case_bytes(&case_input(reader, seeds, a.seed, case), case);
    std::fs::write(dir.join(format!("{stem}.{ext}")), bytes)?;
    std::fs::write(dir.join(format!("{stem}.txt")), format!("{}\n", what))?;
    eprintln!("crash: {} case {case}: {what} (input in {})", reader.name(), dir.display());
    Ok(())
}
