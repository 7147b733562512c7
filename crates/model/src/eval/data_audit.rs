//! An audit of a dataset's SDF targets (`kinediff data audit`), per part: the share of samples
//! inside the part, the signs of the stored samples near its walls against the generalized
//! winding number of its posed tessellation, and how thin its walls are against a meshing
//! lattice's finest cell. A KA-VAE cannot learn a wall its targets get wrong, nor keep one the
//! mesher cannot resolve.

use crate::error::{ModelError, Result};
use crate::shape_prior::data::read_sdf;
use glam::Vec3;
use kinediff_data::dataset::{Manifest, Progress, build_objects, derive_seed};
use kinediff_data::files::{npz_array, open_npz};
use kinediff_geom::mesh_sdf::{MeshSdf, SignMode};
use kinediff_geom::primitive::CHORD_TOLERANCE;
use rand::SeedableRng;
use rand::seq::index::sample;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Settings of an audit.
#[derive(Clone, Debug)]
pub struct AuditOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// At most this many (instance, state) pairs, spread evenly (`None`: all).
    pub max_states: Option<usize>,
    /// Samples within this distance of a part's surface (normalised units) are sign-checked.
    pub near: f32,
    /// Near samples sign-checked per part and state.
    pub checks: usize,
    /// Surface points per part and state whose wall thickness is measured.
    pub thickness_points: usize,
    /// Side of the finest meshing cell the walls are compared with (normalised units).
    pub finest_cell: f32,
    /// Seed of the subsets.
    pub seed: u64,
}

/// The audit of one part.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct PartAudit {
    /// Part name.
    pub name: String,
    /// Share of all stored samples inside this part (its own SDF negative).
    pub inside_share: f64,
    /// Near samples whose stored sign was checked.
    pub sign_checked: usize,
    /// Of those, the ones whose stored sign disagrees with the winding number.
    pub sign_disagreements: usize,
    /// Wall thickness (normalised units) at the 5th percentile of the measured surface points.
    pub thickness_p05: f32,
    /// The median wall thickness (normalised units).
    pub thickness_median: f32,
    /// Share of the measured surface points whose wall is thinner than two finest cells.
    pub thinner_than_two_cells: f64,
}

/// The whole audit.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct AuditReport {
    /// Category.
    pub category: String,
    /// Dataset folder.
    pub data: PathBuf,
    /// (Instance, state) pairs audited.
    pub states: usize,
    /// The finest meshing cell compared with (normalised units).
    pub finest_cell: f32,
    /// Share of all stored samples inside the object.
    pub inside_share: f64,
    /// Per part.
    pub parts: Vec<PartAudit>,
}

