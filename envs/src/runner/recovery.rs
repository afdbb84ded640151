//! Recovery after a kidnap (docs/estimators.md#metrics, docs/estimators.md#kidnap-recovery): how long an estimator needs until its
//! position error is back below a threshold for good.

use super::{RunResult, TrialRecord};
use serde::Serialize;
use swarmslam_core::Real;
use swarmslam_estimators::metrics::mean_and_sample_std;

/// Error threshold of recovery, metres (docs/estimators.md#kidnap-recovery: "below 5 m").
pub const RECOVERY_THRESHOLD_M: Real = 5.0;
/// Consecutive evaluation steps the error must stay below the threshold (docs/protocols.md#p3: 5).
pub const RECOVERY_STEPS: usize = 5;

/// What one estimator did after one kidnap of one trial.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct KidnapRecovery {
    /// Trial index m.
    pub trial: u32,
    /// Time the kidnap took effect (end of its control step), seconds.
    pub t_kidnap: Real,
    /// Position error at the first evaluation step after the kidnap, metres (P3's "error jump").
    pub jump_m: Real,
    /// Evaluation steps from the first one after the kidnap to the first of the
    /// [`RECOVERY_STEPS`] consecutive steps below [`RECOVERY_THRESHOLD_M`]; `None`: not recovered
    /// before the next kidnap or the end of the trial.
    pub steps: Option<usize>,
    /// The same as time: from the kidnap to that first good step, seconds.
    pub recovery_s: Option<Real>,
}

/// The recoveries of estimator `estimator` after each kidnap of `trial` (in time order). The
/// window of a kidnap ends at the next kidnap; a kidnap with no evaluation step after it is
/// left out (nothing to recover in).
///
/// # Panics
/// If `estimator` is not an index into [`TrialRecord::estimators`].
pub fn kidnap_recoveries(trial: &TrialRecord, estimator: usize) -> Vec<KidnapRecovery> {
    let errors: Vec<Real> = trial.position_errors(estimator).collect();
    let first_at = |t: Real| first_eval_from(trial, t);
    let mut out = Vec::new();
    for (k, &t_kidnap) in trial.kidnap_t.iter().enumerate() {
        let Some(start) = first_at(t_kidnap) else {
            continue;
        };
        let end = trial
            .kidnap_t
            .get(k + 1)
            .and_then(|&t| first_at(t))
            .unwrap_or(errors.len())
            .max(start);
        if start >= end {
            continue;
        }
        let window = &errors[start..end];
        let found = recovery_index(window);
        out.push(KidnapRecovery {
            trial: trial.trial,
            t_kidnap,
            jump_m: window[0],
            steps: found,
            recovery_s: found.map(|j| trial.eval_t[start + j] - t_kidnap),
        });
    }
    out
}

/// The index in `errors` (position errors after a kidnap, the first one just after it) of the
/// first of [`RECOVERY_STEPS`] consecutive errors below [`RECOVERY_THRESHOLD_M`]; `None` if there
/// is no such run. NaN errors (a diverged estimate) count as not recovered.
pub fn recovery_index(errors: &[Real]) -> Option<usize> {
    let mut run = 0usize;
    for (j, e) in errors.iter().enumerate() {
        if *e < RECOVERY_THRESHOLD_M {
            run += 1;
            if run >= RECOVERY_STEPS {
                return Some(j + 1 - run);
            }
        } else {
            run = 0;
        }
    }
    None
}

/// Index of the first evaluation step of `trial` at or after time `t` (a kidnap's effect time,
/// [`TrialRecord::kidnap_t`]), with half a control step of slack since evaluation stamps and
/// kidnap times are both sums of Δt; `None` if the trial has no evaluation step after `t`.
///
/// This is *the* "first step after the kidnap" of every kidnap metric (the run's `recovery_s`
/// and the reproduction report's P3 tables).
pub fn first_eval_from(trial: &TrialRecord, t: Real) -> Option<usize> {
    let slack = 0.5 * trial.dt_controls.max(1e-9);
    trial.eval_t.iter().position(|&s| s >= t - slack)
}

