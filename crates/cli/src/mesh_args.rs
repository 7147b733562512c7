//! Command-line overrides of the meshing settings, shared by `generate`, `eval vae`, `eval latent` and `reconstruct-canonical`.

/// Overrides of the run's meshing settings.
#[derive(clap::Args, Clone, Copy, Debug, serde::Serialize)]
pub struct MeshArgs {
    /// Cells per side of the coarsest meshing grid (default: the run config's `mesh.coarse`).
    #[arg(long)]
    pub mesh_coarse: Option<u32>,
    /// Coarse-to-fine halvings near the surface (default: the run config's `mesh.levels`).
    #[arg(long)]
    pub mesh_levels: Option<u32>,
    /// Drop mesh pieces below this fraction of the largest piece's area (default: the run
    /// config's `mesh.min_component`; 0 keeps every piece).
    #[arg(long)]
    pub mesh_min_component: Option<f32>,
    /// Lipschitz bound used to skip parts that cannot be the nearest (default: the run
    /// config's `mesh.lipschitz`; 0 decodes every part everywhere).
    #[arg(long)]
    pub mesh_lipschitz: Option<f32>,
}

impl MeshArgs {
    /// Applies the overrides to a loaded model.
    pub fn apply(&self, vae: &mut kinediff_model::TrainedVae) -> anyhow::Result<()> {
        let mut cfg = vae.mesh_config().clone();
        if let Some(c) = self.mesh_coarse {
            cfg.coarse = c;
        }
        if let Some(l) = self.mesh_levels {
            cfg.levels = l;
        }
        if let Some(m) = self.mesh_min_component {
            cfg.min_component = m;
        }
        if let Some(l) = self.mesh_lipschitz {
            cfg.lipschitz = l;
        }
        Ok(vae.set_mesh_config(cfg)?)
    }
}
