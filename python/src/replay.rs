//! `replay`: estimators on an exported log instead of the simulator, what `swarmslam replay`
//! does (docs/log_format.md#replay), with Python estimators beside the log's own if given.

use crate::errors::{Kind, run_err, scenario_err};
use crate::py_estimator::PyEstimators;
use crate::run::deliver;
use pyo3::prelude::*;
use pyo3::types::PyList;
use std::path::PathBuf;
use swarmslam_envs::export::read_log;
use swarmslam_envs::replay::{ReplayError, replay_log};
use swarmslam_envs::runner::{ControlTracks, RunOptions};
use swarmslam_envs::scenario::Scenario;

/// Replays the export in `log_dir` with the estimators stored with it, or those of the scenario
/// file `scenario`, and the Python `estimators` (`(id, object)` pairs, as in `run_scenario`)
/// beside them; writes the outputs of `swarmslam run` into `out` when given. Returns
/// `(summary_json, records, failures)` as `run_scenario` does. Releases the GIL while replaying
/// unless Python estimators run (then the trials run on this thread, holding it).
#[pyfunction]
#[pyo3(signature = (log_dir, *, scenario=None, out=None, threads=None, records=false,
                    estimators=None))]
pub fn replay<'py>(
    py: Python<'py>,
    log_dir: PathBuf,
    scenario: Option<PathBuf>,
    out: Option<PathBuf>,
    threads: Option<usize>,
    records: bool,
    estimators: Option<&Bound<'py, PyAny>>,
) -> PyResult<(String, Option<Bound<'py, PyList>>, Bound<'py, PyList>)> {
    let scenario = scenario
        .as_deref()
        .map(Scenario::load)
        .transpose()
        .map_err(|e| scenario_err(py, &e))?;
    let python = PyEstimators::from_py(estimators)?;
    let mut options = RunOptions {
        threads,
        control_tracks: ControlTracks::FirstTrial,
        ..RunOptions::default()
    };
    if !python.is_empty() {
        // The trial number a Python estimator is told is its seed's offset from the log's seed.
        let log = read_log(&log_dir).map_err(|e| Kind::Run.err(py, e.to_string()))?;
        options.extra_estimators = python.extra(log.scenario.seed());
        options.threads = Some(1);
    }
    let replayed = if python.is_empty() {
        py.detach(|| replay_log(&log_dir, scenario.as_ref(), options))
    } else {
        // The Python estimators are called from this thread, which keeps the GIL.
        replay_log(&log_dir, scenario.as_ref(), options)
    };
    let result = replayed.map_err(|e| match &e {
        ReplayError::Run(r) => run_err(py, r),
        ReplayError::Scenario(s) => scenario_err(py, s),
        ReplayError::Missing { .. } => Kind::Scenario.err(py, e.to_string()),
        ReplayError::Log(_) | ReplayError::Mismatch { .. } => Kind::Run.err(py, e.to_string()),
    })?;
    deliver(py, result, &python, out, records)
}
