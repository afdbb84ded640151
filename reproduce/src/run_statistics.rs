//! Numbers the reports need beyond [`swarmslam_envs::runner::RunSummary`], computed from the trial records:
//! map counts, key-landmark errors, per-step error profiles, and paired comparisons of two estimators on the same trials (D1).

use swarmslam_core::Real;
use swarmslam_envs::runner::{RunResult, final_map_scores};
use swarmslam_estimators::metrics::{MetricSummary, SeenLandmark, mean_and_sample_std};

/// The index of estimator `id` in `result`.
pub fn index_of(result: &RunResult, id: &str) -> Option<usize> {
    result.estimator_ids.iter().position(|e| e == id)
}

/// Mean over trials of the final map's counts: `(estimated, matched, missed, spurious)`, with
/// the association the metrics use (by id, or gated Hungarian with the scenario's `d_gate`).
pub fn map_counts(result: &RunResult, i: usize) -> [Real; 4] {
    let m = result.trials.len().max(1) as Real;
    let mut sums = [0.0; 4];
    let scores = final_map_scores(result, i, None);
    for (t, score) in result.trials.iter().zip(&scores) {
        sums[0] += t.estimators[i].landmarks.len() as Real;
        sums[1] += score.matched() as Real;
        sums[2] += score.missed as Real;
        sums[3] += score.spurious as Real;
    }
    sums.map(|s| s / m)
}

/// Every landmark of the run's world (trial 0's layout), for scenarios whose landmarks are seen
/// only through the lidar: the runner's "seen" list comes from the landmark detector, which such
/// scenarios do not carry.
pub fn world_landmarks(result: &RunResult) -> Vec<SeenLandmark> {
    result
        .world
        .landmarks
        .iter()
        .map(|l| SeenLandmark {
            id: l.id,
            position: l.position,
        })
        .collect()
}

/// Mean over trials of the number of landmarks of `truth` that have two or more estimates of
/// estimator `i` within `radius` metres (P2's duplicate criterion, docs/estimators.md#simple_fastslam: 0.5 m).
pub fn duplicates(result: &RunResult, i: usize, truth: &[SeenLandmark], radius: Real) -> Real {
    let m = result.trials.len().max(1) as Real;
    let total: usize = result
        .trials
        .iter()
        .map(|t| {
            truth
                .iter()
                .filter(|s| {
                    t.estimators[i]
                        .landmarks
                        .iter()
                        .filter(|l| (l.mean - s.position).norm() <= radius)
                        .count()
                        >= 2
                })
                .count()
        })
        .sum();
    total as Real / m
}

/// Final error of the estimate of true landmark `id` (by id: known association), per trial;
/// `None` for a trial whose map lacks it.
pub fn key_landmark_errors(result: &RunResult, i: usize, id: u32) -> Vec<Option<Real>> {
    result
        .trials
        .iter()
        .map(|t| {
            let truth = t.seen_landmarks.iter().find(|s| s.id == id)?;
            let est = t.estimators[i]
                .landmarks
                .iter()
                .find(|l| l.id == Some(id))?;
            Some((est.mean - truth.position).norm())
        })
        .collect()
}

/// Per-step position errors of estimator `i`, pooled over all trials and evaluation steps.
pub fn pooled_position_errors(result: &RunResult, i: usize) -> Vec<Real> {
    result
        .trials
        .iter()
        .flat_map(|t| t.position_errors(i))
        .collect()
}

/// The `q` quantile (0…1, nearest rank) of `values`; `None` if empty or not all finite.
pub fn quantile(values: &[Real], q: Real) -> Option<Real> {
    if values.is_empty() || !values.iter().all(|v| v.is_finite()) {
        return None;
    }
    let mut v = values.to_vec();
    v.sort_by(Real::total_cmp);
    let k = ((q.clamp(0.0, 1.0) * (v.len() - 1) as Real).round()) as usize;
    Some(v[k])
}

/// The fraction of `values` above `threshold` (0 for none).
pub fn fraction_above(values: &[Real], threshold: Real) -> Real {
    if values.is_empty() {
        return 0.0;
    }
    values.iter().filter(|v| **v > threshold).count() as Real / values.len() as Real
}

