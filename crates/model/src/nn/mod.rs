//! The networks' building blocks (paper Sec. 3): seeded MLPs, the PointNet encoder Phi of the
//! KA-VAE and the pose module, the PointNet++ encoder Gamma of the latent module, and the
//! kinematic structure and part frames through which the articulation decoder sees a category.
//!
//! - [`mlp`]: seeded linear layers and ReLU MLPs;
//! - [`pointnet`]: Phi, a shared per-point MLP and a max-pool;
//! - [`pointnet2`]: Gamma, PointNet++ set abstraction (FPS, ball query, shared MLP, max-pool);
//! - [`kinematics`]: which part each joint moves, joint-state normalisation;
//! - [`part_frames`]: queries mapped into every part's rest frame, differentiably.

pub mod kinematics;
pub mod mlp;
pub mod part_frames;
pub mod pointnet;
pub mod pointnet2;
