//! Articulated object models: rigid parts in the canonical rest frame, a kinematic tree, and the
//! exact per-part signed distance and part label at any point and joint state.
//!
//! Canonical frame (docs/design.md "Conventions"): the base part's frame at the zero joint state, metres, +y up,
//! +z towards the object's front (the side a user faces), x = y cross z.

use crate::error::{DataError, Result};
use glam::Vec3;
use kinediff_geom::mesh_sdf::MeshSdf;
use kinediff_geom::{KinematicTree, Pose, Solid, TriMesh};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The geometry of one rigid part, in the canonical frame at the rest state.
#[derive(Clone, Debug)]
pub enum PartShape {
    /// A union of analytic solids (procedural templates). The SDF is the minimum of the solids'
    /// exact SDFs: exact outside, and a conservative bound (correct sign) inside overlaps.
    Solids(Vec<Solid>),
    /// A closed triangle mesh (URDF import), with its signed distance field.
    Mesh(Arc<MeshPart>),
}

/// A mesh part with its distance structure built once.
#[derive(Debug)]
pub struct MeshPart {
    /// The surface, canonical frame, rest state.
    pub mesh: TriMesh,
    /// Signed distance to `mesh`.
    pub sdf: MeshSdf,
}

/// One rigid part.
#[derive(Clone, Debug)]
pub struct Part {
    /// Name (template part name or URDF link name).
    pub name: String,
    /// Rest-state geometry.
    pub shape: PartShape,
    /// Bounding sphere of each solid (centre, radius) for culling; one entry for mesh parts.
    bounds: Vec<(Vec3, f32)>,
    /// Cached rest-state tessellation.
    mesh: Arc<TriMesh>,
    /// For solid parts, the solid each face of `mesh` belongs to.
    face_solid: Arc<Vec<u32>>,
}

impl Part {
    /// A part made of analytic solids; refuses invalid primitives.
    pub fn from_solids(name: impl Into<String>, solids: Vec<Solid>) -> Result<Self> {
        let name = name.into();
        if solids.is_empty() {
            return Err(DataError::Invalid(format!("part '{name}' has no solid")));
        }
        let mut bounds = Vec::with_capacity(solids.len());
        let mut meshes = Vec::with_capacity(solids.len());
        for s in &solids {
            s.primitive.validate().map_err(|e| DataError::Invalid(format!("part '{name}': {e}")))?;
            let m = s.mesh();
            bounds.push(bounding_sphere(&m));
            meshes.push(m);
        }
        let face_solid =
            meshes.iter().enumerate().flat_map(|(i, m)| std::iter::repeat_n(i as u32, m.faces.len())).collect();
        let mesh = Arc::new(TriMesh::merged(meshes.iter()));
        Ok(Self { name, shape: PartShape::Solids(solids), bounds, mesh, face_solid: Arc::new(face_solid) })
    }

    /// A part made of a closed triangle mesh.
    pub fn from_mesh(name: impl Into<String>, mesh: TriMesh) -> Result<Self> {
        let name = name.into();
        mesh.validate().map_err(|e| DataError::Invalid(format!("part '{name}': {e}")))?;
        if mesh.is_empty() {
            return Err(DataError::Invalid(format!("part '{name}' has an empty mesh")));
        }
        let sdf = MeshSdf::new(&mesh)?;
        let bounds = vec![bounding_sphere(&mesh)];
        let shared = Arc::new(mesh.clone());
        Ok(Self {
            name,
            shape: PartShape::Mesh(Arc::new(MeshPart { mesh, sdf })),
            bounds,
            mesh: shared,
            face_solid: Arc::new(Vec::new()),
        })
    }

    /// Signed distance at a rest-frame point.
    #[inline]
    pub fn sdf_rest(&self, p: Vec3) -> f32 {
        match &self.shape {
            PartShape::Solids(solids) => {
                let mut best = f32::INFINITY;
                for (s, (c, r)) in solids.iter().zip(&self.bounds) {
                    // The bounding sphere gives a lower bound on the solid's distance.
                    if (p - *c).length() - r >= best {
                        continue;
                    }
                    best = best.min(s.sdf(p));
                }
                best
            }
            PartShape::Mesh(m) => m.sdf.signed_distance(p),
        }
    }

    /// Signed distance of the part without solid `skip` (mesh parts: the whole part).
    pub fn sdf_rest_without(&self, p: Vec3, skip: usize) -> f32 {
        match &self.shape {
            PartShape::Solids(solids) => solids
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != skip)
                .map(|(_, s)| s.sdf(p))
                .fold(f32::INFINITY, f32::min),
            PartShape::Mesh(m) => m.sdf.signed_distance(p),
        }
    }

    /// The solid that face `f` of [`Part::rest_mesh`] belongs to (`None` for mesh parts).
    pub fn face_solid(&self, f: usize) -> Option<usize> {
        self.face_solid.get(f).map(|s| *s as usize)
    }

    /// The rest-state surface as one triangle soup.
    pub fn rest_mesh(&self) -> &TriMesh {
        &self.mesh
    }
}

