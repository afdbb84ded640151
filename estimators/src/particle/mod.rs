//! Particle-filter building blocks shared by every particle estimator (ALGORITHMS.md §1.6, §1.7):
//! log-domain weights with `N_eff`, the resamplers, and the weighted pose statistics that a particle
//! filter reports.

mod pose_stats;
mod resampling;
mod weights;

pub use pose_stats::{PoseMoments, weighted_pose_moments};
pub use resampling::Resampler;
pub use weights::{LogWeights, effective_sample_size, log_sum_exp};
