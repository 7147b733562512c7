//! Iso-surfacing of sampled signed distance fields with naive surface nets (fast-surface-nets),
//! densely on a grid or coarse-to-fine in a narrow band (docs/design.md "Meshing": thin parts need
//! a fine lattice, which a dense decode cannot afford; the default `[mesh]`, 32 coarse cells a side
//! refined twice, meshes on 129 nodes a side, an effective 129^3).
//!
//! Both paths run surface nets chunk by chunk over a lattice padded with positive values, so that
//! a surface touching the border still closes, and weld the chunks by global cube index. The
//! resulting mesh is closed wherever the field has a clean zero set, faces wind outward, and
//! positions are in world coordinates (`origin + spacing * node index`).

use crate::error::GeomError;
use crate::marching_tetrahedra::TetMesher;
use crate::mesh::TriMesh;
use fast_surface_nets::ndshape::RuntimeShape;
use fast_surface_nets::{SurfaceNetsBuffer, surface_nets};
use glam::Vec3;
use rustc_hash::{FxHashMap, FxHashSet};

/// A signed distance field sampled on a regular grid (negative inside).
#[derive(Clone, Debug, PartialEq)]
pub struct SdfGrid {
    /// World position of node (0, 0, 0).
    pub origin: Vec3,
    /// Distance between neighbouring nodes (metres, or whatever unit the field uses).
    pub spacing: f32,
    /// Number of nodes along x, y and z.
    pub dims: [u32; 3],
    /// Node values, x fastest: index `x + dims[0] * (y + dims[1] * z)`.
    pub values: Vec<f32>,
}

impl SdfGrid {
    /// A grid from its parts, checked (see [`SdfGrid::validate`]).
    pub fn new(origin: Vec3, spacing: f32, dims: [u32; 3], values: Vec<f32>) -> Result<Self, GeomError> {
        let g = Self { origin, spacing, dims, values };
        g.validate()?;
        Ok(g)
    }

    /// A grid sampled from a function of the world position.
    pub fn from_fn(origin: Vec3, spacing: f32, dims: [u32; 3], f: impl Fn(Vec3) -> f32) -> Result<Self, GeomError> {
        let n = node_count(dims)?;
        let mut values = Vec::with_capacity(n);
        for z in 0..dims[2] {
            for y in 0..dims[1] {
                for x in 0..dims[0] {
                    values.push(f(origin + spacing * Vec3::new(x as f32, y as f32, z as f32)));
                }
            }
        }
        Self::new(origin, spacing, dims, values)
    }

    /// World position of node `(x, y, z)`.
    pub fn node_position(&self, x: u32, y: u32, z: u32) -> Vec3 {
        self.origin + self.spacing * Vec3::new(x as f32, y as f32, z as f32)
    }

    /// Flat index of node `(x, y, z)`.
    pub fn index(&self, x: u32, y: u32, z: u32) -> usize {
        x as usize + self.dims[0] as usize * (y as usize + self.dims[1] as usize * z as usize)
    }

    /// Checks dimensions, spacing, origin and that every value is finite.
    pub fn validate(&self) -> Result<(), GeomError> {
        let n = node_count(self.dims)?;
        if self.values.len() != n {
            return Err(GeomError::Invalid(format!(
                "SdfGrid.values has {} entries, dims {:?} need {n}",
                self.values.len(),
                self.dims
            )));
        }
        if !(self.spacing > 0.0 && self.spacing.is_finite()) {
            return Err(GeomError::Invalid(format!("SdfGrid.spacing must be positive, got {}", self.spacing)));
        }
        if !self.origin.is_finite() {
            return Err(GeomError::Invalid("SdfGrid.origin is not finite".into()));
        }
        if let Some(i) = self.values.iter().position(|v| !v.is_finite()) {
            return Err(GeomError::Invalid(format!("SdfGrid.values[{i}] is not finite ({})", self.values[i])));
        }
        Ok(())
    }
}

fn node_count(dims: [u32; 3]) -> Result<usize, GeomError> {
    if dims.contains(&0) {
        return Err(GeomError::Invalid(format!("SdfGrid.dims must be positive, got {dims:?}")));
    }
    if dims.iter().any(|&d| d >= MAX_NODES_PER_AXIS) {
        return Err(GeomError::Invalid(format!("SdfGrid.dims {dims:?} exceed {MAX_NODES_PER_AXIS} nodes per axis")));
    }
    let n = dims.iter().map(|&d| d as u64).product::<u64>();
    if n > MAX_TOTAL_NODES {
        return Err(GeomError::Invalid(format!("SdfGrid.dims {dims:?} make {n} nodes, more than {MAX_TOTAL_NODES}")));
    }
    Ok(n as usize)
}

/// What the coarse-to-fine extraction cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsoStats {
    /// Number of points given to the evaluator.
    pub evaluated: usize,
    /// Nodes per axis of the fine lattice the surface was extracted on.
    pub fine_dims: [u32; 3],
    /// Distance between neighbouring fine nodes: fine node `n` is evaluated at
    /// `bounds_min + fine_spacing * n`.
    pub fine_spacing: f32,
}

