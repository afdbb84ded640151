//! One Monte Carlo trial: every estimator stepped on the same frames (D1), from the simulation
//! or from an exported log ([`FrameSource`]).

use super::frame_source::{FrameSource, SimFrames};
use super::offline::finish_estimator;
use super::{
    ControlTracks, EstimatorTrack, ExtraEstimator, ParticleHealth, RunError, RunOptions,
    TrialRecord,
};
use crate::scenario::Scenario;
use crate::trial_setup::{ReferenceScans, SetupError, TrialSetup, estimator_context};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};
use swarmslam_core::{Pose2, ScanLayout, TrueIds, trial_seed, wrap_angle};
use swarmslam_estimators::metrics::SeenLandmark;
use swarmslam_estimators::{Estimator, EstimatorConfig};
use swarmslam_sim::config::{EventConfig, SimConfig};
use swarmslam_sim::{Simulation, WorldLayout};

/// What every trial of a run shares.
pub(crate) struct TrialPlan<'a> {
    /// The physical side, overrides applied.
    pub sim: &'a SimConfig,
    /// The estimators to compare, in scenario order.
    pub estimators: &'a [EstimatorConfig],
    /// The caller's estimators, built after the scenario's ([`TrialPlan::build_extra`]).
    pub extra: &'a [ExtraEstimator],
    /// Base seed.
    pub seed: u64,
    /// Which trials keep per-control-step tracks.
    pub control_tracks: ControlTracks,
    /// Once set, trials stop at their next control step ([`RunError::Cancelled`]).
    pub cancel: Option<&'a AtomicBool>,
}

impl<'a> TrialPlan<'a> {
    /// The plan of a run (or replay) of `scenario`, whose physical side is `sim`, with `options`.
    pub(crate) fn new(scenario: &'a Scenario, sim: &'a SimConfig, options: &'a RunOptions) -> Self {
        Self {
            sim,
            estimators: scenario.estimators(),
            extra: &options.extra_estimators,
            seed: scenario.seed(),
            control_tracks: options.control_tracks,
            cancel: options.cancel.as_deref(),
        }
    }

    /// True once the run has been cancelled.
    pub(crate) fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }

    /// True if the scenario carries a sensor estimators correct with (landmarks or lidar): then the
    /// evaluation steps are the observation steps (D12), else every control step.
    fn has_observation_sensor(&self) -> bool {
        self.sim.sensors.landmarks.is_some() || self.sim.sensors.lidar.is_some()
    }

    /// Appends trial `trial`'s instances of the caller's extra estimators to `estimators`, each
    /// built on the context the scenario's get from `sim` (its own id).
    fn build_extra(
        &self,
        sim: &Simulation,
        seed: u64,
        trial: u32,
        estimators: &mut Vec<Box<dyn Estimator>>,
    ) -> Result<(), RunError> {
        for e in self.extra {
            let est = (e.build)(&estimator_context(sim, seed, &e.id)).map_err(|source| {
                RunError::Estimator {
                    trial,
                    id: e.id.clone(),
                    source,
                }
            })?;
            estimators.push(est);
        }
        Ok(())
    }

    /// The ids of the trial's estimators in stepping order: the scenario's, then the extra ones.
    fn ids(&self) -> Vec<&str> {
        self.estimators
            .iter()
            .map(EstimatorConfig::id)
            .chain(self.extra.iter().map(|e| e.id.as_str()))
            .collect()
    }

    fn keeps_control_track(&self, trial: u32) -> bool {
        match self.control_tracks {
            ControlTracks::None => false,
            ControlTracks::FirstTrial => trial == 0,
            ControlTracks::All => true,
        }
    }
}

/// Counts finished trials and reports them to [`RunOptions::progress`].
pub(crate) struct Progress<'a> {
    done: AtomicUsize,
    total: usize,
    report: Option<&'a super::ProgressFn>,
}

impl<'a> Progress<'a> {
    /// `already` of `total` trials done, reported to `options.progress`.
    pub(crate) fn new(options: &'a RunOptions, already: usize, total: usize) -> Self {
        Self {
            done: AtomicUsize::new(already),
            total,
            report: options.progress.as_ref(),
        }
    }

    /// One more trial done.
    pub(crate) fn tick(&self) {
        let n = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(progress) = self.report {
            progress(n, self.total);
        }
    }
}

