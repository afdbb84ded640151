//! `export`: each trial's measurement log, what `swarmslam export` writes (docs/log_format.md).
//! The reader is pure Python (`swarmslam.log`), on numpy alone.

use crate::errors::{Kind, run_err, scenario_err};
use crate::overrides;
use pyo3::prelude::*;
use std::path::PathBuf;
use swarmslam_envs::export::{ExportError, export_scenario};
use swarmslam_envs::runner::RunOptions;
use swarmslam_envs::scenario::Scenario;

/// Records every trial of the scenario at `path` and writes `log.json` and one `trial-NNN.npz`
/// per trial into `out`; returns the paths written, `log.json` first. Releases the GIL while
/// simulating.
#[pyfunction]
#[pyo3(signature = (path, out, *, trials=None, seed=None, max_time=None, overrides=None))]
pub fn export<'py>(
    py: Python<'py>,
    path: PathBuf,
    out: PathBuf,
    trials: Option<u32>,
    seed: Option<u64>,
    max_time: Option<f64>,
    overrides: Option<&Bound<'py, PyAny>>,
) -> PyResult<Vec<String>> {
    let overrides = overrides::from_py(overrides)?;
    let scenario = Scenario::load_with(&path, &overrides).map_err(|e| scenario_err(py, &e))?;
    let options = RunOptions {
        trials,
        seed,
        max_time_override: max_time,
        ..RunOptions::default()
    };
    let summary = py
        .detach(|| export_scenario(&scenario, &options, &out))
        .map_err(|e| match &e {
            ExportError::Run(r) => run_err(py, r),
            ExportError::Io { .. } | ExportError::Scenario(_) => Kind::Run.err(py, e.to_string()),
        })?;
    Ok(summary
        .files
        .iter()
        .map(|p| p.display().to_string())
        .collect())
}
