//! [`MapCounts`]: matched, missed and spurious landmarks of the final maps (docs/estimators.md#metrics).

use super::{RunResult, TrialRecord};
use serde::Serialize;
use swarmslam_core::Real;
use swarmslam_estimators::metrics::{
    MapScore, MetricSummary, SeenLandmark, association_for, score_map,
};

/// The final map of estimator `i` in each trial, scored with the metrics' association (by id, or
/// the gated Hungarian assignment with the run's `d_gate`) against `truth`, or against that
/// trial's seen landmarks when `truth` is `None`.
pub fn final_map_scores(
    result: &RunResult,
    i: usize,
    truth: Option<&[SeenLandmark]>,
) -> Vec<MapScore> {
    result
        .trials
        .iter()
        .map(|t| final_map_score(t, i, result.d_gate, truth))
        .collect()
}

/// The final map of estimator `i` in `trial` scored as [`final_map_scores`] scores each trial's.
pub(crate) fn final_map_score(
    trial: &TrialRecord,
    i: usize,
    d_gate: Real,
    truth: Option<&[SeenLandmark]>,
) -> MapScore {
    let map = &trial.estimators[i].landmarks;
    let association = association_for(map, d_gate);
    score_map(
        truth.unwrap_or(&trial.seen_landmarks),
        map,
        association.as_ref(),
    )
}

/// Landmark counts of the final maps (`map_counts` in `summary.json`), each over the trials
/// (`pooled` = `mean`: the mean count per trial; `per_trial` the counts).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MapCounts {
    /// Estimates matched to a true landmark seen at least once.
    pub matched: MetricSummary,
    /// True landmarks seen at least once but unmatched.
    pub missed: MetricSummary,
    /// Estimates matched to no true landmark.
    pub spurious: MetricSummary,
}

impl MapCounts {
    /// The counts of the scores of [`final_map_scores`].
    pub fn of(scores: &[MapScore]) -> Self {
        let summary = |count: fn(&MapScore) -> usize| {
            let per: Vec<(f64, usize)> = scores.iter().map(|s| (count(s) as f64, 1)).collect();
            MetricSummary::from_sums(&per)
        };
        Self {
            matched: summary(MapScore::matched),
            missed: summary(|s| s.missed),
            spurious: summary(|s| s.spurious),
        }
    }
}
