//! Meshing of a decoded shape (paper: "the SDF is decoded coarse to fine and iso-surfaced"):
//! the object SDF (minimum over parts, within the ball the training shapes fill) is decoded on
//! a coarse-to-fine lattice, iso-surfaced into one closed mesh (pieces far smaller than the
//! largest of their part dropped), its vertices labelled by the segmentation head (the argmin part) and its
//! faces split into part meshes, which are then mapped out of the normalised canonical frame
//! (multiplied by the category scale: canonical metres).

use crate::shape_prior::config::MeshConfig;
use crate::error::{ModelError, Result};
use glam::Vec3;
use kinediff_geom::TriMesh;
use kinediff_geom::isosurface::{extract_isosurface_adaptive_with, trilinear};
use rayon::prelude::*;
use rustc_hash::FxHashMap;
use std::cell::RefCell;
use std::time::{Duration, Instant};

/// A field of per-part signed distances in the normalised canonical frame.
pub trait PartField: Sync {
    /// Number of parts K.
    fn n_parts(&self) -> usize;
    /// Every part's SDF at `points`, row-major `[N, K]`.
    fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>>;
    /// Part `part`'s SDF alone at `points` (default: every part's, one column kept).
    fn part_sdf_one(&self, points: &[Vec3], part: usize) -> Result<Vec<f32>> {
        let k = self.n_parts();
        Ok(self.part_sdf(points)?.chunks_exact(k).map(|r| r[part]).collect())
    }
}

/// Per-part values on the coarse lattice, and the bounds they give inside each coarse cell.
///
/// With a field `L`-Lipschitz in each part, part k's value at p lies within `L |p - c|` of its
/// value at every corner c of p's cell: `LB_k(p) = max_c (G_k(c) - L |p - c|)` and
/// `UB_k(p) = min_c (G_k(c) + L |p - c|)`. A part whose lower bound exceeds another part's upper
/// bound cannot be the minimum (nor the argmin) at p, so it is not decoded there; its lower
/// bound stands in for it. The minimum over parts, hence the mesh and its labels, are unchanged.
struct CoarseBounds {
    k: usize,
    n: usize,
    h: f32,
    lo: f32,
    lipschitz: f32,
    /// `[node][part]`, nodes x-fastest.
    values: Vec<f32>,
}

impl CoarseBounds {
    fn node(&self, i: [usize; 3]) -> usize {
        (i[2] * (self.n + 1) + i[1]) * (self.n + 1) + i[0]
    }

    /// `(lower, upper)` bounds of every part at `p`, or the exact values when p is a node.
    fn bounds(&self, p: Vec3, lower: &mut [f32], upper: &mut [f32]) -> bool {
        let g = (p - Vec3::splat(self.lo)) / self.h;
        let cell = g.to_array().map(|v| (v.floor().max(0.0) as usize).min(self.n - 1));
        lower.fill(f32::NEG_INFINITY);
        upper.fill(f32::INFINITY);
        for corner in 0..8 {
            let c = [cell[0] + (corner & 1), cell[1] + ((corner >> 1) & 1), cell[2] + ((corner >> 2) & 1)];
            let pos = Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32) * self.h + Vec3::splat(self.lo);
            let d = p.distance(pos);
            let row = &self.values[self.node(c) * self.k..][..self.k];
            if d < 1e-4 * self.h {
                lower.copy_from_slice(row);
                upper.copy_from_slice(row);
                return true;
            }
            for ((l, u), v) in lower.iter_mut().zip(upper.iter_mut()).zip(row) {
                *l = l.max(v - self.lipschitz * d);
                *u = u.min(v + self.lipschitz * d);
            }
        }
        false
    }
}

/// What meshing one shape cost.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct MeshStats {
    /// Seconds spent in the field (decoder) for the lattice and the vertex labels (summed over
    /// parts where they are meshed at once, so with `extract_s` it may exceed the wall time).
    pub decode_s: f64,
    /// Seconds spent iso-surfacing, labelling and splitting (everything but the decoder; summed
    /// over parts likewise).
    pub extract_s: f64,
    /// Field evaluations (lattice nodes + vertices).
    pub evaluated: usize,
    /// Part-SDF evaluations (a point decoded for one part counts one; dense decoding is
    /// `evaluated x K`).
    pub part_evaluations: usize,
    /// Nodes per side of the fine lattice.
    pub fine_nodes: u32,
    /// Per part, the dilation (in fine cells) its closed mesh was taken at (empty when the
    /// object was meshed once).
    pub dilation_cells: Vec<f32>,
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
    if field.n_parts() == 0 {
        return Err(ModelError::Invalid("meshing: the field has no part".into()));
    }
    if cfg.closed_parts { mesh_closed_parts(field, cfg, scale) } else { mesh_object_split(field, cfg, scale) }
}

