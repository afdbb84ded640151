//! What an estimator receives at one control step.

use crate::{Control, LandmarkObservations, LidarScan, Real};

/// Everything the sensors produced during one control step: the only input an estimator gets.
///
/// The ground truth is never in here (docs/estimators.md#numerics-truth-separation-and-timing, "separation of truth").
#[derive(Clone, Debug, Default)]
pub struct SensorFrame {
    /// Control-step index, starting at 0.
    pub step: u64,
    /// Time at the end of this step, seconds.
    pub t: Real,
    /// Length of this control step, seconds.
    pub dt: Real,
    /// Noisy control / odometry for this step (what the actuators report).
    pub control: Control,
    /// Landmark observations, on observation steps only.
    pub landmarks: Option<LandmarkObservations>,
    /// Lidar scan, on scan steps only.
    pub lidar: Option<LidarScan>,
    /// Methane concentration, mg/m³, on methane-sample steps only.
    pub methane: Option<Real>,
}

impl SensorFrame {
    /// True if this step carries an observation an estimator corrects with (landmarks or lidar).
    pub fn has_observation(&self) -> bool {
        self.landmarks.is_some() || self.lidar.is_some()
    }
}
