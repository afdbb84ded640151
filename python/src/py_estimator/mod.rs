//! Python estimators in the loop: `run_scenario(..., estimators=[...])` runs Python objects
//! beside the scenario's estimators, on the same frames (docs/python_estimators.md).
//!
//! Each object becomes an [`ExtraEstimator`] of the run (the trial loop's one hook for estimators
//! no scenario entry describes) whose build function calls `reset(context)` on the same object at
//! the start of every trial. The objects are shared by all trials, so a run with Python
//! estimators runs its trials serially, in order, on the calling thread, holding the GIL.
//!
//! A failure (an exception, or a return value [`estimate`] refuses) is recorded once per object
//! with its traceback; the object is not called again in the run, and the caller drops its
//! tracks from the result before writing outputs.

mod adapter;
mod context;
mod estimate;
mod frame;

use adapter::PyEstimator;
pub use context::Context;
pub use frame::Frame;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::{Arc, Mutex, MutexGuard};
use swarmslam_envs::runner::{ExtraEstimator, RunResult};
use swarmslam_estimators::{Estimator, EstimatorContext, EstimatorError};

/// The first failure of one Python estimator in a run.
#[derive(Clone, Debug)]
pub struct Failure {
    /// The estimator's id.
    pub id: String,
    /// Trial index.
    pub trial: u32,
    /// The control step being processed (`predict`, `update`) or just processed (`estimate`);
    /// `None` for `reset` and for `estimate` before the first step.
    pub step: Option<u64>,
    /// The callback: `reset`, `predict`, `update`, `estimate` or `estimate (final map)`.
    pub callback: &'static str,
    /// The exception's text or why the returned value was refused.
    pub message: String,
    /// The formatted traceback, when the callback raised.
    pub traceback: Option<String>,
}

impl Failure {
    /// One line: `estimator "ekf": trial 0, step 17, update(): ZeroDivisionError: ...`.
    pub fn summary(&self) -> String {
        let step = self.step.map_or_else(
            || "before the first step".to_owned(),
            |s| format!("step {s}"),
        );
        format!(
            "estimator {:?}: trial {}, {step}, {}(): {}",
            self.id, self.trial, self.callback, self.message
        )
    }

    /// As a dict `{"id", "trial", "step", "callback", "message", "traceback"}`.
    pub fn to_py<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("id", &self.id)?;
        d.set_item("trial", self.trial)?;
        d.set_item("step", self.step)?;
        d.set_item("callback", self.callback)?;
        d.set_item("message", &self.message)?;
        d.set_item("traceback", &self.traceback)?;
        d.set_item("summary", self.summary())?;
        Ok(d)
    }
}

/// Where an estimator's first failure is kept, shared by its instances of every trial.
pub type FailureSlot = Arc<Mutex<Option<Failure>>>;

/// The slot's content, whether or not a holder panicked.
fn lock(slot: &FailureSlot) -> MutexGuard<'_, Option<Failure>> {
    slot.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// One Python estimator of a run.
struct Entry {
    id: String,
    obj: Arc<Py<PyAny>>,
    failure: FailureSlot,
}

/// The Python estimators of one run.
#[derive(Default)]
pub struct PyEstimators {
    entries: Vec<Entry>,
}

impl PyEstimators {
    /// From `[(id, object), ...]` (the package resolves the ids and checks the methods).
    ///
    /// # Errors
    /// `TypeError` if `list` is not an iterable of `(str, object)` pairs.
    pub fn from_py(list: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let Some(list) = list else {
            return Ok(Self::default());
        };
        let mut entries = Vec::new();
        for item in list.try_iter()? {
            let (id, obj): (String, Bound<'_, PyAny>) = item?
                .extract()
                .map_err(|_| PyTypeError::new_err("estimators must be (id, estimator) pairs"))?;
            entries.push(Entry {
                id,
                obj: Arc::new(obj.unbind()),
                failure: FailureSlot::default(),
            });
        }
        Ok(Self { entries })
    }

    /// True without Python estimators.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The run's extra estimators; trial `m` is told `m = trial_seed − base_seed`.
    pub fn extra(&self, base_seed: u64) -> Vec<ExtraEstimator> {
        self.entries
            .iter()
            .map(|e| {
                let (obj, failure) = (Arc::clone(&e.obj), Arc::clone(&e.failure));
                ExtraEstimator {
                    id: e.id.clone(),
                    build: Arc::new(move |ctx: &EstimatorContext| -> Result<Box<dyn Estimator>, EstimatorError> {
                        let trial = u32::try_from(ctx.trial_seed.wrapping_sub(base_seed))
                            .unwrap_or(u32::MAX);
                        let est = Python::attach(|py| {
                            PyEstimator::start(py, obj.bind(py), Arc::clone(&failure), ctx, trial)
                        });
                        Ok(Box::new(est))
                    }),
                }
            })
            .collect()
    }

    /// The failures of the run, in estimator order.
    pub fn failures(&self) -> Vec<Failure> {
        self.entries
            .iter()
            .filter_map(|e| lock(&e.failure).clone())
            .collect()
    }
}

/// Removes the tracks of the estimators named in `failures` from `result` (ids and every trial's
/// tracks), so the outputs hold only estimators that ran to the end.
pub fn drop_failed(result: &mut RunResult, failures: &[Failure]) {
    let keep: Vec<bool> = result
        .estimator_ids
        .iter()
        .map(|id| !failures.iter().any(|f| &f.id == id))
        .collect();
    let mut k = keep.iter();
    result.estimator_ids.retain(|_| *k.next().unwrap_or(&true));
    for trial in &mut result.trials {
        let mut k = keep.iter();
        trial.estimators.retain(|_| *k.next().unwrap_or(&true));
    }
}
