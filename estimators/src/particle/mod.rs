//! Particle-filter building blocks shared by every particle estimator (docs/estimators.md#particle-weights-and-resampling, docs/estimators.md#what-a-particle-filter-reports):
//! log-domain weights with `N_eff`, the resamplers, and the weighted pose statistics that a particle
//! filter reports.

mod health;
mod pose_stats;
mod resampling;
mod weights;

pub use health::{Lineages, NO_LINEAGE, distinct_poses};
pub use pose_stats::{PoseMoments, weighted_pose_moments};
pub use resampling::Resampler;
pub use weights::{LogWeights, effective_sample_size, log_sum_exp};
