//! [`ParticleHealthSummary`]: the particle set's health over a run (`particle_health` in
//! `summary.json`, docs/estimators.md#particle-set-health).

use super::consistency::finite_median;
use super::{RunResult, TrialRecord};
use serde::Serialize;
use swarmslam_core::Real;

/// How a particle filter's set fared over the trials: its spread (`N_eff`, distinct poses), its
/// collapses onto one pose, its resamplings and the lineages of its initial set.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParticleHealthSummary {
    /// Median `N_eff` over every evaluation step of every trial (`None` if never reported).
    pub neff_median: Option<Real>,
    /// Median number of distinct poses over every evaluation step of every trial.
    pub distinct_poses_median: Real,
    /// Fraction of the evaluation steps of all trials at which every particle held one pose.
    pub single_pose_fraction: Real,
    /// Resamplings (or swarm replacements of the set) per trial.
    pub resamplings_per_trial: Vec<u64>,
    /// Surviving lineages of the initial set at the end of each trial (`None` if not reported).
    pub final_lineages: Vec<Option<u32>>,
    /// Per trial, the first evaluation time at which one lineage was left, seconds (`None`:
    /// never, or not reported).
    pub single_lineage_t: Vec<Option<Real>>,
    /// Swarm-refined filters: the mean over the evaluation steps of the fraction of particles on
    /// a face of the swarm step's search box (0 at steps without a refinement).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on_box_face_fraction: Option<Real>,
}

impl ParticleHealthSummary {
    /// The median over trials of [`Self::final_lineages`] (the upper of the two middle values
    /// for an even count: a lineage count); `None` if no trial reported one.
    pub fn final_lineages_median(&self) -> Option<u32> {
        let mut v: Vec<u32> = self.final_lineages.iter().flatten().copied().collect();
        v.sort_unstable();
        v.get(v.len() / 2).copied()
    }

    /// The summary of estimator `i`, or `None` if it recorded no health (no particle set).
    pub fn of(result: &RunResult, i: usize) -> Option<Self> {
        let mut acc = HealthAccumulator::default();
        for t in &result.trials {
            acc.add(t, i);
        }
        acc.finish()
    }
}

/// [`ParticleHealthSummary`] built one trial at a time, in trial order (a streamed run's
/// summary). The medians are exact, so it keeps `N_eff`, the distinct poses and the box-face
/// fraction of every evaluation step: three numbers per step, not the records.
#[derive(Clone, Debug, Default)]
pub(crate) struct HealthAccumulator {
    /// Some trial recorded health.
    any: bool,
    neff: Vec<Real>,
    distinct: Vec<Real>,
    face: Vec<Real>,
    resamplings_per_trial: Vec<u64>,
    final_lineages: Vec<Option<u32>>,
    single_lineage_t: Vec<Option<Real>>,
}

impl HealthAccumulator {
    /// Adds estimator `i`'s health in `t`.
    pub(crate) fn add(&mut self, t: &TrialRecord, i: usize) {
        let h = &t.estimators[i].health;
        self.any |= !h.is_empty();
        self.neff.extend(h.iter().filter_map(|s| s.neff));
        self.distinct
            .extend(h.iter().map(|s| Real::from(s.distinct)));
        self.face.extend(h.iter().filter_map(|s| {
            let n = s.particles.unwrap_or(1).max(1);
            s.on_box_face.map(|f| Real::from(f) / Real::from(n))
        }));
        self.resamplings_per_trial
            .push(h.iter().map(|s| u64::from(s.resamplings)).sum());
        self.final_lineages.push(h.last().and_then(|s| s.lineages));
        self.single_lineage_t.push(
            h.iter()
                .position(|s| s.lineages == Some(1))
                .and_then(|k| t.eval_t.get(k).copied()),
        );
    }

    /// The summary of the trials added, `None` if none recorded health.
    pub(crate) fn finish(&self) -> Option<ParticleHealthSummary> {
        if !self.any {
            return None;
        }
        let single = self.distinct.iter().filter(|&&d| d <= 1.0).count();
        Some(ParticleHealthSummary {
            neff_median: finite_median(&self.neff),
            distinct_poses_median: finite_median(&self.distinct).unwrap_or(0.0),
            single_pose_fraction: single as Real / self.distinct.len().max(1) as Real,
            resamplings_per_trial: self.resamplings_per_trial.clone(),
            final_lineages: self.final_lineages.clone(),
            single_lineage_t: self.single_lineage_t.clone(),
            on_box_face_fraction: (!self.face.is_empty())
                .then(|| self.face.iter().sum::<Real>() / self.face.len() as Real),
        })
    }
}
