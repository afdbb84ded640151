//! The position error over time across trials: one curve and a Monte Carlo band per estimator.

use crate::runner::{RunResult, TrialRecord};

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
        let mut acc = ErrorBandAccumulator::default();
        for trial in &result.trials {
            acc.add(trial, i);
        }
        acc.finish()
    }
}

/// [`ErrorBand`] built one trial at a time, in trial order (a streamed run's report): per
/// evaluation step the running sum of squares, count, minimum and maximum.
#[derive(Clone, Debug, Default)]
pub(crate) struct ErrorBandAccumulator {
    /// Times of the evaluation steps of the longest trial (the last of equally long ones).
    t: Vec<f64>,
    sum_sq: Vec<f64>,
    count: Vec<usize>,
    min: Vec<f64>,
    max: Vec<f64>,
}

impl ErrorBandAccumulator {
    /// Adds estimator `i`'s position errors in `trial`.
    pub(crate) fn add(&mut self, trial: &TrialRecord, i: usize) {
        if trial.eval_t.len() >= self.t.len() {
            self.t.clone_from(&trial.eval_t);
        }
        for (k, e) in trial.position_errors(i).enumerate() {
            if k == self.sum_sq.len() {
                self.grow(k + 1);
            }
            self.sum_sq[k] += e * e;
            self.count[k] += 1;
            // f64::min/max ignore NaN; keep it visible instead.
            self.min[k] = if e.is_nan() {
                f64::NAN
            } else {
                self.min[k].min(e)
            };
            self.max[k] = if e.is_nan() {
                f64::NAN
            } else {
                self.max[k].max(e)
            };
        }
    }

    /// Resizes the per-step sums to `n` steps, new steps empty.
    fn grow(&mut self, n: usize) {
        self.sum_sq.resize(n, 0.0);
        self.count.resize(n, 0);
        self.min.resize(n, f64::INFINITY);
        self.max.resize(n, f64::NEG_INFINITY);
    }

    /// The band of the trials added, over the steps of the longest.
    pub(crate) fn finish(mut self) -> ErrorBand {
        // To the steps of the longest trial (resize grows or truncates).
        self.grow(self.t.len());
        let centre = self
            .sum_sq
            .iter()
            .zip(&self.count)
            .map(|(s, &c)| {
                if c == 0 {
                    f64::NAN
                } else {
                    (s / c as f64).sqrt()
                }
            })
            .collect();
        ErrorBand {
            t: self.t,
            centre,
            min: self.min,
            max: self.max,
        }
    }
}
