//! [`replay`]: one localisation run on a recorded round, from one start scan once round the loop.

use super::{Cycle, Kidnap, Round};
use crate::trial_setup::SetupError;
use std::sync::Arc;
use std::time::Instant;
use swarmslam_core::Real;
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::localisation::ReferenceDb;

/// What one replay measured.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReplayRun {
    /// Position error ‖x̂ − x‖ after each replayed scan, metres (NaN for a non-finite estimate).
    pub errors: Vec<Real>,
    /// The estimator's evaluations (e.g. similarity or likelihood computations) summed over the
    /// run.
    pub evaluations: u64,
    /// Time spent in the estimator's `step` calls over the run (control steps and scans),
    /// seconds.
    pub step_time_s: Real,
}

impl ReplayRun {
    /// Mean position error over the run's scans (P3's error of a run), NaN if any error is NaN.
    pub fn mean_error(&self) -> Real {
        if self.errors.is_empty() {
            return Real::NAN;
        }
        self.errors.iter().sum::<Real>() / self.errors.len() as Real
    }

    /// Evaluations per replayed scan.
    pub fn evaluations_per_scan(&self) -> Real {
        self.evaluations as Real / self.errors.len().max(1) as Real
    }

    /// Estimator time per replayed scan, milliseconds (the control steps before each scan
    /// included).
    pub fn ms_per_scan(&self) -> Real {
        1e3 * self.step_time_s / self.errors.len().max(1) as Real
    }
}

/// Replays `cycle` of `round` to a fresh estimator built from `cfg`: from cycle position `start`,
/// [`Cycle::len`] scans with the control steps between them, wrapping round the loop, and with
/// `kidnap`'s jump if given. The estimator's context is the round's, with the true pose before
/// the first replayed frame as the shared initial pose (estimators that localise globally ignore
/// it), `seed` as its trial seed and the training round's `reference_db`.
///
/// Deterministic: the result depends only on the round, the arguments and `cfg`, whatever runs
/// beside it.
///
/// # Errors
/// [`SetupError::Estimator`] if the estimator cannot be built.
pub fn replay(
    round: &Round,
    cycle: &Cycle,
    cfg: &EstimatorConfig,
    start: usize,
    kidnap: Option<Kidnap>,
    seed: u64,
    reference_db: Option<Arc<ReferenceDb>>,
) -> Result<ReplayRun, SetupError> {
    let first = cycle.segment(start).start;
    let mut est = round.estimator(cfg, first, seed, reference_db)?;
    let frames = round.frames();
    let truth = round.truth();
    let mut run = ReplayRun {
        errors: Vec::with_capacity(cycle.len()),
        ..ReplayRun::default()
    };
    let mut spent = 0.0;
    for t in 0..cycle.len() {
        let pos = cycle.position(start, t, kidnap);
        for frame in &frames[cycle.segment(pos)] {
            let began = Instant::now();
            est.step(frame);
            spent += began.elapsed().as_secs_f64();
            run.evaluations += est.diagnostics().evaluations;
        }
        let p = est.pose().pose;
        let x = truth[cycle.scan_frame(pos)];
        let e = (p.x - x.x).hypot(p.y - x.y);
        run.errors.push(if e.is_finite() { e } else { Real::NAN });
    }
    run.step_time_s = spent;
    Ok(run)
}
