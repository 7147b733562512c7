//! The KA-VAE shape prior (paper Sec. 3.1, "Kinematic-Aware VAE"): a complete surface cloud is
//! encoded into a latent Z; Z and the joint states decode into per-part SDFs, a segmentation and
//! the joints, through the kinematics-constrained articulation decoder Omega.
//!
//! - [`config`]: `[model]`, `[train]` and `[mesh]` of the run config;
//! - [`ka_vae`]: Phi, Theta_enc, Psi, Theta_dec and Omega assembled (Eq. 1);
//! - [`articulation_decoder`]: Omega, per-part SDFs in part rest frames, the state and joint heads;
//! - [`size_frame`]: the rest-frame box whose proportions a size-normalised Omega divides out;
//! - [`loss`]: the KA-VAE loss (Eq. 2) with the clamp, sign weight, warm-up and free bits;
//! - [`data`]: dataset folder -> cross-articulation batches;
//! - [`train`]: `kinediff train vae`;
//! - [`inference`]: a checkpoint for inference (encode, joints from Z, decode at any state);
//! - [`meshing`]: coarse-to-fine iso-surfacing of decoded part fields into part meshes;
//! - [`eval`]: `kinediff eval vae` (reconstruction and generation).

pub mod articulation_decoder;
pub mod config;
pub mod data;
pub mod eval;
pub mod inference;
pub mod ka_vae;
pub mod loss;
pub mod meshing;
pub mod size_frame;
pub mod train;
