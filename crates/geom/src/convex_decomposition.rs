//! Approximate convex decomposition of a part mesh (parry3d's V-HACD): the collision shape of a
//! simulator twin, a bounded number of closed convex pieces that together cover the part.

use crate::error::GeomError;
use crate::mesh::TriMesh;
use parry3d::transformation::vhacd::{VHACD, VHACDParameters};
use parry3d::transformation::voxelization::FillMode;
use serde::{Deserialize, Serialize};

/// Settings of [`convex_pieces`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ConvexDecompositionConfig {
    /// Voxels along the longest side of the part's bounding box.
    pub resolution: u32,
    /// The most convex pieces a part is cut into.
    pub max_pieces: u32,
    /// Largest concavity (fraction of the part's size) a piece may keep before it is cut again.
    pub concavity: f32,
}

impl Default for ConvexDecompositionConfig {
    fn default() -> Self {
        // The pieces are exact hulls of the mesh's own triangles, so a coarse lattice costs
        // little accuracy: a twin at 32 had its masses within 3 % of one at 48, in 55–75 % of the
        // time (docs/twin.md, "Collision").
        Self { resolution: 32, max_pieces: 16, concavity: 0.01 }
    }
}

impl ConvexDecompositionConfig {
    /// Checks the settings, naming the field at fault.
    pub fn validate(&self) -> Result<(), GeomError> {
        if !(8..=256).contains(&self.resolution) {
            return Err(GeomError::Invalid(format!("convex decomposition: resolution {} is not in 8..=256", self.resolution)));
        }
        if !(1..=256).contains(&self.max_pieces) {
            return Err(GeomError::Invalid(format!("convex decomposition: max_pieces {} is not in 1..=256", self.max_pieces)));
        }
        if !(self.concavity.is_finite() && self.concavity > 0.0 && self.concavity < 1.0) {
            return Err(GeomError::Invalid(format!("convex decomposition: concavity {} is not in (0, 1)", self.concavity)));
        }
        Ok(())
    }
}

/// The convex pieces of `mesh`, each a closed triangle mesh with outward faces; an empty mesh
/// gives none. An open or self-intersecting mesh still decomposes: its flood fill then keeps
/// only the voxels its surface touches, so thin shells become thin pieces.
pub fn convex_pieces(mesh: &TriMesh, cfg: &ConvexDecompositionConfig) -> Result<Vec<TriMesh>, GeomError> {
    cfg.validate()?;
    mesh.validate()?;
    if mesh.faces.is_empty() {
        return Ok(Vec::new());
    }
    let params = VHACDParameters {
        resolution: cfg.resolution,
        max_convex_hulls: cfg.max_pieces,
        concavity: cfg.concavity,
        fill_mode: FillMode::FloodFill { detect_cavities: false },
        ..Default::default()
    };
    let decomposition = VHACD::decompose(&params, &mesh.vertices, &mesh.faces, true);
    let mut pieces = Vec::new();
    for (vertices, faces) in decomposition.compute_exact_convex_hulls(&mesh.vertices, &mesh.faces) {
        let mut piece = TriMesh::new(vertices, faces);
        // A hull of coplanar points has no volume and no use as a collision shape.
        if piece.faces.len() < 4 {
            continue;
        }
        if piece.signed_volume() < 0.0 {
            piece.faces.iter_mut().for_each(|f| f.swap(1, 2));
        }
        if piece.signed_volume() > 0.0 {
            pieces.push(piece);
        }
    }
    // V-HACD bounds its split depth, not its piece count (up to twice the next power of two),
    // and splits walls a few voxels thick that are convex already.
    merge_pieces(&mut pieces, cfg.max_pieces as usize, MERGE_TOLERANCE);
    Ok(pieces)
}

/// Two pieces whose joint hull adds less than this share of their volumes become one.
const MERGE_TOLERANCE: f32 = 0.05;

