//! End-to-end inference of KineDiff3D: a camera-frame partial cloud in; pose, joints and a
//! complete part-segmented mesh out, refined by joint-centric rounds, exported as PLY, GLB and
//! URDF.
//!
//! - [`model_set`]: the pose, KA-VAE and latent models of a category, checked together;
//! - [`observation`]: clouds and depth images into camera-frame points;
//! - [`pipeline`]: pose -> canonicalise -> latent -> decode, then refinement rounds;
//! - [`refine`]: the joint-centric pose step;
//! - [`twin`]: the simulator twin (inertials, convex collision pieces, the URDF);
//! - [`outputs`]: the files of a reconstruction (what `kinediff reconstruct --out` writes);
//! - [`eval_recon`]: the refinement and occlusion ablations.

pub mod error;
pub mod eval_recon;
pub mod inference_settings;
pub mod model_set;
pub mod observation;
pub mod outputs;
pub mod pipeline;
pub mod refine;
pub mod twin;

pub use error::{ReconError, Result};
pub use model_set::ModelSet;
pub use pipeline::{Estimate, ModeLog, ReconConfig, ReconMesh, Reconstruction, kept_mode, mesh_estimate, reconstruct};