/// Kidnap recovery of one estimator over a run (`recovery_s` in `summary.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RecoverySummary {
    /// The threshold used, metres.
    pub threshold_m: Real,
    /// The consecutive evaluation steps required.
    pub consecutive_steps: usize,
    /// Kidnaps over all trials (with at least one evaluation step after them).
    pub kidnaps: usize,
    /// Of those, how many the estimator recovered from.
    pub recovered: usize,
    /// `recovered / kidnaps` (`None` without kidnaps).
    pub success_rate: Option<Real>,
    /// Mean recovery time over the recovered kidnaps, seconds.
    pub pooled: Option<Real>,
    /// Mean of the per-trial values, seconds.
    pub mean: Option<Real>,
    /// Sample standard deviation of the per-trial values, seconds.
    pub std: Option<Real>,
    /// Per trial, the time until it had recovered from all its kidnaps (the largest of its
    /// recovery times), seconds; `None` if it did not recover from one of them or had none.
    pub per_trial: Vec<Option<Real>>,
    /// Mean position error at the first evaluation step after a kidnap, metres.
    pub jump_m: Option<Real>,
    /// Every kidnap, in trial and time order.
    pub events: Vec<KidnapRecovery>,
}

impl RecoverySummary {
    /// The recovery summary of estimator `i` of `result`, `None` if no trial has a kidnap.
    pub fn of(result: &RunResult, i: usize) -> Option<Self> {
        let mut acc = RecoveryAccumulator::default();
        for t in &result.trials {
            acc.add(t, i);
        }
        acc.finish()
    }
}

/// [`RecoverySummary`] built one trial at a time, in trial order (a streamed run's summary).
#[derive(Clone, Debug, Default)]
pub(crate) struct RecoveryAccumulator {
    /// Some trial had a kidnap.
    any_kidnap: bool,
    /// Per trial, the time until it had recovered from all its kidnaps.
    per_trial: Vec<Option<Real>>,
    /// Every kidnap so far.
    events: Vec<KidnapRecovery>,
}

impl RecoveryAccumulator {
    /// Adds estimator `i`'s recoveries in `t`.
    pub(crate) fn add(&mut self, t: &TrialRecord, i: usize) {
        self.any_kidnap |= !t.kidnap_t.is_empty();
        let r = kidnap_recoveries(t, i);
        let worst = if r.is_empty() {
            None
        } else {
            r.iter()
                .map(|e| e.recovery_s)
                .try_fold(Real::NEG_INFINITY, |acc, s| s.map(|s| acc.max(s)))
        };
        self.per_trial.push(worst);
        self.events.extend(r);
    }

