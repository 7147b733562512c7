//! Fuzzing of every file kinediff reads, on stable Rust: a seeded mutator ([`mutate`]), the
//! readers with valid seed files ([`targets`]), and an in-process runner that catches panics
//! and bounds memory ([`run`]). The `kinediff-fuzz` binary supervises runners in child
//! processes, so that an abort or a hang is recorded as a crash and fuzzing goes on; the
//! tests run a few thousand cases per reader (docs/reliability.md).
#![warn(missing_docs)]

pub mod mutate;
pub mod run;
pub mod targets;
