//! Command-line settings of the test-time latent fit, shared by `eval vae` (Z fitted to the
//! complete input cloud) and the reconstructions, `reconstruct` and `eval recon` (Z fitted to
//! the observed points in every refinement round).

use anyhow::{Result, bail};
use kinediff_model::shape_prior::inference::LatentFit;

/// The latent fit's flags; each one not given keeps the command's default.
#[derive(clap::Args, Clone, Copy, Debug, serde::Serialize)]
pub struct LatentFitArgs {
    /// Adam steps that fit Z so that the decoded surface passes through the input points (the
    /// decoder fixed): the encoder's latent in `eval vae`, each round's regenerated latent in a
    /// reconstruction (kept only where it fits the view better). 0: no fit, the paper's protocol.
    /// Default: 0 in `eval vae`; in a reconstruction, the model set's `inference.toml` (0
    /// without one)
    #[arg(long)]
    pub fit_latent: Option<usize>,
    /// Learning rate of --fit-latent (default: 0.02 in `eval vae`; the model set's, else 0.05,
    /// in a reconstruction)
    #[arg(long)]
    pub fit_lr: Option<f32>,
    /// Weight of the pull of --fit-latent back to the latent it starts from, a squared
    /// distance (default: 0.001, or the model set's)
    #[arg(long)]
    pub fit_pull: Option<f32>,
}

impl LatentFitArgs {
    /// `base` with the flags given put over it; refuses a learning rate that is not positive
    /// or a negative pull.
    pub fn over(&self, base: LatentFit) -> Result<LatentFit> {
        let fit = LatentFit {
            iterations: self.fit_latent.unwrap_or(base.iterations),
            lr: self.fit_lr.unwrap_or(base.lr),
            pull: self.fit_pull.unwrap_or(base.pull),
            points: base.points,
        };
        if !fit.is_usable() {
            bail!("--fit-lr must be positive and --fit-pull at least 0 (got {} and {})", fit.lr, fit.pull);
        }
        Ok(fit)
    }
}
