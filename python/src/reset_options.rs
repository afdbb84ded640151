//! Gymnasium's `reset(options={...})` dict → [`ResetOptions`], the one place that reads it (for
//! `Env`, `VecEnv` and their `reset_options=` constructor argument).

use crate::errors::Kind;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};
use swarmslam_envs::gym::ResetOptions;

/// The option names, in the order the error messages list them.
const KEYS: [&str; 7] = [
    "start",
    "leak_source",
    "wind",
    "targets",
    "landmarks",
    "landmark_seed",
    "randomize",
];

/// The reset options in `obj` (`None` or an empty mapping: none).
///
/// # Errors
/// `TypeError` if `obj` is not a dict, a key is not a str, or a value has the wrong type;
/// `InvalidArgument` for an unknown key or a wrong count of numbers. Ranges are checked on reset, natively.
pub fn reset_options_from_py(
    py: Python<'_>,
    obj: Option<&Bound<'_, PyAny>>,
) -> PyResult<ResetOptions> {
    let mut out = ResetOptions::default();
    let Some(obj) = obj else {
        return Ok(out);
    };
    let dict = obj
        .cast::<PyDict>()
        .map_err(|_| PyTypeError::new_err("reset options must be a dict"))?;
    for (k, v) in dict.iter() {
        let key = k
            .cast::<PyString>()
            .map_err(|_| PyTypeError::new_err("reset option names must be str"))?
            .to_str()?
            .to_owned();
        match key.as_str() {
            "start" => out.start = Some(numbers(py, &key, &v)?),
            "leak_source" => out.leak_source = Some(numbers(py, &key, &v)?),
            "wind" => out.wind = Some(numbers(py, &key, &v)?),
            "targets" => out.targets = Some(points(py, &key, &v)?),
            "landmarks" => out.landmarks = Some(points(py, &key, &v)?),
            "landmark_seed" => {
                if v.is_instance_of::<PyBool>() {
                    return Err(PyTypeError::new_err(
                        "reset option `landmark_seed` must be an int, got a bool",
                    ));
                }
                let seed: i128 = v.extract().map_err(|_| {
                    PyTypeError::new_err("reset option `landmark_seed` must be an int")
                })?;
                out.landmark_seed = Some(u64::try_from(seed).map_err(|_| {
                    Kind::InvalidArgument.err(
                        py,
                        format!("reset option `landmark_seed` must be in [0, 2**64), got {seed}"),
                    )
                })?);
            }
            "randomize" => {
                out.randomize = v
                    .cast::<PyBool>()
                    .map_err(|_| PyTypeError::new_err("reset option `randomize` must be a bool"))?
                    .is_true();
            }
            _ => {
                return Err(Kind::InvalidArgument.err(
                    py,
                    format!(
                        "unknown reset option `{key}`; the options: {} (and, for a vector env, \
                         reset_mask)",
                        KEYS.join(", ")
                    ),
                ));
            }
        }
    }
    Ok(out)
}

/// A sequence of `(x, y)` points.
fn points(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<[f64; 2]>> {
    let items: Vec<Bound<'_, PyAny>> = v.extract().map_err(|_| {
        PyTypeError::new_err(format!("reset option `{key}` must be a sequence of (x, y)"))
    })?;
    items.iter().map(|p| numbers::<2>(py, key, p)).collect()
}

/// `N` numbers from a sequence (tuple, list, NumPy array); `InvalidArgument` for another count.
fn numbers<const N: usize>(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<[f64; N]> {
    let items: Vec<f64> = v.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "reset option `{key}` must be a sequence of {N} numbers"
        ))
    })?;
    items.try_into().map_err(|got: Vec<f64>| {
        Kind::InvalidArgument.err(
            py,
            format!(
                "reset option `{key}` must hold {N} numbers, got {}",
                got.len()
            ),
        )
    })
}
