//! Command-line settings of the simulator twin (`kinediff reconstruct`): density, collision
//! pieces, visual mesh budget (docs/twin.md).

use kinediff_recon::twin::TwinConfig;

/// Settings of the URDF twin.
#[derive(clap::Args, Clone, Copy, Debug, serde::Serialize)]
pub struct TwinArgs {
    /// Density of every part in kg/m³ (default: the category's effective density, docs/twin.md
    /// "Mass"; a laptop's is 800).
    #[arg(long, value_parser = parse_positive_f32)]
    pub density: Option<f32>,
    /// Simplify each part's visual mesh in the URDF to at most this many triangles (quadric
    /// edge collapse; default: the mesh as reconstructed). Collision and mass are unaffected.
    #[arg(long, value_parser = clap::value_parser!(u32).range(4..))]
    pub max_faces: Option<u32>,
    /// The most convex collision pieces per part.
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub collision_pieces: u32,
    /// Voxels along a part's longest side in its convex decomposition (finer: tighter pieces,
    /// slower export).
    #[arg(long, default_value_t = 32, value_parser = clap::value_parser!(u32).range(8..=256))]
    pub collision_resolution: u32,
}

impl TwinArgs {
    /// The twin config these arguments ask for.
    pub fn config(&self) -> TwinConfig {
        let mut cfg = TwinConfig { density_kg_m3: self.density, max_visual_faces: self.max_faces.map(|n| n as usize), ..Default::default() };
        cfg.collision.max_pieces = self.collision_pieces;
        cfg.collision.resolution = self.collision_resolution;
        cfg
    }
}

fn parse_positive_f32(text: &str) -> Result<f32, String> {
    match text.parse::<f32>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("expected a positive number, not '{text}'")),
    }
}