/// Meshes the zero level set of a dense grid by surface nets.
pub fn extract_isosurface(grid: &SdfGrid) -> Result<TriMesh, GeomError> {
    extract_isosurface_with(Extractor::SurfaceNets, grid)
}

/// Meshes the zero level set of a dense grid with `extractor`.
pub fn extract_isosurface_with(extractor: Extractor, grid: &SdfGrid) -> Result<TriMesh, GeomError> {
    grid.validate()?;
    let k = grid.dims.map(chunks_along);
    let mut chunks = Vec::new();
    for z in 0..k[2] {
        for y in 0..k[1] {
            for x in 0..k[0] {
                chunks.push([x, y, z]);
            }
        }
    }
    let d = grid.dims.map(|v| v as i64);
    Ok(extract_chunks(extractor, grid.origin, grid.spacing, &chunks, &mut |chunk, arr| {
        for_each_chunk_node(chunk, d, |li, n| arr[li] = grid.values[(n[0] + d[0] * (n[1] + d[1] * n[2])) as usize]);
    }))
}

/// Meshes the zero level set of a batched field evaluator `f` (one value per point, negative
/// inside) within `[bounds_min, bounds_max]`, coarse to fine.
///
/// The box is split into cubic cells of edge `longest extent / coarse` (the grid may overhang
/// `bounds_max` on the shorter axes). Each of `levels` rounds halves the cells that lie in the
/// narrow band (corners of both signs, or a part of the cell that no corner's `|f|` rules out, see
/// [`in_band`]) and evaluates only their new nodes. Every other node of the final lattice takes the
/// trilinear interpolation of the finest cell around it whose corners were evaluated: that cell
/// was left unrefined, so for a distance field all its corners share a sign and the balls of
/// radius `|f|` around them cover it, so the surface misses the cell. For a distance field the mesh
/// is then identical to dense extraction on the fine lattice, at a fraction of the evaluations
/// (see [`IsoStats`]).
pub fn extract_isosurface_adaptive(
    f: &dyn Fn(&[Vec3]) -> Vec<f32>,
    bounds_min: Vec3,
    bounds_max: Vec3,
    coarse: u32,
    levels: u32,
) -> Result<(TriMesh, IsoStats), GeomError> {
    extract_isosurface_adaptive_with(Extractor::SurfaceNets, f, bounds_min, bounds_max, coarse, levels)
}

