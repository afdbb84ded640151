//! Batch runs: `run_scenario` (what `swarmslam run` does), and the two halves of a distributed
//! run, `run_trial` (one trial, e.g. inside a Ray task) and `summarize` (the summary of
//! collected trial records).
//!
//! All three release the GIL while simulating.

use crate::errors::{Kind, run_err, scenario_err, value_err};
use crate::py_estimator::{PyEstimators, drop_failed};
use crate::{overrides, records};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::{Path, PathBuf};
use swarmslam_core::trial_seed;
use swarmslam_envs::output::write_outputs;
use swarmslam_envs::runner::{self, ControlTracks, RunOptions, RunResult, TrialRecord};
use swarmslam_envs::scenario::{Override, Scenario, check_trials};
use swarmslam_sim::WorldLayout;

/// The scenario at `path` with `overrides` written into its text before parsing, so an unknown
/// key or bad value is reported exactly as in the file.
fn load(py: Python<'_>, path: &Path, overrides: &[Override]) -> PyResult<Scenario> {
    Scenario::load_with(path, overrides).map_err(|e| scenario_err(py, &e))
}

/// Loads and checks a scenario (with overrides, trial count and seed applied) without running it:
/// `{"name", "seed", "trials", "estimators": [ids]}`. What a sweep calls on every grid point
/// before running any, so a bad point fails first.
#[pyfunction]
#[pyo3(signature = (path, *, trials=None, seed=None, overrides=None))]
pub fn scenario_info<'py>(
    py: Python<'py>,
    path: PathBuf,
    trials: Option<u32>,
    seed: Option<u64>,
    overrides: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let overrides = overrides::from_py(overrides)?;
    let scenario = load(py, &path, &overrides)?;
    if let Some(t) = trials {
        check_trials(t).map_err(|message| {
            run_err(
                py,
                &runner::RunError::Option {
                    option: "trials",
                    message,
                },
            )
        })?;
    }
    let ids: Vec<&str> = scenario.estimators().iter().map(|e| e.id()).collect();
    let d = PyDict::new(py);
    d.set_item("name", scenario.name())?;
    d.set_item("seed", seed.unwrap_or_else(|| scenario.seed()))?;
    d.set_item("trials", trials.unwrap_or_else(|| scenario.trials()))?;
    d.set_item("estimators", ids)?;
    Ok(d)
}

/// Runs every trial of a scenario and returns `(summary_json, records, failures)`.
///
/// `summary_json` is byte for byte what `swarmslam run` writes to `summary.json` (timings
/// aside, which depend on the machine); `records` is one dict per trial when `records` is true.
/// `estimators` are `(id, object)` pairs of Python estimators run beside the scenario's (then
/// the trials run serially on this thread, holding the GIL); `failures` lists the first failure
/// of each that raised or returned an unusable value, as dicts, and those estimators are left
/// out of the summary, the records and the files. With `out`, the files of `swarmslam run
/// --out` are written there.
#[pyfunction]
#[pyo3(signature = (path, *, trials=None, seed=None, max_time=None, overrides=None, threads=None,
                    records=false, estimators=None, out=None))]
#[allow(clippy::too_many_arguments)]
pub fn run_scenario<'py>(
    py: Python<'py>,
    path: PathBuf,
    trials: Option<u32>,
    seed: Option<u64>,
    max_time: Option<f64>,
    overrides: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
    records: bool,
    estimators: Option<&Bound<'py, PyAny>>,
    out: Option<PathBuf>,
) -> PyResult<(String, Option<Bound<'py, PyList>>, Bound<'py, PyList>)> {
    let overrides = overrides::from_py(overrides)?;
    let scenario = load(py, &path, &overrides)?;
    let python = PyEstimators::from_py(estimators)?;
    let options = RunOptions {
        trials,
        seed,
        max_time_override: max_time,
        threads: if python.is_empty() { threads } else { Some(1) },
        control_tracks: ControlTracks::FirstTrial,
        extra_estimators: python.extra(seed.unwrap_or_else(|| scenario.seed())),
        ..RunOptions::default()
    };
    let result = if python.is_empty() {
        py.detach(|| runner::run_scenario(&scenario, options))
    } else {
        // The Python estimators are called from this thread, which keeps the GIL.
        runner::run_scenario(&scenario, options)
    }
    .map_err(|e| run_err(py, &e))?;
    deliver(py, result, &python, out, records)
}

