//! The simulator twin of a reconstruction (docs/twin.md): per part, a visual mesh (optionally
//! simplified), closed convex collision pieces and the mass properties of a solid part, written
//! as a URDF that PyBullet, MuJoCo and ROS tools load.
//!
//! - [`density`]: the effective density of each category;
//! - [`urdf`]: the URDF and its meshes.

pub mod density;
pub mod urdf;

use crate::error::{ReconError, Result};
use kinediff_geom::convex_decomposition::{ConvexDecompositionConfig, convex_pieces};
use kinediff_geom::mass_properties::{RigidBodyMass, solid_mass, voxel_mass};
use kinediff_geom::mesh_topology::Topology;
use kinediff_geom::simplify::simplified;
use kinediff_geom::TriMesh;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// How the twin is built.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TwinConfig {
    /// Density of every part, kg/m³ (`None`: the category's, [`density::category_density`]).
    pub density_kg_m3: Option<f32>,
    /// The convex decomposition of each part into collision pieces.
    pub collision: ConvexDecompositionConfig,
    /// Simplify each part's visual mesh to at most this many triangles (`None`: keep it whole).
    pub max_visual_faces: Option<usize>,
}

impl TwinConfig {
    /// Checks the settings, naming the field at fault.
    pub fn validate(&self) -> Result<()> {
        if let Some(d) = self.density_kg_m3
            && !(d.is_finite() && d > 0.0)
        {
            return Err(ReconError::Invalid(format!("twin: density {d} kg/m³ is not positive")));
        }
        if self.max_visual_faces == Some(0) {
            return Err(ReconError::Invalid("twin: max_visual_faces must be at least 1".into()));
        }
        Ok(self.collision.validate()?)
    }

    /// The density used for `category`.
    pub fn density_for(&self, category: &str) -> f32 {
        self.density_kg_m3.unwrap_or_else(|| density::category_density(category))
    }
}

/// Where a part's mass properties came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MassSource {
    /// The part mesh itself, watertight (every edge shared by two faces).
    ClosedPartMesh,
    /// Voxels inside the part mesh (the mesh is open or not manifold), [`MASS_VOXELS`] of them
    /// over its bounding box.
    Voxels,
    /// The union of its convex collision pieces: the mesh is open and its voxels claim more
    /// than [`VOXEL_TRUST`] times what the pieces or the mesh's own signed volume enclose (a
    /// fragmented part whose surface gives no consistent inside).
    CollisionPieces,
    /// Neither encloses any volume (an empty or flat part): a token mass, see [`TOKEN_MASS_KG`].
    Token,
}

/// Voxels over a part's bounding box when its mass is counted in voxels: a 7 mm laptop lid is
/// then about three voxels thick.
pub const MASS_VOXELS: usize = 50_000;

/// How far the voxel volume of an open part may exceed the larger of its collision pieces' volume
/// and its own signed volume before the voxels are distrusted (pieces are convex hulls, so they
/// cover a consistent solid; a part that fits in neither is a sign test gone wrong).
pub const VOXEL_TRUST: f32 = 2.0;

/// The mass of a part that encloses no volume: light enough not to matter, not zero, which a
/// simulator would read as fixed.
pub const TOKEN_MASS_KG: f32 = 1e-3;

/// One part of the twin, in the frame its meshes were given in.
#[derive(Debug, Clone)]
pub struct TwinPart {
    /// The visual mesh (simplified when the config asks).
    pub visual: TriMesh,
    /// Closed convex pieces whose union approximates the part.
    pub collision: Vec<TriMesh>,
    /// Mass, centre of mass and inertia.
    pub mass: RigidBodyMass,
    /// What the mass was computed on.
    pub mass_source: MassSource,
}

/// Builds the twin part of each mesh in `parts` (in parallel; each part's frame is kept) at
/// `density` kg/m³.
pub fn build_parts(parts: &[TriMesh], density: f32, cfg: &TwinConfig) -> Result<Vec<TwinPart>> {
    cfg.validate()?;
    parts.par_iter().map(|m| build_part(m, density, cfg)).collect()
}