/// [`extract_isosurface_adaptive`] with `extractor`.
pub fn extract_isosurface_adaptive_with(
    extractor: Extractor,
    f: &dyn Fn(&[Vec3]) -> Vec<f32>,
    bounds_min: Vec3,
    bounds_max: Vec3,
    coarse: u32,
    levels: u32,
) -> Result<(TriMesh, IsoStats), GeomError> {
    let extent = bounds_max - bounds_min;
    if !bounds_min.is_finite() || !bounds_max.is_finite() || extent.min_element() <= 0.0 {
        return Err(GeomError::Invalid(format!(
            "iso-surface bounds {bounds_min} .. {bounds_max} are empty or not finite"
        )));
    }
    if coarse == 0 || coarse > 1024 || levels > 16 {
        return Err(GeomError::Invalid(format!(
            "iso-surface: coarse = {coarse} must be in 1..=1024 and levels = {levels} <= 16"
        )));
    }
    let h0 = extent.max_element() / coarse as f32;
    // The small tolerance keeps an axis exactly k cells long from rounding up to k + 1.
    let cells0: [u32; 3] = (extent / h0).to_array().map(|e| ((e - 1e-4).ceil() as u32).max(1));
    let factor = 1u32 << levels;
    let fine_cells = cells0.map(|c| c as u64 * factor as u64);
    if fine_cells.iter().any(|&c| c + 1 >= MAX_NODES_PER_AXIS as u64) {
        return Err(GeomError::Invalid(format!(
            "iso-surface: {coarse} coarse cells refined {levels} times exceed {MAX_NODES_PER_AXIS} nodes per axis"
        )));
    }
    let fine_cells = fine_cells.map(|c| c as u32);
    let fine_dims = fine_cells.map(|c| c + 1);
    let hf = h0 / factor as f32;

    let mut lattice = SparseLattice { values: FxHashMap::default(), evaluated: 0, bounds_min, hf };

    // Level 0: the dense coarse grid, kept as an array for the background interpolation.
    let coarse_dims = cells0.map(|c| c + 1);
    let mut nodes = Vec::with_capacity(node_count(coarse_dims)?);
    for z in 0..coarse_dims[2] {
        for y in 0..coarse_dims[1] {
            for x in 0..coarse_dims[0] {
                nodes.push([x * factor, y * factor, z * factor]);
            }
        }
    }
    lattice.evaluate(f, &nodes)?;
    let coarse_values: Vec<f32> = nodes.iter().map(|n| lattice.values[&key(*n)]).collect();

    let mut active: Vec<[u32; 3]> = Vec::new();
    for z in 0..cells0[2] {
        for y in 0..cells0[1] {
            for x in 0..cells0[0] {
                let c = [x, y, z];
                if in_band(&lattice.corners(c, factor), h0) {
                    active.push(c);
                }
            }
        }
    }
    // known[l - 1]: the level-l cells whose corners were evaluated (children of active cells).
    let mut known: Vec<Vec<[u32; 3]>> = Vec::with_capacity(levels as usize);
    for l in 0..levels {
        let step = factor >> l;
        let half = step / 2;
        let mut new_nodes = Vec::new();
        let mut pending = FxHashSet::default();
        for c in &active {
            for dz in 0..3 {
                for dy in 0..3 {
                    for dx in 0..3 {
                        let n = [c[0] * step + dx * half, c[1] * step + dy * half, c[2] * step + dz * half];
                        if !lattice.values.contains_key(&key(n)) && pending.insert(key(n)) {
                            new_nodes.push(n);
                        }
                    }
                }
            }
        }
        lattice.evaluate(f, &new_nodes)?;
        let children: Vec<[u32; 3]> = active
            .iter()
            .flat_map(|c| (0..8u32).map(move |o| [c[0] * 2 + (o & 1), c[1] * 2 + ((o >> 1) & 1), c[2] * 2 + (o >> 2)]))
            .collect();
        let side = h0 / (1u32 << (l + 1)) as f32;
        active = children.iter().copied().filter(|c| in_band(&lattice.corners(*c, half), side)).collect();
        known.push(children);
    }

    // Bucket the refined cells by the chunks they touch; chunks touched by none lie wholly in
    // unrefined coarse cells, which share one sign, so they hold no surface.
    let mut buckets: FxHashMap<[u32; 3], Vec<(u32, [u32; 3])>> = FxHashMap::default();
    let n_chunks = fine_dims.map(chunks_along);
    for (li, cells) in known.iter().enumerate() {
        let level = li as u32 + 1;
        let step = (factor >> level) as i64;
        for c in cells {
            let range = |a: usize| {
                let lo = c[a] as i64 * step;
                let hi = lo + step;
                // Chunk k covers fine nodes [k C - 1, k C + C].
                let kmin = ((lo + CHUNK - 1).div_euclid(CHUNK) - 1).max(0);
                let kmax = ((hi + 1).div_euclid(CHUNK)).min(n_chunks[a] as i64 - 1);
                kmin..=kmax
            };
            for kz in range(2) {
                for ky in range(1) {
                    for kx in range(0) {
                        buckets.entry([kx as u32, ky as u32, kz as u32]).or_default().push((level, *c));
                    }
                }
            }
        }
    }
    let mut chunks: Vec<[u32; 3]> = buckets.keys().copied().collect();
    chunks.sort_unstable_by_key(|c| (c[2], c[1], c[0]));
    // With no refinement at all (levels = 0) every chunk is filled from the coarse grid.
    if levels == 0 {
        chunks.clear();
        for z in 0..n_chunks[2] {
            for y in 0..n_chunks[1] {
                for x in 0..n_chunks[0] {
                    chunks.push([x, y, z]);
                }
            }
        }
    }

    let d = fine_dims.map(|v| v as i64);
    let cd = coarse_dims.map(|v| v as usize);
    let fac = factor as i64;
    let mesh = extract_chunks(extractor, bounds_min, hf, &chunks, &mut |chunk, arr| {
        // Background: trilinear interpolation of the coarse grid.
        for_each_chunk_node(chunk, d, |li, n| {
            let c = [0, 1, 2].map(|a| (n[a] / fac).min(cells0[a] as i64 - 1).max(0));
            let t = [0, 1, 2].map(|a| (n[a] - c[a] * fac) as f32 / fac as f32);
            let at = |o: usize| {
                let (x, y, z) = (c[0] as usize + (o & 1), c[1] as usize + ((o >> 1) & 1), c[2] as usize + (o >> 2));
                coarse_values[x + cd[0] * (y + cd[1] * z)]
            };
            arr[li] = trilinear(&[at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7)], t);
        });
        // Then every refined cell over it, coarse levels first so that finer cells win.
        if let Some(cells) = buckets.get_mut(&chunk) {
            cells.sort_unstable_by_key(|(l, _)| *l);
            for (l, c) in cells.iter() {
                let step = factor >> l;
                let corners = lattice.corners(*c, step);
                let base = [0, 1, 2].map(|a| c[a] as i64 * step as i64);
                let org = [0, 1, 2].map(|a| chunk[a] as i64 * CHUNK - 1);
                let lo = [0, 1, 2].map(|a| base[a].max(org[a]));
                let hi = [0, 1, 2].map(|a| (base[a] + step as i64).min(org[a] + CHUNK_NODES - 1));
                for z in lo[2]..=hi[2] {
                    for y in lo[1]..=hi[1] {
                        for x in lo[0]..=hi[0] {
                            let t = [
                                (x - base[0]) as f32 / step as f32,
                                (y - base[1]) as f32 / step as f32,
                                (z - base[2]) as f32 / step as f32,
                            ];
                            let li =
                                ((x - org[0]) + CHUNK_NODES * ((y - org[1]) + CHUNK_NODES * (z - org[2]))) as usize;
                            arr[li] = trilinear(&corners, t);
                        }
                    }
                }
            }
        }
    });
    Ok((mesh, IsoStats { evaluated: lattice.evaluated, fine_dims, fine_spacing: hf }))
}

/// Evaluated nodes of the fine lattice, keyed by their packed fine index.
struct SparseLattice {
    values: FxHashMap<u64, f32>,
    evaluated: usize,
    bounds_min: Vec3,
    hf: f32,
}

