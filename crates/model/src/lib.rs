//! Burn models of kinediff (KineDiff3D), laid out as the paper: the building blocks, the three
//! learned modules, the baselines, and what training and evaluation share.
//!
//! - [`nn`]: MLPs, PointNet Phi, PointNet++ Gamma, kinematics, part frames (Sec. 3);
//! - [`shape_prior`]: the KA-VAE shape prior (Sec. 3.1);
//! - [`pose`]: pose and joint estimation by score-based diffusion (Sec. 3.2);
//! - [`latent`]: latent completion by diffusion (Sec. 3.3);
//! - [`baselines`]: direct regression for the pose and latent modules, and A-SDF (Sec. 4);
//! - [`training`]: run config, devices, checkpoints, run folders, the training loop;
//! - [`eval`]: the metrics every evaluation shares (Sec. 4, docs/design.md "Metrics");
//! - [`error`]: the crate's typed errors.
//!
//! Backend-agnostic: tensors are Burn's `Tensor<D>` on a runtime [`burn::prelude::Device`]
//! (`flex` on the CPU; Vulkan with the `gpu` feature), chosen by the run config. Frames, units
//! and the joint parameterisation: docs/design.md.

#![warn(missing_docs)]

pub mod baselines;
pub mod error;
pub mod eval;
pub mod latent;
pub mod nn;
pub mod pose;
pub mod shape_prior;
pub mod training;

pub use burn;
pub use error::{ModelError, Result};
pub use nn::kinematics::Kinematics;
pub use shape_prior::config::{MeshConfig, MeshOverrides, ModelConfig, TrainConfig};
pub use shape_prior::inference::TrainedVae;
pub use shape_prior::ka_vae::{KaVae, VaeOutput};
pub use shape_prior::train::{TrainOptions, TrainSummary, train_vae};
pub use training::device::DeviceChoice;
pub use training::run_config::RunConfig;