fn bounding_sphere(m: &TriMesh) -> (Vec3, f32) {
    let (lo, hi) = m.bounds().unwrap_or((Vec3::ZERO, Vec3::ZERO));
    let c = 0.5 * (lo + hi);
    let r = m.vertices.iter().map(|v| (*v - c).length()).fold(0.0f32, f32::max);
    (c, r + 1e-5)
}

/// Instance-level description stored beside the data (what the template drew).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ObjectInfo {
    /// Category name.
    pub category: String,
    /// Template parameters drawn for this instance (metres/radians), free-form per category.
    pub params: serde_json::Value,
    /// Part names, index = part label.
    pub part_names: Vec<String>,
    /// Kinematic tree with joint parameters in the canonical frame.
    pub tree: KinematicTree,
    /// The category's fixed normalisation scale `s_cat` (metres): canonical / s_cat lies in the
    /// unit sphere for every instance and state.
    pub scale: f32,
}

/// An articulated object: rigid parts linked by a kinematic tree.
#[derive(Clone, Debug)]
pub struct ArticulatedObject {
    /// Category, parameters, part names, joints and scale.
    pub info: ObjectInfo,
    /// Parts; index = part label; part 0 is the base.
    pub parts: Vec<Part>,
}

/// An object posed at one joint state: every part's motion and its inverse.
#[derive(Clone, Debug)]
pub struct ObjectState<'a> {
    /// The object.
    pub object: &'a ArticulatedObject,
    /// Joint values, one per joint of the tree.
    pub q: Vec<f32>,
    /// Rest frame -> canonical frame at `q`, per part.
    pub motions: Vec<Pose>,
    inverse: Vec<Pose>,
}

impl ArticulatedObject {
    /// Assembles an object, checking that parts and joints agree.
    pub fn new(
        category: &str,
        params: serde_json::Value,
        parts: Vec<Part>,
        tree: KinematicTree,
        scale: f32,
    ) -> Result<Self> {
        if parts.len() != tree.n_parts {
            return Err(DataError::Invalid(format!(
                "{} parts but the kinematic tree has {}",
                parts.len(),
                tree.n_parts
            )));
        }
        if !(scale > 0.0) {
            return Err(DataError::Invalid(format!("scale {scale} must be positive")));
        }
        let info = ObjectInfo {
            category: category.to_string(),
            params,
            part_names: parts.iter().map(|p| p.name.clone()).collect(),
            tree,
            scale,
        };
        Ok(Self { info, parts })
    }

    /// Number of parts.
    pub fn n_parts(&self) -> usize {
        self.parts.len()
    }

    /// The kinematic tree.
    pub fn tree(&self) -> &KinematicTree {
        &self.info.tree
    }

    /// Poses the object at joint state `q` (refused outside the limits).
    pub fn at_state(&self, q: &[f32]) -> Result<ObjectState<'_>> {
        let motions = self.info.tree.part_motions(q)?;
        let inverse = motions.iter().map(Pose::inverse).collect();
        Ok(ObjectState { object: self, q: q.to_vec(), motions, inverse })
    }
}

impl ObjectState<'_> {
    /// Part `k`'s own signed distance at a canonical point.
    #[inline]
    pub fn part_sdf(&self, k: usize, p: Vec3) -> f32 {
        self.object.parts[k].sdf_rest(self.inverse[k].apply(p))
    }

    /// Every part's signed distance at `p` written into `out` (length = number of parts);
    /// returns the object's SDF (their minimum) and the label (their argmin).
    #[inline]
    pub fn sdf_all(&self, p: Vec3, out: &mut [f32]) -> (f32, u32) {
        let mut best = (f32::INFINITY, 0u32);
        for (k, o) in out.iter_mut().enumerate() {
            *o = self.part_sdf(k, p);
            if *o < best.0 {
                best = (*o, k as u32);
            }
        }
        best
    }

    /// The object's SDF at `p` leaving out one solid of one part: how deep a point of that
    /// solid's surface lies inside the rest of the object.
    pub fn sdf_without(&self, p: Vec3, part: usize, solid: usize) -> f32 {
        let mut best = f32::INFINITY;
        for k in 0..self.object.n_parts() {
            let local = self.inverse[k].apply(p);
            let d = if k == part {
                self.object.parts[k].sdf_rest_without(local, solid)
            } else {
                self.object.parts[k].sdf_rest(local)
            };
            best = best.min(d);
        }
        best
    }

    /// The object's signed distance and part label at a canonical point.
    pub fn sdf(&self, p: Vec3) -> (f32, u32) {
        let mut buf = vec![0.0; self.object.n_parts()];
        self.sdf_all(p, &mut buf)
    }

    /// Each part's tessellation posed at this state (canonical frame).
    pub fn part_meshes(&self) -> Vec<TriMesh> {
        self.object.parts.iter().zip(&self.motions).map(|(p, m)| p.rest_mesh().transformed(m)).collect()
    }
}