impl SparseLattice {
    fn evaluate(&mut self, f: &dyn Fn(&[Vec3]) -> Vec<f32>, nodes: &[[u32; 3]]) -> Result<(), GeomError> {
        if nodes.is_empty() {
            return Ok(());
        }
        let pts: Vec<Vec3> = nodes
            .iter()
            .map(|n| self.bounds_min + self.hf * Vec3::new(n[0] as f32, n[1] as f32, n[2] as f32))
            .collect();
        let vals = f(&pts);
        if vals.len() != pts.len() {
            return Err(GeomError::Invalid(format!(
                "iso-surface: the field evaluator returned {} values for {} points",
                vals.len(),
                pts.len()
            )));
        }
        if let Some(i) = vals.iter().position(|v| !v.is_finite()) {
            return Err(GeomError::Invalid(format!("iso-surface: the field is {} at {}", vals[i], pts[i])));
        }
        for (n, v) in nodes.iter().zip(vals) {
            self.values.insert(key(*n), v);
        }
        self.evaluated += pts.len();
        Ok(())
    }

    /// The 8 corner values (bit 0 = +x, bit 1 = +y, bit 2 = +z) of the cell `c` of edge `step`
    /// fine cells; all of them are evaluated by construction.
    fn corners(&self, c: [u32; 3], step: u32) -> [f32; 8] {
        std::array::from_fn(|o| {
            let o = o as u32;
            let n = [(c[0] + (o & 1)) * step, (c[1] + ((o >> 1) & 1)) * step, (c[2] + (o >> 2)) * step];
            self.values.get(&key(n)).copied().unwrap_or(f32::MAX)
        })
    }
}

/// Whether the surface may cross a cell of edge `side` with corner values `v` (bit 0 = +x, bit 1
/// = +y, bit 2 = +z): corners of both signs, or a point of the cell that no corner rules out.
/// For a field that is 1-Lipschitz (a distance field, or a bound below one) a corner of value
/// `v_i` rules out the ball of radius `|v_i|` around it; the cell is checked an eighth at a time,
/// each octant ruled out when one corner's ball holds the octant's farthest point from it. Against
/// requiring one corner a diagonal away, this keeps the exactness and refines a band less than half
/// as thick beside a flat wall (an axis-aligned wall's cells are skipped from 0.23 of a cell off,
/// not 0.73).
fn in_band(v: &[f32; 8], side: f32) -> bool {
    let neg = v.iter().any(|&x| x < 0.0);
    let pos = v.iter().any(|&x| x >= 0.0);
    if neg && pos {
        return true;
    }
    // FARTHEST[k]: from a corner, the farthest point of an octant whose position differs from the
    // corner's along k axes, in cell edges: sqrt(3/4 + 3k/4).
    const FARTHEST: [f32; 4] = [0.866_025_4, 1.224_744_9, 1.5, 1.732_050_8];
    (0..8u32).any(|octant| {
        (0..8u32).all(|corner| v[corner as usize].abs() <= FARTHEST[(octant ^ corner).count_ones() as usize] * side)
    })
}

/// The trilinear value at `t` (each in [0, 1], x fastest) of a cell with corner values `v` (bit 0
/// = +x, bit 1 = +y, bit 2 = +z): what the extraction fills a cell's unevaluated nodes with.
pub fn trilinear(v: &[f32; 8], [tx, ty, tz]: [f32; 3]) -> f32 {
    let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
    let x00 = lerp(v[0], v[1], tx);
    let x10 = lerp(v[2], v[3], tx);
    let x01 = lerp(v[4], v[5], tx);
    let x11 = lerp(v[6], v[7], tx);
    lerp(lerp(x00, x10, ty), lerp(x01, x11, ty), tz)
}

fn key(n: [u32; 3]) -> u64 {
    n[0] as u64 | (n[1] as u64) << 21 | (n[2] as u64) << 42
}

/// Node indices are packed into 21 bits per axis.
const MAX_NODES_PER_AXIS: u32 = 1 << 20;
/// Largest dense grid (16 GiB of f32) accepted, so that absurd dimensions fail cleanly instead
/// of aborting on allocation.
const MAX_TOTAL_NODES: u64 = 1 << 32;
/// Cubes owned by one chunk along each axis.
const CHUNK: i64 = 32;
/// Nodes of one chunk array along each axis: its cubes plus one layer of overlap on each side.
const CHUNK_NODES: i64 = CHUNK + 2;
/// [`extract_chunks`] by marching tetrahedra.
fn tet_chunks(origin: Vec3, spacing: f32, chunks: &[[u32; 3]], fill: &mut dyn FnMut([u32; 3], &mut [f32])) -> TriMesh {
    let s = CHUNK_NODES as usize;
    let mut arr = vec![0.0f32; s * s * s];
    // Padded node g is lattice node g - 1: the mesher works in lattice units from `origin`.
    let mut mesher = TetMesher::new(origin - Vec3::splat(spacing), spacing);
    let pack = |n: [i64; 3]| key(n.map(|v| v as u32));
    for &chunk in chunks {
        arr.fill(PAD * spacing);
        fill(chunk, &mut arr);
        if !arr.iter().any(|&v| v < 0.0) || arr.iter().all(|&v| v < 0.0) {
            continue;
        }
        let base = chunk.map(|k| k as i64 * CHUNK);
        mesher.add_chunk(&arr, CHUNK_NODES, CHUNK, base, &pack);
    }
    mesher.mesh
}

