//! `Scenario-v0`: any scenario file; reward = progress along its route (see `route_follow.md`).

use super::route_geometry::{Polyline, route_waypoints};
use super::{StepContext, TaskSetup, TaskStep};
use crate::gym::registry::TaskParams;
use crate::gym::{EnvError, TaskInfo, TaskKind, TaskParam};
use swarmslam_core::Point2;

/// The parameters of `Scenario-v0`.
#[rustfmt::skip]
pub(crate) const PARAMS: &[TaskParam] = &[
    TaskParam::new("progress_weight", 1.0, 0.0, 1e6, false, "1/m",
        "reward per metre of new progress along the route"),
    TaskParam::new("corridor", 2.0, 0.01, 1e4, false, "m",
        "progress counts only while the robot is within this distance of the route"),
    TaskParam::new("finish_tolerance", 1.0, 0.0, 1e4, false, "m",
        "the route is complete once progress is within this distance of its end"),
    TaskParam::new("collision_penalty", 0.0, 0.0, 1e6, false, "1/step",
        "subtracted on every step with a contact"),
];

/// The registry entry of `Scenario-v0`.
pub(crate) const INFO: TaskInfo = TaskInfo {
    kind: TaskKind::Scenario,
    id: "swarmslam/Scenario-v0",
    default_scenario: "gym_landmark_field.toml",
    max_episode_steps: 2000,
    doc: include_str!("route_follow.md"),
    params: PARAMS,
    reward_threshold: None,
};

/// Per-episode state of route following.
#[derive(Clone, Debug)]
pub(crate) struct RouteFollow {
    route: Polyline,
    /// Best arc length reached so far, metres.
    progress: f64,
    weight: f64,
    corridor: f64,
    finish_tolerance: f64,
    collision_penalty: f64,
}

impl RouteFollow {
    /// Route following at the start of an episode: the polyline from the start position through
    /// the route's waypoints (empty for script and external routes).
    ///
    /// # Errors
    /// None at present; kept fallible like the other tasks.
    pub(crate) fn new(params: &TaskParams, setup: &TaskSetup<'_>) -> Result<Self, EnvError> {
        let waypoints = route_waypoints(setup);
        let route = if waypoints.is_empty() {
            Polyline::default()
        } else {
            let mut pts: Vec<Point2> = Vec::with_capacity(waypoints.len() + 1);
            pts.push(setup.sim.initial_pose().position());
            pts.extend(waypoints);
            Polyline::new(pts)
        };
        Ok(Self {
            route,
            progress: 0.0,
            weight: params.get("progress_weight"),
            corridor: params.get("corridor"),
            finish_tolerance: params.get("finish_tolerance"),
            collision_penalty: params.get("collision_penalty"),
        })
    }

    /// Scores one step (see the docstring's Rewards and Episode End).
    pub(crate) fn step(&mut self, ctx: &StepContext<'_>) -> TaskStep {
        let mut reward = 0.0;
        if ctx.collisions > 0 {
            reward -= self.collision_penalty;
        }
        let p = ctx.truth.position();
        // Search a window around the progress so far: a route that passes the same place twice
        // (loops, out-and-back legs) is credited leg by leg, never by skipping ahead.
        let lo = self.progress - self.corridor;
        let hi = self.progress + 2.0 * self.corridor + 1.0;
        if let Some((s, d)) = self.route.project_window(p, lo, hi)
            && d <= self.corridor
            && s > self.progress
        {
            reward += self.weight * (s - self.progress);
            self.progress = s;
        }
        let success = !self.route.points().is_empty()
            && self.progress >= self.route.length() - self.finish_tolerance;
        TaskStep {
            reward,
            terminated: success,
            success,
        }
    }

    /// The route polyline (start first).
    pub(crate) fn route(&self) -> &[Point2] {
        self.route.points()
    }
}
