//! The kinds of trained model a checkpoint header can name (its `model` field): one per module
//! and baseline, so that a checkpoint is never loaded or resumed as another kind.

/// The model kind of the KA-VAE shape prior.
pub const KA_VAE_KIND: &str = "ka-vae";
/// The model kind of the pose and joint score network.
pub const POSE_SCORE_KIND: &str = "pose-score";
/// The model kind of the pose and joint direct-regression baseline.
pub const POSE_REGRESSION_KIND: &str = "pose-regression";
/// The model kind of the latent diffusion denoiser.
pub const LATENT_DIFFUSION_KIND: &str = "latent-diffusion";
/// The model kind of the latent direct-regression baseline.
pub const LATENT_REGRESSION_KIND: &str = "latent-regression";
/// The model kind of the A-SDF-style auto-decoder baseline.
pub const ASDF_KIND: &str = "asdf";
