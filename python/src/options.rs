//! The constructor arguments shared by `Env` and `VecEnv`: [`EnvArgs`] → the [`TaskKind`] and
//! [`EnvOptions`], and the native build with the GIL released.

use crate::errors::{env_err, value_err};
use crate::overrides;
use crate::reset_options::reset_options_from_py;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyMapping, PyString};
use std::path::PathBuf;
use swarmslam_envs::gym::{EnvError, EnvOptions, TaskKind};

/// The arguments both native constructors take, as PyO3 hands them over (the signatures of
/// `Env.__new__` and `VecEnv.__new__` list them; this is the one place that reads them).
pub struct EnvArgs<'a, 'py> {
    /// Task id, with or without the `swarmslam/` namespace.
    pub task: &'a str,
    /// Scenario file replacing the task's default.
    pub scenario: Option<PathBuf>,
    /// Mapping of dotted scenario keys to values.
    pub overrides: Option<&'a Bound<'py, PyAny>>,
    /// Id of the estimator run in the loop.
    pub estimator: Option<String>,
    /// Mapping of task parameter names to numbers.
    pub params: Option<&'a Bound<'py, PyAny>>,
    /// `(width, height)` of rendered frames in pixels.
    pub render_size: Option<(i64, i64)>,
    /// Time limit in control steps.
    pub max_episode_steps: Option<u32>,
    /// Clip out-of-range action components instead of rejecting them.
    pub clip_actions: bool,
    /// The dict of reset options used by every reset that names none.
    pub reset_options: Option<&'a Bound<'py, PyAny>>,
}

impl EnvArgs<'_, '_> {
    /// The task and the options; `None` arguments keep [`EnvOptions::default`]'s values.
    ///
    /// # Errors
    /// `InvalidArgument` for an unknown task id, `TypeError` for a wrong argument type (e.g.
    /// non-numeric params), `ValueError` for a render size that is not two positive pixel
    /// counts.
    fn resolve(self, py: Python<'_>) -> PyResult<(TaskKind, EnvOptions)> {
        let kind = TaskKind::from_id(self.task).map_err(|e| env_err(py, &e))?;
        let mut opts = EnvOptions {
            scenario_path: self.scenario,
            overrides: overrides::from_py(self.overrides)?,
            estimator: self.estimator,
            params: params_from_py(self.params)?,
            max_episode_steps: self.max_episode_steps,
            clip_actions: self.clip_actions,
            reset_options: reset_options_from_py(py, self.reset_options)?,
            ..EnvOptions::default()
        };
        if let Some((w, h)) = self.render_size {
            let px = |v: i64| u32::try_from(v).ok().filter(|&v| v > 0);
            match (px(w), px(h)) {
                (Some(w), Some(h)) => opts.render_size = (w, h),
                _ => {
                    return Err(value_err(format!(
                        "render_size must be (width, height) in positive pixels, got ({w}, {h})"
                    )));
                }
            }
        }
        Ok((kind, opts))
    }

    /// Resolves the arguments, then runs `build` on them with the GIL released (loading the
    /// scenario and building the simulation take a while); its error becomes the matching
    /// `swarmslam` exception.
    ///
    /// # Errors
    /// Those of [`Self::resolve`] and of `build`.
    pub fn build<T: Send>(
        self,
        py: Python<'_>,
        build: impl FnOnce(TaskKind, EnvOptions) -> Result<T, EnvError> + Send,
    ) -> PyResult<T> {
        let (kind, opts) = self.resolve(py)?;
        py.detach(|| build(kind, opts)).map_err(|e| env_err(py, &e))
    }
}

fn params_from_py(params: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<(String, f64)>> {
    let Some(params) = params else {
        return Ok(Vec::new());
    };
    let mapping = params.cast::<PyMapping>().map_err(|_| {
        PyTypeError::new_err("params must be a mapping of parameter names to numbers")
    })?;
    let mut out = Vec::new();
    for item in mapping.items()?.iter() {
        let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
        let k = k
            .cast::<PyString>()
            .map_err(|_| PyTypeError::new_err("params keys must be str"))?
            .to_str()?
            .to_owned();
        let v: f64 = v
            .extract()
            .map_err(|_| PyTypeError::new_err(format!("params[{k:?}] must be a number")))?;
        out.push((k, v));
    }
    Ok(out)
}
