//! The position error over time across trials: one curve and a Monte Carlo band per estimator.

use crate::runner::RunResult;

/// Position error of one estimator against time, aligned across trials by evaluation-step index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ErrorBand {
    /// Times of the evaluation steps, seconds (from the longest trial).
    pub t: Vec<f64>,
    /// With one trial, its error; with several, `RMSE_pos(k) = sqrt(mean_m e²_{k,m})` over the
    /// trials that reached step k (the RMSE-over-time curve of docs/estimators.md#metrics), metres.
    pub centre: Vec<f64>,
    /// Smallest error over the trials at step k, metres.
    pub min: Vec<f64>,
    /// Largest error over the trials at step k, metres.
    pub max: Vec<f64>,
}

impl ErrorBand {
    /// The band of estimator `i` of `result`. Non-finite errors (a diverged estimator) make that
    /// step's values NaN, which the plot skips.
    pub fn of(result: &RunResult, i: usize) -> ErrorBand {
        let longest = result.trials.iter().max_by_key(|t| t.eval_t.len());
        let Some(longest) = longest else {
            return ErrorBand::default();
        };
        let n = longest.eval_t.len();
        let mut sum_sq = vec![0.0; n];
        let mut count = vec![0usize; n];
        let mut min = vec![f64::INFINITY; n];
        let mut max = vec![f64::NEG_INFINITY; n];
        for trial in &result.trials {
            for (k, e) in trial.position_errors(i).enumerate() {
                sum_sq[k] += e * e;
                count[k] += 1;
                // f64::min/max ignore NaN; keep it visible instead.
                min[k] = if e.is_nan() { f64::NAN } else { min[k].min(e) };
                max[k] = if e.is_nan() { f64::NAN } else { max[k].max(e) };
            }
        }
        let centre = sum_sq
            .iter()
            .zip(&count)
            .map(|(s, &c)| {
                if c == 0 {
                    f64::NAN
                } else {
                    (s / c as f64).sqrt()
                }
            })
            .collect();
        ErrorBand {
            t: longest.eval_t.clone(),
            centre,
            min,
            max,
        }
    }
}
