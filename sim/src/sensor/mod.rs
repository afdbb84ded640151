//! Sensors: lidar, landmark detector, odometry, methane.

mod plume;

pub use plume::Plume;