/// Builds trial `trial` of `plan` (seed `trial_seed(plan.seed, trial)`): its simulation at t = 0
/// and every estimator, with the reference-scan database `reference` says, then the caller's
/// extra estimators. The one place a trial's estimators are built, for a live run and a replay
/// alike.
///
/// # Errors
/// [`RunError::Simulation`] / [`RunError::Estimator`] naming the trial.
pub(crate) fn setup_trial(
    plan: &TrialPlan<'_>,
    trial: u32,
    reference: ReferenceScans,
) -> Result<TrialSetup, RunError> {
    let seed = trial_seed(plan.seed, u64::from(trial));
    let mut setup = TrialSetup::with_reference(plan.sim, plan.estimators, seed, reference)
        .map_err(|e| match e {
            SetupError::Simulation(source) => RunError::Simulation { trial, source },
            SetupError::Estimator { id, source } => RunError::Estimator { trial, id, source },
        })?;
    plan.build_extra(&setup.sim, seed, trial, &mut setup.estimators)?;
    Ok(setup)
}

/// Runs trial `trial` with seed `trial_seed(plan.seed, trial)` on the simulation to its end;
/// trial 0 also returns its world layout (for drawing).
pub(crate) fn run_trial(
    plan: &TrialPlan<'_>,
    trial: u32,
) -> Result<(TrialRecord, Option<WorldLayout>), RunError> {
    let TrialSetup {
        seed,
        sim,
        estimators,
    } = setup_trial(plan, trial, ReferenceScans::Record)?;
    drive_trial(plan, trial, seed, &mut SimFrames::new(sim), estimators)
}

/// Steps every estimator of trial `trial` (seeded `seed`) on the frames of `source` to the end
/// and records the evaluation steps; trial 0 also returns its world layout (for drawing).
///
/// Single-threaded: the estimators are stepped one after the other on each frame, and only their
/// `step` calls (and an offline estimator's solve after the run) are timed
/// (docs/estimators.md#numerics-truth-separation-and-timing, "Timing").
///
/// # Errors
/// [`RunError::Estimator`] if an offline estimator's solve fails.
pub(crate) fn drive_trial(
    plan: &TrialPlan<'_>,
    trial: u32,
    seed: u64,
    source: &mut impl FrameSource,
    mut estimators: Vec<Box<dyn Estimator>>,
) -> Result<(TrialRecord, Option<WorldLayout>), RunError> {
    let keep_control = plan.keeps_control_track(trial);
    let eval_every_step = !plan.has_observation_sensor();
    let n_landmarks = source.layout().landmarks.len();
    // Without a landmark detector, landmarks (e.g. object centres, P2) are seen through the lidar.
    let lidar_only = plan.sim.sensors.landmarks.is_none() && n_landmarks > 0;
    let dt = plan.sim.timing.dt_controls;

    let mut record = TrialRecord {
        trial,
        seed,
        estimators: vec![EstimatorTrack::default(); estimators.len()],
        dt_controls: dt,
        kidnap_t: kidnap_times(plan.sim, dt),
        ..TrialRecord::default()
    };
    let mut time_in_step = vec![Duration::ZERO; estimators.len()];
    // Each estimator's cumulative resampling count at the last evaluation step.
    let mut resamplings = vec![0u64; estimators.len()];
    let mut seen = vec![false; n_landmarks];
    if keep_control {
        record.control_t.push(0.0);
        record.control_truth.push(source.truth());
        for (est, track) in estimators.iter().zip(&mut record.estimators) {
            track.control.push(est.pose().pose);
        }
    }

    while source.advance() {
        if plan.cancelled() {
            return Err(RunError::Cancelled { trial });
        }
        let frame = source.frame();
        for ((est, spent), track) in estimators
            .iter_mut()
            .zip(&mut time_in_step)
            .zip(&mut record.estimators)
        {
            let start = Instant::now();
            est.step(frame);
            *spent += start.elapsed();
            track.evaluations += est.diagnostics().evaluations;
        }
        if let Some(obs) = &frame.landmarks {
            for &id in obs.ids.for_known_association() {
                if id != TrueIds::CLUTTER
                    && let Some(s) = seen.get_mut(id as usize)
                {
                    *s = true;
                }
            }
        } else if lidar_only && let Some(scan) = &frame.lidar {
            mark_in_scan_footprint(
                source.sensor_pose(),
                source.layout(),
                &scan.layout,
                &mut seen,
            );
        }
        let truth = source.truth();
        if eval_every_step || frame.has_observation() {
            record.eval_t.push(frame.t);
            record.eval_truth.push(truth);
            for ((est, track), before) in estimators
                .iter()
                .zip(&mut record.estimators)
                .zip(&mut resamplings)
            {
                track.eval.push(est.pose());
                let d = est.diagnostics();
                if let Some(h) = ParticleHealth::of(&d, *before) {
                    track.health.push(h);
                }
                *before = d.resamplings;
            }
        }
        if keep_control {
            record.control_t.push(frame.t);
            record.control_truth.push(truth);
            for (est, track) in estimators.iter().zip(&mut record.estimators) {
                track.control.push(est.pose().pose);
            }
        }
        record.steps += 1;
    }
    record.route_complete = source.route_complete();
    let ids = plan.ids();
    finish_trial(
        &mut record,
        &mut estimators,
        &ids,
        &mut time_in_step,
        source.layout(),
        &seen,
    )?;
    let layout = (trial == 0).then(|| source.layout().clone());
    Ok((record, layout))
}

