//! [`run_scenario`]: every trial of a scenario, in parallel, collected in trial order.

use super::trial::{Progress, TrialPlan, run_trial};
use super::{ExtraEstimator, RunError, RunMeta, RunOptions, RunResult, TrialRecord};
use crate::scenario::{Scenario, check_trials};
use rayon::prelude::*;
use std::collections::{BTreeMap, BTreeSet};
use swarmslam_core::trial_seed;
use swarmslam_sim::{Simulation, WorldLayout};

/// Runs the scenario's trials (trial m with seed `s_m = seed + m`) and returns their records.
///
/// Trials run in parallel on rayon (see [`RunOptions::threads`]); each trial is single-threaded
/// and depends only on its seed, and results are collected in trial order, so the result is the
/// same for every thread count (timings aside). Nothing is written to disk here: a caller that
/// stores records as they finish passes [`RunOptions::on_record`], and resumes with
/// [`RunOptions::finished`].
///
/// A run cancelled through [`RunOptions::cancel`] returns the trials finished so far (and the
/// `finished` ones), in trial order, with [`RunResult::is_complete`] false.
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
/// bad thread count, a bad or repeated id of an extra estimator, or a `finished` record that is
/// not a trial of this run, [`RunError::Simulation`] / [`RunError::Estimator`] if a trial cannot
/// be built (the lowest failing trial is reported), [`RunError::Record`] if `on_record` failed,
/// [`RunError::ThreadPool`].
pub fn run_scenario(scenario: &Scenario, mut options: RunOptions) -> Result<RunResult, RunError> {
    let scenario = scenario_of_run(scenario, &options)?;
    let trials = scenario.trials();
    let mut records = finished_records(&scenario, std::mem::take(&mut options.finished))?;
    let todo: Vec<u32> = (0..trials).filter(|m| !records.contains_key(m)).collect();
    let (done, world) = run_todo(&scenario, &options, todo, records.len(), |r| r)?;
    for record in done {
        records.insert(record.trial, record);
    }
    let mut result = assemble(
        &scenario,
        &options.extra_estimators,
        records.into_values().collect(),
        world,
    );
    result.trials_planned = trials;
    Ok(result)
}

/// What [`run_scenario_streamed`] returns: the run without its records, which went to
/// [`RunOptions::on_record`] (and are read back from there to write the outputs).
#[derive(Clone, Debug)]
pub struct StreamedRun {
    /// The run's scenario, seed, estimators and planned trial count.
    pub meta: RunMeta,
    /// Trial 0's world (obstacles, landmarks, bounds), for drawing.
    pub world: WorldLayout,
    /// The trials done, the `done` ones given included, in increasing order (all of them unless
    /// the run was cancelled).
    pub trials_done: Vec<u32>,
}

impl StreamedRun {
    /// True unless the run was cancelled before every planned trial finished.
    pub fn is_complete(&self) -> bool {
        self.trials_done.len() >= self.meta.trials_planned as usize
    }
}

/// [`run_scenario`] for a run of any length: each trial's record goes to
/// [`RunOptions::on_record`] (which must be given) as soon as the trial is done and is then
/// dropped, so memory does not grow with the trial count. `done` lists trials already done
/// (records the caller holds, e.g. on disk): they are not run again.
///
/// # Errors
/// As [`run_scenario`]; [`RunError::Option`] without `on_record`, with `finished` records (give
/// their trials in `done`), or for a `done` trial that is not one of the run's or is repeated.
pub fn run_scenario_streamed(
    scenario: &Scenario,
    options: RunOptions,
    done: &[u32],
) -> Result<StreamedRun, RunError> {
    let scenario = scenario_of_run(scenario, &options)?;
    let trials = scenario.trials();
    let bad = |message: String| RunError::Option {
        option: "on_record",
        message,
    };
    if options.on_record.is_none() {
        return Err(bad(
            "a streamed run needs on_record to keep its records".to_owned()
        ));
    }
    if !options.finished.is_empty() {
        return Err(RunError::Option {
            option: "finished",
            message: "a streamed run takes the trials already done, not their records".to_owned(),
        });
    }
    let mut already = BTreeSet::new();
    for &m in done {
        if let Some(message) = not_a_trial_of_run(m, None, scenario.seed(), trials) {
            return Err(RunError::Option {
                option: "done",
                message,
            });
        }
        if !already.insert(m) {
            return Err(RunError::Option {
                option: "done",
                message: format!("trial {m} is given twice"),
            });
        }
    }
    let todo: Vec<u32> = (0..trials).filter(|m| !already.contains(m)).collect();
    let (ran, world) = run_todo(&scenario, &options, todo, already.len(), |r| r.trial)?;
    already.extend(ran);
    let mut result = assemble(&scenario, &options.extra_estimators, Vec::new(), world);
    result.trials_planned = trials;
    Ok(StreamedRun {
        meta: result.meta(),
        world: result.world,
        trials_done: already.into_iter().collect(),
    })
}

