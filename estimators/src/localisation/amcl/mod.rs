//! `amcl`: adaptive Monte Carlo localisation on the known floor plan (docs/estimators.md#amcl),
//! as careful as ROS `amcl`: likelihood-field or beam laser model on an occupancy map rasterised
//! from the world's static geometry, the odometry motion model, KLD-sampling, update thresholds,
//! resampling interval and augmented MCL's recovery.

mod beam_model;
mod clusters;
mod config;
mod distance_transform;
mod kld;
mod likelihood_field;
mod localiser;
mod odometry_motion;
mod recovery;
mod scan_score;

pub use beam_model::expected_range;
pub use clusters::{ClusterStats, Clusterer};
pub use config::{AmclConfig, AmclInit, LaserModel, MAX_AMCL_PARTICLES, MAX_MAP_CELLS};
pub use distance_transform::squared_distance_transform;
pub use kld::{BinSet, PoseBins, kld_limit};
pub use likelihood_field::LikelihoodField;
pub use localiser::Amcl;
pub use odometry_motion::{decompose, noise_sigmas, sample};
pub use recovery::LikelihoodAverages;