/// Merges pieces pairwise into their joint convex hull, always the pair whose hull adds the least
/// volume relative to theirs, while more than `max` remain or the hull adds less than `tolerance` of the pair's
/// volume.
fn merge_pieces(pieces: &mut Vec<TriMesh>, max: usize, tolerance: f32) {
    let n = pieces.len();
    if n <= 1 {
        return;
    }
    let volume: Vec<f32> = pieces.iter().map(TriMesh::signed_volume).collect();
    let mut alive: Vec<Option<(TriMesh, f32)>> = pieces.drain(..).zip(volume).map(Some).collect();
    // cost[i][j]: the joint hull and the volume it adds over the two pieces.
    let mut cost: Vec<Vec<Option<(TriMesh, f32)>>> = vec![vec![None; n]; n];
    let pair = |a: &(TriMesh, f32), b: &(TriMesh, f32)| -> Option<(TriMesh, f32)> {
        let hull = hull_of(a.0.vertices.iter().chain(&b.0.vertices).copied().collect())?;
        // Relative to the pair, so small pieces merge as readily as large ones.
        let added = (hull.signed_volume() - a.1 - b.1) / (a.1 + b.1);
        Some((hull, added))
    };
    for i in 0..n {
        for j in i + 1..n {
            cost[i][j] = pair(alive[i].as_ref().unwrap(), alive[j].as_ref().unwrap());
        }
    }
    let mut left = n;
    while left > 1 {
        let mut best: Option<(usize, usize, f32)> = None;
        for (i, row) in cost.iter().enumerate() {
            for (j, c) in row.iter().enumerate() {
                if let Some((_, added)) = c
                    && alive[i].is_some()
                    && alive[j].is_some()
                    && best.is_none_or(|b| *added < b.2)
                {
                    best = Some((i, j, *added));
                }
            }
        }
        let Some((i, j, added)) = best else { break };
        if left <= max && added >= tolerance {
            break;
        }
        let (hull, _) = cost[i][j].take().unwrap();
        let v = hull.signed_volume();
        alive[i] = Some((hull, v));
        alive[j] = None;
        left -= 1;
        for k in 0..n {
            if k == i || alive[k].is_none() {
                continue;
            }
            let (a, b) = (i.min(k), i.max(k));
            cost[a][b] = pair(alive[a].as_ref().unwrap(), alive[b].as_ref().unwrap());
        }
    }
    pieces.extend(alive.into_iter().flatten().map(|(m, _)| m));
}

/// The convex hull of `points` with outward faces; `None` when they span no volume.
fn hull_of(points: Vec<glam::Vec3>) -> Option<TriMesh> {
    let (vertices, faces) = parry3d::transformation::try_convex_hull(&points).ok()?;
    let mut hull = TriMesh::new(vertices, faces);
    if hull.signed_volume() < 0.0 {
        hull.faces.iter_mut().for_each(|f| f.swap(1, 2));
    }
    (hull.faces.len() >= 4 && hull.signed_volume() > 0.0).then_some(hull)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh_topology::Topology;
    use crate::sampling::fixtures::box_mesh;
    use glam::Vec3;

    /// An L of two boxes: not convex, so it needs at least two pieces, each closed and convex,
    /// together about the L's volume and inside its bounds.
    #[test]
    fn an_l_shape_is_cut_into_closed_convex_pieces_that_cover_it() {
        let mut l = box_mesh(Vec3::new(0.2, 0.05, 0.05), Vec3::new(0.2, 0.05, 0.05));
        l.append(&box_mesh(Vec3::new(0.05, 0.25, 0.05), Vec3::new(0.05, 0.15, 0.05)));
        let pieces = convex_pieces(&l, &ConvexDecompositionConfig::default()).unwrap();
        assert!(pieces.len() >= 2 && pieces.len() <= 16, "{} pieces", pieces.len());
        let volume: f32 = pieces.iter().map(TriMesh::signed_volume).sum();
        let truth = 0.4 * 0.1 * 0.1 + 0.3 * 0.1 * 0.1;
        assert!((volume - truth).abs() < 0.25 * truth, "pieces {volume} against {truth}");
        for p in &pieces {
            assert!(Topology::of(p).is_watertight(), "a piece is not closed");
            let (lo, hi) = p.bounds().unwrap();
            assert!(lo.min_element() > -0.02 && hi.max_element() < 0.42, "{lo} {hi}");
            // Convex: every vertex lies behind every face's plane.
            for i in 0..p.faces.len() {
                let [a, _, _] = p.triangle(i);
                let n = p.face_normal(i);
                assert!(p.vertices.iter().all(|v| (*v - a).dot(n) < 1e-4));
            }
        }
        let one = ConvexDecompositionConfig { max_pieces: 1, ..Default::default() };
        assert_eq!(convex_pieces(&l, &one).unwrap().len(), 1);
        assert!(convex_pieces(&TriMesh::default(), &one).unwrap().is_empty());
        assert!(convex_pieces(&l, &ConvexDecompositionConfig { resolution: 2, ..Default::default() }).is_err());
    }
}