/// Every part's SDF at `pts` on all cores (one Burn flex call uses about one core), row-major
/// `[N, K]`, or part `one`'s alone `[N]`.
fn decode_dense(field: &dyn PartField, cfg: &MeshConfig, pts: &[Vec3], one: Option<usize>) -> Result<Vec<f32>> {
    let width = if one.is_some() { 1 } else { field.n_parts() };
    let mut out = Vec::with_capacity(pts.len() * width);
    if pts.is_empty() {
        return Ok(out);
    }
    let size = cfg.chunk.min(pts.len().div_ceil(rayon::current_num_threads()).max(256));
    let results: Vec<Result<Vec<f32>>> = pts
        .par_chunks(size)
        .map(|c| match one {
            Some(part) => field.part_sdf_one(c, part),
            None => field.part_sdf(c),
        })
        .collect();
    for (chunk, res) in pts.chunks(size).zip(results) {
        let v = res?;
        if v.len() != chunk.len() * width {
            return Err(ModelError::Invalid(format!(
                "meshing: the field returned {} values for {} points x {width} parts",
                v.len(),
                chunk.len()
            )));
        }
        out.extend(v);
    }
    Ok(out)
}

/// Each part meshed from its own SDF (within the clip ball) into a closed mesh, its largest body
/// kept; the object mesh holds the part faces that lie outside every other part.
fn mesh_closed_parts(field: &dyn PartField, cfg: &MeshConfig, scale: f32) -> Result<PartMeshes> {
    let k = field.n_parts();
    let cell = cfg.fine_cell();
    // The parts are meshed at once: iso-surfacing runs on one core, and the decoder calls of
    // one part fill the cores another part's surfacing leaves idle.
    let meshed: Vec<ClosedPart> =
        (0..k).into_par_iter().map(|part| mesh_closed_part(field, cfg, part, cell)).collect::<Result<_>>()?;
    let mut decode_s: f64 = meshed.iter().map(|m| m.decode_s).sum();
    let mut extract_s: f64 = meshed.iter().map(|m| m.extract_s).sum();
    let mut part_evaluations: usize = meshed.iter().map(|m| m.evaluations).sum();
    let evaluated = meshed.iter().map(|m| m.evaluated).sum();
    let fine_nodes = meshed.last().map_or(0, |m| m.fine_nodes);
    let dilations = meshed.iter().map(|m| m.dilation).collect();
    let (mut parts, lattices): (Vec<TriMesh>, Vec<DecodedLattice>) =
        meshed.into_iter().map(|m| (m.mesh, m.lattice)).unzip();
    let t_rest = Instant::now();
    let mut decode_rest = Duration::ZERO;
    // The faces of each part that lie inside another part are internal: left out of the
    // object mesh (which the metrics and previews sample), kept in the closed part meshes. Only
    // vertices within another part's bounding box are tested against it, read from the lattice
    // that part's meshing decoded (the field its mesh was cut from), decoded only where that
    // lattice does not reach.
    let mut inside_other: Vec<Vec<bool>> = parts.iter().map(|m| vec![false; m.vertices.len()]).collect();
    for j in 0..k {
        let Some((lo, hi)) = parts[j].bounds() else { continue };
        let (lo, hi) = (lo - Vec3::splat(cell), hi + Vec3::splat(cell));
        for (label, m) in parts.iter().enumerate().filter(|(l, _)| *l != j) {
            let near: Vec<usize> = (0..m.vertices.len())
                .filter(|&v| m.vertices[v].cmpge(lo).all() && m.vertices[v].cmple(hi).all())
                .collect();
            let read: Vec<Option<f32>> = near.par_iter().map(|&v| lattices[j].at(m.vertices[v])).collect();
            let mut todo = Vec::new();
            for (&v, s) in near.iter().zip(read) {
                match s {
                    Some(s) => inside_other[label][v] |= s < -0.25 * cell,
                    None => todo.push(v),
                }
            }
            let pts: Vec<Vec3> = todo.iter().map(|&v| m.vertices[v]).collect();
            let t = Instant::now();
            let sdf = decode_dense(field, cfg, &pts, Some(j))?;
            decode_rest += t.elapsed();
            part_evaluations += pts.len();
            for (&v, s) in todo.iter().zip(sdf) {
                inside_other[label][v] |= s < -0.25 * cell;
            }
        }
    }
    let mut object = TriMesh::default();
    let (mut vertex_labels, mut face_labels) = (Vec::new(), Vec::new());
    for (label, m) in parts.iter().enumerate() {
        let inside = &inside_other[label];
        let kept = m.select_faces(|i| !m.faces[i].iter().all(|&v| inside[v as usize]));
        vertex_labels.extend(std::iter::repeat_n(label as u32, kept.vertices.len()));
        face_labels.extend(std::iter::repeat_n(label as u32, kept.faces.len()));
        object.append(&kept);
    }
    for v in object.vertices.iter_mut().chain(parts.iter_mut().flat_map(|p| p.vertices.iter_mut())) {
        *v *= scale;
    }
    decode_s += decode_rest.as_secs_f64();
    extract_s += (t_rest.elapsed() - decode_rest).as_secs_f64();
    let stats = MeshStats { decode_s, extract_s, evaluated, part_evaluations, fine_nodes, dilation_cells: dilations };
    Ok(PartMeshes { object, vertex_labels, face_labels, parts, stats })
}

