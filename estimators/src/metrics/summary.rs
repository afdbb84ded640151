//! Monte Carlo summaries of a per-trial metric: pooled value, mean ± sd over trials, per-trial list.

use super::SquaredErrorSum;
use serde::{Deserialize, Serialize};
use swarmslam_core::Real;

/// A metric summarised over the trials of a run (docs/models.md#seeding-and-monte-carlo-trials, docs/estimators.md#metrics).
///
/// Every value is finite or `None` (`null` in JSON):
/// - a trial with no samples (no evaluation step, no matched landmark) has `per_trial = None` and is
///   left out of `mean` and `std`;
/// - a trial whose value is not finite (a diverged estimator) also has `per_trial = None`, and it
///   makes `pooled`, `mean` and `std` all `None`: an average that silently skipped a divergence
///   would flatter the estimator.
///
/// `std` is the sample standard deviation (denominator M − 1), `None` with fewer than two values.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MetricSummary {
    /// The pooled statistic over every trial and step (the headline scalar, D12).
    pub pooled: Option<Real>,
    /// Mean of the per-trial values.
    pub mean: Option<Real>,
    /// Sample standard deviation of the per-trial values.
    pub std: Option<Real>,
    /// One value per trial, in trial order.
    pub per_trial: Vec<Option<Real>>,
}

/// One trial's value before summarising.
#[derive(Clone, Copy, Debug)]
enum TrialValue {
    /// No samples in this trial.
    Empty,
    /// A value, possibly non-finite.
    Value(Real),
}

impl MetricSummary {
    /// Summarises an RMSE: per trial `sqrt(Σe²/n)`, pooled `sqrt(Σ_m Σe² / Σ_m n)`.
    pub fn from_squared_errors(trials: &[SquaredErrorSum]) -> Self {
        let values = trials.iter().map(|t| {
            if t.count == 0 {
                TrialValue::Empty
            } else {
                TrialValue::Value((t.sum / t.count as Real).sqrt())
            }
        });
        let total = trials
            .iter()
            .fold(SquaredErrorSum::default(), |a, b| a.merged(*b));
        let pooled = (total.count > 0).then(|| (total.sum / total.count as Real).sqrt());
        Self::summarise(values, pooled)
    }

    /// Summarises a mean: per trial `Σx/n` from `(Σx, n)` pairs, pooled `Σ_m Σx / Σ_m n`.
    pub fn from_sums(trials: &[(Real, usize)]) -> Self {
        let values = trials.iter().map(|&(sum, n)| {
            if n == 0 {
                TrialValue::Empty
            } else {
                TrialValue::Value(sum / n as Real)
            }
        });
        let (sum, n) = trials
            .iter()
            .fold((0.0, 0usize), |(s, c), &(x, k)| (s + x, c + k));
        let pooled = (n > 0).then(|| sum / n as Real);
        Self::summarise(values, pooled)
    }

    fn summarise(values: impl Iterator<Item = TrialValue>, pooled: Option<Real>) -> Self {
        let mut per_trial = Vec::new();
        let mut present = Vec::new();
        let mut diverged = false;
        for v in values {
            match v {
                TrialValue::Empty => per_trial.push(None),
                TrialValue::Value(x) if x.is_finite() => {
                    per_trial.push(Some(x));
                    present.push(x);
                }
                TrialValue::Value(_) => {
                    per_trial.push(None);
                    diverged = true;
                }
            }
        }
        if diverged {
            return Self {
                pooled: None,
                mean: None,
                std: None,
                per_trial,
            };
        }
        let (mean, std) = mean_and_sample_std(&present);
        Self {
            pooled: pooled.filter(|p| p.is_finite()),
            mean,
            std,
            per_trial,
        }
    }
}

/// Mean and sample standard deviation (denominator n − 1) of `values`.
///
/// The mean is `None` for an empty slice, the standard deviation for fewer than two values.
pub fn mean_and_sample_std(values: &[Real]) -> (Option<Real>, Option<Real>) {
    let n = values.len();
    if n == 0 {
        return (None, None);
    }
    let mean = values.iter().sum::<Real>() / n as Real;
    if n < 2 {
        return (Some(mean), None);
    }
    let var = values.iter().map(|x| (x - mean).powi(2)).sum::<Real>() / (n - 1) as Real;
    (Some(mean), Some(var.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn acc(errors: &[Real]) -> SquaredErrorSum {
        errors.iter().copied().collect()
    }

    #[test]
    fn rmse_summary_of_two_trials() {
        let s = MetricSummary::from_squared_errors(&[acc(&[3.0, 4.0]), acc(&[1.0])]);
        let t0 = 12.5f64.sqrt();
        assert_relative_eq!(s.per_trial[0].unwrap(), t0, epsilon = 1e-12);
        assert_relative_eq!(s.per_trial[1].unwrap(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(s.pooled.unwrap(), (26.0f64 / 3.0).sqrt(), epsilon = 1e-12);
        assert_relative_eq!(s.mean.unwrap(), (t0 + 1.0) / 2.0, epsilon = 1e-12);
        // Sample sd of two values a, b is |a − b| / √2.
        assert_relative_eq!(s.std.unwrap(), (t0 - 1.0) / 2f64.sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn empty_trials_are_skipped_and_divergence_poisons() {
        let s = MetricSummary::from_squared_errors(&[acc(&[2.0]), acc(&[])]);
        assert_eq!(s.per_trial, vec![Some(2.0), None]);
        assert_eq!((s.pooled, s.mean, s.std), (Some(2.0), Some(2.0), None));

        let s = MetricSummary::from_squared_errors(&[acc(&[2.0]), acc(&[f64::NAN])]);
        assert_eq!(s.per_trial, vec![Some(2.0), None]);
        assert_eq!((s.pooled, s.mean, s.std), (None, None, None));

        let s = MetricSummary::from_squared_errors(&[]);
        assert_eq!(s, MetricSummary::default());
    }

    #[test]
    fn mean_summary_pools_by_count() {
        // 10 µs over 2 steps and 40 µs over 2 steps: per trial 5 and 20, pooled 50 / 4.
        let s = MetricSummary::from_sums(&[(10.0, 2), (40.0, 2), (0.0, 0)]);
        assert_eq!(s.per_trial, vec![Some(5.0), Some(20.0), None]);
        assert_relative_eq!(s.pooled.unwrap(), 12.5, epsilon = 1e-12);
        assert_relative_eq!(s.mean.unwrap(), 12.5, epsilon = 1e-12);
        assert_relative_eq!(s.std.unwrap(), 15.0 / 2f64.sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn serialises_missing_values_as_null() {
        let s = MetricSummary::from_squared_errors(&[acc(&[])]);
        let json = serde_json::to_string(&s).unwrap();
        assert_eq!(
            json,
            r#"{"pooled":null,"mean":null,"std":null,"per_trial":[null]}"#
        );
    }

    #[test]
    fn sample_std_matches_the_textbook_value() {
        let (m, s) = mean_and_sample_std(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]);
        assert_relative_eq!(m.unwrap(), 5.0, epsilon = 1e-12);
        assert_relative_eq!(s.unwrap(), (32.0f64 / 7.0).sqrt(), epsilon = 1e-12);
        assert_eq!(mean_and_sample_std(&[]), (None, None));
    }
}
