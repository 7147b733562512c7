//! Command-line overrides of the meshing settings, shared by `generate`, `eval vae`, `eval latent`, `eval floor` and
//! `reconstruct-canonical`.

use kinediff_geom::isosurface::Extractor;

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
    /// How the lattice becomes triangles (default: the run config's `mesh.extractor`, surface
    /// nets; marching tetrahedra with --mesh-closed-parts).
    #[arg(long, value_enum)]
    pub mesh_extractor: Option<ExtractorArg>,
    /// Mesh every part from its own SDF into its own closed, watertight mesh (by marching
    /// tetrahedra unless --mesh-extractor says otherwise) instead of meshing the object once
    /// and splitting its faces by part.
    #[arg(long)]
    pub mesh_closed_parts: bool,
}

/// `--mesh-extractor` values.
#[derive(clap::ValueEnum, Clone, Copy, Debug, serde::Serialize)]
pub enum ExtractorArg {
    /// Naive surface nets.
    SurfaceNets,
    /// Marching tetrahedra.
    MarchingTetrahedra,
}

impl MeshArgs {
    /// Applies the overrides to a loaded model.
    pub fn apply(&self, vae: &mut kinediff_model::TrainedVae) -> anyhow::Result<()> {
        Ok(vae.set_mesh_config(self.over(vae.mesh_config()))?)
    }

    /// `base` with the overrides applied.
    pub fn over(&self, base: &kinediff_model::MeshConfig) -> kinediff_model::MeshConfig {
        let mut cfg = base.clone();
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
        if self.mesh_closed_parts {
            cfg.closed_parts = true;
            cfg.extractor = Extractor::MarchingTetrahedra;
        }
        if let Some(e) = self.mesh_extractor {
            cfg.extractor = match e {
                ExtractorArg::SurfaceNets => Extractor::SurfaceNets,
                ExtractorArg::MarchingTetrahedra => Extractor::MarchingTetrahedra,
            };
        }
        cfg
    }
}
