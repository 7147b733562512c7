//! Meshing of a decoded shape (paper: "the SDF is decoded coarse to fine and iso-surfaced"):
//! the object SDF (minimum over parts, within the ball the training shapes fill) is decoded on
//! a coarse-to-fine lattice, iso-surfaced into one closed mesh (pieces far smaller than the
//! largest of their part dropped), its vertices labelled by the segmentation head (the argmin part) and its
//! faces split into part meshes, which are then mapped out of the normalised canonical frame
//! (multiplied by the category scale: canonical metres).

use crate::config::MeshConfig;
use crate::error::{ModelError, Result};
use glam::Vec3;
use kinediff_geom::TriMesh;
use kinediff_geom::isosurface::extract_isosurface_adaptive;
use rayon::prelude::*;
use std::cell::RefCell;
use std::time::{Duration, Instant};

/// A field of per-part signed distances in the normalised canonical frame.
pub trait PartField: Sync {
    /// Number of parts K.
    fn n_parts(&self) -> usize;
    /// Every part's SDF at `points`, row-major `[N, K]`.
    fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>>;
}

/// What meshing one shape cost.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct MeshStats {
    /// Seconds spent in the field (decoder) for the lattice and the vertex labels.
    pub decode_s: f64,
    /// Seconds spent iso-surfacing, labelling and splitting (everything but the decoder).
    pub extract_s: f64,
    /// Field evaluations (lattice nodes + vertices).
    pub evaluated: usize,
    /// Nodes per side of the fine lattice.
    pub fine_nodes: u32,
}

/// A decoded shape as meshes in canonical metres.
#[derive(Clone, Debug, Default)]
pub struct PartMeshes {
    /// The closed object mesh.
    pub object: TriMesh,
    /// Part label of every object-mesh vertex.
    pub vertex_labels: Vec<u32>,
    /// Part label of every object-mesh face (the label two or three of its corners share).
    pub face_labels: Vec<u32>,
    /// One mesh per part (the object's faces of that label; may be empty).
    pub parts: Vec<TriMesh>,
    /// Cost of the meshing.
    pub stats: MeshStats,
}

/// Meshes `field` on `cfg`'s lattice and scales the result by `scale` (metres per normalised unit).
pub fn mesh_parts(field: &dyn PartField, cfg: &MeshConfig, scale: f32) -> Result<PartMeshes> {
    cfg.validate().map_err(ModelError::Invalid)?;
    let k = field.n_parts();
    if k == 0 {
        return Err(ModelError::Invalid("meshing: the field has no part".into()));
    }
    let start = Instant::now();
    let decode_time = RefCell::new(Duration::ZERO);
    let failure: RefCell<Option<ModelError>> = RefCell::new(None);
    // Part SDFs of `pts`, row-major [N, K].
    let eval = |pts: &[Vec3]| -> Vec<f32> {
        let t = Instant::now();
        let mut out = Vec::with_capacity(pts.len() * k);
        // The decoder runs on one core per call: chunks go to every core.
        let size = cfg.chunk.min(pts.len().div_ceil(rayon::current_num_threads()).max(256));
        let results: Vec<Result<Vec<f32>>> = pts.par_chunks(size).map(|c| field.part_sdf(c)).collect();
        for (chunk, res) in pts.chunks(size).zip(results) {
            match res {
                Ok(v) if v.len() == chunk.len() * k => out.extend(v),
                Ok(v) => {
                    failure.borrow_mut().get_or_insert(ModelError::Invalid(format!(
                        "meshing: the field returned {} values for {} points x {k} parts",
                        v.len(),
                        chunk.len()
                    )));
                    out.extend(std::iter::repeat_n(1.0, chunk.len() * k));
                }
                Err(e) => {
                    failure.borrow_mut().get_or_insert(e);
                    out.extend(std::iter::repeat_n(1.0, chunk.len() * k));
                }
            }
        }
        *decode_time.borrow_mut() += t.elapsed();
        out
    };
    // Intersected with the ball of radius `clip_radius`: every training shape lies in the unit
    // sphere and no sample supervises the space outside it, where a learned SDF is arbitrary.
    let object_sdf = |pts: &[Vec3]| -> Vec<f32> {
        eval(pts)
            .chunks_exact(k)
            .zip(pts)
            .map(|(r, p)| r.iter().copied().fold(f32::INFINITY, f32::min).max(p.length() - cfg.clip_radius))
            .collect()
    };
    let b = Vec3::splat(cfg.bound);
    let (mesh, iso) = extract_isosurface_adaptive(&object_sdf, -b, b, cfg.coarse, cfg.levels)
        .map_err(|e| ModelError::Invalid(format!("meshing: {e}")))?;
    let vertex_sdf = eval(&mesh.vertices);
    if let Some(e) = failure.into_inner() {
        return Err(e);
    }
    let vertex_labels: Vec<u32> = vertex_sdf.chunks_exact(k).map(|r| argmin(r) as u32).collect();
    let face_labels: Vec<u32> = mesh.faces.iter().map(|f| majority(f.map(|v| vertex_labels[v as usize]))).collect();
    // Floating pieces are judged against the largest piece of the same part, so that a thin
    // part broken into pieces (eyeglasses temples) is not dropped beside a big base.
    let (mesh, vertex_labels, face_labels) = if cfg.min_component > 0.0 {
        let keep = mesh.large_component_faces(cfg.min_component, &face_labels);
        let (kept, old) = mesh.select_faces_mapped(|i| keep[i]);
        let fl = face_labels.iter().zip(&keep).filter(|(_, k)| **k).map(|(l, _)| *l).collect();
        (kept, old.iter().map(|&v| vertex_labels[v as usize]).collect(), fl)
    } else {
        (mesh, vertex_labels, face_labels)
    };
    let mut object = mesh;
    for v in &mut object.vertices {
        *v *= scale;
    }
    let parts = (0..k as u32).map(|p| object.select_faces(|i| face_labels[i] == p)).collect();
    let decode_s = decode_time.into_inner().as_secs_f64();
    let stats = MeshStats {
        decode_s,
        extract_s: (start.elapsed().as_secs_f64() - decode_s).max(0.0),
        evaluated: iso.evaluated + object.vertices.len(),
        fine_nodes: iso.fine_dims[0],
    };
    Ok(PartMeshes { object, vertex_labels, face_labels, parts, stats })
}

