//! Rust errors → Python exceptions.
//!
//! The exception classes are defined in Python (`swarmslam/errors.py`), because several of them
//! derive from two bases (`ScenarioError(SwarmslamError, ValueError)`,
//! `ResetNeeded(SwarmslamError, gymnasium.error.ResetNeeded)`), which `create_exception!` cannot
//! express. They are imported once and cached. The mapping:
//!
//! | Rust | Python |
//! |---|---|
//! | `ScenarioError::Read` of a missing file | `ScenarioNotFoundError` (a `FileNotFoundError`) |
//! | other `ScenarioError`, `SimError`, `EstimatorError` | `ScenarioError` (a `ValueError`) |
//! | `EnvError::InvalidAction` | `InvalidAction` (a `ValueError`) |
//! | `EnvError::NotReset` | `ResetNeeded` (a `gymnasium.error.ResetNeeded`) |
//! | `EnvError::InvalidArgument`, `RunError::Option` | `InvalidArgument` (a `ValueError`) |
//! | `RunError::ThreadPool`, `EnvError::Internal` | `RunError` |

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;
use swarmslam_envs::gym::EnvError;
use swarmslam_envs::runner::RunError;
use swarmslam_envs::scenario::ScenarioError;
use swarmslam_sim::SimError;

/// `errno` of a missing file (ENOENT; the same value on every platform CPython supports).
const ENOENT: i32 = 2;

/// The exception classes of `swarmslam.errors`.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    /// `ScenarioError`.
    Scenario,
    /// `ScenarioNotFoundError`.
    ScenarioNotFound,
    /// `InvalidAction`.
    InvalidAction,
    /// `InvalidArgument`.
    InvalidArgument,
    /// `ResetNeeded`.
    ResetNeeded,
    /// `RunError`.
    Run,
}

impl Kind {
    fn class_name(self) -> &'static str {
        match self {
            Kind::Scenario => "ScenarioError",
            Kind::ScenarioNotFound => "ScenarioNotFoundError",
            Kind::InvalidAction => "InvalidAction",
            Kind::InvalidArgument => "InvalidArgument",
            Kind::ResetNeeded => "ResetNeeded",
            Kind::Run => "RunError",
        }
    }

    fn class<'py>(self, py: Python<'py>) -> PyResult<&'py Bound<'py, PyType>> {
        static CELLS: [PyOnceLock<Py<PyType>>; 6] = [
            PyOnceLock::new(),
            PyOnceLock::new(),
            PyOnceLock::new(),
            PyOnceLock::new(),
            PyOnceLock::new(),
            PyOnceLock::new(),
        ];
        CELLS[self as usize].import(py, "swarmslam.errors", self.class_name())
    }

    /// The exception `self(message)`.
    pub fn err(self, py: Python<'_>, message: impl Into<String>) -> PyErr {
        match self.class(py) {
            Ok(ty) => PyErr::from_type(ty.clone(), message.into()),
            Err(import_failed) => import_failed,
        }
    }
}

/// `ScenarioNotFoundError(ENOENT, strerror, filename)`: a `FileNotFoundError` whose `errno` and
/// `filename` are set, so it prints like Python's own `[Errno 2] ...: 'path'`.
fn not_found(py: Python<'_>, strerror: String, filename: String) -> PyErr {
    match Kind::ScenarioNotFound.class(py) {
        Ok(ty) => PyErr::from_type(ty.clone(), (ENOENT, strerror, filename)),
        Err(import_failed) => import_failed,
    }
}

/// The Python exception for a scenario error.
pub fn scenario_err(py: Python<'_>, e: &ScenarioError) -> PyErr {
    match e {
        ScenarioError::Read { path, source } if source.kind() == std::io::ErrorKind::NotFound => {
            not_found(
                py,
                format!("scenario file not found ({e})"),
                path.display().to_string(),
            )
        }
        other => Kind::Scenario.err(py, other.to_string()),
    }
}

/// The Python exception for a simulator build error (a bad value of the scenario).
pub fn sim_err(py: Python<'_>, e: &SimError, context: &str) -> PyErr {
    Kind::Scenario.err(py, format!("{context}{e}"))
}

/// The Python exception for an environment error.
pub fn env_err(py: Python<'_>, e: &EnvError) -> PyErr {
    match e {
        EnvError::Scenario(s) => scenario_err(py, s),
        EnvError::Sim(s) => sim_err(py, s, "cannot build the simulation: "),
        EnvError::Estimator(_) => Kind::Scenario.err(py, e.to_string()),
        EnvError::InvalidAction(_) => Kind::InvalidAction.err(py, e.to_string()),
        EnvError::NotReset => Kind::ResetNeeded.err(py, e.to_string()),
        EnvError::InvalidArgument(_) => Kind::InvalidArgument.err(py, e.to_string()),
        EnvError::Internal(_) => Kind::Run.err(py, e.to_string()),
    }
}

/// The Python exception for a run error.
pub fn run_err(py: Python<'_>, e: &RunError) -> PyErr {
    match e {
        RunError::Scenario(s) => scenario_err(py, s),
        RunError::Simulation { trial, source } => sim_err(py, source, &format!("trial {trial}: ")),
        RunError::Estimator { .. } => Kind::Scenario.err(py, e.to_string()),
        RunError::Option { .. } => Kind::InvalidArgument.err(py, e.to_string()),
        RunError::ThreadPool { .. } | RunError::Record { .. } | RunError::Cancelled { .. } => {
            Kind::Run.err(py, e.to_string())
        }
    }
}

/// A plain `ValueError` (wrong shapes and lengths of arrays, by Python convention).
pub fn value_err(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}
