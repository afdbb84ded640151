//! Sensors: lidar, landmark detector, odometry, methane.

mod landmark_detector;
mod lidar;
mod lidar_spec;
mod lidar_sweep;
mod meander;
mod methane;
mod odometry;
mod plume;

pub use landmark_detector::{LandmarkDetector, OCCLUSION_PREFILTER_MARGIN, OWN_OBJECT_TOLERANCE};
pub use lidar::Lidar;
pub use lidar_spec::LidarSpec;
pub use meander::{MAX_HISTORY_STEPS, MIN_RELATIVE_SPREAD, MeanderingPlume};
pub use methane::MethaneSensor;
pub use odometry::Odometry;
pub use plume::{PLUME_NEAR_FIELD, Plume};
