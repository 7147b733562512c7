//! Evaluation figures shared by every component's `eval` (the paper's Sec. 4 metrics, as
//! docs/design.md "Metrics" defines them).
//!
//! - [`metrics`]: Chamfer pairs, the ground truth of a state, mesh comparison, means and medians;
//! - [`floor`]: the mesher's floor, the ground truth's own SDF meshed at our settings;
//! - [`data_audit`]: the SDF targets' signs, inside shares and wall thickness per part.

pub mod data_audit;
pub mod floor;
pub mod metrics;
