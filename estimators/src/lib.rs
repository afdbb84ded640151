//! # swarmslam_estimators — estimators, swarm optimisers and metrics
//!
//! Every estimator implements [`Estimator`]: it is built from its scenario entry
//! ([`EstimatorConfig`]) and an [`EstimatorContext`] (initial pose, motion model, sensor noise), then
//! fed one [`swarmslam_core::SensorFrame`] per control step. Estimators see only controls and
//! measurements, never the ground truth (except the shared initial pose). This crate does not
//! depend on the physics.
//!
//! ```
//! use swarmslam_core::{Control, MotionModel, Pose2, SensorFrame};
//! use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorContext};
//! let ctx = EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, 7);
//! let cfg: EstimatorConfig = EstimatorConfig::dead_reckoning();
//! let mut est = cfg.build(&ctx).unwrap();
//! est.step(&SensorFrame { dt: 0.1, control: Control::new(1.0, 0.0), ..Default::default() });
//! assert!((est.pose().pose.x - 0.1).abs() < 1e-12);
//! ```

mod config;
mod context;
mod dead_reckoning;
mod error;
mod estimator;
pub mod features;
pub mod grid_slam;
pub mod localisation;
pub mod metrics;
pub mod optim;
pub mod particle;
pub mod slam;
pub mod smoother;
pub mod swarm_slam;

pub use config::{DeadReckoningConfig, EstimatorConfig, EstimatorKind};
pub use context::{ControlNoise, EstimatorContext, LandmarkSensorSpec};
pub use dead_reckoning::DeadReckoning;
pub use error::EstimatorError;
pub use estimator::{Diagnostics, Estimator};
pub use slam::{
    EkfSlam, EkfSlamConfig, FastSlam1, FastSlam2, FastSlamConfig, SimpleFastSlam,
    SimpleFastSlamConfig,
};
