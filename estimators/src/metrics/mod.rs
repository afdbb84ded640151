//! Evaluation metrics (docs/estimators.md#metrics): pose errors, RMSEs, Monte Carlo summaries, map scores.
//!
//! These functions see the truth, so only the harness calls them, never an estimator.

pub(crate) mod chi_square;
mod hungarian;
mod landmark_rmse;
mod landmarks;
mod nees;
mod rmse;
mod summary;

pub use chi_square::{chi_square_cdf, chi_square_quantile, ln_gamma, regularised_gamma_p};
pub use hungarian::hungarian;
pub use landmark_rmse::{AssociateHungarian, score_map_unknown_ids};
pub use landmarks::{
    AssociateById, LandmarkAssociation, MapScore, SeenLandmark, association_for, score_map,
};
pub use nees::{
    BandFractions, Nees, NeesBand, POSE_REGULARISATION, average_over_trials, pose_nees,
    position_nees,
};
pub use rmse::{SquaredErrorSum, heading_error, pooled_rmse, position_error, rmse};
pub use summary::{MetricSummary, mean_and_sample_std};
