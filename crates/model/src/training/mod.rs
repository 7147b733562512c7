//! What every trainer shares: the run config, devices, config fingerprints, checkpoints, run
//! folders, the one optimisation loop, loss curves, the host-side Adam of test-time fits, and
//! the peak-memory probe of the evaluations.
//!
//! - [`run_config`]: the whole `configs/*.toml`, aggregating each component's sections;
//! - [`device`]: `cpu` (Burn flex) or `gpu` (Vulkan, feature `gpu`);
//! - [`fingerprint`]: FNV-1a config fingerprints;
//! - [`checkpoint`]: atomic checkpoint folders, headers, refusal of foreign checkpoints;
//! - [`model_kind`]: the kinds of model a checkpoint can hold;
//! - [`run_folder`]: refuse, resume, JSONL log, atomic text;
//! - [`train_loop`]: Adam, log, checkpoints, resume and curve for every trainer;
//! - [`loss_curve`]: the loss-curve PNG;
//! - `host_adam`: Adam on a host vector (crate-private);
//! - [`peak_memory`]: the process's peak resident set.

pub mod checkpoint;
pub mod device;
pub mod fingerprint;
pub(crate) mod host_adam;
pub mod loss_curve;
pub mod model_kind;
pub mod peak_memory;
pub mod run_config;
pub mod run_folder;
pub mod train_loop;