    /// The summary of the trials added, `None` if none had a kidnap.
    pub(crate) fn finish(&self) -> Option<RecoverySummary> {
        if !self.any_kidnap {
            return None;
        }
        let events = self.events.clone();
        let per_trial = self.per_trial.clone();
        let times: Vec<Real> = events.iter().filter_map(|e| e.recovery_s).collect();
        let present: Vec<Real> = per_trial.iter().flatten().copied().collect();
        let (mean, std) = mean_and_sample_std(&present);
        let jumps: Vec<Real> = events
            .iter()
            .map(|e| e.jump_m)
            .filter(|j| j.is_finite())
            .collect();
        let kidnaps = events.len();
        Some(RecoverySummary {
            threshold_m: RECOVERY_THRESHOLD_M,
            consecutive_steps: RECOVERY_STEPS,
            kidnaps,
            recovered: times.len(),
            success_rate: (kidnaps > 0).then(|| times.len() as Real / kidnaps as Real),
            pooled: mean_and_sample_std(&times).0,
            mean,
            std,
            per_trial,
            jump_m: mean_and_sample_std(&jumps).0,
            events,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner::EstimatorTrack;
    use nalgebra::Matrix3;
    use swarmslam_core::{Pose2, PoseEstimate};

    /// Truth at the origin; the estimate is `errors[k]` metres off in x at t = k s.
    fn trial(errors: &[Real], kidnaps: &[Real]) -> TrialRecord {
        TrialRecord {
            eval_t: (0..errors.len()).map(|k| k as Real).collect(),
            eval_truth: vec![Pose2::default(); errors.len()],
            estimators: vec![EstimatorTrack {
                eval: errors
                    .iter()
                    .map(|&e| PoseEstimate {
                        pose: Pose2::new(e, 0.0, 0.0),
                        cov: Matrix3::identity(),
                    })
                    .collect(),
                ..EstimatorTrack::default()
            }],
            kidnap_t: kidnaps.to_vec(),
            dt_controls: 0.1,
            ..TrialRecord::default()
        }
    }

    #[test]
    fn recovery_counts_to_the_first_of_five_good_steps() {
        // Kidnap at t = 3: errors 60, 40, 2 (one good step), 30, then 1 ×5 from t = 7.
        let e = [
            0.5, 0.5, 0.5, 60.0, 40.0, 2.0, 30.0, 1.0, 1.0, 1.0, 1.0, 1.0, 9.0,
        ];
        let r = kidnap_recoveries(&trial(&e, &[3.0]), 0);
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].jump_m, 60.0);
        assert_eq!(r[0].steps, Some(4));
        assert_eq!(r[0].recovery_s, Some(4.0));
    }

    #[test]
    fn four_good_steps_at_the_end_are_not_a_recovery() {
        let e = [0.5, 60.0, 1.0, 1.0, 1.0, 1.0];
        let r = kidnap_recoveries(&trial(&e, &[1.0]), 0);
        assert_eq!(r[0].steps, None);
        assert_eq!(r[0].recovery_s, None);
    }

    #[test]
    fn a_second_kidnap_closes_the_first_window() {
        // Kidnap at 1: good from 2 to 4 only (three steps) before the kidnap at 5.
        let mut e = vec![0.5, 60.0, 1.0, 1.0, 1.0, 70.0];
        e.extend([1.0; 5]);
        let r = kidnap_recoveries(&trial(&e, &[1.0, 5.0]), 0);
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].recovery_s, None);
        assert_eq!((r[1].jump_m, r[1].recovery_s), (70.0, Some(1.0)));
    }

    #[test]
    fn summary_counts_successes_and_reports_the_worst_time_per_trial() {
        let good = trial(&[0.5, 60.0, 1.0, 1.0, 1.0, 1.0, 1.0], &[1.0]);
        let mut slow = trial(&[0.5, 60.0, 9.0, 9.0, 1.0, 1.0, 1.0, 1.0, 1.0], &[1.0]);
        slow.trial = 1;
        let mut never = trial(&[0.5, 80.0, 9.0, 9.0, 9.0], &[1.0]);
        never.trial = 2;
        let result = RunResult {
            scenario: "kidnap".into(),
            seed: 0,
            estimator_ids: vec!["x".into()],
            offline: vec![false],
            d_gate: 1.0,
            trials_planned: 3,
            trials: vec![good, slow, never],
            world: Default::default(),
        };
        let s = RecoverySummary::of(&result, 0).unwrap();
        assert_eq!((s.kidnaps, s.recovered), (3, 2));
        assert_eq!(s.per_trial, vec![Some(1.0), Some(3.0), None]);
        assert_eq!(s.pooled, Some(2.0));
        assert_eq!(s.mean, Some(2.0));
        assert!((s.success_rate.unwrap() - 2.0 / 3.0).abs() < 1e-12);
        assert!((s.jump_m.unwrap() - 200.0 / 3.0).abs() < 1e-12);
        assert_eq!(s.events.len(), 3);
    }
}