/// One part's closed mesh and what it cost.
struct ClosedPart {
    mesh: TriMesh,
    /// The dilation (fine cells) it was taken at.
    dilation: f32,
    /// Points given to the iso-surfacer, over every dilation tried.
    evaluated: usize,
    /// Points decoded (each node once, whatever the dilations).
    evaluations: usize,
    fine_nodes: u32,
    /// The part's SDF as its meshing decoded it.
    lattice: DecodedLattice,
    decode_s: f64,
    extract_s: f64,
}

/// A part's SDF on the coarse-to-fine lattice its meshing decoded (node values by position, clipped
/// to the ball), read at any point as the iso-surfacer sees it: the trilinear value of the finest
/// cell around the point whose eight corners were decoded.
struct DecodedLattice {
    values: FxHashMap<[u32; 3], f32>,
    lo: Vec3,
    /// Fine node spacing.
    spacing: f32,
    /// Cells per axis of the coarse lattice.
    coarse: u32,
    levels: u32,
}

impl DecodedLattice {
    /// The lattice's value at `p`, or `None` outside the lattice or where no cell around `p` has
    /// all its corners decoded.
    fn at(&self, p: Vec3) -> Option<f32> {
        let g = (p - self.lo) / self.spacing;
        let fine_cells = self.coarse << self.levels;
        if !g.is_finite() || g.min_element() < 0.0 || g.max_element() > fine_cells as f32 {
            return None;
        }
        (0..=self.levels).rev().find_map(|level| {
            let step = 1u32 << (self.levels - level);
            let cell = g.to_array().map(|v| (v as u32 / step).min((self.coarse << level) - 1) * step);
            let mut corners = [0.0f32; 8];
            for (o, c) in corners.iter_mut().enumerate() {
                let n = [0, 1, 2].map(|a| cell[a] + ((o as u32 >> a) & 1) * step);
                let pos = self.lo + self.spacing * Vec3::new(n[0] as f32, n[1] as f32, n[2] as f32);
                *c = *self.values.get(&pos.to_array().map(f32::to_bits))?;
            }
            Some(trilinear(&corners, [0, 1, 2].map(|a| (g[a] - cell[a] as f32) / step as f32)))
        })
    }
}

