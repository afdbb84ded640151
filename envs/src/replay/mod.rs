//! `swarmslam replay`: estimators run on an exported log ([`crate::export`]) instead of the
//! simulator, through the trial loop of a live run ([`crate::runner`]), so a replay produces the
//! [`RunResult`] a run does and the same output files ([`crate::output`]).
//!
//! **What comes from where** (docs/log_format.md#replay): the frames, the truth and the
//! reference-scan database come from the trial archives; the estimator context (start pose,
//! motion model, noise, sensor specs, mount offset, trial seed), the world (for the landmarks seen
//! and the drawing) and `amcl`'s occupancy map are rebuilt from the scenario stored with the log,
//! by building its simulation at t = 0 without stepping it: the code a live trial builds them
//! with, so they are the live run's to the bit. Each archive's start pose and step length are
//! checked against it.

mod error;
mod log_frames;

pub use error::ReplayError;

use crate::export::{ExportedLog, LoggedTrial, read_log, read_trial};
use crate::runner::{
    Progress, RunError, RunOptions, RunResult, TrialPlan, TrialRecord, check_extra, collect_trials,
    drive_trial, map_trials, setup_trial,
};
use crate::scenario::Scenario;
use crate::trial_setup::{ReferenceScans, needs_reference_db};
use log_frames::LogFrames;
use std::path::Path;
use std::sync::Arc;
use swarmslam_core::trial_seed;
use swarmslam_sim::{LidarSpec, WorldLayout};

/// The scenario a replay of `log` runs: the log's own, or, with `estimators`, the log's with
/// that scenario's `[[estimators]]` and `[evaluation]` in place of its own. Everything physical
/// (world, robot, route, sensors, timing, events, trials, seed) is the log's: the physical part of
/// `estimators` is ignored.
///
/// # Errors
/// [`ReplayError::Scenario`] if the combination does not validate (e.g. an estimator id clash).
pub fn replay_scenario(
    log: &ExportedLog,
    estimators: Option<&Scenario>,
) -> Result<Scenario, ReplayError> {
    let Some(other) = estimators else {
        return Ok(log.scenario.clone());
    };
    let mut file = log.scenario.file().clone();
    file.estimators = other.file().estimators.clone();
    file.evaluation = other.file().evaluation.clone();
    Ok(Scenario::from_file(file, log.scenario.path())?)
}

/// Replays the export in `dir`: every trial of the log, with the estimators of the scenario
/// stored with it, or those of `scenario` ([`replay_scenario`]). The result is the one the live
/// run of the same scenario and seed returns (timings aside): the estimators see the same frames
/// and context, bit for bit.
///
/// Of `options`, `threads`, `control_tracks` and `progress` apply; the log fixes the trials, seed
/// and time limit, so setting those is an error.
///
/// ```no_run
/// use swarmslam_envs::replay::replay_log;
/// use swarmslam_envs::runner::RunOptions;
/// let result = replay_log("runs/export".as_ref(), None, RunOptions::default()).unwrap();
/// println!("{}", result.summary_json());
/// ```
///
/// # Errors
/// [`ReplayError::Log`] for a missing or malformed log, [`ReplayError::Scenario`] if `scenario`'s
/// estimators do not combine with it, [`ReplayError::Run`] for a bad option or an estimator that
/// cannot be built on the log (e.g. one needing a lidar on a log without scans),
/// [`ReplayError::Missing`] if an estimator needs a reference-scan database the log does not hold,
/// [`ReplayError::Mismatch`] if an archive disagrees with the stored scenario.
pub fn replay_log(
    dir: &Path,
    scenario: Option<&Scenario>,
    options: RunOptions,
) -> Result<RunResult, ReplayError> {
    for (set, option) in [
        (options.trials.is_some(), "trials"),
        (options.seed.is_some(), "seed"),
        (options.max_time_override.is_some(), "max_time"),
    ] {
        if set {
            return Err(RunError::Option {
                option,
                message: "the log fixes it; a replay cannot change it".to_owned(),
            }
            .into());
        }
    }
    let log = read_log(dir)?;
    let scenario = replay_scenario(&log, scenario)?;
    check_extra(&scenario, &options.extra_estimators)?;
    let sim = scenario.sim_config();
    let plan = TrialPlan::new(&scenario, &sim, &options);
    let total = log.trials.len();
    let progress = Progress::new(&options, 0, total);
    let one = |m: u32| {
        let r = replay_trial(&plan, &log.trials[m as usize]);
        progress.tick();
        r
    };
    let trials = u32::try_from(total).unwrap_or(u32::MAX);
    let results = map_trials((0..trials).collect(), options.threads, one)?;
    collect_trials(&scenario, &options.extra_estimators, results)
}

/// Replays one logged trial through the live trial loop.
fn replay_trial(
    plan: &TrialPlan<'_>,
    logged: &LoggedTrial,
) -> Result<(TrialRecord, Option<WorldLayout>), ReplayError> {
    let m = logged.trial;
    let mismatch = |message: String| ReplayError::Mismatch {
        path: logged.file.clone(),
        message,
    };
    let seed = trial_seed(plan.seed, u64::from(m));
    if logged.seed != seed {
        return Err(mismatch(format!(
            "trial {m} has seed {}, the scenario's seed gives {seed}",
            logged.seed
        )));
    }
    let lidar = plan
        .sim
        .sensors
        .lidar
        .as_ref()
        .map(|l| LidarSpec::from_config(l, plan.sim.timing.dt_controls).layout());
    let trial = read_trial(&logged.file, lidar.as_ref())?;
    if trial.frames.len() != logged.steps {
        return Err(mismatch(format!(
            "{} steps, log.json says {}",
            trial.frames.len(),
            logged.steps
        )));
    }
    let reference = trial.reference_db.map(Arc::new);
    if reference.is_none() && lidar.is_some() && needs_reference_db(plan.estimators) {
        let ids: Vec<&str> = plan
            .estimators
            .iter()
            .filter(|e| e.kind.needs_reference_db())
            .map(|e| e.id())
            .collect();
        return Err(ReplayError::Missing {
            trial: m,
            message: format!(
                "{} need{} a reference-scan database, which the log does not hold (export a \
                 scenario with such an estimator to record one)",
                ids.join(", "),
                if ids.len() == 1 { "s" } else { "" }
            ),
        });
    }
    let setup = setup_trial(plan, m, ReferenceScans::Given(reference))?;
    let start = setup.sim.initial_pose();
    if start != trial.truth_initial {
        return Err(mismatch(format!(
            "start pose {:?}, the scenario's is {start:?}",
            trial.truth_initial
        )));
    }
    let dt = setup.sim.dt();
    if let Some(f) = trial.frames.iter().find(|f| f.dt != dt) {
        return Err(mismatch(format!(
            "step {} lasts {} s, the scenario's control step {dt} s",
            f.step, f.dt
        )));
    }
    let mut frames = LogFrames::new(
        trial.frames,
        trial.truth,
        trial.truth_initial,
        setup.sim.sensor_offset(),
        setup.sim.world().layout.clone(),
        logged.route_complete,
    );
    Ok(drive_trial(
        plan,
        m,
        setup.seed,
        &mut frames,
        setup.estimators,
    )?)
}

#[cfg(test)]
mod tests;
