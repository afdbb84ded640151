//! [`PyEstimator`]: one trial's run of a Python estimator object, driven through the
//! [`Estimator`] trait like the built-in estimators.
//!
//! Per control step: `predict((v, w), dt)`, then `update(frame)` when the step carries a
//! measurement; `estimate()` is called only when the trial asks for the pose (evaluation steps,
//! control tracks), at most once per step, and for the map at the end of the trial. The bound
//! methods are looked up once per trial. The first exception or refused return value stops the
//! object for the rest of the run (it is recorded in the shared [`FailureSlot`]); the trial
//! carries on with the other estimators, and this one reports its last good pose.

use super::estimate::{self, Refusal};
use super::{Context, Failure, FailureSlot, Frame};
use pyo3::intern;
use pyo3::prelude::*;
use std::cell::Cell;
use swarmslam_core::{LandmarkEstimate, PoseEstimate, SensorFrame};
use swarmslam_estimators::{Estimator, EstimatorContext};

/// The bound methods of the object, looked up at `reset`.
struct Methods {
    predict: Py<PyAny>,
    update: Py<PyAny>,
    estimate: Py<PyAny>,
}

/// What went wrong in one callback.
enum Cause {
    /// The callback raised.
    Raised(PyErr),
    /// It returned something unusable.
    Refused(Refusal),
}

/// A Python estimator in one trial.
pub struct PyEstimator {
    id: String,
    trial: u32,
    /// `None` if the object failed (in this trial's `reset` or in an earlier trial).
    methods: Option<Methods>,
    failure: FailureSlot,
    /// Set at the first failure in this trial.
    failed: Cell<bool>,
    /// The last control step stepped (`None`: right after `reset`).
    step: Option<u64>,
    /// `estimate()`'s pose since the last step, if already asked for.
    cached: Cell<Option<PoseEstimate>>,
    /// The last pose accepted (the initial pose before any).
    last: Cell<PoseEstimate>,
}

impl PyEstimator {
    /// Looks up the object's methods and calls `reset(context)`; an object that failed before
    /// (`failure` holds its failure) is not called again.
    pub fn start(
        py: Python<'_>,
        obj: &Bound<'_, PyAny>,
        failure: FailureSlot,
        ctx: &EstimatorContext,
        trial: u32,
    ) -> Self {
        let already_failed = super::lock(&failure).is_some();
        let mut est = Self {
            id: ctx.id.clone(),
            trial,
            methods: None,
            failure,
            failed: Cell::new(already_failed),
            step: None,
            cached: Cell::new(None),
            last: Cell::new(PoseEstimate::certain(ctx.initial_pose)),
        };
        if already_failed {
            return est;
        }
        let started = (|| -> PyResult<Methods> {
            let methods = Methods {
                predict: obj.getattr(intern!(py, "predict"))?.unbind(),
                update: obj.getattr(intern!(py, "update"))?.unbind(),
                estimate: obj.getattr(intern!(py, "estimate"))?.unbind(),
            };
            let context = Bound::new(py, Context::new(py, ctx, trial)?)?;
            obj.call_method1(intern!(py, "reset"), (context,))?;
            Ok(methods)
        })();
        match started {
            Ok(m) => est.methods = Some(m),
            Err(e) => est.fail(py, "reset", None, Cause::Raised(e)),
        }
        est
    }

    /// Records the first failure of this object, in `callback` at control step `step` (`None`:
    /// before the first), and stops calling it.
    fn fail(&self, py: Python<'_>, callback: &'static str, step: Option<u64>, cause: Cause) {
        self.failed.set(true);
        let (message, traceback) = match cause {
            Cause::Raised(e) => (e.to_string(), Some(format_traceback(py, &e))),
            Cause::Refused(r) => (r, None),
        };
        let mut slot = super::lock(&self.failure);
        if slot.is_none() {
            *slot = Some(Failure {
                id: self.id.clone(),
                trial: self.trial,
                step,
                callback,
                message,
                traceback,
            });
        }
    }

    /// Calls `estimate()` and checks its value.
    fn call_estimate(&self, with_map: bool) -> Option<(PoseEstimate, Vec<LandmarkEstimate>)> {
        let m = self.methods.as_ref().filter(|_| !self.failed.get())?;
        let callback = if with_map {
            "estimate (final map)"
        } else {
            "estimate"
        };
        Python::attach(|py| {
            let parsed = match m.estimate.bind(py).call0() {
                Ok(v) => estimate::parse(&v, with_map).map_err(Cause::Refused),
                Err(e) => Err(Cause::Raised(e)),
            };
            parsed
                .map_err(|c| self.fail(py, callback, self.step, c))
                .ok()
        })
    }
}

impl Estimator for PyEstimator {
    fn step(&mut self, frame: &SensorFrame) {
        self.cached.set(None);
        if let Some(m) = self.methods.as_ref().filter(|_| !self.failed.get()) {
            Python::attach(|py| {
                let control = (frame.control.v, frame.control.w);
                let step = Some(frame.step);
                if let Err(e) = m.predict.bind(py).call1((control, frame.dt)) {
                    return self.fail(py, "predict", step, Cause::Raised(e));
                }
                if Frame::has_measurement(frame) {
                    let called = Bound::new(py, Frame::new(py, frame))
                        .and_then(|f| m.update.bind(py).call1((f,)));
                    if let Err(e) = called {
                        self.fail(py, "update", step, Cause::Raised(e));
                    }
                }
            });
        }
        self.step = Some(frame.step);
    }

    fn pose(&self) -> PoseEstimate {
        if let Some(c) = self.cached.get() {
            return c;
        }
        match self.call_estimate(false) {
            Some((e, _)) => {
                self.last.set(e);
                self.cached.set(Some(e));
                e
            }
            None => self.last.get(),
        }
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        self.call_estimate(true)
            .map(|(_, map)| map)
            .unwrap_or_default()
    }
}

/// `traceback.format_exception(e)` joined, or the exception's text if that fails.
fn format_traceback(py: Python<'_>, e: &PyErr) -> String {
    let formatted = (|| -> PyResult<String> {
        let lines = py.import(intern!(py, "traceback"))?.call_method1(
            intern!(py, "format_exception"),
            (e.get_type(py), e.value(py), e.traceback(py)),
        )?;
        Ok(lines.extract::<Vec<String>>()?.concat())
    })();
    formatted.unwrap_or_else(|_| e.to_string())
}
