//! `TransformerTank-v0`: visit every inspection point (see `inspection_tour.md`).

use super::{StepContext, Target, TaskSetup, TaskStep, nearest_unvisited};
use crate::gym::registry::TaskParams;
use crate::gym::{EnvError, TaskInfo, TaskKind, TaskParam};
use swarmslam_core::Point2;

/// The parameters of `TransformerTank-v0`.
#[rustfmt::skip]
pub(crate) const PARAMS: &[TaskParam] = &[
    TaskParam::new("visit_radius", 0.15, 0.001, 100.0, false, "m",
        "an inspection point counts as visited when the robot's centre comes this close"),
    TaskParam::new("visit_bonus", 1.0, 0.0, 1e6, false, "",
        "reward for each newly visited point"),
    TaskParam::new("completion_bonus", 5.0, 0.0, 1e6, false, "",
        "extra reward when the last point is visited"),
    TaskParam::new("collision_penalty", 0.5, 0.0, 1e6, false, "1/step",
        "subtracted on every step with a wall or obstacle contact"),
    TaskParam::new("distance_weight", 0.5, 0.0, 1e6, false, "1/m",
        "weight w_d of the distance-to-nearest-unvisited-point potential"),
    TaskParam::new("step_cost", 0.001, 0.0, 1e6, false, "1/step",
        "subtracted on every step"),
];

/// The registry entry of `TransformerTank-v0`.
pub(crate) const INFO: TaskInfo = TaskInfo {
    kind: TaskKind::TransformerTank,
    id: "swarmslam/TransformerTank-v0",
    default_scenario: "gym_transformer_tank.toml",
    max_episode_steps: 4000,
    doc: include_str!("inspection_tour.md"),
    params: PARAMS,
    // four inspection points × visit_bonus + completion_bonus at the defaults.
    reward_threshold: Some(4.0 * 1.0 + 5.0),
};

/// Per-episode state of the inspection tour.
#[derive(Clone, Debug)]
pub(crate) struct InspectionTour {
    targets: Vec<Target>,
    visit_radius: f64,
    visit_bonus: f64,
    completion_bonus: f64,
    collision_penalty: f64,
    w_d: f64,
    step_cost: f64,
    potential: f64,
}

impl InspectionTour {
    /// The tour at the start of an episode: every point of `layout.inspection_points` unvisited.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if the world has no inspection points.
    pub(crate) fn new(params: &TaskParams, setup: &TaskSetup<'_>) -> Result<Self, EnvError> {
        let targets: Vec<_> = setup
            .sim
            .world()
            .layout
            .inspection_points
            .iter()
            .map(|&position| Target {
                position,
                visited: false,
            })
            .collect();
        if targets.is_empty() {
            return Err(EnvError::argument(
                "TransformerTank-v0 needs inspection points: use a transformer_tank world",
            ));
        }
        let mut s = Self {
            targets,
            visit_radius: params.get("visit_radius"),
            visit_bonus: params.get("visit_bonus"),
            completion_bonus: params.get("completion_bonus"),
            collision_penalty: params.get("collision_penalty"),
            w_d: params.get("distance_weight"),
            step_cost: params.get("step_cost"),
            potential: 0.0,
        };
        s.potential = s.potential_at(setup.sim.truth().position());
        Ok(s)
    }

    /// `Φ = −w_d · (distance to the nearest unvisited point)`, 0 once all are visited.
    fn potential_at(&self, p: Point2) -> f64 {
        nearest_unvisited(&self.targets, p).map_or(0.0, |d| -self.w_d * d)
    }

    /// The radius within which a target counts as reached, metres.
    pub(crate) fn visit_radius(&self) -> f64 {
        self.visit_radius
    }

    /// Scores one step (see the docstring's Rewards and Episode End).
    pub(crate) fn step(&mut self, ctx: &StepContext<'_>) -> TaskStep {
        let p = ctx.truth.position();
        let mut reward = -self.step_cost;
        if ctx.collisions > 0 {
            reward -= self.collision_penalty;
        }
        // Shaping on the old target set first, then the visits (whose bonus replaces the
        // potential's jump to the next point).
        let before = self.potential_at(p);
        reward += before - self.potential;
        for t in &mut self.targets {
            if !t.visited && (t.position - p).norm() <= self.visit_radius {
                t.visited = true;
                reward += self.visit_bonus;
            }
        }
        self.potential = self.potential_at(p);
        let success = self.targets.iter().all(|t| t.visited);
        if success {
            reward += self.completion_bonus;
        }
        TaskStep {
            reward,
            terminated: success,
            success,
        }
    }

    /// The inspection points and whether each was visited.
    pub(crate) fn targets(&self) -> &[Target] {
        &self.targets
    }
}
