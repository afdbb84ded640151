//! The tasks: reward, termination and targets of each registered environment.
//!
//! Each task file is named after what the agent must do (`leak_search`, `inspection_tour`,
//! `waypoint_tour`, `route_follow`, `active_slam`) and holds its registry entry (`INFO`, with the docstring from
//! the `.md` file of the same name beside it), its parameters and its per-episode state;
//! `route_geometry` holds the route helpers two of them share. [`TaskState`] dispatches to them.

pub(crate) mod active_slam;
#[cfg(test)]
mod active_slam_belief_only;
pub(crate) mod inspection_tour;
pub(crate) mod leak_search;
pub(crate) mod route_follow;
mod route_geometry;
pub(crate) mod waypoint_tour;

use crate::gym::belief::Belief;
use crate::gym::registry::TaskParams;
use crate::gym::{EnvError, TaskKind};
use swarmslam_core::{Point2, Pose2, PoseEstimate};
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;

/// A place the robot has to visit (inspection point, waypoint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Target {
    /// Position, metres.
    pub position: Point2,
    /// Whether it has been visited in this episode.
    pub visited: bool,
}

/// What a task sees after a control step.
pub(crate) struct StepContext<'a> {
    /// True sensor pose at the end of the step.
    pub truth: Pose2,
    /// The estimator's estimate after this step's frame, when one runs.
    pub estimate: Option<&'a PoseEstimate>,
    /// Contacts of the robot with obstacles during the step.
    pub collisions: u32,
    /// The latest methane reading, mg/m³ (0 without a methane sensor).
    pub methane: f64,
    /// The estimator's belief after this step (the active-SLAM tasks only).
    pub belief: Option<&'a Belief>,
}

/// A task's verdict on one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct TaskStep {
    /// Reward of the step.
    pub reward: f64,
    /// The episode reached a terminal state (success, or failure the task defines).
    pub terminated: bool,
    /// The task was accomplished this step.
    pub success: bool,
}

/// What a task needs to know when an episode starts.
pub(crate) struct TaskSetup<'a> {
    /// The freshly built simulation (before its first step).
    pub sim: &'a Simulation,
    /// The physical sections of the scenario.
    pub config: &'a SimConfig,
    /// Whether an estimator runs in the loop.
    pub has_estimator: bool,
    /// The methane reading at the start pose, mg/m³ (0 without a methane sensor).
    pub methane: f64,
    /// The estimator's belief before the first step (the active-SLAM tasks, when an estimator
    /// runs).
    pub belief: Option<&'a Belief>,
}

/// The per-episode state of the selected task.
#[derive(Clone, Debug)]
pub(crate) enum TaskState {
    /// `PipelineDistrict-v0`.
    LeakSearch(leak_search::LeakSearch),
    /// `TransformerTank-v0`.
    InspectionTour(inspection_tour::InspectionTour),
    /// `LandmarkField-v0`.
    WaypointTour(waypoint_tour::WaypointTour),
    /// `Scenario-v0`.
    RouteFollow(route_follow::RouteFollow),
    /// `ActiveSLAM-v0`, `ActiveSLAMDistrict-v0`.
    ActiveSlam(active_slam::ActiveSlam),
}

impl TaskState {
    /// The task's state at the start of an episode.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] when the scenario lacks what the task needs (a leak for the
    /// district task, inspection points for the tank, waypoints for the field) or a parameter
    /// needs an estimator and none runs.
    pub(crate) fn new(
        kind: TaskKind,
        params: &TaskParams,
        setup: &TaskSetup<'_>,
    ) -> Result<Self, EnvError> {
        Ok(match kind {
            TaskKind::PipelineDistrict => {
                TaskState::LeakSearch(leak_search::LeakSearch::new(params, setup)?)
            }
            TaskKind::TransformerTank => {
                TaskState::InspectionTour(inspection_tour::InspectionTour::new(params, setup)?)
            }
            TaskKind::LandmarkField => {
                TaskState::WaypointTour(waypoint_tour::WaypointTour::new(params, setup)?)
            }
            TaskKind::Scenario => {
                TaskState::RouteFollow(route_follow::RouteFollow::new(params, setup)?)
            }
            TaskKind::ActiveSlam | TaskKind::ActiveSlamDistrict => {
                TaskState::ActiveSlam(active_slam::ActiveSlam::new(params, setup)?)
            }
        })
    }

    /// Scores one step.
    pub(crate) fn step(&mut self, ctx: &StepContext<'_>) -> TaskStep {
        match self {
            TaskState::LeakSearch(t) => t.step(ctx),
            TaskState::InspectionTour(t) => t.step(ctx),
            TaskState::WaypointTour(t) => t.step(ctx),
            TaskState::RouteFollow(t) => t.step(ctx),
            TaskState::ActiveSlam(t) => t.step(ctx),
        }
    }

    /// The targets shown in the observation and the picture (empty for tasks without).
    pub(crate) fn targets(&self) -> &[Target] {
        match self {
            TaskState::InspectionTour(t) => t.targets(),
            TaskState::WaypointTour(t) => t.targets(),
            TaskState::LeakSearch(_) | TaskState::RouteFollow(_) | TaskState::ActiveSlam(_) => &[],
        }
    }

    /// The radius within which a target counts as visited, metres (0 without targets).
    pub(crate) fn target_radius(&self) -> f64 {
        match self {
            TaskState::InspectionTour(t) => t.visit_radius(),
            TaskState::WaypointTour(t) => t.reach_radius(),
            TaskState::LeakSearch(_) | TaskState::RouteFollow(_) | TaskState::ActiveSlam(_) => 0.0,
        }
    }

    /// A goal region to draw: `(centre, radius)` (the leak and its success radius).
    pub(crate) fn goal(&self) -> Option<(Point2, f64)> {
        match self {
            TaskState::LeakSearch(t) => Some(t.goal()),
            _ => None,
        }
    }

    /// The route polyline to draw, if the task follows one.
    pub(crate) fn route(&self) -> &[Point2] {
        match self {
            TaskState::RouteFollow(t) => t.route(),
            _ => &[],
        }
    }
}

/// Distance from `p` to the nearest unvisited target, `None` when all are visited.
pub(crate) fn nearest_unvisited(targets: &[Target], p: Point2) -> Option<f64> {
    targets
        .iter()
        .filter(|t| !t.visited)
        .map(|t| (t.position - p).norm())
        .min_by(f64::total_cmp)
}