/// Audits the dataset at `opts.data`, ticking `progress` once per (instance, state).
pub fn audit_dataset(opts: &AuditOptions, progress: &dyn Progress) -> Result<AuditReport> {
    let manifest = Manifest::load(&opts.data)?;
    let objects = build_objects(&manifest.config)?;
    let k = manifest.part_names.len();
    let scale = manifest.scale;
    let all: Vec<_> = manifest.instances.iter().flat_map(|i| i.states.iter().map(move |s| (i, s))).collect();
    let n = opts.max_states.unwrap_or(all.len()).min(all.len());
    let picked: Vec<_> = (0..n).map(|j| all[j * all.len() / n.max(1)]).collect();
    progress.start(picked.len(), 0);
    let mut parts: Vec<PartAudit> =
        manifest.part_names.iter().map(|name| PartAudit { name: name.clone(), ..Default::default() }).collect();
    let (mut inside, mut object_inside, mut total) = (vec![0usize; k], 0usize, 0usize);
    let mut thickness: Vec<Vec<f32>> = vec![Vec::new(); k];
    for (inst, st) in picked {
        let (_, object) = objects.get(inst.id).ok_or_else(|| {
            ModelError::Invalid(format!("{}: instance {} is not among the config's objects", opts.data.display(), inst.id))
        })?;
        let state = object.at_state(&st.q)?;
        let (outside, inner) = read_sdf(&opts.data.join(&st.sdf), k)?;
        let meshes = state.part_meshes();
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(opts.seed, &[inst.id as u64, st.index as u64]));
        for set in [&outside, &inner] {
            total += set.len();
            for row in set.parts.chunks_exact(k) {
                object_inside += usize::from(row.iter().any(|&v| v < 0.0));
                for (c, v) in inside.iter_mut().zip(row) {
                    *c += usize::from(*v < 0.0);
                }
            }
        }
        for part in 0..k {
            // Stored signs near the part's walls against its tessellation's winding number; the
            // tessellation departs from the analytic surface by up to the chord tolerance.
            let floor = 2.0 * CHORD_TOLERANCE / scale;
            let near: Vec<(Vec3, f32)> = [&outside, &inner]
                .iter()
                .flat_map(|s| (0..s.len()).map(move |i| (s, i)))
                .map(|(s, i)| (Vec3::from_slice(&s.xyz[3 * i..3 * i + 3]), s.parts[i * k + part]))
                .filter(|(_, d)| d.abs() < opts.near && d.abs() > floor)
                .collect();
            if !near.is_empty() && !meshes[part].is_empty() {
                let sdf = MeshSdf::with_sign_mode(&meshes[part], SignMode::WindingNumber)
                    .map_err(|e| ModelError::Invalid(format!("part {part}: {e}")))?;
                let m = opts.checks.min(near.len());
                for j in sample(&mut rng, near.len(), m) {
                    let (p, stored) = near[j];
                    let wound_inside = sdf.winding_number(p * scale).abs() > 0.5;
                    parts[part].sign_checked += 1;
                    parts[part].sign_disagreements += usize::from(wound_inside != (stored < 0.0));
                }
            }
        }
        // Wall thickness: from surface points, inwards along the normal with the part's exact SDF.
        let path = opts.data.join(&st.surface);
        let mut npz = open_npz(&path)?;
        let pts = npz_array::<f32>(&mut npz, &path, "points")?;
        let normals = npz_array::<f32>(&mut npz, &path, "normals")?;
        let labels = npz_array::<u8>(&mut npz, &path, "labels")?;
        let (pts, normals): (Vec<f32>, Vec<f32>) = (pts.iter().copied().collect(), normals.iter().copied().collect());
        let labels: Vec<u8> = labels.iter().copied().collect();
        if pts.len() != normals.len() || pts.len() != 3 * labels.len() {
            return Err(ModelError::Invalid(format!("{}: points, normals and labels disagree in length", path.display())));
        }
        let step = 0.05 * opts.finest_cell * scale;
        let cap = 0.2 * scale;
        for part in 0..k {
            let on: Vec<usize> = (0..labels.len()).filter(|&i| labels[i] as usize == part).collect();
            let m = opts.thickness_points.min(on.len());
            for j in sample(&mut rng, on.len(), m) {
                let i = on[j];
                let p = Vec3::from_slice(&pts[3 * i..3 * i + 3]);
                let nrm = Vec3::from_slice(&normals[3 * i..3 * i + 3]).normalize_or_zero();
                // Deepest point along the inward normal before leaving the part: a slab of
                // thickness w reaches -w/2 at its mid-plane.
                let (mut t, mut deepest) = (step, 0.0f32);
                while t < cap {
                    let d = state.part_sdf(part, p - nrm * t);
                    if d > 0.0 {
                        break;
                    }
                    deepest = deepest.min(d);
                    t += step;
                }
                thickness[part].push(-2.0 * deepest / scale);
            }
        }
        progress.tick();
    }
    for (part, t) in parts.iter_mut().zip(thickness.iter_mut()) {
        t.sort_by(f32::total_cmp);
        let at = |q: f64| t.get(((t.len() as f64 - 1.0) * q).round() as usize).copied().unwrap_or(0.0);
        part.thickness_p05 = at(0.05);
        part.thickness_median = at(0.5);
        part.thinner_than_two_cells =
            t.iter().filter(|&&w| w < 2.0 * opts.finest_cell).count() as f64 / t.len().max(1) as f64;
    }
    for (part, c) in parts.iter_mut().zip(&inside) {
        part.inside_share = *c as f64 / total.max(1) as f64;
    }
    Ok(AuditReport {
        category: manifest.category.clone(),
        data: opts.data.clone(),
        states: n,
        finest_cell: opts.finest_cell,
        inside_share: object_inside as f64 / total.max(1) as f64,
        parts,
    })
}
