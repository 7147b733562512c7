//! Mass, centre of mass and inertia tensor of a solid bounded by closed triangle meshes (parry3d's
//! mass properties): the `<inertial>` of a simulator twin's link.

use crate::error::GeomError;
use crate::mesh::TriMesh;
use glam::{Mat3, Vec3};
use parry3d::mass_properties::MassProperties;
use serde::Serialize;

/// The mass properties of a rigid body, in the frame of the meshes it was computed from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RigidBodyMass {
    /// Kilograms (density times volume).
    pub mass_kg: f32,
    /// Cubic metres enclosed.
    pub volume_m3: f32,
    /// Centre of mass, metres.
    pub center_of_mass: Vec3,
    /// Inertia tensor about the centre of mass, axes of the mesh frame, kg m².
    pub inertia: Mat3,
}

/// The mass properties of the solid enclosed by `pieces` (closed meshes with outward faces whose
/// interiors do not overlap, such as convex decomposition pieces) at `density` kg/m³.
pub fn solid_mass(pieces: &[TriMesh], density: f32) -> Result<RigidBodyMass, GeomError> {
    if !(density.is_finite() && density > 0.0) {
        return Err(GeomError::Invalid(format!("mass properties: density {density} kg/m³ is not positive")));
    }
    let mut total: Option<MassProperties> = None;
    let mut volume = 0.0f32;
    for p in pieces {
        p.validate()?;
        if p.faces.is_empty() {
            continue;
        }
        volume += p.signed_volume();
        let m = MassProperties::from_trimesh(density, &p.vertices, &p.faces);
        total = Some(total.map_or(m, |t| t + m));
    }
    let Some(total) = total.filter(|t| volume > 0.0 && t.mass() > 0.0) else {
        return Err(GeomError::Invalid(format!("mass properties: the pieces enclose no volume ({volume} m³)")));
    };
    Ok(RigidBodyMass {
        mass_kg: total.mass(),
        volume_m3: volume,
        center_of_mass: total.local_com,
        inertia: total.reconstruct_inertia_matrix(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::fixtures::box_mesh;

    /// A solid box against its closed-form mass, centre and inertia; two halves give the same
    /// body as the whole.
    #[test]
    fn a_box_has_its_closed_form_mass_centre_and_inertia() {
        let (c, h) = (Vec3::new(0.1, -0.2, 0.3), Vec3::new(0.2, 0.05, 0.1));
        let m = solid_mass(&[box_mesh(c, h)], 500.0).unwrap();
        let (a, b, d) = (2.0 * h.x, 2.0 * h.y, 2.0 * h.z);
        let mass = 500.0 * a * b * d;
        assert!((m.mass_kg - mass).abs() < 1e-4 * mass, "{} against {mass}", m.mass_kg);
        assert!((m.volume_m3 - a * b * d).abs() < 1e-6);
        assert!(m.center_of_mass.distance(c) < 1e-5);
        let i = Vec3::new(b * b + d * d, a * a + d * d, a * a + b * b) * (mass / 12.0);
        let diag = Vec3::new(m.inertia.x_axis.x, m.inertia.y_axis.y, m.inertia.z_axis.z);
        assert!((diag - i).abs().max_element() < 1e-3 * i.max_element(), "{diag} against {i}");
        assert!(m.inertia.x_axis.y.abs() < 1e-6 && m.inertia.x_axis.z.abs() < 1e-6 && m.inertia.y_axis.z.abs() < 1e-6);

        let halves = [
            box_mesh(c - Vec3::X * h.x / 2.0, Vec3::new(h.x / 2.0, h.y, h.z)),
            box_mesh(c + Vec3::X * h.x / 2.0, Vec3::new(h.x / 2.0, h.y, h.z)),
        ];
        let two = solid_mass(&halves, 500.0).unwrap();
        assert!((two.mass_kg - m.mass_kg).abs() < 1e-4 * mass && two.center_of_mass.distance(c) < 1e-5);
        let d2 = Vec3::new(two.inertia.x_axis.x, two.inertia.y_axis.y, two.inertia.z_axis.z);
        assert!((d2 - diag).abs().max_element() < 1e-3 * i.max_element());

        assert!(solid_mass(&[], 500.0).is_err());
        assert!(solid_mass(&[box_mesh(c, h)], 0.0).is_err());
    }
}