/// Value of the padding nodes around the lattice, in units of the spacing (positive = outside).
const PAD: f32 = 1.0;
/// Whether to reverse fast-surface-nets' winding: for a negative-inside field it already winds
/// counter-clockwise seen from outside (the sphere tests check the signed volume), so no.
const FLIP_WINDING: bool = false;

/// Number of chunks along an axis with `nodes` lattice nodes. In padded coordinates (`g = n + 1`)
/// there are `nodes + 3` nodes (one layer of padding below, two above: surface nets does not emit
/// the faces of a chunk's last cube layer), and chunk `k` owns the edges starting at `g` in
/// `[kC, kC + C)` along their axis.
fn chunks_along(nodes: u32) -> u32 {
    (nodes as i64 + 2).div_euclid(CHUNK) as u32 + 1
}

/// Calls `f(local index, lattice node)` for every node of `chunk` that lies inside the lattice of
/// `dims` nodes; the others stay padding.
fn for_each_chunk_node(chunk: [u32; 3], dims: [i64; 3], mut f: impl FnMut(usize, [i64; 3])) {
    let org = chunk.map(|k| k as i64 * CHUNK - 1);
    let lo = [0, 1, 2].map(|a| (-org[a]).max(0));
    let hi = [0, 1, 2].map(|a| (dims[a] - org[a]).min(CHUNK_NODES));
    for z in lo[2]..hi[2] {
        for y in lo[1]..hi[1] {
            for x in lo[0]..hi[0] {
                let li = (x + CHUNK_NODES * (y + CHUNK_NODES * z)) as usize;
                f(li, [org[0] + x, org[1] + y, org[2] + z]);
            }
        }
    }
}

/// How a lattice's zero level set becomes triangles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Extractor {
    /// Naive surface nets (one vertex per cube): smooth and light, but a wall thinner than a
    /// cube shares its vertices between both sides, which leaves non-manifold edges.
    SurfaceNets,
    /// Marching tetrahedra ([`crate::marching_tetrahedra`]): watertight and manifold, about
    /// twice the triangles.
    #[default]
    MarchingTetrahedra,
}

