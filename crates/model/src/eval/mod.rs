//! Evaluation figures shared by every component's `eval` (the paper's Sec. 4 metrics, as
//! docs/design.md "Metrics" defines them).
//!
//! - [`metrics`]: Chamfer pairs, the ground truth of a state, mesh comparison, means and medians.

pub mod metrics;
