//! [`estimator_context`]: what an estimator is told about the robot and its sensors, filled from
//! the simulation. Called by [`super::TrialSetup`] (a run, a Gym episode, the inspector) and by
//! [`crate::rounds::Round`] (replays), which both build their estimators with
//! [`super::build_estimator`].

use swarmslam_estimators::{ControlNoise, EstimatorContext, LandmarkSensorSpec};
use swarmslam_sim::Simulation;

/// The context of estimator `id` in the trial (or episode) seeded `trial_seed` of `sim`: the
/// shared initial pose, the filter-form motion model, the control step, the scenario's odometry
/// noise (the default filter Q), the landmark detector's geometry and noise, the lidar layout and
/// the sensor mount offset.
///
/// Nothing of the truth beyond the initial pose goes in (docs/estimators.md#numerics-truth-separation-and-timing).
pub fn estimator_context(sim: &Simulation, trial_seed: u64, id: &str) -> EstimatorContext {
    let odo = sim.odometry_noise();
    EstimatorContext {
        initial_pose: sim.initial_pose(),
        motion: sim.motion_model(),
        dt_controls: sim.dt(),
        control_noise: ControlNoise {
            sigma_v: odo.sigma_v,
            k_v: odo.k_v,
            sigma_w: odo.sigma_w,
            k_w: odo.k_w,
            k_wv: odo.k_wv,
        },
        landmark_sensor: sim
            .landmark_spec()
            .map(|(max_range, fov, sigma_r, sigma_b)| LandmarkSensorSpec {
                max_range,
                fov,
                sigma_r,
                sigma_b,
            }),
        lidar_layout: sim.lidar_layout(),
        sensor_offset: sim.sensor_offset(),
        reference_db: None,
        occupancy_map: None,
        trial_seed,
        id: id.to_owned(),
    }
}
