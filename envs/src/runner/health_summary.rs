//! [`ParticleHealthSummary`]: the particle set's health over a run (`particle_health` in
//! `summary.json`, docs/estimators.md#particle-set-health).

use super::RunResult;
use super::consistency::finite_median;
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
        let tracks: Vec<_> = result
            .trials
            .iter()
            .map(|t| (&t.eval_t, &t.estimators[i].health))
            .collect();
        if tracks.iter().all(|(_, h)| h.is_empty()) {
            return None;
        }
        let neff: Vec<Real> = tracks
            .iter()
            .flat_map(|(_, h)| h.iter().filter_map(|s| s.neff))
            .collect();
        let distinct: Vec<Real> = tracks
            .iter()
            .flat_map(|(_, h)| h.iter().map(|s| Real::from(s.distinct)))
            .collect();
        let single = distinct.iter().filter(|&&d| d <= 1.0).count();
        let face: Vec<Real> = tracks
            .iter()
            .flat_map(|(_, h)| {
                h.iter().filter_map(|s| {
                    let n = s.particles.unwrap_or(1).max(1);
                    s.on_box_face.map(|f| Real::from(f) / Real::from(n))
                })
            })
            .collect();
        Some(Self {
            neff_median: finite_median(&neff),
            distinct_poses_median: finite_median(&distinct).unwrap_or(0.0),
            single_pose_fraction: single as Real / distinct.len().max(1) as Real,
            resamplings_per_trial: tracks
                .iter()
                .map(|(_, h)| h.iter().map(|s| u64::from(s.resamplings)).sum())
                .collect(),
            final_lineages: tracks
                .iter()
                .map(|(_, h)| h.last().and_then(|s| s.lineages))
                .collect(),
            single_lineage_t: tracks
                .iter()
                .map(|(t, h)| {
                    h.iter()
                        .position(|s| s.lineages == Some(1))
                        .and_then(|k| t.get(k).copied())
                })
                .collect(),
            on_box_face_fraction: (!face.is_empty())
                .then(|| face.iter().sum::<Real>() / face.len() as Real),
        })
    }
}
