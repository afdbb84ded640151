//! # swarmslam_core — the shared vocabulary of swarmslam
//!
//! Poses, angles, controls, measurements, the occupancy map a localiser is given, the filter-form motion and observation models with their
//! Jacobians, and seeding. Both the simulator (`swarmslam_sim`) and the estimators
//! (`swarmslam_estimators`) speak these types; this crate depends on neither, and on no physics.
//!
//! ## Conventions (written once, used everywhere)
//! - World frame: right-handed, x forward/east, y left/north.
//! - Heading θ counter-clockwise from +x, in radians, wrapped to [−π, π) by [`wrap_angle`].
//! - SI units everywhere: metres, seconds, radians, kilograms; methane in mg/m³.
//! - All scalars are [`Real`] = `f64`.
//!
//! ## Quick start
//! ```
//! use swarmslam_core::{Control, MotionModel, Pose2, range_bearing};
//! let model = MotionModel::Bicycle { wheelbase: 4.0 };
//! let pose = model.predict(&Pose2::new(0.0, 0.0, 0.0), &Control::new(3.0, 0.0), 0.025);
//! assert!((pose.x - 0.075).abs() < 1e-12);
//! let z = range_bearing::observe(&pose, &[10.0, 0.0].into());
//! assert!((z.range - 9.925).abs() < 1e-12);
//! ```

pub mod check;
pub mod control;
pub mod estimate;
pub mod frame;
pub mod math;
pub mod measurement;
pub mod motion;
pub mod occupancy_map;
pub mod range_bearing;
pub mod rng;

pub use control::Control;
pub use estimate::{LandmarkEstimate, PoseEstimate};
pub use frame::SensorFrame;
pub use math::{Point2, Pose2, Real, circular_mean, wrap_angle};
pub use measurement::{LandmarkObservations, LidarScan, RangeBearing, ScanLayout, TrueIds};
pub use motion::MotionModel;
pub use occupancy_map::OccupancyMap;
pub use rng::{SimRng, stream_rng, trial_seed};
