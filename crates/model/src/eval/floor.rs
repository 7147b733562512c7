//! The mesher's floor (`kinediff eval floor`): the ground truth's own SDF, meshed by our mesher
//! at its settings and compared with the true surface as every evaluation compares a decoded
//! shape. No learned model can score below it at those settings, so it tells how much of an
//! error is the mesher's; it also counts the topology of the meshes (open and non-manifold
//! edges, bodies) and the field queries they cost.

use crate::error::{ModelError, Result};
use crate::eval::metrics::{Cd, compare_mesh, mean, mean_cd, read_truth};
use crate::shape_prior::config::MeshConfig;
use crate::shape_prior::meshing::{PartField, mesh_parts};
use glam::Vec3;
use kinediff_data::dataset::{Manifest, Progress, Split, build_objects, derive_seed};
use kinediff_data::object::ObjectState;
use kinediff_geom::mesh_topology::{Topology, TopologySummary};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::time::Instant;

/// The exact part SDFs of a posed object, in the normalised canonical frame.
pub struct GroundTruthField<'a> {
    /// The posed object.
    pub state: ObjectState<'a>,
    /// The category scale `s_cat` (metres per normalised unit).
    pub scale: f32,
    /// Every surface is offset outward by this (normalised units): each part's SDF becomes
    /// `min(s, |s| - tau)`, so a shell thinner than a cell still has an inside (0: the exact SDF).
    pub thicken: f32,
}

impl PartField for GroundTruthField<'_> {
    fn n_parts(&self) -> usize {
        self.state.object.n_parts()
    }

    fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
        let k = self.n_parts();
        let mut out = vec![0.0f32; points.len() * k];
        for (p, row) in points.iter().zip(out.chunks_exact_mut(k)) {
            self.state.sdf_all(*p * self.scale, row);
            row.iter_mut().for_each(|v| {
                *v /= self.scale;
                *v = v.min(v.abs() - self.thicken);
            });
        }
        Ok(out)
    }
}

/// Settings of a floor evaluation.
#[derive(Clone, Debug)]
pub struct FloorOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// Which instances.
    pub split: Split,
    /// At most this many instances (`None`: all of the split).
    pub max_instances: Option<usize>,
    /// The meshing settings to measure.
    pub mesh: MeshConfig,
    /// Points sampled on each mesh for the Chamfer distances.
    pub samples: usize,
    /// Seed of the mesh sampling.
    pub seed: u64,
    /// Thickening of the ground truth's shells ([`GroundTruthField::thicken`]).
    pub thicken: f32,
}

/// One meshed ground-truth shape.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FloorShape {
    /// Instance id.
    pub instance: usize,
    /// State index.
    pub state: usize,
    /// CD-w against the true surface (`None`: empty mesh).
    pub cd_w: Option<Cd>,
    /// CD-s.
    pub cd_s: Option<Cd>,
    /// CD-m.
    pub cd_m: Option<Cd>,
    /// Topology of the object mesh.
    pub object: Topology,
    /// Topology of each part's mesh.
    pub parts: Vec<Topology>,
    /// Part-SDF evaluations of the meshing.
    pub part_evaluations: usize,
    /// Seconds to mesh (field and extraction).
    pub mesh_s: f64,
}

/// Means over the shapes.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FloorSummary {
    /// Shapes meshed.
    pub shapes: usize,
    /// Mean CD-w.
    pub cd_w: Option<Cd>,
    /// Mean CD-s.
    pub cd_s: Option<Cd>,
    /// Mean CD-m.
    pub cd_m: Option<Cd>,
    /// Topology of the part meshes.
    pub parts: TopologySummary,
    /// Mean part-SDF evaluations per shape.
    pub part_evaluations: f64,
    /// Mean meshing time per shape (ms).
    pub mesh_ms: f64,
}

/// The whole floor evaluation.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FloorReport {
    /// Category.
    pub category: String,
    /// Dataset folder.
    pub data: PathBuf,
    /// The split meshed.
    pub split: Split,
    /// The meshing settings.
    pub mesh: MeshConfig,
    /// Thickening of the ground truth's shells (normalised units).
    pub thicken: f32,
    /// Nodes per side of the fine lattice.
    pub mesh_nodes: u64,
    /// Side of a fine cell (normalised units).
    pub finest_cell: f32,
    /// Part-SDF evaluations of a dense 256^3 lattice, for comparison.
    pub dense_256_evaluations: u64,
    /// Means.
    pub summary: FloorSummary,
    /// Every shape.
    pub shapes: Vec<FloorShape>,
}

/// Meshes the ground truth of every (instance, state) of the split, ticking `progress`.
pub fn eval_floor(opts: &FloorOptions, progress: &dyn Progress) -> Result<FloorReport> {
    opts.mesh.validate().map_err(ModelError::Invalid)?;
    let manifest = Manifest::load(&opts.data)?;
    let objects = build_objects(&manifest.config)?;
    let instances: Vec<_> = manifest
        .instances
        .iter()
        .filter(|i| i.split == opts.split)
        .take(opts.max_instances.unwrap_or(usize::MAX))
        .collect();
    let jobs: usize = instances.iter().map(|i| i.states.len()).sum();
    progress.start(jobs, 0);
    let mut shapes = Vec::with_capacity(jobs);
    for inst in instances {
        let (_, object) = objects.get(inst.id).ok_or_else(|| {
            ModelError::Invalid(format!(
                "{}: instance {} is not among the config's objects",
                opts.data.display(),
                inst.id
            ))
        })?;
        for st in &inst.states {
            let field =
                GroundTruthField { state: object.at_state(&st.q)?, scale: manifest.scale, thicken: opts.thicken };
            let t = Instant::now();
            let meshes = mesh_parts(&field, &opts.mesh, manifest.scale)?;
            let mesh_s = t.elapsed().as_secs_f64();
            let truth = read_truth(&opts.data, st)?;
            let seed = derive_seed(opts.seed, &[inst.id as u64, st.index as u64]);
            let (cd_w, cd_s, cd_m) = compare_mesh(&meshes, &truth, opts.samples, seed)?;
            shapes.push(FloorShape {
                instance: inst.id,
                state: st.index,
                cd_w,
                cd_s,
                cd_m,
                object: Topology::of(&meshes.object),
                parts: meshes.parts.iter().map(Topology::of).collect(),
                part_evaluations: meshes.stats.part_evaluations,
                mesh_s,
            });
            progress.tick();
        }
    }
    let summary = FloorSummary {
        shapes: shapes.len(),
        cd_w: mean_cd(shapes.iter().filter_map(|s| s.cd_w.as_ref())),
        cd_s: mean_cd(shapes.iter().filter_map(|s| s.cd_s.as_ref())),
        cd_m: mean_cd(shapes.iter().filter_map(|s| s.cd_m.as_ref())),
        parts: TopologySummary::of(shapes.iter().flat_map(|s| &s.parts)),
        part_evaluations: mean(shapes.iter().map(|s| s.part_evaluations as f64)).unwrap_or(0.0),
        mesh_ms: mean(shapes.iter().map(|s| s.mesh_s * 1e3)).unwrap_or(0.0),
    };
    let k = manifest.part_names.len() as u64;
    Ok(FloorReport {
        category: manifest.category.clone(),
        data: opts.data.clone(),
        split: opts.split,
        mesh: opts.mesh.clone(),
        thicken: opts.thicken,
        mesh_nodes: opts.mesh.fine_nodes(),
        finest_cell: opts.mesh.fine_cell(),
        dense_256_evaluations: 256u64.pow(3) * k,
        summary,
        shapes,
    })
}