/// Part `part` meshed alone from its own SDF (clipped to the ball), at the first dilation that
/// joins it into one body (see [`DILATIONS`]), its vertices moved back by that dilation.
fn mesh_closed_part(field: &dyn PartField, cfg: &MeshConfig, part: usize, cell: f32) -> Result<ClosedPart> {
    let start = Instant::now();
    let decode_time = RefCell::new(Duration::ZERO);
    let failure: RefCell<Option<ModelError>> = RefCell::new(None);
    let evaluations = RefCell::new(0usize);
    let b = Vec3::splat(cfg.bound);
    let mut evaluated = 0;
    let mut fine_nodes = 0;
    let mut spacing = 0.0;
    // Decoded values by position, so that meshing the part again at another level decodes
    // only the nodes it did not decode before.
    let cache: RefCell<FxHashMap<[u32; 3], f32>> = RefCell::new(FxHashMap::default());
    let clipped = |pts: &[Vec3]| -> Vec<f32> {
        // One lookup a point: cached values are taken at once, the others decoded together.
        let mut out = vec![0.0f32; pts.len()];
        let mut todo: Vec<usize> = Vec::new();
        {
            let c = cache.borrow();
            for (i, p) in pts.iter().enumerate() {
                match c.get(&p.to_array().map(f32::to_bits)) {
                    Some(&v) => out[i] = v,
                    None => todo.push(i),
                }
            }
        }
        let todo_pts: Vec<Vec3> = todo.iter().map(|&i| pts[i]).collect();
        let t = Instant::now();
        *evaluations.borrow_mut() += todo.len();
        let v = decode_dense(field, cfg, &todo_pts, Some(part)).unwrap_or_else(|e| {
            failure.borrow_mut().get_or_insert(e);
            vec![1.0; todo.len()]
        });
        *decode_time.borrow_mut() += t.elapsed();
        let mut c = cache.borrow_mut();
        for ((&i, p), s) in todo.iter().zip(&todo_pts).zip(v) {
            out[i] = s.max(p.length() - cfg.clip_radius);
            c.insert(p.to_array().map(f32::to_bits), out[i]);
        }
        out
    };
    // A part thinner than a cell comes out in pieces: it is meshed again at a dilated level
    // (half a cell, then a cell) until one body holds most of its surface; a part that no
    // dilation joins (pieces apart) is kept at its first level. Either way every body above
    // `min_component` of the largest and near it is kept, as the split object keeps its
    // pieces: dropping them would lose real surface.
    // With `mesh.dilation`, every part starts at that level (and goes on to the larger ones).
    let levels = std::iter::once(cfg.dilation).chain(DILATIONS.into_iter().filter(|&d| d > cfg.dilation));
    let mut first = None;
    let mut chosen = None;
    for dilation in levels {
        let tau = dilation * cell;
        let f = |pts: &[Vec3]| clipped(pts).into_iter().map(|v| v - tau).collect::<Vec<f32>>();
        let (mesh, iso) = extract_isosurface_adaptive_with(cfg.extractor, &f, -b, b, cfg.coarse, cfg.levels)
            .map_err(|e| ModelError::Invalid(format!("meshing part {part}: {e}")))?;
        if let Some(e) = failure.borrow_mut().take() {
            return Err(e);
        }
        evaluated += iso.evaluated;
        fine_nodes = iso.fine_dims[0];
        spacing = iso.fine_spacing;
        if largest_body_share(&mesh) >= ONE_BODY_SHARE {
            chosen = Some((mesh, dilation));
            break;
        }
        first.get_or_insert((mesh, dilation));
    }
    // The pieces left beside the main body (under a tenth of the area) are kept when they
    // are sizeable and near it: small rims and lenses are surface the metrics and a user
    // need; a blob far from the part is the decoder's, where no sample is near.
    let (mesh, dilation) = chosen.or(first).unwrap_or_default();
    let mut body = large_bodies(&mesh, cfg.min_component, DETACHED_GAP);
    // The dilation joined the pieces; its offset would fatten the whole part by `tau` (a
    // cell is most of a thin frame's thickness). Each vertex goes back along its normal, so
    // the topology of the dilated level stays and the surface returns near the part's own.
    let lattice =
        DecodedLattice { values: cache.into_inner(), lo: -b, spacing, coarse: cfg.coarse, levels: cfg.levels };
    if dilation > 0.0 {
        move_back(&mut body, &lattice, dilation * cell);
    }
    let decode_s = decode_time.into_inner().as_secs_f64();
    Ok(ClosedPart {
        mesh: body,
        dilation,
        evaluated,
        evaluations: evaluations.into_inner(),
        fine_nodes,
        lattice,
        decode_s,
        extract_s: (start.elapsed().as_secs_f64() - decode_s).max(0.0),
    })
}

/// Moves each vertex of a mesh taken `tau` outside the decoded surface back along its normal by
/// `tau` over the decoded SDF's slope there: a learned SDF seldom rises at 1, so the level `tau`
/// lies `tau / slope` out, not `tau`. The slope is read outward from the vertex (inward, across a
/// wall thinner than a cell, the lattice's trilinear values flatten it). Where it is too flat to
/// trust, or the lattice does not reach, the vertex goes back by `tau`.
fn move_back(mesh: &mut TriMesh, lattice: &DecodedLattice, tau: f32) {
    let normals = mesh.vertex_normals();
    let h = 0.5 * lattice.spacing;
    for (v, n) in mesh.vertices.iter_mut().zip(normals) {
        let slope = match (lattice.at(*v + n * h), lattice.at(*v)) {
            (Some(a), Some(b)) => (a - b) / h,
            _ => 0.0,
        };
        let back = if slope > MIN_TRUSTED_SLOPE { (tau / slope).min(MAX_MOVE_BACK * tau) } else { tau };
        *v -= n * back;
    }
}

