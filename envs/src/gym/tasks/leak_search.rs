//! `PipelineDistrict-v0`: find the gas leak (see `leak_search.md` for the docstring).

use super::{StepContext, TaskSetup, TaskStep};
use crate::gym::obs::METHANE_SATURATION;
use crate::gym::registry::TaskParams;
use crate::gym::{EnvError, TaskInfo, TaskKind, TaskParam};
use swarmslam_core::Point2;
use swarmslam_sim::sensor::Plume;

/// The parameters of `PipelineDistrict-v0`.
#[rustfmt::skip]
pub(crate) const PARAMS: &[TaskParam] = &[
    TaskParam::new("success_radius", 1.0, 0.01, 1e3, false, "m",
        "a reported position within this distance of the leak is a success"),
    TaskParam::new("dwell_steps", 10.0, 1.0, 1e6, true, "steps",
        "consecutive steps the robot must stay within success_radius to report"),
    TaskParam::new("success_bonus", 10.0, 0.0, 1e6, false, "",
        "reward on the step the leak is reported"),
    TaskParam::new("collision_penalty", 1.0, 0.0, 1e6, false, "1/step",
        "subtracted on every step with a contact"),
    TaskParam::new("concentration_weight", 1.0, 0.0, 1e6, false, "",
        "weight w_c of the log-concentration potential (of the sensed methane reading)"),
    TaskParam::new("concentration_ref", 1.0, 1e-9, 1e9, false, "mg/m^3",
        "reference concentration c_ref of the log-concentration potential"),
    TaskParam::new("distance_weight", 0.0, 0.0, 1e6, false, "1/m",
        "weight w_d of the true distance-to-leak potential (privileged information; off by default)"),
    TaskParam::new("step_cost", 0.005, 0.0, 1e6, false, "1/step",
        "subtracted on every step"),
    TaskParam::new("report_from_estimate", 0.0, 0.0, 1.0, true, "",
        "1: the reported position is the estimator's mean (needs an estimator); 0: the true position"),
];

/// The registry entry of `PipelineDistrict-v0`.
pub(crate) const INFO: TaskInfo = TaskInfo {
    kind: TaskKind::PipelineDistrict,
    id: "swarmslam/PipelineDistrict-v0",
    default_scenario: "gym_pipeline_district.toml",
    max_episode_steps: 1200,
    doc: include_str!("leak_search.md"),
    params: PARAMS,
    // success_bonus at the defaults.
    reward_threshold: Some(10.0),
};

/// Per-episode state of the leak search.
#[derive(Clone, Debug)]
pub(crate) struct LeakSearch {
    plume: Plume,
    success_radius: f64,
    dwell_steps: u32,
    success_bonus: f64,
    collision_penalty: f64,
    w_c: f64,
    c_ref: f64,
    w_d: f64,
    step_cost: f64,
    report_from_estimate: bool,
    /// Potential Φ of the current state.
    potential: f64,
    /// Consecutive steps the reported position has been within the success radius.
    dwell: u32,
}

impl LeakSearch {
    /// The search at the start of an episode.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if the world has no leak (`world.leak.enabled = false` or a
    /// world other than the district), or `report_from_estimate = 1` without an estimator.
    pub(crate) fn new(params: &TaskParams, setup: &TaskSetup<'_>) -> Result<Self, EnvError> {
        let Some(plume) = setup.sim.world().layout.plume.clone() else {
            return Err(EnvError::argument(
                "PipelineDistrict-v0 needs a gas leak: use a pipeline_district world with \
                 world.leak.enabled = true",
            ));
        };
        let report_from_estimate = params.get("report_from_estimate") != 0.0;
        if report_from_estimate && !setup.has_estimator {
            return Err(EnvError::argument(
                "report_from_estimate = 1 needs an estimator in the loop",
            ));
        }
        let mut s = Self {
            plume,
            success_radius: params.get("success_radius"),
            dwell_steps: params.get("dwell_steps") as u32,
            success_bonus: params.get("success_bonus"),
            collision_penalty: params.get("collision_penalty"),
            w_c: params.get("concentration_weight"),
            c_ref: params.get("concentration_ref"),
            w_d: params.get("distance_weight"),
            step_cost: params.get("step_cost"),
            report_from_estimate,
            potential: 0.0,
            dwell: 0,
        };
        s.potential = s.potential_at(setup.methane, setup.sim.truth().position());
        Ok(s)
    }

    /// `Φ = w_c ln(1 + min(m, C_sat)/c_ref) − w_d ‖p − source‖` with the sensed methane reading
    /// `m` and the true position `p` (the distance term is privileged and off by default).
    fn potential_at(&self, methane: f64, p: Point2) -> f64 {
        let c = methane.clamp(0.0, METHANE_SATURATION);
        let distance = if self.w_d > 0.0 {
            self.w_d * (p - self.plume.source).norm()
        } else {
            0.0
        };
        self.w_c * (c / self.c_ref).ln_1p() - distance
    }

    /// Scores one step (see the docstring's Rewards and Episode End).
    pub(crate) fn step(&mut self, ctx: &StepContext<'_>) -> TaskStep {
        let p = ctx.truth.position();
        let phi = self.potential_at(ctx.methane, p);
        let mut reward = phi - self.potential - self.step_cost;
        self.potential = phi;
        if ctx.collisions > 0 {
            reward -= self.collision_penalty;
        }
        let reported = match (self.report_from_estimate, ctx.estimate) {
            (true, Some(e)) => e.pose.position(),
            _ => p,
        };
        if (reported - self.plume.source).norm() <= self.success_radius {
            self.dwell += 1;
        } else {
            self.dwell = 0;
        }
        let success = self.dwell >= self.dwell_steps;
        if success {
            reward += self.success_bonus;
        }
        TaskStep {
            reward,
            terminated: success,
            success,
        }
    }

    /// The leak and the success radius around it.
    pub(crate) fn goal(&self) -> (Point2, f64) {
        (self.plume.source, self.success_radius)
    }
}
