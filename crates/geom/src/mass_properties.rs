//! Mass, centre of mass and inertia tensor of a solid: exactly for closed triangle meshes
//! (parry3d's mass properties), by voxels classified inside or out for a mesh with holes. The
//! `<inertial>` of a simulator twin's link.

use crate::error::GeomError;
use crate::mesh::TriMesh;
use crate::mesh_sdf::{MeshSdf, SignMode};
use glam::DVec3;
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
    check_density(density)?;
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

/// The mass properties of the solid `mesh` bounds, by the centres of about `max_voxels` cubes
/// over its bounding box, each inside when its signed distance (pseudo-normal sign, right away
/// from the holes of an open mesh) is negative. For meshes that are not closed; a closed one is
/// exact with [`solid_mass`].
pub fn voxel_mass(mesh: &TriMesh, density: f32, max_voxels: usize) -> Result<RigidBodyMass, GeomError> {
    check_density(density)?;
    let Some((lo, hi)) = mesh.bounds() else {
        return Err(GeomError::Invalid("mass properties: the mesh is empty".into()));
    };
    let size = (hi - lo).max(Vec3::splat(1e-6));
    // Cubes of equal side sized to the budget, at least 8 across the longest side.
    let h = ((size.x * size.y * size.z) / max_voxels.max(1) as f32).cbrt().min(size.max_element() / 8.0);
    let n = (size / h).ceil().max(Vec3::ONE).as_uvec3();
    let sdf = MeshSdf::with_sign_mode(mesh, SignMode::PseudoNormal)?;
    let centre = |i: u32, j: u32, k: u32| lo + (Vec3::new(i as f32, j as f32, k as f32) + 0.5) * h;
    let (mut count, mut first, mut second) = (0usize, DVec3::ZERO, glam::DMat3::ZERO);
    for j in 0..n.y {
        for i in 0..n.x {
            // Along a column, the centres closer than |d| to one with signed distance d share its
            // sign: one query classifies them all (sphere tracing), most of a bulky part at once.
            let mut k = 0;
            while k < n.z {
                let d = sdf.signed_distance(centre(i, j, k));
                let run = ((d.abs() / h) as u32).max(1).min(n.z - k);
                if d < 0.0 {
                    for kk in k..k + run {
                        let r = centre(i, j, kk).as_dvec3();
                        count += 1;
                        first += r;
                        second += glam::DMat3::from_cols(r * r.x, r * r.y, r * r.z);
                    }
                }
                k += run;
            }
        }
    }
    if count == 0 {
        return Err(GeomError::Invalid("mass properties: no voxel lies inside the mesh".into()));
    }
    let cell = (h as f64).powi(3);
    let mass = density as f64 * cell * count as f64;
    let com = first / count as f64;
    // Second moment about the centre of mass, then I = tr(S) 1 - S, plus each cube's own h²/6.
    let s = (second / count as f64 - glam::DMat3::from_cols(com * com.x, com * com.y, com * com.z)) * mass;
    let trace = s.x_axis.x + s.y_axis.y + s.z_axis.z;
    let own = mass * (h as f64).powi(2) / 6.0;
    let inertia = glam::DMat3::from_diagonal(DVec3::splat(trace + own)) - s;
    Ok(RigidBodyMass {
        mass_kg: mass as f32,
        volume_m3: (cell * count as f64) as f32,
        center_of_mass: com.as_vec3(),
        inertia: inertia.as_mat3(),
    })
}

fn check_density(density: f32) -> Result<(), GeomError> {
    if !(density.is_finite() && density > 0.0) {
        return Err(GeomError::Invalid(format!("mass properties: density {density} kg/m³ is not positive")));
    }
    Ok(())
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

        // The voxel estimate of the same box, closed and with a face missing: within 2 %.
        let mut open = box_mesh(c, h);
        for mesh in [box_mesh(c, h), { open.faces.pop(); open }] {
            let v = voxel_mass(&mesh, 500.0, 100_000).unwrap();
            assert!((v.mass_kg / mass - 1.0).abs() < 0.02, "{} against {mass}", v.mass_kg);
            assert!(v.center_of_mass.distance(c) < 2e-3);
            let dv = Vec3::new(v.inertia.x_axis.x, v.inertia.y_axis.y, v.inertia.z_axis.z);
            assert!((dv - i).abs().max_element() < 0.05 * i.max_element(), "{dv} against {i}");
        }

        assert!(solid_mass(&[], 500.0).is_err());
        assert!(solid_mass(&[box_mesh(c, h)], 0.0).is_err());
    }
}
