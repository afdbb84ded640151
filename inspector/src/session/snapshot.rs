//! [`Snapshot`]: what the inspector records of one control step.

use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, wrap_angle};
use swarmslam_estimators::Diagnostics;

/// One estimator's state after a control step.
#[derive(Clone, Debug, PartialEq)]
pub struct EstimatorFrame {
    /// The pose estimate.
    pub pose: PoseEstimate,
    /// Particle (or swarm-filter) poses with normalised weights; emptied for steps older than
    /// [`super::HEAVY_HISTORY_STEPS`] to bound memory.
    pub particles: Vec<(Pose2, f64)>,
    /// The map (highest-weight particle's for particle filters).
    pub landmarks: Vec<LandmarkEstimate>,
    /// The optimiser swarm of this step, iteration by iteration (see
    /// [`swarmslam_estimators::Estimator::swarm`]); emptied like `particles`.
    pub swarm: Vec<Pose2>,
    /// Individuals per swarm iteration (0 if no swarm ran).
    pub swarm_agents: usize,
    /// Diagnostics of the step.
    pub diagnostics: Diagnostics,
    /// Wall-clock time of this step's `Estimator::step`, microseconds (display only).
    pub step_time_us: f64,
}

impl EstimatorFrame {
    /// Position error `‖p̂ − p‖` against `truth`, metres.
    pub fn position_error(&self, truth: &Pose2) -> f64 {
        (self.pose.pose.position() - truth.position()).norm()
    }

    /// Absolute heading error `|wrap(θ̂ − θ)|` against `truth`, degrees.
    pub fn heading_error_deg(&self, truth: &Pose2) -> f64 {
        wrap_angle(self.pose.pose.theta - truth.theta)
            .abs()
            .to_degrees()
    }

    /// The index of the highest-weight particle (the first of equals), if there are particles.
    pub fn best_particle(&self) -> Option<usize> {
        self.particles
            .iter()
            .enumerate()
            .fold(
                None,
                |best: Option<(usize, f64)>, (i, &(_, w))| match best {
                    Some((_, bw)) if bw >= w => best,
                    _ => Some((i, w)),
                },
            )
            .map(|(i, _)| i)
    }
}

/// The recorded state after control step `step` (step 0: the initial state).
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// Control step index (0 before the first step).
    pub step: u64,
    /// Simulation time, seconds.
    pub t: f64,
    /// The true (sensor) pose.
    pub truth: Pose2,
    /// Each estimator's state, in scenario order.
    pub estimators: Vec<EstimatorFrame>,
    /// This step's lidar ranges (metres, `INFINITY` for no return), if the lidar fired.
    pub lidar: Option<Vec<f64>>,
    /// True ids of the landmarks detected this step (clutter excluded).
    pub observed: Vec<u32>,
    /// True if the robot was kidnapped (dragged) at this step.
    pub kidnapped: bool,
    /// Each mover's track time at this step ([`swarmslam_sim::World::mover_times`]).
    pub mover_times: Vec<f64>,
}
