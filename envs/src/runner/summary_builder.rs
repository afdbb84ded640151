//! [`SummaryBuilder`]: a run's [`RunSummary`] built one trial record at a time, in trial order, so
//! that a long run's summary needs only a few numbers per trial in memory, not the records
//! (`swarmslam run` streams its records from disk through it). [`RunSummary::of`] is the same
//! builder over the records of a [`RunResult`]: one computation, two ways to feed it.

use super::consistency::NeesAccumulator;
use super::health_summary::HealthAccumulator;
use super::map_counts::{MapCounts, final_map_score};
use super::recovery::RecoveryAccumulator;
use super::{EstimatorSummary, NeesSeries, RunResult, RunSummary, TrialRecord};
use swarmslam_core::Real;
use swarmslam_estimators::metrics::{MapScore, MetricSummary, SquaredErrorSum};

/// What a run's summary and report say besides the trials: the scenario, its seed, the estimators
/// and the trial count planned. [`RunResult::meta`] of a run in memory.
#[derive(Clone, Debug, PartialEq)]
pub struct RunMeta {
    /// Scenario name.
    pub scenario: String,
    /// Base seed of the run.
    pub seed: u64,
    /// Estimator ids, in scenario order.
    pub estimator_ids: Vec<String>,
    /// Per estimator (same order), whether it is offline ([`RunResult::offline`]).
    pub offline: Vec<bool>,
    /// Landmark association gate `d_gate` of the scenario's `[evaluation]`, metres.
    pub d_gate: Real,
    /// The number of trials the run was to have.
    pub trials_planned: u32,
}

impl RunResult {
    /// Everything of the run but its trials and world.
    pub fn meta(&self) -> RunMeta {
        RunMeta {
            scenario: self.scenario.clone(),
            seed: self.seed,
            estimator_ids: self.estimator_ids.clone(),
            offline: self.offline.clone(),
            d_gate: self.d_gate,
            trials_planned: self.trials_planned,
        }
    }
}

/// The summary of a run, fed one trial record at a time in trial order ([`Self::add`]) and read
/// at the end ([`Self::finish`]). It keeps per trial a handful of numbers per estimator, and per
/// evaluation step the running NEES sums and (for particle filters) three health values, never
/// a record.
#[derive(Clone, Debug)]
pub struct SummaryBuilder {
    meta: RunMeta,
    trials_done: Vec<u32>,
    estimators: Vec<EstimatorAccumulator>,
}

/// One estimator's share of a [`SummaryBuilder`].
#[derive(Clone, Debug, Default)]
struct EstimatorAccumulator {
    position: Vec<SquaredErrorSum>,
    heading: Vec<SquaredErrorSum>,
    time: Vec<(f64, usize)>,
    has_map: bool,
    map_scores: Vec<MapScore>,
    counts_evaluations: bool,
    evaluations: Vec<(f64, usize)>,
    nees: NeesAccumulator,
    recovery: RecoveryAccumulator,
    health: HealthAccumulator,
}

impl SummaryBuilder {
    /// An empty summary of the run `meta` describes.
    pub fn new(meta: RunMeta) -> Self {
        let estimators = vec![EstimatorAccumulator::default(); meta.estimator_ids.len()];
        Self {
            meta,
            trials_done: Vec::new(),
            estimators,
        }
    }

    /// Adds the record of one trial (records must come in trial order for the summary to equal
    /// [`RunSummary::of`] of the same run to the bit).
    ///
    /// # Panics
    /// If `record` has fewer estimator tracks than the run has estimators.
    pub fn add(&mut self, record: &TrialRecord) {
        self.trials_done.push(record.trial);
        let d_gate = self.meta.d_gate;
        for (i, acc) in self.estimators.iter_mut().enumerate() {
            let track = &record.estimators[i];
            acc.position.push(record.position_errors(i).collect());
            acc.heading.push(record.heading_errors_deg(i).collect());
            acc.time.push((track.step_time_us, track.steps));
            acc.has_map |= !track.landmarks.is_empty();
            acc.map_scores
                .push(final_map_score(record, i, d_gate, None));
            acc.counts_evaluations |= track.evaluations > 0;
            acc.evaluations
                .push((track.evaluations as f64, record.eval_t.len()));
            acc.nees.add(record, i);
            acc.recovery.add(record, i);
            acc.health.add(record, i);
        }
    }

    /// The trial-averaged NEES of estimator `i` over the trials added (for `report.svg`); `None`
    /// if it never reported a covariance or `i` is out of range.
    pub fn nees_series(&self, i: usize) -> Option<NeesSeries> {
        self.estimators.get(i)?.nees.series()
    }

    /// The summary of the trials added.
    pub fn finish(&self) -> RunSummary {
        let complete = self.trials_done.len() >= self.meta.trials_planned as usize;
        let estimators = self
            .meta
            .estimator_ids
            .iter()
            .zip(&self.estimators)
            .enumerate()
            .map(|(i, (id, acc))| {
                let offline = self.meta.offline.get(i).copied().unwrap_or(false);
                (id.clone(), acc.summary(offline))
            })
            .collect();
        RunSummary {
            scenario: self.meta.scenario.clone(),
            seed: self.meta.seed,
            trials: u32::try_from(self.trials_done.len()).unwrap_or(u32::MAX),
            complete,
            trials_planned: (!complete).then_some(self.meta.trials_planned),
            trials_done: (!complete).then(|| self.trials_done.clone()),
            estimators,
        }
    }
}

impl EstimatorAccumulator {
    fn summary(&self, offline: bool) -> EstimatorSummary {
        let scores = self.has_map.then_some(&self.map_scores);
        let landmark_rmse_m = scores.map(|scores| {
            let per_trial: Vec<SquaredErrorSum> = scores.iter().map(|s| s.squared_error).collect();
            MetricSummary::from_squared_errors(&per_trial)
        });
        EstimatorSummary {
            offline,
            position_rmse_m: MetricSummary::from_squared_errors(&self.position),
            heading_rmse_deg: MetricSummary::from_squared_errors(&self.heading),
            landmark_rmse_m,
            map_counts: scores.map(|s| MapCounts::of(s)),
            nees: self.nees.summary(),
            evals_per_step: self
                .counts_evaluations
                .then(|| MetricSummary::from_sums(&self.evaluations)),
            recovery_s: self.recovery.finish(),
            particle_health: self.health.finish(),
            time_per_step_us: MetricSummary::from_sums(&self.time),
        }
    }
}

impl RunSummary {
    /// Computes the summary of `result` (a [`SummaryBuilder`] fed its trials).
    pub fn of(result: &RunResult) -> Self {
        let mut builder = SummaryBuilder::new(result.meta());
        for t in &result.trials {
            builder.add(t);
        }
        builder.finish()
    }
}
