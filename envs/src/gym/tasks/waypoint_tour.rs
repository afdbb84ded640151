//! `LandmarkField-v0`: reach the route's waypoints in order (see `waypoint_tour.md`).

use super::route_geometry::route_waypoints;
use super::{StepContext, Target, TaskSetup, TaskStep};
use crate::gym::registry::TaskParams;
use crate::gym::{EnvError, TaskInfo, TaskKind, TaskParam};
use swarmslam_core::Point2;

/// The parameters of `LandmarkField-v0`.
#[rustfmt::skip]
pub(crate) const PARAMS: &[TaskParam] = &[
    TaskParam::new("reach_radius", 2.0, 0.01, 1e4, false, "m",
        "the current waypoint is reached when the robot comes this close"),
    TaskParam::new("reach_bonus", 1.0, 0.0, 1e6, false, "",
        "reward for each waypoint reached"),
    TaskParam::new("completion_bonus", 5.0, 0.0, 1e6, false, "",
        "extra reward when the last waypoint is reached"),
    TaskParam::new("collision_penalty", 1.0, 0.0, 1e6, false, "1/step",
        "subtracted on every step with a contact"),
    TaskParam::new("distance_weight", 0.05, 0.0, 1e6, false, "1/m",
        "weight w_d of the distance-to-current-waypoint potential"),
    TaskParam::new("step_cost", 0.001, 0.0, 1e6, false, "1/step",
        "subtracted on every step"),
    TaskParam::new("estimate_error_weight", 0.0, 0.0, 1e6, false, "1/(m step)",
        "w_e: subtracts w_e times the estimator's position error every step (needs an estimator)"),
];

/// The registry entry of `LandmarkField-v0`.
pub(crate) const INFO: TaskInfo = TaskInfo {
    kind: TaskKind::LandmarkField,
    id: "swarmslam/LandmarkField-v0",
    default_scenario: "gym_landmark_field.toml",
    max_episode_steps: 1500,
    doc: include_str!("waypoint_tour.md"),
    params: PARAMS,
    // four waypoints × reach_bonus + completion_bonus at the defaults.
    reward_threshold: Some(4.0 * 1.0 + 5.0),
};

/// Per-episode state of the waypoint tour.
#[derive(Clone, Debug)]
pub(crate) struct WaypointTour {
    targets: Vec<Target>,
    /// Index of the current waypoint (`targets.len()` when all are reached).
    next: usize,
    reach_radius: f64,
    reach_bonus: f64,
    completion_bonus: f64,
    collision_penalty: f64,
    w_d: f64,
    step_cost: f64,
    w_e: f64,
    potential: f64,
}

impl WaypointTour {
    /// The tour at the start of an episode.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if the scenario's route has no waypoints, or
    /// `estimate_error_weight > 0` without an estimator.
    pub(crate) fn new(params: &TaskParams, setup: &TaskSetup<'_>) -> Result<Self, EnvError> {
        let targets: Vec<_> = route_waypoints(setup)
            .into_iter()
            .map(|position| Target {
                position,
                visited: false,
            })
            .collect();
        if targets.is_empty() {
            return Err(EnvError::argument(
                "LandmarkField-v0 needs waypoints: give the scenario a route with \
                 kind = \"waypoints\"",
            ));
        }
        let w_e = params.get("estimate_error_weight");
        if w_e > 0.0 && !setup.has_estimator {
            return Err(EnvError::argument(
                "estimate_error_weight > 0 needs an estimator in the loop",
            ));
        }
        let mut s = Self {
            targets,
            next: 0,
            reach_radius: params.get("reach_radius"),
            reach_bonus: params.get("reach_bonus"),
            completion_bonus: params.get("completion_bonus"),
            collision_penalty: params.get("collision_penalty"),
            w_d: params.get("distance_weight"),
            step_cost: params.get("step_cost"),
            w_e,
            potential: 0.0,
        };
        s.potential = s.potential_at(setup.sim.truth().position());
        Ok(s)
    }

    /// `Φ = −w_d · (distance to the current waypoint)`, 0 once all are reached.
    fn potential_at(&self, p: Point2) -> f64 {
        self.targets
            .get(self.next)
            .map_or(0.0, |t| -self.w_d * (t.position - p).norm())
    }

    /// The radius within which a target counts as reached, metres.
    pub(crate) fn reach_radius(&self) -> f64 {
        self.reach_radius
    }

    /// Scores one step (see the docstring's Rewards and Episode End).
    pub(crate) fn step(&mut self, ctx: &StepContext<'_>) -> TaskStep {
        let p = ctx.truth.position();
        let mut reward = -self.step_cost + self.potential_at(p) - self.potential;
        if ctx.collisions > 0 {
            reward -= self.collision_penalty;
        }
        if let Some(e) = ctx.estimate {
            reward -= self.w_e * (e.pose.position() - p).norm();
        }
        while let Some(t) = self.targets.get_mut(self.next) {
            if (t.position - p).norm() > self.reach_radius {
                break;
            }
            t.visited = true;
            self.next += 1;
            reward += self.reach_bonus;
        }
        self.potential = self.potential_at(p);
        let success = self.next == self.targets.len();
        if success {
            reward += self.completion_bonus;
        }
        TaskStep {
            reward,
            terminated: success,
            success,
        }
    }

    /// The waypoints and whether each was reached.
    pub(crate) fn targets(&self) -> &[Target] {
        &self.targets
    }
}
