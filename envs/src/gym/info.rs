//! [`Info`]: the per-step diagnostics returned next to the observation.

use swarmslam_core::Pose2;

/// Diagnostics of the current state (Gymnasium's `info` dict).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Info {
    /// Ground-truth sensor pose.
    pub true_pose: Pose2,
    /// The estimator's mean pose, when one runs.
    pub estimate: Option<Pose2>,
    /// `‖estimate − truth‖` of the position, metres.
    pub position_error: Option<f64>,
    /// `|wrap(θ_estimate − θ_truth)|`, radians.
    pub heading_error: Option<f64>,
    /// Contacts with obstacles summed over the episode.
    pub collisions: u32,
    /// Simulated time since the episode started, seconds.
    pub t: f64,
    /// Contacts during the latest step.
    pub collisions_step: u32,
    /// Control steps taken in this episode.
    pub steps: u32,
    /// The episode's seed (the simulation's trial seed).
    pub episode_seed: u64,
    /// Whether the task has been accomplished (the leak reported, every point visited, ...).
    pub success: bool,
    /// Reward summed over the episode so far.
    pub episode_return: f64,
}
