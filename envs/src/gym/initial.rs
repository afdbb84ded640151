//! [`InitialSensors`]: the lidar scan and methane sample at t = 0, so that the observation
//! returned by `reset` shows the start instead of an empty scan.
//!
//! The simulator's sensors first fire during the first control step; the reset observation needs
//! readings at the start pose. They are taken here with the scenario's own sensor models (same
//! beam layout, noise, dropout and detection floor) from RNG streams of the episode seed that the
//! simulation does not use (`"gym/initial_scan"`, `"gym/initial_methane"`), so the simulation's
//! own draws are unchanged.

use swarmslam_core::{Pose2, stream_rng};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Lidar, LidarSpec, MethaneSensor, Simulation};

/// The sensor models used for the t = 0 readings, built once per environment.
pub(crate) struct InitialSensors {
    lidar: Option<(Lidar, Vec<f64>)>,
    methane: Option<MethaneSensor>,
}

impl InitialSensors {
    /// The scenario's lidar and methane sensor, over the static world of `sim` (every episode of
    /// an environment has the same static world: it depends on the scenario only).
    pub(crate) fn new(cfg: &SimConfig, sim: &Simulation) -> Self {
        let lidar = match &cfg.sensors.lidar {
            Some(l) => {
                let lidar = Lidar::new(LidarSpec::from_config(l, sim.dt()), sim.world());
                let beams = lidar.beams();
                Some((lidar, vec![0.0; beams]))
            }
            None => None,
        };
        Self {
            lidar,
            methane: cfg.sensors.methane.as_ref().map(MethaneSensor::new),
        }
    }

    /// The scan at the start pose into `ranges` (metres, `INFINITY` = invalid), if there is a lidar.
    pub(crate) fn scan(
        &mut self,
        sim: &Simulation,
        pose: &Pose2,
        seed: u64,
        ranges: &mut Vec<f64>,
    ) {
        if let Some((lidar, truth)) = &mut self.lidar {
            lidar.cast_sweep(sim.world(), pose, sim.robot().body_handle(), truth);
            lidar.measure(truth, &mut stream_rng(seed, "gym/initial_scan"), ranges);
        }
    }

    /// The methane reading at the start pose (mg/m³), 0 without a sensor: of the plume at
    /// t = 0 (a meandering plume's state at the episode's start).
    pub(crate) fn methane(&self, sim: &Simulation, pose: &Pose2, seed: u64) -> f64 {
        self.methane.as_ref().map_or(0.0, |m| {
            m.read(
                sim.methane_concentration(pose.position()),
                &mut stream_rng(seed, "gym/initial_methane"),
            )
        })
    }
}
