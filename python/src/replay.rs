//! `replay`: estimators on an exported log instead of the simulator, what `swarmslam replay`
//! does (docs/log_format.md#replay).

use crate::errors::{Kind, run_err, scenario_err};
use crate::records;
use pyo3::prelude::*;
use pyo3::types::PyList;
use std::path::PathBuf;
use swarmslam_envs::output::write_outputs;
use swarmslam_envs::replay::{ReplayError, replay_log};
use swarmslam_envs::runner::{ControlTracks, RunOptions};
use swarmslam_envs::scenario::Scenario;

/// Replays the export in `log_dir` with the estimators stored with it, or those of the scenario
/// file `scenario`; writes the outputs of `swarmslam run` into `out` when given. Returns
/// `(summary_json, records)` as `run_scenario` does. Releases the GIL while replaying.
#[pyfunction]
#[pyo3(signature = (log_dir, *, scenario=None, out=None, threads=None, records=false))]
pub fn replay<'py>(
    py: Python<'py>,
    log_dir: PathBuf,
    scenario: Option<PathBuf>,
    out: Option<PathBuf>,
    threads: Option<usize>,
    records: bool,
) -> PyResult<(String, Option<Bound<'py, PyList>>)> {
    let estimators = scenario
        .as_deref()
        .map(Scenario::load)
        .transpose()
        .map_err(|e| scenario_err(py, &e))?;
    let options = RunOptions {
        threads,
        control_tracks: ControlTracks::FirstTrial,
        ..RunOptions::default()
    };
    let result = py
        .detach(|| replay_log(&log_dir, estimators.as_ref(), options))
        .map_err(|e| match &e {
            ReplayError::Run(r) => run_err(py, r),
            ReplayError::Scenario(s) => scenario_err(py, s),
            ReplayError::Missing { .. } => Kind::Scenario.err(py, e.to_string()),
            ReplayError::Log(_) | ReplayError::Mismatch { .. } => Kind::Run.err(py, e.to_string()),
        })?;
    if let Some(out) = &out {
        write_outputs(&result, out).map_err(|e| Kind::Run.err(py, e.to_string()))?;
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
    Ok((result.summary_json(), list))
}