/// Slopes of the decoded SDF along a normal below this are not trusted by [`move_back`].
const MIN_TRUSTED_SLOPE: f32 = 0.25;
/// [`move_back`] moves a vertex at most this many times the dilation.
const MAX_MOVE_BACK: f32 = 3.0;

/// Dilations (in fine cells) a part is meshed at, in turn, until one body holds most of it.
const DILATIONS: [f32; 3] = [0.0, 0.5, 1.0];
/// The share of a part's surface area its largest body must hold.
const ONE_BODY_SHARE: f64 = 0.9;

/// The connected pieces of `mesh`: each face's piece, and each piece's area.
fn body_areas(mesh: &TriMesh) -> (Vec<u32>, Vec<f64>) {
    let (comp, n) = mesh.face_components();
    let mut area = vec![0.0f64; n];
    for (i, &c) in comp.iter().enumerate() {
        area[c as usize] += mesh.face_area(i) as f64;
    }
    (comp, area)
}

/// The share of `mesh`'s area its largest connected piece holds (0 for an empty mesh, which a
/// dilation may fill).
fn largest_body_share(mesh: &TriMesh) -> f64 {
    let (_, area) = body_areas(mesh);
    let total: f64 = area.iter().sum();
    if total > 0.0 { area.iter().copied().fold(0.0, f64::max) / total } else { 0.0 }
}

/// How far (normalised units, between bounding boxes) a side body of a closed part may lie
/// from the part's largest body and be kept. A part is one rigid piece, so a body this far
/// off is a stray of the decoder: on the drawer a blob 0.4 below the cabinet, which tripled
/// CD-w on three views of 24 (docs/history/shape-prior-2026-12.md, section 12). About six fine
/// cells.
const DETACHED_GAP: f32 = 0.1;

/// The pieces of `mesh` whose area is at least `min_share` of its largest piece's and whose
/// bounding box comes within `max_gap` of the largest piece's.
fn large_bodies(mesh: &TriMesh, min_share: f32, max_gap: f32) -> TriMesh {
    let (comp, area) = body_areas(mesh);
    let Some(main) = (0..area.len()).max_by(|&a, &b| area[a].total_cmp(&area[b])) else { return TriMesh::default() };
    let mut boxes = vec![(Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)); area.len()];
    for (f, &c) in mesh.faces.iter().zip(&comp) {
        let (lo, hi) = &mut boxes[c as usize];
        for &v in f {
            *lo = lo.min(mesh.vertices[v as usize]);
            *hi = hi.max(mesh.vertices[v as usize]);
        }
    }
    let (main_lo, main_hi) = boxes[main];
    // The gap between two boxes: the length of the per-axis separation.
    let near: Vec<bool> =
        boxes.iter().map(|(lo, hi)| ((main_lo - *hi).max(*lo - main_hi).max(Vec3::ZERO)).length() <= max_gap).collect();
    mesh.select_faces(|i| {
        let c = comp[i] as usize;
        area[c] >= min_share as f64 * area[main] && near[c]
    })
}