/// Runs the trials `todo` of `scenario` (overrides applied) with `options` (`already` trials
/// counted as done for the progress), handing each record to `on_record` and then to `keep`;
/// returns what `keep` made of the finished trials, in trial order, and trial 0's world (built
/// afresh when trial 0 is not among those run).
fn run_todo<T: Send>(
    scenario: &Scenario,
    options: &RunOptions,
    todo: Vec<u32>,
    already: usize,
    keep: impl Fn(TrialRecord) -> T + Sync + Send,
) -> Result<(Vec<T>, WorldLayout), RunError> {
    let sim = scenario.sim_config();
    let plan = TrialPlan::new(scenario, &sim, options);
    let progress = Progress::new(options, already, scenario.trials() as usize);
    let one = |m: u32| {
        if plan.cancelled() {
            return Err(RunError::Cancelled { trial: m });
        }
        let (record, layout) = run_trial(&plan, m)?;
        if let Some(store) = &options.on_record {
            store(&record).map_err(|message| RunError::Record { trial: m, message })?;
        }
        progress.tick();
        Ok((keep(record), layout))
    };
    let results = map_trials(todo, options.threads, one)?;
    let mut world = None;
    let mut kept = Vec::with_capacity(results.len());
    for r in results {
        match r {
            Ok((value, layout)) => {
                world = world.or(layout);
                kept.push(value);
            }
            Err(RunError::Cancelled { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    let world = match world {
        Some(w) => w,
        None => first_world(&plan)?,
    };
    Ok((kept, world))
}

/// The records of a resumed run by trial index, each checked to be a trial of `scenario`.
fn finished_records(
    scenario: &Scenario,
    finished: Vec<TrialRecord>,
) -> Result<BTreeMap<u32, TrialRecord>, RunError> {
    let mut by_trial = BTreeMap::new();
    for record in finished {
        let m = record.trial;
        let problem = not_a_trial_of_run(m, Some(record.seed), scenario.seed(), scenario.trials())
            .or_else(|| {
                by_trial
                    .contains_key(&m)
                    .then(|| format!("trial {m} is given twice"))
            });
        if let Some(message) = problem {
            return Err(RunError::Option {
                option: "finished",
                message,
            });
        }
        by_trial.insert(m, record);
    }
    Ok(by_trial)
}

/// Why trial `m` (of a record with seed `seed`, when there is one) is not a trial of a run of
/// `trials` trials from base seed `base`, or `None` if it is: the check of every trial a caller
/// says is done already (records in memory, on disk, or their indices).
pub(crate) fn not_a_trial_of_run(
    m: u32,
    seed: Option<u64>,
    base: u64,
    trials: u32,
) -> Option<String> {
    let want = trial_seed(base, u64::from(m));
    if m >= trials {
        return Some(format!("trial {m} is not one of the run's {trials} trials"));
    }
    seed.filter(|&s| s != want)
        .map(|seed| format!("trial {m} has seed {seed}, the run's seed gives {want}"))
}

/// Trial 0's world when trial 0 did not run here (resumed, or dropped): its simulation built at
/// t = 0, the world a live trial 0 ends with.
fn first_world(plan: &TrialPlan<'_>) -> Result<WorldLayout, RunError> {
    let sim = Simulation::new(plan.sim, trial_seed(plan.seed, 0))
        .map_err(|source| RunError::Simulation { trial: 0, source })?;
    Ok(sim.world().layout.clone())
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
    Ok(assemble(
        scenario,
        extra,
        records,
        world.unwrap_or_default(),
    ))
}

/// The result of `records` (in trial order) of a run of `scenario` with `extra` estimators.
fn assemble(
    scenario: &Scenario,
    extra: &[ExtraEstimator],
    records: Vec<TrialRecord>,
    world: WorldLayout,
) -> RunResult {
    let mut result = RunResult::new(scenario, records, world);
    result
        .estimator_ids
        .extend(extra.iter().map(|e| e.id.clone()));
    result.offline.extend(extra.iter().map(|_| false));
    result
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

/// [`RunError::Option`] for a thread count of 0.
fn check_threads(threads: Option<usize>) -> Result<(), RunError> {
    if threads == Some(0) {
        return Err(RunError::Option {
            option: "threads",
            message: "must be at least 1".to_owned(),
        });
    }
    Ok(())
}

/// `one(m)` for every trial `m` of `trials`, in that order, on the worker threads `threads` asks
/// for ([`RunOptions::threads`]): `None` rayon's current pool, `Some(1)` serially in the calling
/// thread, `Some(n)` a new pool of `n` threads.
///
/// # Errors
/// [`RunError::Option`] for `Some(0)`, [`RunError::ThreadPool`] if the pool cannot start.
pub(crate) fn map_trials<T: Send>(
    trials: Vec<u32>,
    threads: Option<usize>,
    one: impl Fn(u32) -> T + Sync + Send,
) -> Result<Vec<T>, RunError> {
    check_threads(threads)?;
    Ok(match threads {
        Some(0 | 1) => trials.into_iter().map(one).collect(),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| RunError::ThreadPool {
                threads: n,
                message: e.to_string(),
            })?
            .install(|| trials.into_par_iter().map(&one).collect()),
        None => trials.into_par_iter().map(one).collect(),
    })
}

/// The scenario a run of `scenario` with `options` runs: its trials, seed and time limit
/// overridden, and re-validated (so an override such as a time limit shorter than a scripted
/// event is reported like a bad value in the file). What [`run_scenario`] runs; a caller that
/// identifies a run (e.g. to resume it) identifies it by this scenario.
///
/// # Errors
/// As [`run_scenario`]'s [`RunError::Scenario`] and [`RunError::Option`].
pub fn scenario_of_run(scenario: &Scenario, options: &RunOptions) -> Result<Scenario, RunError> {
    check_threads(options.threads)?;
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