/// Runs the extractor on every listed chunk (each filled by `fill`, over a background of
/// padding) and welds the pieces into one mesh in world coordinates.
fn extract_chunks(
    extractor: Extractor,
    origin: Vec3,
    spacing: f32,
    chunks: &[[u32; 3]],
    fill: &mut dyn FnMut([u32; 3], &mut [f32]),
) -> TriMesh {
    if extractor == Extractor::MarchingTetrahedra {
        return tet_chunks(origin, spacing, chunks, fill);
    }
    let s = CHUNK_NODES as u32;
    let shape = RuntimeShape::<u32, 3>::new([s, s, s]);
    let mut arr = vec![0.0f32; (s * s * s) as usize];
    let mut buf = SurfaceNetsBuffer::default();
    let mut mesh = TriMesh::default();
    // Global cube (padded coordinates) -> vertex of the output: chunks overlap by one cube layer
    // and must share the vertices of those cubes.
    let mut cube_to_vertex: FxHashMap<u64, u32> = FxHashMap::default();
    let mut local_to_global: Vec<u32> = Vec::new();
    for &chunk in chunks {
        arr.fill(PAD * spacing);
        fill(chunk, &mut arr);
        let neg = arr.iter().any(|&v| v < 0.0);
        if !neg || arr.iter().all(|&v| v < 0.0) {
            continue;
        }
        surface_nets(&arr, &shape, [0; 3], [s - 1; 3], &mut buf);
        let g0 = chunk.map(|k| k * CHUNK as u32);
        local_to_global.clear();
        local_to_global.resize(buf.positions.len(), u32::MAX);
        let mut global = |i: u32, mesh: &mut TriMesh| -> u32 {
            let slot = &mut local_to_global[i as usize];
            if *slot == u32::MAX {
                let p = buf.surface_points[i as usize];
                let cube = key([g0[0] + p[0], g0[1] + p[1], g0[2] + p[2]]);
                *slot = *cube_to_vertex.entry(cube).or_insert_with(|| {
                    let q = buf.positions[i as usize];
                    // Local node l is padded node g0 + l, i.e. lattice node g0 + l - 1.
                    let lattice =
                        Vec3::new(q[0] + g0[0] as f32 - 1.0, q[1] + g0[1] as f32 - 1.0, q[2] + g0[2] as f32 - 1.0);
                    mesh.vertices.push(origin + spacing * lattice);
                    mesh.vertices.len() as u32 - 1
                });
            }
            *slot
        };
        for t in buf.indices.chunks_exact(3) {
            let (a, b, c) = (global(t[0], &mut mesh), global(t[1], &mut mesh), global(t[2], &mut mesh));
            mesh.faces.push(if FLIP_WINDING { [a, c, b] } else { [a, b, c] });
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh_sdf::MeshSdf;
    use crate::sampling::fixtures::{icosphere, is_closed};
    use crate::sampling::sample_surface;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn sphere(c: Vec3, r: f32) -> impl Fn(Vec3) -> f32 {
        move |p| p.distance(c) - r
    }

    /// Chamfer (both conventions) between the mesh and the analytic sphere, with exact nearest
    /// distances both ways on 3000 samples of each surface.
    fn chamfer_to_sphere(mesh: &TriMesh, c: Vec3, r: f32) -> (f64, f64) {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let on_mesh: Vec<f64> = sample_surface(mesh, 3000, &mut rng)
            .unwrap()
            .into_iter()
            .map(|(p, _)| (p.distance(c) - r).abs() as f64)
            .collect();
        let sdf = MeshSdf::new(mesh).unwrap();
        let sphere = icosphere(c, r, 4);
        let on_sphere: Vec<f64> = sample_surface(&sphere, 3000, &mut rng)
            .unwrap()
            .into_iter()
            // Project the facet sample onto the true sphere first.
            .map(|(p, _)| sdf.signed_distance(c + (p - c).normalize() * r).abs() as f64)
            .collect();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let sq = |v: &[f64]| v.iter().map(|x| x * x).collect::<Vec<_>>();
        (0.5 * (mean(&on_mesh) + mean(&on_sphere)), mean(&sq(&on_mesh)) + mean(&sq(&on_sphere)))
    }

    #[test]
    fn dense_sphere_is_closed_outward_and_accurate() {
        let (c, r) = (Vec3::new(0.05, -0.02, 0.1), 0.6);
        let h = 0.05;
        let grid = SdfGrid::from_fn(Vec3::splat(-1.0), h, [41, 41, 41], sphere(c, r)).unwrap();
        let mesh = extract_isosurface(&grid).unwrap();
        assert!(mesh.faces.len() > 1000);
        assert!(is_closed(&mesh), "every edge must be shared by two faces");
        let vol = mesh.signed_volume();
        let want = 4.0 / 3.0 * std::f32::consts::PI * r.powi(3);
        assert!(vol > 0.0, "faces must wind outward, volume {vol}");
        assert!((vol - want).abs() < 0.03 * want, "volume {vol} vs {want}");
        for v in &mesh.vertices {
            assert!((v.distance(c) - r).abs() < 0.2 * h, "vertex off the sphere by {}", v.distance(c) - r);
        }
        let (l1, l2) = chamfer_to_sphere(&mesh, c, r);
        assert!(l1 < 0.05 * h as f64 && l2 < 1e-5, "chamfer {l1} {l2}");
    }

    #[test]
    fn tetrahedra_mesh_a_sphere_watertight_outward_and_accurate() {
        use crate::mesh_topology::Topology;
        let (c, r) = (Vec3::new(0.05, -0.02, 0.1), 0.6);
        let h = 0.05;
        let grid = SdfGrid::from_fn(Vec3::splat(-1.0), h, [41, 41, 41], sphere(c, r)).unwrap();
        let mesh = extract_isosurface_with(Extractor::MarchingTetrahedra, &grid).unwrap();
        let t = Topology::of(&mesh);
        assert!(t.is_watertight() && t.bodies == 1, "{t:?}");
        let vol = mesh.signed_volume();
        let want = 4.0 / 3.0 * std::f32::consts::PI * r.powi(3);
        assert!((vol - want).abs() < 0.03 * want, "volume {vol} vs {want}");
        let (l1, l2) = chamfer_to_sphere(&mesh, c, r);
        assert!(l1 < 0.05 * h as f64 && l2 < 1e-5, "chamfer {l1} {l2}");
        // The adaptive path gives the same kind of surface.
        let f = |pts: &[Vec3]| pts.iter().map(|p| p.distance(c) - r).collect::<Vec<_>>();
        let (adaptive, _) =
            extract_isosurface_adaptive_with(Extractor::MarchingTetrahedra, &f, Vec3::splat(-1.0), Vec3::splat(1.0), 10, 2)
                .unwrap();
        assert!(Topology::of(&adaptive).is_watertight());
    }

    #[test]
    fn tetrahedra_keep_thin_walls_rods_and_touching_shapes_manifold() {
        use crate::mesh_topology::Topology;
        // Shapes one node thick (a wall, a rod) and two spheres touching at a point.
        let fields: [(&str, Box<dyn Fn(Vec3) -> f32>); 3] = [
            ("wall", Box::new(|p: Vec3| p.y.abs() - 0.008)),
            ("rod", Box::new(|p: Vec3| Vec3::new(p.x, 0.0, p.z).length() - 0.01)),
            (
                "spheres",
                Box::new(|p: Vec3| {
                    (p.distance(Vec3::new(-0.2, 0.0, 0.0)) - 0.2).min(p.distance(Vec3::new(0.2, 0.0, 0.0)) - 0.2)
                }),
            ),
        ];
        for (name, f) in fields {
            let grid = SdfGrid::from_fn(Vec3::splat(-0.5), 0.05, [21, 21, 21], f).unwrap();
            let t = Topology::of(&extract_isosurface_with(Extractor::MarchingTetrahedra, &grid).unwrap());
            assert!(t.faces > 0 && t.is_watertight(), "{name}: {t:?}");
        }
    }

    #[test]
    fn surface_cut_by_the_border_is_closed() {
        // A sphere sticking out of every face of the grid: the padding caps the cuts.
        let grid = SdfGrid::from_fn(Vec3::splat(-0.5), 0.05, [21, 21, 21], sphere(Vec3::ZERO, 0.6)).unwrap();
        let mesh = extract_isosurface(&grid).unwrap();
        assert!(is_closed(&mesh));
        assert!(mesh.signed_volume() > 0.0);
        // Spanning several chunks in a long grid still welds into one closed surface.
        // A capsule along x through 121 nodes, i.e. four chunks.
        let grid = SdfGrid::from_fn(Vec3::new(-3.0, -0.3, -0.3), 0.05, [121, 13, 13], |p| {
            p.distance(Vec3::X * p.x.clamp(-2.5, 2.5)) - 0.2
        })
        .unwrap();
        let mesh = extract_isosurface(&grid).unwrap();
        assert!(is_closed(&mesh) && mesh.signed_volume() > 0.0);
        let (lo, hi) = mesh.bounds().unwrap();
        assert!(lo.x < -2.6 && hi.x > 2.6, "capsule spans the chunks: {lo} {hi}");
    }

    #[test]
    fn grid_errors() {
        assert!(SdfGrid::new(Vec3::ZERO, 0.1, [2, 2, 2], vec![0.0; 7]).is_err());
        assert!(SdfGrid::new(Vec3::ZERO, 0.0, [2, 2, 2], vec![0.0; 8]).is_err());
        assert!(SdfGrid::new(Vec3::ZERO, 0.1, [2, 0, 2], vec![]).is_err());
        assert!(SdfGrid::from_fn(Vec3::ZERO, 0.1, [1 << 19; 3], |_| 0.0).is_err());
        let f1 = |p: &[Vec3]| vec![1.0; p.len()];
        assert!(extract_isosurface_adaptive(&f1, Vec3::ZERO, Vec3::ONE, 5000, 1).is_err());
        let mut v = vec![1.0; 8];
        v[3] = f32::NAN;
        assert!(SdfGrid::new(Vec3::ZERO, 0.1, [2, 2, 2], v).is_err());
        let bad = SdfGrid { origin: Vec3::ZERO, spacing: 0.1, dims: [2, 2, 2], values: vec![1.0; 3] };
        assert!(extract_isosurface(&bad).is_err());
        let f = |p: &[Vec3]| vec![0.0; p.len() + 1];
        assert!(extract_isosurface_adaptive(&f, Vec3::ZERO, Vec3::ONE, 4, 1).is_err());
        let f = |p: &[Vec3]| vec![0.5; p.len()];
        assert!(extract_isosurface_adaptive(&f, Vec3::ONE, Vec3::ZERO, 4, 1).is_err());
        assert!(extract_isosurface_adaptive(&f, Vec3::ZERO, Vec3::ONE, 0, 1).is_err());
        // A field with no zero crossing gives an empty mesh.
        let (m, _) = extract_isosurface_adaptive(&f, Vec3::ZERO, Vec3::ONE, 4, 2).unwrap();
        assert!(m.is_empty());
    }

    fn sorted_vertices(m: &TriMesh) -> Vec<[u32; 3]> {
        let mut v: Vec<[u32; 3]> = m.vertices.iter().map(|p| p.to_array().map(f32::to_bits)).collect();
        v.sort_unstable();
        v
    }

    /// The largest distance between the i-th vertices of two meshes, each sorted by position.
    fn vertex_gap(a: &TriMesh, b: &TriMesh) -> f32 {
        let to_vec = |p: &[u32; 3]| Vec3::from_array(p.map(f32::from_bits));
        sorted_vertices(a)
            .iter()
            .zip(&sorted_vertices(b))
            .map(|(p, q)| to_vec(p).distance(to_vec(q)))
            .fold(0.0f32, f32::max)
    }

    #[test]
    fn adaptive_matches_dense_with_far_fewer_evaluations() {
        let (c, r) = (Vec3::new(0.03, -0.05, 0.02), 0.55);
        let field = sphere(c, r);
        let batched = |pts: &[Vec3]| pts.iter().map(|p| field(*p)).collect::<Vec<f32>>();
        let (lo, hi) = (Vec3::splat(-1.0), Vec3::splat(1.0));
        let (mesh, stats) = extract_isosurface_adaptive(&batched, lo, hi, 8, 4).unwrap();
        assert_eq!(stats.fine_dims, [129, 129, 129]);
        let dense_nodes = 129usize.pow(3);
        assert!(stats.evaluated * 4 < dense_nodes, "evaluated {} of {dense_nodes}", stats.evaluated);
        assert!(is_closed(&mesh) && mesh.signed_volume() > 0.0);

        // The dense grid on the same fine lattice gives the same surface.
        let h = 2.0 / 128.0;
        let grid = SdfGrid::from_fn(lo, h, [129, 129, 129], &field).unwrap();
        let dense = extract_isosurface(&grid).unwrap();
        assert_eq!(mesh.faces.len(), dense.faces.len());
        assert_eq!(mesh.vertices.len(), dense.vertices.len());
        let gap = vertex_gap(&mesh, &dense);
        assert!(gap < 1e-5, "vertices differ by {gap}");
        let (l1, l2) = chamfer_to_sphere(&mesh, c, r);
        assert!(l1 < 0.05 * h as f64 && l2 < 1e-6, "chamfer {l1} {l2}");
    }

    /// The model sets' lattice (16 coarse cells refined 3 times) against the KA-VAE's (32
    /// refined twice): the same 129-node fine lattice, so for a distance field the same mesh, and
    /// fewer evaluations, as the coarse nodes far from a hollow carcass's walls are skipped.
    #[test]
    fn a_coarser_start_refined_once_more_gives_the_same_mesh_from_fewer_evaluations() {
        let cuboid = |p: Vec3, half: Vec3| {
            let q = p.abs() - half;
            q.max(Vec3::ZERO).length() + q.max_element().min(0.0)
        };
        // A closed carcass with walls of 1.3 fine cells (0.02 units).
        let field = move |p: Vec3| cuboid(p, Vec3::new(0.5, 0.4, 0.45)).max(-cuboid(p, Vec3::new(0.48, 0.38, 0.43)));
        let batched = |pts: &[Vec3]| pts.iter().map(|p| field(*p)).collect::<Vec<f32>>();
        let b = Vec3::splat(1.05);
        let (fine, fine_stats) =
            extract_isosurface_adaptive_with(Extractor::MarchingTetrahedra, &batched, -b, b, 32, 2).unwrap();
        let (start16, stats16) =
            extract_isosurface_adaptive_with(Extractor::MarchingTetrahedra, &batched, -b, b, 16, 3).unwrap();
        assert_eq!(fine_stats.fine_dims, stats16.fine_dims);
        assert!(
            stats16.evaluated * 10 < fine_stats.evaluated * 9,
            "16 x 3 evaluated {}, 32 x 2 {}",
            stats16.evaluated,
            fine_stats.evaluated
        );
        assert!(!fine.is_empty() && crate::mesh_topology::Topology::of(&fine).is_watertight());
        assert_eq!(fine.faces.len(), start16.faces.len());
        assert_eq!(fine.vertices.len(), start16.vertices.len());
        let gap = vertex_gap(&fine, &start16);
        assert!(gap < 1e-5, "vertices differ by {gap}");
    }

    /// A flat wall below a unit cell, `d` cells under its bottom face: the bottom corners read
    /// `d`, the top ones `d + 1`. From `d` = 0.225 on every octant has a corner whose ball holds
    /// it, so the cell is skipped; requiring one corner a diagonal away skipped it only from 0.732.
    #[test]
    fn a_cell_is_skipped_once_its_corners_rule_out_every_octant() {
        let wall = |d: f32| std::array::from_fn::<f32, 8, _>(|o| if o & 4 == 0 { d } else { d + 1.0 });
        assert!(in_band(&wall(0.2), 1.0), "0.2 below: the wall may touch the bottom face's centre");
        assert!(!in_band(&wall(0.25), 1.0) && !in_band(&wall(0.5), 1.0), "0.25 below: ruled out");
        assert!(!in_band(&wall(0.5).map(|v| -v), 1.0), "inside alike");
        assert!(!in_band(&wall(0.5).map(|v| 2.0 * v), 2.0), "a cell twice as large, twice as far");
        let mut crossing = wall(0.5);
        crossing[7] = -0.01;
        assert!(in_band(&crossing, 1.0), "corners of both signs are always refined");
        // A ball of radius 0.1 at the centre: every corner outside it, yet the cell is refined.
        assert!(in_band(&[0.766; 8], 1.0), "a blob inside the cell is kept");
        // A wall at 45 degrees 0.05 beyond corner 0 misses the cell: the far corner rules it out.
        let diagonal: [f32; 8] = std::array::from_fn(|o| 0.05 + (o.count_ones() as f32) * 0.577);
        assert!(!in_band(&diagonal, 1.0));
    }

    #[test]
    fn adaptive_handles_non_cubic_bounds_and_thin_shells() {
        // A slab 1.5 fine cells thick, far thinner than the coarse cells.
        let field = |p: Vec3| (p.z - 0.013).abs() - 0.012;
        let batched = |pts: &[Vec3]| pts.iter().map(|p| field(*p)).collect::<Vec<f32>>();
        let (mesh, stats) =
            extract_isosurface_adaptive(&batched, Vec3::new(-0.5, -0.25, -0.25), Vec3::new(0.5, 0.25, 0.25), 8, 3)
                .unwrap();
        assert_eq!(stats.fine_dims, [65, 33, 33]);
        assert!(is_closed(&mesh) && mesh.signed_volume() > 0.0);
        let (lo, hi) = mesh.bounds().unwrap();
        assert!((lo.z - 0.001).abs() < 0.005 && (hi.z - 0.025).abs() < 0.005, "slab {lo} {hi}");
        // Without refinement the slab is lost between coarse nodes.
        let (coarse_only, _) =
            extract_isosurface_adaptive(&batched, Vec3::new(-0.5, -0.25, -0.25), Vec3::new(0.5, 0.25, 0.25), 8, 0)
                .unwrap();
        assert!(coarse_only.is_empty());
    }
}