fn build_part(mesh: &TriMesh, density: f32, cfg: &TwinConfig) -> Result<TwinPart> {
    let collision = convex_pieces(mesh, &cfg.collision)?;
    let closed = !mesh.faces.is_empty() && Topology::of(mesh).is_watertight() && mesh.signed_volume() > 0.0;
    let (mass, mass_source) = match (closed, solid_mass(std::slice::from_ref(mesh), density)) {
        (true, Ok(m)) => (m, MassSource::ClosedPartMesh),
        _ => {
            let pieces = solid_mass(&collision, density).ok();
            let bound = pieces.map_or(0.0, |p| p.volume_m3).max(mesh.signed_volume().abs());
            match (voxel_mass(mesh, density, MASS_VOXELS), pieces) {
                (Ok(v), _) if v.volume_m3 <= VOXEL_TRUST * bound => (v, MassSource::Voxels),
                (_, Some(p)) => (p, MassSource::CollisionPieces),
                (Ok(v), None) => (v, MassSource::Voxels),
                (Err(_), None) => (token_mass(mesh), MassSource::Token),
            }
        }
    };
    let visual = match cfg.max_visual_faces {
        Some(n) => simplified(mesh, n),
        None => mesh.clone(),
    };
    Ok(TwinPart { visual, collision, mass, mass_source })
}

/// [`TOKEN_MASS_KG`] at the mesh's centre, with the inertia of a 1 cm sphere of that mass.
fn token_mass(mesh: &TriMesh) -> RigidBodyMass {
    let center = mesh.bounds().map_or(glam::Vec3::ZERO, |(lo, hi)| 0.5 * (lo + hi));
    let i = 0.4 * TOKEN_MASS_KG * 0.01 * 0.01;
    RigidBodyMass { mass_kg: TOKEN_MASS_KG, volume_m3: 0.0, center_of_mass: center, inertia: glam::Mat3::from_diagonal(glam::Vec3::splat(i)) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;
    use kinediff_geom::Primitive;

    /// A closed cuboid takes its mass from itself; the same cuboid with a face removed from its
    /// voxels, within a few percent; two open cubes wound inside out (whose voxels claim the
    /// space between them) from their collision pieces; an empty part gets the token mass.
    #[test]
    fn mass_comes_from_the_closed_mesh_else_voxels_else_the_pieces_else_a_token() {
        let cuboid = Primitive::Cuboid { half: Vec3::new(0.15, 0.01, 0.1), round: 0.0 }.mesh();
        let mut open = cuboid.clone();
        open.faces.pop();
        let cfg = TwinConfig { max_visual_faces: Some(6), ..Default::default() };
        let parts = build_parts(&[cuboid.clone(), open, TriMesh::default()], 800.0, &cfg).unwrap();
        let truth = 800.0 * 0.3 * 0.02 * 0.2;
        assert_eq!(parts[0].mass_source, MassSource::ClosedPartMesh);
        assert!((parts[0].mass.mass_kg - truth).abs() < 1e-3 * truth);
        assert_eq!(parts[1].mass_source, MassSource::Voxels);
        assert!((parts[1].mass.mass_kg / truth - 1.0).abs() < 0.05, "{} against {truth}", parts[1].mass.mass_kg);
        assert!(parts[1].mass.center_of_mass.length() < 0.01);
        assert_eq!((parts[2].mass_source, parts[2].mass.mass_kg), (MassSource::Token, TOKEN_MASS_KG));

        let cube = |x: f32| {
            let mut c = Primitive::Cuboid { half: Vec3::splat(0.02), round: 0.0 }.mesh().transformed(&kinediff_geom::Pose::from_translation(Vec3::X * x));
            c.faces.pop();
            c.faces.iter_mut().for_each(|f| f.swap(1, 2));
            c
        };
        let mut pair = cube(-0.2);
        pair.append(&cube(0.2));
        let inverted = build_parts(&[pair], 800.0, &TwinConfig::default()).unwrap();
        assert_eq!(inverted[0].mass_source, MassSource::CollisionPieces);
        let two = 800.0 * 2.0 * 0.04f32.powi(3);
        assert!(inverted[0].mass.mass_kg < 1.5 * two, "{} against {two}", inverted[0].mass.mass_kg);
        assert!(parts[2].collision.is_empty());
        assert!(parts.iter().all(|p| p.visual.faces.len() <= 6));
        let bad = TwinConfig { density_kg_m3: Some(-1.0), ..Default::default() };
        assert!(build_parts(&[cuboid], 800.0, &bad).is_err());
    }
}
