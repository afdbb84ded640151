//! [`NeesSummary`]: the pose NEES of an estimator over a run against its χ² band (docs/protocols.md
//! docs/estimators.md#metrics; Bar-Shalom, Li & Kirubarajan 2001).

use super::{RunResult, TrialRecord};
use serde::Serialize;
use swarmslam_core::Real;
use swarmslam_estimators::metrics::{NeesBand, pose_nees};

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
        NeesAccumulator::over(result, i).summary()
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
        NeesAccumulator::over(result, i).series()
    }
}

/// The pose NEES of one estimator built one trial at a time, in trial order (a streamed run's
/// summary): per evaluation step the running sum and count of `ε_{k,m}` over the trials, and per
/// trial its mean and median; what [`NeesSeries`] and [`NeesSummary`] are computed from. The sums
/// run in trial order from 0, as
/// [`average_over_trials`](swarmslam_estimators::metrics::average_over_trials) does, so the average is the same to the bit.
#[derive(Clone, Debug, Default)]
pub(crate) struct NeesAccumulator {
    /// Some evaluation covariance was not zero.
    has_cov: bool,
    /// Trials added.
    trials: usize,
    /// `Σ_m ε_{k,m}` over the trials that reached step k.
    sum: Vec<Real>,
    /// The number of those trials.
    count: Vec<usize>,
    /// Times of the evaluation steps of the longest trial (the last of equally long ones).
    t: Vec<Real>,
    /// (trial, step) covariances that needed regularisation.
    regularised: usize,
    /// Per trial, the mean NEES over its steps.
    per_trial_mean: Vec<Option<Real>>,
    /// Per trial, the median NEES over its steps.
    per_trial_median: Vec<Option<Real>>,
    /// One trial's NEES values (a buffer reused from trial to trial).
    scratch: Vec<Real>,
}

impl NeesAccumulator {
    /// The accumulator of estimator `i` over every trial of `result`.
    fn over(result: &RunResult, i: usize) -> Self {
        let mut acc = Self::default();
        for t in &result.trials {
            acc.add(t, i);
        }
        acc
    }

    /// Adds estimator `i`'s NEES in `t`.
    pub(crate) fn add(&mut self, t: &TrialRecord, i: usize) {
        let eval = &t.estimators[i].eval;
        self.has_cov |= eval.iter().any(|e| e.cov.iter().any(|v| *v != 0.0));
        self.trials += 1;
        self.scratch.clear();
        for (truth, est) in t.eval_truth.iter().zip(eval) {
            let n = pose_nees(truth, est);
            self.regularised += usize::from(n.regularised);
            self.scratch.push(n.value);
        }
        if self.scratch.len() > self.sum.len() {
            self.sum.resize(self.scratch.len(), 0.0);
            self.count.resize(self.scratch.len(), 0);
        }
        for (k, v) in self.scratch.iter().enumerate() {
            self.sum[k] += v;
            self.count[k] += 1;
        }
        if t.eval_t.len() >= self.t.len() {
            self.t.clone_from(&t.eval_t);
        }
        self.per_trial_mean.push(finite_mean(&self.scratch));
        self.per_trial_median.push(finite_median(&self.scratch));
    }

    /// The series of the trials added; `None` if no covariance was reported.
    pub(crate) fn series(&self) -> Option<NeesSeries> {
        if !self.has_cov {
            return None;
        }
        Some(NeesSeries {
            t: self.t.clone(),
            average: self
                .sum
                .iter()
                .zip(&self.count)
                .map(|(s, &n)| s / n as Real)
                .collect(),
            band: NeesBand::new(NEES_DOF, self.trials.max(1), NEES_CONFIDENCE),
            regularised: self.regularised,
        })
    }

    /// The summary of the trials added; `None` if no covariance was reported.
    pub(crate) fn summary(&self) -> Option<NeesSummary> {
        let NeesSeries {
            average: avg,
            band,
            regularised,
            ..
        } = self.series()?;
        let fractions = band.classify(&avg);
        let one = NeesBand::new(NEES_DOF, 1, NEES_CONFIDENCE);
        let medians: Vec<Real> = self.per_trial_median.iter().flatten().copied().collect();
        let trials_inside = (!medians.is_empty()).then(|| {
            medians
                .iter()
                .filter(|m| (one.lower..=one.upper).contains(*m))
                .count() as Real
                / medians.len() as Real
        });
        Some(NeesSummary {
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
            per_trial: self.per_trial_mean.clone(),
            per_trial_median: self.per_trial_median.clone(),
            trial_lower: one.lower,
            trial_upper: one.upper,
            trials_inside,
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
