//! The baselines the paper compares against (Sec. 4), under our data and protocol: direct
//! regression in place of each diffusion model, and an A-SDF-style auto-decoder.
//!
//! - [`pose_regression`]: the pose module's encoder with heads straight to the state;
//! - [`latent_regression`]: Gamma with an MLP straight to Z0;
//! - [`asdf`]: the A-SDF-style auto-decoder with test-time fitting of code and joint state.

pub mod asdf;
pub mod latent_regression;
pub mod pose_regression;
