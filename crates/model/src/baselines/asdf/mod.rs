//! The A-SDF-style baseline (Mu et al. 2021, after DeepSDF): one SDF MLP of (point, shape code,
//! joint states), a learned code per training instance, and at test time a code (and joint
//! state) fitted to the observation given its ground-truth pose (docs/asdf.md).
//!
//! - [`config`]: `[asdf.model]`, `[asdf.train]`, `[asdf.fit]`;
//! - [`net`]: the auto-decoder and its codes;
//! - [`train`]: `kinediff train asdf`;
//! - [`inference`]: test-time fitting and one-part meshing;
//! - [`eval`]: `kinediff eval asdf`, A-SDF's protocol beside ours.

pub mod config;
pub mod eval;
pub mod inference;
pub mod net;
pub mod train;
