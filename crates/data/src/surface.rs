//! Ground-truth surface samples of a posed object, per part (area-weighted, on the union's
//! boundary only: points of a primitive that lie inside another one are rejected).

use crate::error::{DataError, Result};
use crate::object::ObjectState;
use glam::Vec3;
use kinediff_geom::TriMesh;
use kinediff_geom::primitive::CHORD_TOLERANCE;
use rand::Rng;

/// Points on the object's outer surface with normals and part labels (canonical frame, metres).
#[derive(Clone, Debug, Default)]
pub struct SurfaceSamples {
    /// Positions.
    pub points: Vec<Vec3>,
    /// Outward unit normals.
    pub normals: Vec<Vec3>,
    /// Part label of each point.
    pub labels: Vec<u32>,
}

/// Mesh parts: how far inside the union a point may sit and still count as surface.
const INSIDE_TOLERANCE: f32 = 2.0 * CHORD_TOLERANCE + 2e-5;
/// Solid parts: a point of one solid this close to (or inside) another solid is on a contact
/// or internal face, not on the outer surface.
const CONTACT_TOLERANCE: f32 = 5e-5;

/// Draws `n` area-weighted points on the visible-from-outside surface of `state`.
pub fn sample_surface(state: &ObjectState<'_>, n: usize, rng: &mut impl Rng) -> Result<SurfaceSamples> {
    let meshes = state.part_meshes();
    let mut soup = TriMesh::default();
    let mut face_part = Vec::new();
    let mut face_local = Vec::new();
    for (k, m) in meshes.iter().enumerate() {
        soup.append(m);
        face_part.extend(std::iter::repeat_n(k as u32, m.faces.len()));
        face_local.extend(0..m.faces.len() as u32);
    }
    let mut out = SurfaceSamples::default();
    let mut buf = vec![0.0; state.object.n_parts()];
    let sampler = kinediff_geom::sampling::SurfaceSampler::new(&soup)?;
    let mut drawn = 0usize;
    while out.points.len() < n {
        let batch = (n - out.points.len()) * 5 / 4 + 64;
        drawn += batch;
        if drawn > 50 * n + 10_000 {
            return Err(DataError::Invalid(format!(
                "only {} of {n} surface samples lie on the outer surface; the object's parts are nested",
                out.points.len()
            )));
        }
        for sample in sampler.sample_with_normals(batch, rng) {
            let p = sample.point;
            let k = face_part[sample.face as usize] as usize;
            let keep = match state.object.parts[k].face_solid(face_local[sample.face as usize] as usize) {
                Some(solid) => state.sdf_without(p, k, solid) > CONTACT_TOLERANCE,
                None => state.sdf_all(p, &mut buf).0 >= -INSIDE_TOLERANCE,
            };
            if !keep {
                continue;
            }
            out.points.push(p);
            out.normals.push(sample.normal);
            out.labels.push(face_part[sample.face as usize]);
            if out.points.len() == n {
                break;
            }
        }
    }
    Ok(out)
}
