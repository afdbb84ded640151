//! [`RunResult`]: the records of every trial of a run, and the errors derived from them.

use super::{RunSummary, TrialRecord};
use crate::scenario::Scenario;
use swarmslam_core::Real;
use swarmslam_estimators::metrics::{heading_error, position_error};
use swarmslam_sim::WorldLayout;

/// Everything a run produced, in memory: what the outputs, the Python package and the inspector
/// read. Computing the summary ([`Self::summary`]) or writing files never reruns anything.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// Scenario name.
    pub scenario: String,
    /// Base seed of the run.
    pub seed: u64,
    /// Estimator ids, in scenario order (the order of [`TrialRecord::estimators`]).
    pub estimator_ids: Vec<String>,
    /// Per estimator (same order), whether it is offline and revised its estimates after the run
    /// (the `smoother`: a reference, not a filter).
    pub offline: Vec<bool>,
    /// Landmark association gate `d_gate` of the scenario's `[evaluation]`, metres.
    pub d_gate: Real,
    /// One record per trial, in trial order (of a cancelled run: the finished trials only).
    pub trials: Vec<TrialRecord>,
    /// The number of trials the run was to have: `trials.len()` unless it was cancelled.
    pub trials_planned: u32,
    /// Trial 0's world (obstacles, landmarks, bounds), for drawing.
    pub world: WorldLayout,
}

impl RunResult {
    /// Wraps the trial records of a run of `scenario`.
    pub fn new(scenario: &Scenario, trials: Vec<TrialRecord>, world: WorldLayout) -> Self {
        Self {
            scenario: scenario.name().to_owned(),
            seed: scenario.seed(),
            estimator_ids: scenario
                .estimators()
                .iter()
                .map(|e| e.id().to_owned())
                .collect(),
            offline: scenario
                .estimators()
                .iter()
                .map(|e| e.kind.is_offline())
                .collect(),
            d_gate: scenario.file().evaluation.d_gate,
            trials_planned: u32::try_from(trials.len()).unwrap_or(u32::MAX),
            trials,
            world,
        }
    }

    /// True unless the run was cancelled before every planned trial finished.
    pub fn is_complete(&self) -> bool {
        self.trials.len() >= self.trials_planned as usize
    }

    /// The metric summary of the run (docs/estimators.md#metrics).
    pub fn summary(&self) -> RunSummary {
        RunSummary::of(self)
    }

    /// [`Self::summary`] as pretty-printed JSON with a final newline (the `summary.json` file).
    pub fn summary_json(&self) -> String {
        self.summary().to_json()
    }
}

impl TrialRecord {
    /// Position errors `‖p̂ − p‖` of estimator `estimator` at the evaluation steps, metres.
    ///
    /// # Panics
    /// If `estimator` is not an index into [`Self::estimators`].
    pub fn position_errors(&self, estimator: usize) -> impl Iterator<Item = Real> + '_ {
        self.eval_truth
            .iter()
            .zip(&self.estimators[estimator].eval)
            .map(|(t, e)| position_error(t, &e.pose))
    }

    /// Wrapped heading errors `wrap(θ̂ − θ)` of estimator `estimator` at the evaluation steps, degrees.
    ///
    /// # Panics
    /// If `estimator` is not an index into [`Self::estimators`].
    pub fn heading_errors_deg(&self, estimator: usize) -> impl Iterator<Item = Real> + '_ {
        self.eval_truth
            .iter()
            .zip(&self.estimators[estimator].eval)
            .map(|(t, e)| heading_error(t, &e.pose).to_degrees())
    }
}
