//! Evaluation metrics (ALGORITHMS.md §1.10): pose errors, RMSEs, Monte Carlo summaries, map scores.
//!
//! These functions see the truth, so only the harness calls them, never an estimator.

mod landmarks;
mod rmse;
mod summary;

pub use landmarks::{
    AssociateById, LandmarkAssociation, MapScore, SeenLandmark, association_for, score_map,
};
pub use rmse::{SquaredErrorSum, heading_error, pooled_rmse, position_error, rmse};
pub use summary::{MetricSummary, mean_and_sample_std};
