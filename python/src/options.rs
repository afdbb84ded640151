//! The keyword arguments shared by `Env` and `VecEnv` → [`EnvOptions`] and the [`TaskKind`].

use crate::errors::{env_err, value_err};
use crate::overrides;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyMapping, PyString};
use std::path::PathBuf;
use swarmslam_envs::gym::{EnvOptions, TaskKind};

/// The task named `task` (`"LandmarkField-v0"`, with or without the `swarmslam/` namespace).
pub fn task_kind(py: Python<'_>, task: &str) -> PyResult<TaskKind> {
    TaskKind::from_id(task).map_err(|e| env_err(py, &e))
}

/// Builds the options; `None` arguments keep [`EnvOptions::default`]'s values.
///
/// # Errors
/// `TypeError` for a wrong argument type (e.g. a non-str estimator id, non-numeric params),
/// `ValueError` for a render size that is not two positive pixel counts.
pub fn env_options(
    scenario: Option<PathBuf>,
    overrides: Option<&Bound<'_, PyAny>>,
    estimator: Option<String>,
    params: Option<&Bound<'_, PyAny>>,
    render_size: Option<(i64, i64)>,
    max_episode_steps: Option<u32>,
) -> PyResult<EnvOptions> {
    let mut opts = EnvOptions {
        scenario_path: scenario,
        overrides: overrides::from_py(overrides)?,
        estimator,
        params: params_from_py(params)?,
        max_episode_steps,
        ..EnvOptions::default()
    };
    if let Some((w, h)) = render_size {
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
    Ok(opts)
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
