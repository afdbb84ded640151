//! What an estimator is told about the robot and its sensors when it is built.

use crate::EstimatorError;
use crate::localisation::ReferenceDb;
use std::sync::Arc;
use swarmslam_core::{MotionModel, OccupancyMap, Pose2, Real, ScanLayout};

/// The scenario's odometry / control noise, `σ_v = sigma_v + k_v|v|`, `σ_w = sigma_w + k_w|w| + k_wv|v|`.
/// Estimators use it as their filter Q unless their entry overrides it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlNoise {
    /// Constant part of σ_v, m/s.
    pub sigma_v: Real,
    /// Speed-proportional part of σ_v.
    pub k_v: Real,
    /// Constant part of σ_w, rad or rad/s.
    pub sigma_w: Real,
    /// |w|-proportional part of σ_w.
    pub k_w: Real,
    /// |v|-proportional part of σ_w.
    pub k_wv: Real,
}

impl ControlNoise {
    /// This noise with constant overrides, an estimator entry's `q_sigma_v` / `q_sigma_w`: a set
    /// `sigma_v` replaces the σ_v model (its speed-proportional term dropped), a set `sigma_w`
    /// the σ_w model.
    #[must_use]
    pub fn with_constant(mut self, sigma_v: Option<Real>, sigma_w: Option<Real>) -> Self {
        if let Some(s) = sigma_v {
            self.sigma_v = s;
            self.k_v = 0.0;
        }
        if let Some(s) = sigma_w {
            self.sigma_w = s;
            self.k_w = 0.0;
            self.k_wv = 0.0;
        }
        self
    }
}

/// The landmark detector's geometry and noise (true values; the filter's R defaults to them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandmarkSensorSpec {
    /// Maximum range, metres.
    pub max_range: Real,
    /// Field of view, radians.
    pub fov: Real,
    /// Range noise σ_r, metres.
    pub sigma_r: Real,
    /// Bearing noise σ_b, radians.
    pub sigma_b: Real,
}

/// Everything an estimator may know when it is built: never the truth beyond the initial pose.
#[derive(Clone, Debug)]
pub struct EstimatorContext {
    /// The shared initial pose (the only piece of truth an estimator gets).
    pub initial_pose: Pose2,
    /// The filter-form motion model of the scenario's robot.
    pub motion: MotionModel,
    /// Control step, seconds.
    pub dt_controls: Real,
    /// The scenario's control / odometry noise.
    pub control_noise: ControlNoise,
    /// The landmark detector, if the scenario has one.
    pub landmark_sensor: Option<LandmarkSensorSpec>,
    /// The lidar's beam layout, if the scenario has one.
    pub lidar_layout: Option<Arc<ScanLayout>>,
    /// The sensor mount `(l_x, l_y, l_θ)` (metres, radians) in the robot frame (`sensors.offset`,
    /// docs/models.md#frames-poses-and-angles): the lidar and the landmark detector measure from `x ⊕ sensor_offset`.
    /// Zero (the default) puts them at the robot's reference point; landmark models compose a
    /// non-zero one with `swarmslam_core::range_bearing::{observe,jacobians,inverse}_mounted`.
    pub sensor_offset: Pose2,
    /// The P3 reference-scan database (scans of a training round at their true poses: the prior
    /// map of `mcl` and `dpso_tracker`, docs/estimators.md#reference-scans-and-similarity), if the runner recorded one.
    pub reference_db: Option<Arc<ReferenceDb>>,
    /// The floor plan as an occupancy grid of the world's static geometry (movers absent): the
    /// prior map of `amcl`, at the resolution it asked for
    /// ([`crate::EstimatorKind::map_resolution`]), if the trial built one.
    pub occupancy_map: Option<Arc<OccupancyMap>>,
    /// The trial seed `s_m`; an estimator seeds its own stream from `(s_m, id)` (docs/models.md#seeding-and-monte-carlo-trials).
    pub trial_seed: u64,
    /// The estimator's id in the scenario (its RNG stream name and output file name).
    pub id: String,
}

impl EstimatorContext {
    /// A context with no sensors and zero noise; fill in the rest with struct update syntax.
    pub fn new(
        initial_pose: Pose2,
        motion: MotionModel,
        dt_controls: Real,
        trial_seed: u64,
    ) -> Self {
        Self {
            initial_pose,
            motion,
            dt_controls,
            control_noise: ControlNoise::default(),
            landmark_sensor: None,
            lidar_layout: None,
            sensor_offset: Pose2::default(),
            reference_db: None,
            occupancy_map: None,
            trial_seed,
            id: String::new(),
        }
    }

    /// For estimators without a sensor-mount model: `Ok` if `sensor_offset` is zero, else
    /// [`EstimatorError::UnsupportedSensorOffset`] naming `kind`.
    pub fn require_zero_sensor_offset(&self, kind: &str) -> Result<(), EstimatorError> {
        let l = self.sensor_offset;
        if l.x == 0.0 && l.y == 0.0 && l.theta == 0.0 {
            Ok(())
        } else {
            Err(EstimatorError::UnsupportedSensorOffset {
                estimator: self.id.clone(),
                kind: kind.to_string(),
            })
        }
    }
}
