//! `trial-NNN/<id>_landmarks.csv`: an estimator's final map in one trial, each landmark with its
//! covariance and the true landmark the metrics paired it with.

use crate::runner::{RunResult, TrialRecord};
use std::fmt::Write;
use swarmslam_estimators::metrics::association_for;

/// The CSV header line.
pub const LANDMARKS_CSV_HEADER: &str =
    "landmark_id,x,y,cov_xx,cov_xy,cov_yy,truth_id,truth_x,truth_y,error_m\n";

/// True if estimator `i` returned a non-empty map in some trial (then every trial gets its
/// `<id>_landmarks.csv`, header-only where its map is empty).
pub fn has_map(result: &RunResult, i: usize) -> bool {
    result
        .trials
        .iter()
        .any(|t| !t.estimators[i].landmarks.is_empty())
}

/// Per estimator of `result`, whether it returns a map ([`has_map`]).
pub(crate) fn map_flags(result: &RunResult) -> Vec<bool> {
    (0..result.estimator_ids.len())
        .map(|i| has_map(result, i))
        .collect()
}

/// One row per landmark of estimator `i`'s final map in `trial`, in the estimator's order:
/// its id (empty when the estimator does not know ids), mean (m) and covariance entries (m²),
/// then the paired true landmark — by id, or by the gated Hungarian assignment with `d_gate`
/// metres, as for `landmark_rmse_m` — with its position and the distance to it (m); the truth
/// columns are empty for a spurious estimate. Nine decimals.
///
/// # Panics
/// If `i` is not an index into [`TrialRecord::estimators`].
pub fn landmarks_csv(trial: &TrialRecord, i: usize, d_gate: f64) -> String {
    let map = &trial.estimators[i].landmarks;
    let association = association_for(map, d_gate);
    let mut pairs = Vec::new();
    association.associate(&trial.seen_landmarks, map, &mut pairs);
    let mut truth_of = vec![None; map.len()];
    for &(t, j) in &pairs {
        truth_of[j] = Some(t);
    }
    let mut s = String::from(LANDMARKS_CSV_HEADER);
    for (l, truth) in map.iter().zip(truth_of) {
        let id = l.id.map_or_else(String::new, |id| id.to_string());
        // Writing to a String cannot fail.
        let _ = write!(
            s,
            "{id},{:.9},{:.9},{:.9},{:.9},{:.9},",
            l.mean.x,
            l.mean.y,
            l.cov[(0, 0)],
            0.5 * (l.cov[(0, 1)] + l.cov[(1, 0)]),
            l.cov[(1, 1)]
        );
        match truth.map(|t| &trial.seen_landmarks[t]) {
            Some(t) => {
                let _ = writeln!(
                    s,
                    "{},{:.9},{:.9},{:.9}",
                    t.id,
                    t.position.x,
                    t.position.y,
                    (l.mean - t.position).norm()
                );
            }
            None => s.push_str(",,,\n"),
        }
    }
    s
}
