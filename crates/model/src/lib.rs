//! Burn models of kinediff: the KA-VAE shape prior of KineDiff3D (PointNet Phi, Theta_enc /
//! Theta_dec, Psi and the kinematics-constrained articulation decoder Omega), its loss, data
//! loader, training loop and checkpoints.
//!
//! Backend-agnostic: tensors are Burn's `Tensor<D>` on a runtime [`burn::prelude::Device`]
//! (`flex` on the CPU; Vulkan with the `gpu` feature), chosen by the run config.

#![warn(missing_docs)]

pub mod articulation_decoder;
pub mod asdf_config;
pub mod asdf_net;
pub mod checkpoint;
pub mod config;
pub mod ddpm;
pub mod device;
pub mod error;
pub mod eval_asdf;
pub mod eval_latent;
pub mod eval_pose;
pub mod eval_vae;
pub(crate) mod host_adam;
pub mod ka_vae;
pub mod kinematics;
pub mod latent_config;
pub mod latent_data;
pub mod latent_denoiser;
pub mod latent_model;
pub mod loss;
pub mod loss_curve;
pub mod meshing;
pub mod mlp;
pub mod part_frames;
pub mod peak_memory;
pub mod pf_ode;
pub mod pointnet;
pub mod pointnet2;
pub mod pose_aggregate;
pub mod pose_config;
pub mod pose_data;
pub mod pose_net;
pub mod pose_state;
pub mod run_folder;
pub mod train_asdf;
pub mod train_vae;
pub mod train_loop;
pub mod train_latent;
pub mod train_pose;
pub mod trained_asdf;
pub mod trained_latent;
pub mod trained_pose;
pub mod trained_vae;
pub mod ve_sde;
pub mod vae_data;

pub use burn;
pub use config::{DeviceChoice, MeshConfig, ModelConfig, RunConfig, TrainConfig};
pub use error::{ModelError, Result};
pub use ka_vae::{KaVae, VaeOutput};
pub use kinematics::Kinematics;
pub use train_vae::{TrainOptions, TrainSummary, train_vae};
pub use trained_vae::TrainedVae;
