//! The hook of the FastSLAM cycle through which the swarm-refined variants (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam) move the
//! predicted poses and may replace resampling.

use super::association::Association;
use super::fastslam_particle::{Particle, Scan};
use crate::particle::Lineages;
use swarmslam_core::{Real, SimRng};

/// A step inserted into the FastSLAM cycle by the swarm-refined variants (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam): it moves
/// the predicted poses after data association and before weighting, and may replace resampling.
pub(crate) trait UpdateHook: Send {
    /// Moves particle poses. `prev_weights` are the normalised weights of the previous step,
    /// `assoc[i]` is particle `i`'s association set, fixed for this scan (docs/estimators.md#swarm-refined-fastslam decision 3).
    fn refine(
        &mut self,
        particles: &mut [Particle],
        prev_weights: &[Real],
        assoc: &[Vec<Association>],
        scan: &Scan<'_>,
        rng: &mut SimRng,
    );

    /// If true, resampling is replaced by [`UpdateHook::replace_resampling`] and the order of
    /// docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam (ISCSO-FastSLAM) is used: weights from the prior maps, report, replacement, then the
    /// EKF updates at the final poses.
    fn replaces_resampling(&self) -> bool {
        false
    }

    /// The replacement of resampling (LWPO), called when `N_eff < N_th` with the normalised
    /// weights, before the map updates; a particle that takes another's map must also take its
    /// association set in `assoc`, and its lineage in `lineages`. The core then resets the
    /// weights to uniform.
    fn replace_resampling(
        &mut self,
        _particles: &mut [Particle],
        _assoc: &mut [Vec<Association>],
        _weights: &[Real],
        _neff: Real,
        _rng: &mut SimRng,
        _lineages: &mut Lineages,
    ) {
    }

    /// Whether the core should track each particle's motion prior: the noise-free prediction
    /// `Particle::prior` and, in FastSLAM 1.0, the propagated covariance in `Particle::pv`, both
    /// restarted from the posterior pose after every observation step. Default: no.
    fn wants_motion_prior(&self) -> bool {
        false
    }

    /// Per-particle terms the core adds to the log-weights after [`UpdateHook::refine`] (e.g.
    /// `ln p(x | prior) − ln q(x)` for a hook that draws the poses from its own proposal), or
    /// `None`. Default: none.
    fn log_weight_corrections(&self) -> Option<&[Real]> {
        None
    }

    /// Objective evaluations of the last observation step.
    fn evaluations(&self) -> u64;

    /// For downcasting to the concrete hook (its reports).
    fn as_any(&self) -> &dyn std::any::Any;
}