/// The object's SDF meshed once, its vertices labelled by the nearest part and its faces split
/// into (open) part meshes.
fn mesh_object_split(field: &dyn PartField, cfg: &MeshConfig, scale: f32) -> Result<PartMeshes> {
    let k = field.n_parts();
    let start = Instant::now();
    let decode_time = RefCell::new(Duration::ZERO);
    let failure: RefCell<Option<ModelError>> = RefCell::new(None);
    // A failure is kept (the mesh is then thrown away) so that the extractor's callback can go on.
    let dense = |pts: &[Vec3], one: Option<usize>| -> Vec<f32> {
        decode_dense(field, cfg, pts, one).unwrap_or_else(|e| {
            failure.borrow_mut().get_or_insert(e);
            vec![1.0; pts.len() * if one.is_some() { 1 } else { k }]
        })
    };
    let part_evals = RefCell::new(0usize);
    let t = Instant::now();
    let bounds = (k > 1 && cfg.lipschitz > 0.0).then(|| {
        let n = cfg.coarse as usize;
        let h = 2.0 * cfg.bound / n as f32;
        let nodes: Vec<Vec3> = (0..(n + 1).pow(3))
            .map(|i| Vec3::new((i % (n + 1)) as f32, ((i / (n + 1)) % (n + 1)) as f32, (i / (n + 1).pow(2)) as f32) * h - Vec3::splat(cfg.bound))
            .collect();
        *part_evals.borrow_mut() += nodes.len() * k;
        CoarseBounds { k, n, h, lo: -cfg.bound, lipschitz: cfg.lipschitz, values: dense(&nodes, None) }
    });
    *decode_time.borrow_mut() += t.elapsed();
    // Part SDFs of `pts`, row-major [N, K]: parts that cannot be the nearest are not decoded.
    let eval = |pts: &[Vec3]| -> Vec<f32> {
        let t = Instant::now();
        let out = match &bounds {
            None => {
                *part_evals.borrow_mut() += pts.len() * k;
                dense(pts, None)
            }
            Some(b) => {
                let mut out = vec![0.0f32; pts.len() * k];
                let mut todo: Vec<Vec<usize>> = vec![Vec::new(); k];
                let (mut lo, mut hi) = (vec![0.0f32; k], vec![0.0f32; k]);
                for (i, p) in pts.iter().enumerate() {
                    let exact = b.bounds(*p, &mut lo, &mut hi);
                    let best_upper = hi.iter().copied().fold(f32::INFINITY, f32::min);
                    for part in 0..k {
                        out[i * k + part] = lo[part];
                        if !exact && lo[part] <= best_upper {
                            todo[part].push(i);
                        }
                    }
                }
                for (part, idx) in todo.iter().enumerate() {
                    let sub: Vec<Vec3> = idx.iter().map(|&i| pts[i]).collect();
                    *part_evals.borrow_mut() += sub.len();
                    for (&i, v) in idx.iter().zip(dense(&sub, Some(part))) {
                        out[i * k + part] = v;
                    }
                }
                out
            }
        };
        *decode_time.borrow_mut() += t.elapsed();
        out
    };
    // Intersected with the ball of radius `clip_radius`: every training shape lies in the unit
    // sphere and no sample supervises the space outside it, where a learned SDF is arbitrary.
    // At `mesh.dilation` cells outside, the vertices then moved back (as a closed part's).
    let tau = cfg.dilation * cfg.fine_cell();
    let object_sdf = |pts: &[Vec3]| -> Vec<f32> {
        eval(pts)
            .chunks_exact(k)
            .zip(pts)
            .map(|(r, p)| r.iter().copied().fold(f32::INFINITY, f32::min).max(p.length() - cfg.clip_radius) - tau)
            .collect()
    };
    let b = Vec3::splat(cfg.bound);
    let (mut mesh, iso) = extract_isosurface_adaptive_with(cfg.extractor, &object_sdf, -b, b, cfg.coarse, cfg.levels)
        .map_err(|e| ModelError::Invalid(format!("meshing: {e}")))?;
    if tau > 0.0 {
        let normals = mesh.vertex_normals();
        for (v, n) in mesh.vertices.iter_mut().zip(normals) {
            *v -= n * tau;
        }
    }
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
        part_evaluations: part_evals.into_inner(),
        fine_nodes: iso.fine_dims[0],
        dilation_cells: Vec::new(),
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

    /// The object meshed once and split by part, with surface nets (the meshing before closed
    /// parts).
    fn split_config() -> MeshConfig {
        MeshConfig::default()
    }

    #[test]
    fn an_analytic_sphere_meshes_closed_close_to_the_true_sphere_and_splits_by_part() {
        let scale = 0.5;
        let m = mesh_parts(&SplitSphere, &split_config(), scale).unwrap();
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

    #[test]
    fn skipping_parts_that_cannot_be_nearest_leaves_the_mesh_unchanged() {
        let dense = MeshConfig { lipschitz: 0.0, ..split_config() };
        let a = mesh_parts(&SplitSphere, &dense, 1.0).unwrap();
        let b = mesh_parts(&SplitSphere, &split_config(), 1.0).unwrap();
        assert_eq!(a.object.vertices, b.object.vertices);
        assert_eq!(a.object.faces, b.object.faces);
        assert_eq!(a.vertex_labels, b.vertex_labels);
        assert_eq!(a.stats.part_evaluations, 2 * a.stats.evaluated, "dense decoding: every part at every point");
        assert!(
            b.stats.part_evaluations * 10 < a.stats.part_evaluations * 8,
            "culling decodes {} part values against {} dense",
            b.stats.part_evaluations,
            a.stats.part_evaluations
        );
    }

    #[test]
    fn closed_parts_are_watertight_single_bodies_and_the_object_is_their_outside() {
        use kinediff_geom::mesh_topology::Topology;
        let scale = 0.5;
        let m = mesh_parts(&SplitSphere, &MeshConfig::closed(), scale).unwrap();
        for (k, part) in m.parts.iter().enumerate() {
            let t = Topology::of(part);
            assert!(t.is_watertight() && t.bodies == 1, "part {k}: {t:?}");
            assert!(part.signed_volume() > 0.0, "part {k} must wind outward");
        }
        // The object keeps each part's faces outside the other part: the sphere's two halves,
        // not the caps inside it.
        let inner = m.object.vertices.iter().filter(|v| v.length() < 0.6 * scale - 0.02).count();
        assert!(inner * 100 < m.object.vertices.len(), "{inner} of {} object vertices lie inside", m.object.vertices.len());
        let area = m.object.area();
        let want = 4.0 * std::f32::consts::PI * (0.6 * scale).powi(2);
        assert!((area - want).abs() < 0.03 * want, "object area {area} against the sphere's {want}");
        assert_eq!(m.stats.dilation_cells, [0.0, 0.0]);
    }

    #[test]
    fn a_parts_decoded_lattice_reads_back_its_field() {
        let cfg = MeshConfig::closed();
        let cell = cfg.fine_cell();
        let part = mesh_closed_part(&SplitSphere, &cfg, 1, cell).unwrap();
        let truth = |p: Vec3| SplitSphere.part_sdf(&[p]).unwrap()[1];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        use rand::Rng;
        for _ in 0..2000 {
            let p = Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let v = part.lattice.at(p).expect("inside the lattice");
            let t = truth(p).max(p.length() - cfg.clip_radius);
            // Near the part's surface the fine cells were decoded: their trilinear value is within a
            // tenth of a cell; far off only coarse cells were, which keep the sign.
            if t.abs() < cell {
                assert!((v - t).abs() < 0.1 * cell, "at {p}: {v} against {t}");
            } else {
                assert_eq!(v > 0.0, t > 0.0, "at {p}: {v} against {t}");
            }
        }
        assert_eq!(part.lattice.at(Vec3::splat(1.2)), None, "outside the lattice");
    }

    #[test]
    fn a_dilated_sphere_comes_back_to_its_own_radius_closed_or_split() {
        let cell = 2.0 * 1.05 / 128.0;
        for base in [MeshConfig::closed(), split_config()] {
            let mean_radius = |m: &PartMeshes| {
                m.object.vertices.iter().map(|v| v.length()).sum::<f32>() / m.object.vertices.len() as f32
            };
            let plain = mesh_parts(&SplitSphere, &base, 1.0).unwrap();
            let dilated = mesh_parts(&SplitSphere, &MeshConfig { dilation: 1.0, ..base.clone() }, 1.0).unwrap();
            let (r0, r1) = (mean_radius(&plain), mean_radius(&dilated));
            assert!((r0 - 0.6).abs() < 0.05 * cell, "undilated radius {r0}");
            // Meshed a cell outside and moved back: within a tenth of a cell of the sphere.
            assert!((r1 - 0.6).abs() < 0.1 * cell, "dilated radius {r1} (cell {cell}, closed {})", base.closed_parts);
            if base.closed_parts {
                assert_eq!(dilated.stats.dilation_cells, [1.0, 1.0]);
            }
        }
        let bad = MeshConfig { dilation: 5.0, ..MeshConfig::closed() };
        assert!(mesh_parts(&SplitSphere, &bad, 1.0).unwrap_err().to_string().contains("mesh.dilation"));
    }

    /// A sphere of radius 0.6 whose field rises at half the slope of a distance, as a learned SDF
    /// often does: its level `tau` lies `2 tau` out.
    struct HalfSlopeSphere;

    impl PartField for HalfSlopeSphere {
        fn n_parts(&self) -> usize {
            1
        }
        fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
            Ok(points.iter().map(|p| 0.5 * (p.length() - 0.6)).collect())
        }
    }

    #[test]
    fn a_closed_part_dilated_on_a_field_of_half_slope_comes_back_by_the_slope_not_by_tau() {
        let cell = 2.0 * 1.05 / 128.0;
        let m = mesh_parts(&HalfSlopeSphere, &MeshConfig { dilation: 1.0, ..MeshConfig::closed() }, 1.0).unwrap();
        let r = m.parts[0].vertices.iter().map(|v| v.length()).sum::<f32>() / m.parts[0].vertices.len() as f32;
        // Back by tau alone it would sit a whole cell out.
        assert!((r - 0.6).abs() < 0.1 * cell, "radius {r} (cell {cell})");
    }

    /// A plate 0.4 fine cells thick, between lattice nodes: at its own level it falls apart, so
    /// the mesher takes it dilated.
    struct ThinPlate;

    impl PartField for ThinPlate {
        fn n_parts(&self) -> usize {
            1
        }
        fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
            let cell = 2.0 * 1.05 / 128.0;
            Ok(points.iter().map(|p| (p.y - 0.3 * cell).abs().max(p.x.abs().max(p.z.abs()) - 0.4) - 0.2 * cell).collect())
        }
    }

    #[test]
    fn a_plate_thinner_than_a_cell_is_kept_in_one_watertight_body() {
        use kinediff_geom::mesh_topology::Topology;
        let m = mesh_parts(&ThinPlate, &MeshConfig::closed(), 1.0).unwrap();
        let t = Topology::of(&m.parts[0]);
        assert!(t.is_watertight() && t.bodies == 1, "{t:?}");
        // Both faces of a 0.8 x 0.8 plate.
        let area = m.parts[0].area();
        assert!((area - 1.28).abs() < 0.15, "plate area {area}");
        assert!(m.stats.dilation_cells[0] > 0.0, "the plate should have needed a dilation");
        // Pulled back from the dilated level: the faces lie within the plate's half-thickness
        // (0.2 cell) of its mid-plane plus a fraction of a cell, not a whole dilation away.
        let cell = 2.0 * 1.05 / 128.0;
        let inner: Vec<f32> = m.parts[0].vertices.iter().filter(|v| v.x.abs() < 0.3 && v.z.abs() < 0.3).map(|v| (v.y - 0.3 * cell).abs()).collect();
        let mean = inner.iter().sum::<f32>() / inner.len().max(1) as f32;
        assert!(!inner.is_empty() && mean < 0.45 * cell, "mean distance from the mid-plane {mean} (cell {cell})");
    }

    /// Two balls in one part, `gap` apart (surface to surface, along x): no dilation joins them.
    struct TwoBalls {
        gap: f32,
    }

    impl PartField for TwoBalls {
        fn n_parts(&self) -> usize {
            1
        }
        fn part_sdf(&self, points: &[Vec3]) -> Result<Vec<f32>> {
            let (a, b) = (Vec3::new(-0.3, 0.0, 0.0), Vec3::new(-0.1 + self.gap + 0.15, 0.0, 0.0));
            Ok(points.iter().map(|p| ((*p - a).length() - 0.2).min((*p - b).length() - 0.15)).collect())
        }
    }

    #[test]
    fn a_part_in_pieces_no_dilation_joins_keeps_every_sizeable_near_piece_undilated() {
        use kinediff_geom::mesh_topology::Topology;
        let m = mesh_parts(&TwoBalls { gap: 0.06 }, &MeshConfig::closed(), 1.0).unwrap();
        let t = Topology::of(&m.parts[0]);
        assert!(t.is_watertight() && t.bodies == 2, "{t:?}");
        assert_eq!(m.stats.dilation_cells, [0.0]);
        let want = 4.0 * std::f32::consts::PI * (0.2f32.powi(2) + 0.15f32.powi(2));
        assert!((m.parts[0].area() - want).abs() < 0.03 * want, "area {} against {want}", m.parts[0].area());
        // Pieces below min_component of the largest are still dropped.
        let cfg = MeshConfig { min_component: 0.9, ..MeshConfig::closed() };
        assert_eq!(Topology::of(&mesh_parts(&TwoBalls { gap: 0.06 }, &cfg, 1.0).unwrap().parts[0]).bodies, 1);
    }

    #[test]
    fn a_sizeable_piece_far_from_its_part_is_dropped() {
        use kinediff_geom::mesh_topology::Topology;
        let m = mesh_parts(&TwoBalls { gap: 0.4 }, &MeshConfig::closed(), 1.0).unwrap();
        let t = Topology::of(&m.parts[0]);
        assert!(t.is_watertight() && t.bodies == 1, "{t:?}");
        // The larger ball stays.
        let want = 4.0 * std::f32::consts::PI * 0.2f32.powi(2);
        assert!((m.parts[0].area() - want).abs() < 0.03 * want, "area {} against {want}", m.parts[0].area());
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
