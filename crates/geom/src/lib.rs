//! Geometry core of kinediff: rigid transforms, 6D rotations, joints and kinematic chains,
//! analytic primitives, triangle meshes and their I/O, surface sampling, ray casting, mesh SDF,
//! iso-surfacing, nearest-neighbour Chamfer distances, and what a simulator twin needs (convex
//! decomposition, mass properties, simplification).

pub mod articulated_glb;
pub mod chamfer;
pub mod convex_decomposition;
pub mod error;
pub mod isosurface;
pub mod joint;
pub mod label_grid;
pub mod joint_error;
pub mod marching_tetrahedra;
pub mod mass_properties;
pub mod mesh;
pub mod mesh_io;
pub mod mesh_sdf;
pub mod mesh_topology;
pub mod part_chamfer;
pub mod point_grouping;
pub mod primitive;
pub mod raycast;
pub mod rotation6d;
pub mod sampling;
pub mod simplify;
pub mod transform;

pub use error::GeomError;
pub use glam::{Mat3, Vec2, Vec3};
pub use joint::{Joint, JointKind, KinematicTree};
pub use mesh::TriMesh;
pub use primitive::{Primitive, Solid};
pub use transform::Pose;
