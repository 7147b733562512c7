//! Command-line overrides of the meshing settings, shared by `generate`, `reconstruct`,
//! `reconstruct-canonical` and `eval vae`, `latent`, `recon` and `floor`. Each default below is the
//! KA-VAE run config's, under a model set's own `[mesh]` (its inference.toml) where one is loaded.

use kinediff_geom::isosurface::Extractor;

/// Overrides of the meshing settings.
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
    /// and splitting its faces by part; `--mesh-closed-parts false` splits the object (by surface
    /// nets) where the model set's inference.toml closes the parts.
    #[arg(long, value_name = "BOOL", num_args = 0..=1, default_missing_value = "true")]
    pub mesh_closed_parts: Option<bool>,
    /// Mesh every surface this many fine cells outside the decoded one, then move its vertices
    /// back along their normals by as much, so that walls drawn thinner than that, or holed,
    /// come out closed (default: the run config's `mesh.dilation`, 0; at most 4).
    #[arg(long, value_name = "CELLS")]
    pub mesh_dilation: Option<f32>,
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
        kinediff_model::MeshOverrides {
            coarse: self.mesh_coarse,
            levels: self.mesh_levels,
            min_component: self.mesh_min_component,
            lipschitz: self.mesh_lipschitz,
            extractor: self.mesh_extractor.map(|e| match e {
                ExtractorArg::SurfaceNets => Extractor::SurfaceNets,
                ExtractorArg::MarchingTetrahedra => Extractor::MarchingTetrahedra,
            }),
            closed_parts: self.mesh_closed_parts,
            dilation: self.mesh_dilation,
        }
        .over(base)
    }
}
