//! [`run_scenario`]: every trial of a scenario, in parallel, collected in trial order.

use super::trial::{TrialPlan, run_trial};
use super::{ExtraEstimator, RunError, RunOptions, RunResult, TrialRecord};
use crate::scenario::{Scenario, check_trials};
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use swarmslam_sim::WorldLayout;

/// Runs the scenario's trials (trial m with seed `s_m = seed + m`) and returns their records.
///
/// Trials run in parallel on rayon (see [`RunOptions::threads`]); each trial is single-threaded
/// and depends only on its seed, and results are collected in trial order, so the result is the
/// same for every thread count (timings aside). Nothing is written to disk.
///
/// ```no_run
/// use swarmslam_envs::runner::{RunOptions, run_scenario};
/// use swarmslam_envs::scenario::Scenario;
/// let scenario = Scenario::load("scenarios/default.toml").unwrap();
/// let result = run_scenario(&scenario, RunOptions { trials: Some(2), ..Default::default() }).unwrap();
/// println!("{}", result.summary_json());
/// ```
///
/// # Errors
/// [`RunError::Scenario`] if an override makes the scenario invalid, [`RunError::Option`] for a
/// bad thread count or a bad or repeated id of an extra estimator, [`RunError::Simulation`] /
/// [`RunError::Estimator`] if a trial cannot be built (the lowest failing trial is reported),
/// [`RunError::ThreadPool`].
pub fn run_scenario(scenario: &Scenario, options: RunOptions) -> Result<RunResult, RunError> {
    let scenario = apply_overrides(scenario, &options)?;
    let sim = scenario.sim_config();
    let plan = TrialPlan {
        sim: &sim,
        estimators: scenario.estimators(),
        extra: &options.extra_estimators,
        seed: scenario.seed(),
        control_tracks: options.control_tracks,
    };
    let trials = scenario.trials();
    let done = AtomicUsize::new(0);
    let total = trials as usize;
    let one = |m: u32| {
        let r = run_trial(&plan, m);
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(progress) = &options.progress {
            progress(n, total);
        }
        r
    };
    let results = map_trials(trials, options.threads, one)?;
    collect_trials(&scenario, &options.extra_estimators, results)
}

/// The result of a run of `scenario` with the caller's `extra` estimators from its trials'
/// outcomes, in trial order: the first failing trial's error, or the records with trial 0's world.
pub(crate) fn collect_trials<E>(
    scenario: &Scenario,
    extra: &[ExtraEstimator],
    results: Vec<Result<(TrialRecord, Option<WorldLayout>), E>>,
) -> Result<RunResult, E> {
    let mut records = Vec::with_capacity(results.len());
    let mut world = None;
    for r in results {
        let (record, layout) = r?;
        world = world.or(layout);
        records.push(record);
    }
    let mut result = RunResult::new(scenario, records, world.unwrap_or_default());
    result
        .estimator_ids
        .extend(extra.iter().map(|e| e.id.clone()));
    result.offline.extend(extra.iter().map(|_| false));
    Ok(result)
}

/// Checks the ids of the caller's extra estimators against the scenario's and each other.
///
/// # Errors
/// [`RunError::Option`] naming the first bad or repeated id.
pub(crate) fn check_extra(scenario: &Scenario, extra: &[ExtraEstimator]) -> Result<(), RunError> {
    super::extra::check_extra_ids(scenario.estimators().iter().map(|e| e.id()), extra).map_err(
        |message| RunError::Option {
            option: "extra_estimators",
            message,
        },
    )
}

/// `one(m)` for every trial `m < trials`, in trial order, on the worker threads `threads` asks
/// for ([`RunOptions::threads`]): `None` rayon's current pool, `Some(1)` serially in the calling
/// thread, `Some(n)` a new pool of `n` threads.
///
/// # Errors
/// [`RunError::Option`] for `Some(0)`, [`RunError::ThreadPool`] if the pool cannot start.
pub(crate) fn map_trials<T: Send>(
    trials: u32,
    threads: Option<usize>,
    one: impl Fn(u32) -> T + Sync + Send,
) -> Result<Vec<T>, RunError> {
    Ok(match threads {
        Some(0) => {
            return Err(RunError::Option {
                option: "threads",
                message: "must be at least 1".to_owned(),
            });
        }
        Some(1) => (0..trials).map(one).collect(),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| RunError::ThreadPool {
                threads: n,
                message: e.to_string(),
            })?
            .install(|| (0..trials).into_par_iter().map(&one).collect()),
        None => (0..trials).into_par_iter().map(one).collect(),
    })
}

/// The scenario with the run's overrides applied and re-validated (so an override such as a
/// time limit shorter than a scripted event is reported like a bad value in the file).
pub(crate) fn apply_overrides(
    scenario: &Scenario,
    options: &RunOptions,
) -> Result<Scenario, RunError> {
    if let Some(trials) = options.trials {
        check_trials(trials).map_err(|message| RunError::Option {
            option: "trials",
            message,
        })?;
    }
    if let Some(t) = options.max_time_override
        && !(t.is_finite() && t > 0.0)
    {
        return Err(RunError::Option {
            option: "max_time",
            message: format!("must be a positive number of seconds, got {t}"),
        });
    }
    check_extra(scenario, &options.extra_estimators)?;
    if options.trials.is_none() && options.seed.is_none() && options.max_time_override.is_none() {
        return Ok(scenario.clone());
    }
    let mut file = scenario.file().clone();
    if let Some(trials) = options.trials {
        file.trials = trials;
    }
    if let Some(seed) = options.seed {
        file.seed = seed;
    }
    if let Some(t) = options.max_time_override {
        file.timing.max_time = t;
    }
    // Keep the name the scenario was loaded with (it may be the file stem).
    file.name = Some(scenario.name().to_owned());
    Ok(Scenario::from_file(file, scenario.path())?)
}