/// Index of the smallest value (the first on ties).
pub(crate) fn argmin(row: &[f32]) -> usize {
    row.iter().enumerate().fold((0, f32::INFINITY), |(bi, bv), (i, &v)| if v < bv { (i, v) } else { (bi, bv) }).0
}

/// The label two or three corners share, else the first corner's.
fn majority([a, b, c]: [u32; 3]) -> u32 {
    if b == c { b } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinediff_geom::chamfer::chamfer_both;
    use kinediff_geom::sampling::sample_surface;
    use rand::SeedableRng;

    /// A sphere of radius 0.6 whose part 0 is the half x < 0 and part 1 the half x > 0: each
    /// part's field is the sphere's SDF plus the distance past the plane, so the minimum over
    /// the parts is exactly the sphere's SDF and the argmin is the half.
    struct SplitSphere;

    impl PartField for SplitSphere {
        fn n_parts(&self) -> usize {
            2
        }
        fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
            Ok(points
                .iter()
                .flat_map(|p| {
                    let s = p.length() - 0.6;
                    [s + p.x.max(0.0), s + (-p.x).max(0.0)]
                })
                .collect())
        }
    }

    #[test]
    fn an_analytic_sphere_meshes_closed_close_to_the_true_sphere_and_splits_by_part() {
        let scale = 0.5;
        let m = mesh_parts(&SplitSphere, &MeshConfig::default(), scale).unwrap();
        assert!(m.object.is_closed(), "the object mesh must be closed");
        assert!(m.object.signed_volume() > 0.0, "faces must wind outward");
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let pred: Vec<Vec3> = sample_surface(&m.object, 20_000, &mut rng).unwrap().into_iter().map(|s| s.0).collect();
        let truth: Vec<Vec3> = (0..20_000)
            .map(|i| {
                // Fibonacci sphere: near-uniform true surface points.
                let y = 1.0 - 2.0 * (i as f32 + 0.5) / 20_000.0;
                let r = (1.0 - y * y).sqrt();
                let phi = i as f32 * 2.399_963;
                Vec3::new(r * phi.cos(), y, r * phi.sin()) * 0.6 * scale
            })
            .collect();
        // Unit-sphere units: divide by the sphere radius in metres (0.3).
        let cd = chamfer_both(&pred, &truth).unwrap();
        let l2_x1000 = cd.l2 / (0.6 * scale as f64).powi(2) * 1000.0;
        // 20k samples on each side alone give about 0.3 (nearest-neighbour spacing), so 0.5 leaves
        // room for the mesh only; the vertices themselves must lie within 0.2 voxel of the sphere.
        assert!(l2_x1000 < 0.5, "CD-L2 x1000 = {l2_x1000}");
        let voxel = 2.0 * 1.05 / 128.0 * scale;
        let worst = m.object.vertices.iter().map(|v| (v.length() - 0.6 * scale).abs()).fold(0.0f32, f32::max);
        assert!(worst < 0.2 * voxel, "a vertex lies {worst} m off the sphere (voxel {voxel} m)");
        assert_eq!(m.parts.len(), 2);
        for (k, part) in m.parts.iter().enumerate() {
            assert!(!part.is_empty());
            let sign = if k == 0 { -1.0 } else { 1.0 };
            let wrong = part.vertices.iter().filter(|v| v.x * sign < -0.01).count();
            assert_eq!(wrong, 0, "part {k} holds vertices of the other half");
        }
        let faces: usize = m.parts.iter().map(|p| p.faces.len()).sum();
        assert_eq!(faces, m.object.faces.len(), "every face goes to exactly one part");
        assert!(m.stats.evaluated < 129usize.pow(3) / 4, "coarse to fine must decode far fewer nodes than dense");
    }

    struct Failing;

    impl PartField for Failing {
        fn n_parts(&self) -> usize {
            1
        }
        fn part_sdf(&self, _: &[Vec3]) -> Result<Vec<f32>> {
            Err(ModelError::Invalid("decoder broke".into()))
        }
    }

    #[test]
    fn a_failing_field_is_reported_not_meshed() {
        let e = mesh_parts(&Failing, &MeshConfig::default(), 1.0).unwrap_err();
        assert!(e.to_string().contains("decoder broke"));
    }
}
