//! Pose and joint estimation (paper Sec. 3.2, "Articulated Pose Estimation"): a GenPose-style
//! score model of the state x (base rotation and translation, joint states and parameters)
//! conditioned on the observed cloud, trained by denoising score matching on a VE SDE, sampled
//! by the probability-flow ODE, and aggregated into one estimate with its spread.
//!
//! - [`config`]: `[pose.model]`, `[pose.train]`, `[pose.sample]`;
//! - [`state`]: the state x and the articulated pose it stands for, kinematic chaining;
//! - [`score_net`]: the score network `s(x(t), t | O)`;
//! - [`ve_sde`]: the VE SDE's noise schedule;
//! - [`pf_ode`]: probability-flow sampling by Dormand–Prince RK45;
//! - [`loss`]: denoising score matching (Eq. 5);
//! - [`aggregate`]: hypotheses -> densest rotation mode -> one estimate and its spread;
//! - [`preprocess`]: an observed cloud as the networks see it (training and inference);
//! - [`data`]: dataset views -> clouds and ground-truth states;
//! - [`train`]: `kinediff train pose`;
//! - [`inference`]: a checkpoint for inference (cloud -> articulated pose);
//! - [`eval`]: `kinediff eval pose`.

pub mod aggregate;
pub mod config;
pub mod data;
pub mod eval;
pub mod inference;
pub mod loss;
pub mod pf_ode;
pub mod preprocess;
pub mod score_net;
pub mod state;
pub mod train;
pub mod ve_sde;
