//! [`NeesSummary`]: the pose NEES of an estimator over a run against its χ² band (docs/protocols.md
//! docs/estimators.md#metrics; Bar-Shalom, Li & Kirubarajan 2001).

use super::RunResult;
use serde::Serialize;
use swarmslam_core::Real;
use swarmslam_estimators::metrics::{NeesBand, average_over_trials, pose_nees};

/// Confidence of the two-sided band of the trial-averaged NEES (docs/estimators.md#metrics: 95 %).
pub const NEES_CONFIDENCE: Real = 0.95;
/// Degrees of freedom of the pose NEES `(x, y, θ)`.
pub const NEES_DOF: usize = 3;

/// The pose NEES of one estimator (`nees` in `summary.json`).
///
/// At every evaluation step k, `ε̄_k = (1/M) Σ_m ε_{k,m}` is the NEES averaged over the M trials
/// (over the trials that reached step k when their lengths differ); the filter is consistent at
/// 95 % where `ε̄_k` lies in `[χ²_{0.025}(3M)/M, χ²_{0.975}(3M)/M]`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NeesSummary {
    /// State dimension n (3: position and heading).
    pub dof: usize,
    /// Lower bound of the band (below: pessimistic).
    pub lower: Real,
    /// Upper bound of the band (above: overconfident).
    pub upper: Real,
    /// Mean over the evaluation steps of `ε̄_k` (finite values; `None` if there are none).
    pub mean: Option<Real>,
    /// Median over the evaluation steps of `ε̄_k` (finite values): robust to the huge values of
    /// collapsed, regularised covariances that dominate the mean.
    pub median: Option<Real>,
    /// Fraction of the steps with `ε̄_k` inside the band.
    pub inside: Real,
    /// Fraction of the steps with `ε̄_k` above the band.
    pub above: Real,
    /// Fraction of the steps with `ε̄_k` below the band.
    pub below: Real,
    /// Steps left out of the fractions because `ε̄_k` is not a number.
    pub nan_steps: usize,
    /// How many (trial, step) covariances were not positive definite and needed the
    /// regularisation `diag(1e-6, 1e-6, 1e-8)` (docs/estimators.md#metrics).
    pub regularised: usize,
    /// Per trial, the mean NEES over its evaluation steps (`None` without a finite value).
    pub per_trial: Vec<Option<Real>>,
    /// Per trial, the median NEES over its evaluation steps (`None` without a finite value): one
    /// collapsed trial cannot move the others' medians.
    pub per_trial_median: Vec<Option<Real>>,
    /// The band a single trial's NEES falls in with [`NEES_CONFIDENCE`] when the filter is
    /// consistent: `[χ²_{0.025}(3), χ²_{0.975}(3)]`, lower bound.
    pub trial_lower: Real,
    /// Upper bound of the one-trial band.
    pub trial_upper: Real,
    /// Fraction of the trials (with a finite median) whose median lies inside the one-trial band;
    /// `None` if no trial has one.
    pub trials_inside: Option<Real>,
}

impl NeesSummary {
    /// The NEES summary of estimator `i` of `result`; `None` if it never reports a covariance
    /// (every evaluation covariance zero: NEES is meaningless for it).
    pub fn of(result: &RunResult, i: usize) -> Option<Self> {
        let NeesSeries {
            per_trial: per_trial_series,
            average: avg,
            band,
            regularised,
            ..
        } = NeesSeries::of(result, i)?;
        let fractions = band.classify(&avg);
        let one = NeesBand::new(NEES_DOF, 1, NEES_CONFIDENCE);
        let per_trial_median: Vec<Option<Real>> =
            per_trial_series.iter().map(|s| finite_median(s)).collect();
        let medians: Vec<Real> = per_trial_median.iter().flatten().copied().collect();
        let trials_inside = (!medians.is_empty()).then(|| {
            medians
                .iter()
                .filter(|m| (one.lower..=one.upper).contains(*m))
                .count() as Real
                / medians.len() as Real
        });
        Some(Self {
            dof: NEES_DOF,
            lower: band.lower,
            upper: band.upper,
            mean: finite_mean(&avg),
            median: finite_median(&avg),
            inside: fractions.inside,
            above: fractions.above,
            below: fractions.below,
            nan_steps: fractions.nan,
            regularised,
            per_trial: per_trial_series.iter().map(|s| finite_mean(s)).collect(),
            per_trial_median,
            trial_lower: one.lower,
            trial_upper: one.upper,
            trials_inside,
        })
    }

    /// The median over the trials of the per-trial median NEES (`None` without one).
    pub fn trial_median(&self) -> Option<Real> {
        let medians: Vec<Real> = self.per_trial_median.iter().flatten().copied().collect();
        finite_median(&medians)
    }

    /// Fraction of the trials (with a finite median) whose median lies above the one-trial band
    /// (overconfident); `None` if no trial has one.
    pub fn trials_above(&self) -> Option<Real> {
        let medians: Vec<Real> = self.per_trial_median.iter().flatten().copied().collect();
        (!medians.is_empty()).then(|| {
            medians.iter().filter(|m| **m > self.trial_upper).count() as Real
                / medians.len() as Real
        })
    }
}

/// The pose NEES of one estimator at every evaluation step: per trial, and averaged over the
/// trials (ANEES) with its χ² band; what [`NeesSummary`] summarises and `report.svg` plots.
#[derive(Clone, Debug, PartialEq)]
pub struct NeesSeries {
    /// Times of the evaluation steps of the longest trial, seconds.
    pub t: Vec<Real>,
    /// `ε_{k,m}` per trial m and evaluation step k.
    pub per_trial: Vec<Vec<Real>>,
    /// `ε̄_k`, the average over the trials that reached step k.
    pub average: Vec<Real>,
    /// The 95 % band of `ε̄_k` for the run's trial count.
    pub band: NeesBand,
    /// (trial, step) covariances that needed regularisation.
    pub regularised: usize,
}

impl NeesSeries {
    /// The series of estimator `i` of `result`; `None` if it never reports a covariance.
    pub fn of(result: &RunResult, i: usize) -> Option<Self> {
        let has_cov = result.trials.iter().any(|t| {
            t.estimators[i]
                .eval
                .iter()
                .any(|e| e.cov.iter().any(|v| *v != 0.0))
        });
        if !has_cov {
            return None;
        }
        let mut regularised = 0usize;
        let per_trial: Vec<Vec<Real>> = result
            .trials
            .iter()
            .map(|t| {
                t.eval_truth
                    .iter()
                    .zip(&t.estimators[i].eval)
                    .map(|(truth, est)| {
                        let n = pose_nees(truth, est);
                        regularised += usize::from(n.regularised);
                        n.value
                    })
                    .collect()
            })
            .collect();
        let average = average_over_trials(&per_trial);
        let t = result
            .trials
            .iter()
            .max_by_key(|t| t.eval_t.len())
            .map(|t| t.eval_t.clone())
            .unwrap_or_default();
        Some(Self {
            t,
            per_trial,
            average,
            band: NeesBand::new(NEES_DOF, result.trials.len().max(1), NEES_CONFIDENCE),
            regularised,
        })
    }
}

/// Mean of the finite values, `None` if there are none.
fn finite_mean(values: &[Real]) -> Option<Real> {
    let (s, n) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    (n > 0).then(|| s / n as Real)
}

/// Median of the finite values (the mean of the two middle ones for an even count), `None` if
/// there are none.
pub(crate) fn finite_median(values: &[Real]) -> Option<Real> {
    let mut v: Vec<Real> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(Real::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}
