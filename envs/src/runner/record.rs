//! What one trial leaves behind: truth and every estimator's estimates at the evaluation steps,
//! optional per-control-step tracks, final maps, landmarks seen, and timings.

use serde::{Deserialize, Serialize};
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, Real};
use swarmslam_estimators::metrics::SeenLandmark;

/// One estimator's record of one trial. Index `k` of [`Self::eval`] belongs to
/// [`TrialRecord::eval_t`]`[k]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EstimatorTrack {
    /// The reported estimate (mean and covariance) at each evaluation step, after that step's update.
    pub eval: Vec<PoseEstimate>,
    /// The estimated pose at the start (t = 0) and after every control step, when the trial keeps
    /// control tracks (else empty); index `i` belongs to [`TrialRecord::control_t`]`[i]`.
    pub control: Vec<Pose2>,
    /// The map at the end of the trial (empty for pure localisers).
    pub landmarks: Vec<LandmarkEstimate>,
    /// Wall-clock time spent inside the estimator's `step` calls, microseconds (monotonic clock).
    pub step_time_us: Real,
    /// Number of `step` calls (control steps).
    pub steps: usize,
    /// Fitness / similarity evaluations over the trial, the sum of
    /// [`swarmslam_estimators::Diagnostics::evaluations`] after every step (0 for estimators that
    /// do not count them).
    pub evaluations: u64,
    /// The particle set's health at each evaluation step, for estimators that hold a particle set
    /// (they report [`swarmslam_estimators::Diagnostics::distinct_poses`]); empty for the others.
    pub health: Vec<ParticleHealth>,
}

/// A particle filter's degeneracy diagnostics at one evaluation step
/// (docs/estimators.md#particle-set-health), from [`swarmslam_estimators::Diagnostics`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParticleHealth {
    /// Particles held (it adapts with `amcl`'s KLD-sampling).
    pub particles: Option<u32>,
    /// Effective sample size of the last weighting.
    pub neff: Option<Real>,
    /// Distinct poses of the set the estimate came from.
    pub distinct: u32,
    /// Surviving lineages of the initial particle set.
    pub lineages: Option<u32>,
    /// Resamplings since the previous evaluation step (for the first, since the start).
    pub resamplings: u32,
    /// Poses drawn afresh by the last resampling (augmented MCL), else `None`.
    pub injected: Option<u32>,
    /// Particles on a face of the swarm step's search box (swarm-refined FastSLAM), else `None`.
    pub on_box_face: Option<u32>,
}

impl ParticleHealth {
    /// The sample of `d`, or `None` for an estimator without a particle set; `resamplings_before`
    /// is the cumulative count at the previous evaluation step.
    pub fn of(d: &swarmslam_estimators::Diagnostics, resamplings_before: u64) -> Option<Self> {
        let clamp = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        Some(Self {
            particles: d.particle_count.map(clamp),
            neff: d.neff,
            distinct: clamp(d.distinct_poses?),
            lineages: d.lineages.map(clamp),
            resamplings: u32::try_from(d.resamplings.saturating_sub(resamplings_before))
                .unwrap_or(u32::MAX),
            injected: d.injected.map(clamp),
            on_box_face: d.on_box_face.map(clamp),
        })
    }
}

/// The record of one trial of a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// Trial index m.
    pub trial: u32,
    /// Its seed s_m = base seed + m (docs/models.md#seeding-and-monte-carlo-trials).
    pub seed: u64,
    /// Times of the evaluation steps, seconds (end of the control step).
    pub eval_t: Vec<Real>,
    /// True sensor pose at each evaluation step.
    pub eval_truth: Vec<Pose2>,
    /// Times of the control-track samples (0, then the end of each control step), when kept.
    pub control_t: Vec<Real>,
    /// True pose at each control-track sample, when kept.
    pub control_truth: Vec<Pose2>,
    /// One track per estimator, in scenario order.
    pub estimators: Vec<EstimatorTrack>,
    /// The true landmarks observed at least once, sorted by id: by the landmark detector, or, in
    /// a scenario without one, inside the footprint of some lidar scan (range and angular span
    /// from the true sensor pose, no occlusion check).
    pub seen_landmarks: Vec<SeenLandmark>,
    /// Control steps simulated.
    pub steps: u64,
    /// True if the trial ended because the route was complete (false: time limit).
    pub route_complete: bool,
    /// Control step Δt of the trial, seconds.
    pub dt_controls: Real,
    /// Times at which the scenario's kidnaps took effect (the end of the control step each fired
    /// in), seconds, in time order; empty without kidnaps.
    pub kidnap_t: Vec<Real>,
}