/// The end of a trial: an offline estimator's revised estimates ([`finish_estimator`]), each
/// estimator's final map, step time and step count, and the landmarks seen (sorted by id) from
/// `seen`, indexed by landmark id.
fn finish_trial(
    record: &mut TrialRecord,
    estimators: &mut [Box<dyn Estimator>],
    ids: &[&str],
    time_in_step: &mut [Duration],
    layout: &WorldLayout,
    seen: &[bool],
) -> Result<(), RunError> {
    for (k, ((est, track), spent)) in estimators
        .iter_mut()
        .zip(&mut record.estimators)
        .zip(time_in_step.iter_mut())
        .enumerate()
    {
        let start = Instant::now();
        let id = ids.get(k).copied().unwrap_or("?");
        finish_estimator(
            est.as_mut(),
            id,
            record.trial,
            &record.eval_t,
            &record.control_t,
            track,
        )?;
        *spent += start.elapsed();
        track.landmarks = est.landmarks();
        track.step_time_us = spent.as_secs_f64() * 1e6;
        track.steps = usize::try_from(record.steps).unwrap_or(usize::MAX);
    }
    record.seen_landmarks = layout
        .landmarks
        .iter()
        .filter(|l| seen.get(l.id as usize).copied().unwrap_or(false))
        .map(|l| SeenLandmark {
            id: l.id,
            position: l.position,
        })
        .collect();
    record.seen_landmarks.sort_by_key(|l| l.id);
    Ok(())
}

/// Marks as seen every world landmark inside the footprint of a scan taken from the true sensor
/// pose now: within `[range_min, range_max]` and inside the beams' angular span (half a beam
/// spacing beyond the first and last beam).
///
/// **Decision** (docs/estimators.md#metrics defines "seen at least once" for the landmark detector): for scenarios
/// whose landmarks are observed only through the lidar (P2's object centres), a landmark counts as
/// seen when it was inside the scanned region at some scan. Occlusion is not checked: a landmark
/// hidden behind another object all the time counts as seen, so it shows as missed if the
/// estimator never mapped it (a conservative count).
fn mark_in_scan_footprint(
    pose: Pose2,
    world: &WorldLayout,
    layout: &ScanLayout,
    seen: &mut [bool],
) {
    let half = 0.5 * layout.angle_increment.abs();
    let (a0, a1) = {
        let last = layout.angle(layout.beams.saturating_sub(1));
        (
            layout.angle_min.min(last) - half,
            layout.angle_min.max(last) + half,
        )
    };
    let full_circle = a1 - a0 >= std::f64::consts::TAU - 1e-9;
    for l in &world.landmarks {
        let Some(s) = seen.get_mut(l.id as usize) else {
            continue;
        };
        if *s {
            continue;
        }
        let (dx, dy) = (l.position.x - pose.x, l.position.y - pose.y);
        let r = dx.hypot(dy);
        if !(layout.range_min..=layout.range_max).contains(&r) {
            continue;
        }
        let bearing = wrap_angle(dy.atan2(dx) - pose.theta);
        // The span may start below −π (e.g. a 360° scanner from −π − half a beam).
        let inside = full_circle
            || [
                bearing,
                bearing + std::f64::consts::TAU,
                bearing - std::f64::consts::TAU,
            ]
            .iter()
            .any(|b| (a0..=a1).contains(b));
        *s = inside;
    }
}

/// The times at which the kidnaps of `sim` take effect: an event at `t` fires at the end of the
/// first control step ending at or after `t` (the simulator's rule), sorted.
fn kidnap_times(sim: &SimConfig, dt: f64) -> Vec<f64> {
    let mut times: Vec<f64> = sim
        .events
        .iter()
        .map(|e| match e {
            EventConfig::Kidnap { t, .. } => ((t / dt - 1e-9).ceil()).max(1.0) * dt,
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times
}
