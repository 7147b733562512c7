//! Latent completion (paper Sec. 3.3, "Latent Diffusion"): a partial view, canonicalised with
//! its pose, is completed into the KA-VAE latent of the whole object by a DDPM whose
//! Z0-predicting denoiser cross-attends to PointNet++ (Gamma) tokens of the view.
//!
//! - [`config`]: `[latent.model]`, `[latent.train]`, `[latent.sample]`;
//! - [`denoiser`]: the Z0-predicting cross-attention denoiser;
//! - [`ddpm`]: beta schedules, the forward process, ancestral and strided samplers;
//! - [`model`]: Gamma and the denoiser;
//! - [`loss`]: the diffusion objective (Eq. 7);
//! - [`preprocess`]: a view into the normalised canonical frame (training and inference);
//! - [`data`]: canonicalised views and their Z0 targets, standardisation;
//! - [`train`]: `kinediff train latent`;
//! - [`inference`]: a checkpoint for inference (latent samples per view);
//! - [`eval`]: `kinediff eval latent`.

pub mod config;
pub mod data;
pub mod ddpm;
pub mod denoiser;
pub mod eval;
pub mod inference;
pub mod loss;
pub mod model;
pub mod preprocess;
pub mod train;