/// Mean over trials of the time spent inside estimator `i`'s `step` calls per trial, seconds.
pub fn run_time_s(result: &RunResult, i: usize) -> Real {
    let m = result.trials.len().max(1) as Real;
    result
        .trials
        .iter()
        .map(|t| t.estimators[i].step_time_us * 1e-6)
        .sum::<Real>()
        / m
}

/// Mean and sample standard deviation of the finite values.
pub fn mean_std(values: &[Real]) -> (Option<Real>, Option<Real>) {
    let finite: Vec<Real> = values.iter().copied().filter(|v| v.is_finite()).collect();
    mean_and_sample_std(&finite)
}

/// The result of comparing two estimators' per-trial values on the same trials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paired {
    /// Pooled value of the first.
    pub a: Real,
    /// Pooled value of the second.
    pub b: Real,
    /// Mean over trials of `a_m − b_m`.
    pub mean_diff: Real,
    /// Standard error of that mean (sd / √M; 0 for one trial).
    pub se: Real,
}

impl Paired {
    /// Compares the pooled values of `a` and `b` and their per-trial differences (trials where
    /// either is missing are left out). `None` if a pooled value is missing.
    pub fn of(a: &MetricSummary, b: &MetricSummary) -> Option<Self> {
        let (pa, pb) = (a.pooled?, b.pooled?);
        let d: Vec<Real> = a
            .per_trial
            .iter()
            .zip(&b.per_trial)
            .filter_map(|(x, y)| Some((*x)? - (*y)?))
            .collect();
        let (mean, sd) = mean_and_sample_std(&d);
        let n = d.len().max(1) as Real;
        Some(Self {
            a: pa,
            b: pb,
            mean_diff: mean.unwrap_or(pa - pb),
            se: sd.map_or(0.0, |s| s / n.sqrt()),
        })
    }

    /// True if `a < b` in the pooled value.
    pub fn a_lower(&self) -> bool {
        self.a < self.b
    }

    /// True if the paired difference is at least two standard errors from zero (and nonzero).
    pub fn significant(&self) -> bool {
        self.mean_diff.abs() > 2.0 * self.se && self.mean_diff != 0.0
    }

    /// `a − b` relative to `b`, percent.
    pub fn relative_percent(&self) -> Real {
        100.0 * (self.a - self.b) / self.b
    }
}

#[cfg(test)]
mod tests {
    use super::super::testdata::two_trial_result;
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn paired_comparison_and_quantiles() {
        let a = MetricSummary {
            pooled: Some(1.0),
            mean: None,
            std: None,
            per_trial: vec![Some(1.0), Some(1.1), Some(0.9)],
        };
        let b = MetricSummary {
            pooled: Some(2.0),
            per_trial: vec![Some(2.0), Some(2.2), Some(1.9)],
            ..a.clone()
        };
        let p = Paired::of(&a, &b).unwrap();
        assert!(p.a_lower() && p.significant());
        assert_relative_eq!(p.relative_percent(), -50.0, epsilon = 1e-12);
        assert_eq!(quantile(&[3.0, 1.0, 2.0], 0.5), Some(2.0));
        assert_eq!(quantile(&[], 0.5), None);
        assert_relative_eq!(fraction_above(&[1.0, 2.0, 3.0, 4.0], 2.5), 0.5);
    }

    #[test]
    fn map_counts_nees_and_key_landmarks() {
        let r = two_trial_result();
        let [est, matched, missed, spurious] = map_counts(&r, 1);
        assert_relative_eq!(est, 2.0);
        assert_relative_eq!(matched, 1.0);
        assert_relative_eq!(missed, 1.0);
        assert_relative_eq!(spurious, 1.0);
        let e = key_landmark_errors(&r, 1, 0);
        assert_relative_eq!(e[0].unwrap(), 0.1, epsilon = 1e-12);
        assert_relative_eq!(duplicates(&r, 1, &r.trials[0].seen_landmarks, 0.5), 0.0);
        let n = swarmslam_envs::runner::NeesSummary::of(&r, 1).unwrap();
        assert!(n.lower < 1.0 && n.upper > 1.0);
        // Error (1, 0, 0) with unit covariance: NEES 1 at every step.
        assert_relative_eq!(n.median.unwrap(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(n.inside, 1.0, epsilon = 1e-12);
    }
}