/// What `run_scenario` and `replay` return for a finished run: the estimators in `python` that
/// failed are dropped from `result` (and listed as failures), the files of `swarmslam run --out`
/// are written into `out` if given, and the records are converted if asked for.
pub(crate) fn deliver<'py>(
    py: Python<'py>,
    mut result: RunResult,
    python: &PyEstimators,
    out: Option<PathBuf>,
    records: bool,
) -> PyResult<(String, Option<Bound<'py, PyList>>, Bound<'py, PyList>)> {
    let failures = python.failures();
    drop_failed(&mut result, &failures);
    if let Some(dir) = out {
        py.detach(|| write_outputs(&result, &dir))
            .map_err(|e| Kind::Run.err(py, e.to_string()))?;
    }
    let list = if records {
        let dicts = result
            .trials
            .iter()
            .map(|r| records::to_py(py, r, &result.estimator_ids))
            .collect::<PyResult<Vec<_>>>()?;
        Some(PyList::new(py, dicts)?)
    } else {
        None
    };
    let failures = failures
        .iter()
        .map(|f| f.to_py(py))
        .collect::<PyResult<Vec<_>>>()?;
    Ok((result.summary_json(), list, PyList::new(py, failures)?))
}

/// Runs trial `trial` of a scenario alone and returns its record (a dict of NumPy arrays).
///
/// Trial m of a run with base seed s uses seed `s + m` (docs/models.md#seeding-and-monte-carlo-trials) and depends on
/// nothing else, so this is the same record `run_scenario` produces for that trial: it runs a
/// one-trial run with base seed `s + m` and renumbers the trial. Trial 0 keeps its
/// control-step tracks, as in `run_scenario`.
#[pyfunction]
#[pyo3(signature = (path, trial, *, seed=None, overrides=None))]
pub fn run_trial<'py>(
    py: Python<'py>,
    path: PathBuf,
    trial: u32,
    seed: Option<u64>,
    overrides: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let overrides = overrides::from_py(overrides)?;
    let scenario = load(py, &path, &overrides)?;
    let base = seed.unwrap_or_else(|| scenario.seed());
    let options = RunOptions {
        trials: Some(1),
        seed: Some(trial_seed(base, u64::from(trial))),
        threads: Some(1),
        control_tracks: if trial == 0 {
            ControlTracks::FirstTrial
        } else {
            ControlTracks::None
        },
        ..RunOptions::default()
    };
    let mut result = py
        .detach(|| runner::run_scenario(&scenario, options))
        .map_err(|e| run_err(py, &renumber(e, trial)))?;
    let mut record = result
        .trials
        .pop()
        .ok_or_else(|| value_err("the one-trial run produced no trial"))?;
    record.trial = trial;
    Ok(records::to_py(py, &record, &result.estimator_ids)?.into_any())
}

/// The summary JSON of a run made of `records` (dicts from `run_trial`, any order).
///
/// Equal to `run_scenario`'s summary for the same scenario, overrides, seed and trials
/// (timings aside).
#[pyfunction]
#[pyo3(signature = (path, records, *, seed=None, overrides=None))]
pub fn summarize<'py>(
    py: Python<'py>,
    path: PathBuf,
    records: &Bound<'py, PyAny>,
    seed: Option<u64>,
    overrides: Option<&Bound<'py, PyAny>>,
) -> PyResult<String> {
    let overrides = overrides::from_py(overrides)?;
    let scenario = load(py, &path, &overrides)?;
    let ids: Vec<String> = scenario
        .estimators()
        .iter()
        .map(|e| e.id().to_owned())
        .collect();
    let mut trials = records
        .try_iter()?
        .map(|r| records::from_py(&r?, &ids))
        .collect::<PyResult<Vec<TrialRecord>>>()?;
    trials.sort_by_key(|t| t.trial);
    for (m, t) in trials.iter().enumerate() {
        if usize::try_from(t.trial).ok() != Some(m) {
            return Err(value_err(format!(
                "records must be trials 0..{} exactly once; trial {m} is missing or repeated",
                trials.len()
            )));
        }
    }
    if trials.is_empty() {
        return Err(value_err("no trial records to summarize"));
    }
    let mut file = scenario.file().clone();
    if let Some(seed) = seed {
        file.seed = seed;
    }
    file.name = Some(scenario.name().to_owned());
    let scenario = Scenario::from_file(file, scenario.path()).map_err(|e| scenario_err(py, &e))?;
    Ok(RunResult::new(&scenario, trials, WorldLayout::default()).summary_json())
}

/// A one-trial run's error about its trial 0, renamed to trial `trial`.
fn renumber(e: runner::RunError, trial: u32) -> runner::RunError {
    match e {
        runner::RunError::Simulation { source, .. } => {
            runner::RunError::Simulation { trial, source }
        }
        runner::RunError::Estimator { id, source, .. } => {
            runner::RunError::Estimator { trial, id, source }
        }
        other => other,
    }
}
