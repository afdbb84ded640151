//! `errors.csv`: the position and heading error of every estimator at every evaluation step.

use crate::runner::{RunResult, TrialRecord};
use std::fmt::Write;

/// The CSV header line.
pub const ERRORS_CSV_HEADER: &str = "trial,t,estimator,position_error_m,heading_error_deg\n";

/// One row per (trial, evaluation step, estimator), in that order (estimators in scenario order);
/// errors as in [`crate::runner::TrialRecord::position_errors`] and
/// [`crate::runner::TrialRecord::heading_errors_deg`], nine decimals.
pub fn errors_csv(result: &RunResult) -> String {
    let mut s = String::from(ERRORS_CSV_HEADER);
    for trial in &result.trials {
        push_error_rows(&mut s, trial, &result.estimator_ids);
    }
    s
}

/// Appends the rows of `trial` (a run with estimators `ids`) to `s`: what [`errors_csv`] writes
/// for it.
pub(crate) fn push_error_rows(s: &mut String, trial: &TrialRecord, ids: &[String]) {
    let position: Vec<Vec<f64>> = (0..ids.len())
        .map(|i| trial.position_errors(i).collect())
        .collect();
    let heading: Vec<Vec<f64>> = (0..ids.len())
        .map(|i| trial.heading_errors_deg(i).collect())
        .collect();
    for (k, t) in trial.eval_t.iter().enumerate() {
        for (i, id) in ids.iter().enumerate() {
            // Writing to a String cannot fail.
            let _ = writeln!(
                s,
                "{},{t:.9},{id},{:.9},{:.9}",
                trial.trial, position[i][k], heading[i][k]
            );
        }
    }
}
