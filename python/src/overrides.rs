//! Python override mappings (`{"sensors.lidar.beams": 360}`) → `(key, toml_edit::Value)` pairs
//! ([`Override`]s).
//!
//! The values are written into the scenario's TOML text by `Scenario::load_with` before it is parsed,
//! so an unknown key or a bad value fails exactly as it would in the file (a `ScenarioError`).
//! Here only the Python types are checked: `bool`, `int` (anything with `__index__`, e.g.
//! `numpy.int64`), `float` (anything with `__float__`), `str`, lists/tuples of those, and dicts
//! with `str` keys (inline tables). Anything else, `None` included, is a `TypeError`.

use pyo3::exceptions::{PyOverflowError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyMapping, PyString, PyTuple};
use swarmslam_envs::scenario::Override;
use toml_edit::{Array, InlineTable, Value};

/// The overrides of `mapping` (`None`: none), in the mapping's iteration order.
///
/// # Errors
/// `TypeError` if `mapping` is not a mapping, a key is not a `str` or a value has no TOML form;
/// `OverflowError` for an int outside the 64-bit signed range of TOML integers.
pub fn from_py(mapping: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<Override>> {
    let Some(mapping) = mapping else {
        return Ok(Vec::new());
    };
    let mapping = mapping.cast::<PyMapping>().map_err(|_| {
        PyTypeError::new_err(format!(
            "overrides must be a mapping of dotted scenario keys to values, got {}",
            type_name(mapping)
        ))
    })?;
    let mut out = Vec::new();
    for item in mapping.items()?.iter() {
        let (key, value): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
        let key = key_str(&key, "override keys")?;
        let value = value_from_py(&value).map_err(|e| prefix(value.py(), &key, e))?;
        out.push((key, value));
    }
    Ok(out)
}

/// One Python value as a TOML value.
pub fn value_from_py(value: &Bound<'_, PyAny>) -> PyResult<Value> {
    if value.is_instance_of::<PyBool>() || is_numpy_bool(value) {
        return Ok(Value::from(value.extract::<bool>()?));
    }
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(Value::from(s.to_str()?.to_owned()));
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(Value::from(value.extract::<f64>()?));
    }
    if value.hasattr("__index__")? {
        return match value.extract::<i64>() {
            Ok(i) => Ok(Value::from(i)),
            Err(_) => Err(PyOverflowError::new_err(format!(
                "{} does not fit a TOML integer (64-bit signed)",
                value.repr()?
            ))),
        };
    }
    if value.hasattr("__float__")? {
        return Ok(Value::from(value.extract::<f64>()?));
    }
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let mut array = Array::new();
        for element in value.try_iter()? {
            let element = element?;
            array.push(value_from_py(&element)?);
        }
        return Ok(Value::Array(array));
    }
    if let Ok(dict) = value.cast::<PyDict>() {
        let mut table = InlineTable::new();
        for (k, v) in dict.iter() {
            let k = key_str(&k, "inline-table keys")?;
            table.insert(&k, value_from_py(&v)?);
        }
        return Ok(Value::InlineTable(table));
    }
    Err(PyTypeError::new_err(format!(
        "{} has no TOML form (use bool, int, float, str, list or dict)",
        type_name(value)
    )))
}

fn key_str(key: &Bound<'_, PyAny>, what: &str) -> PyResult<String> {
    key.cast::<PyString>()
        .map_err(|_| PyTypeError::new_err(format!("{what} must be str, got {}", type_name(key))))?
        .to_str()
        .map(str::to_owned)
}

fn is_numpy_bool(value: &Bound<'_, PyAny>) -> bool {
    value.get_type().fully_qualified_name().is_ok_and(|n| {
        n.to_str()
            .is_ok_and(|n| n == "numpy.bool" || n == "numpy.bool_")
    })
}

fn type_name(value: &Bound<'_, PyAny>) -> String {
    value
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_owned())
}

/// The same `TypeError`/`OverflowError` with the override's key prepended to its message
/// (other exceptions, e.g. raised by a user's `__index__`, pass unchanged).
fn prefix(py: Python<'_>, key: &str, e: PyErr) -> PyErr {
    let message = || e.value(py).str().map(|s| s.to_string()).unwrap_or_default();
    if e.is_instance_of::<PyOverflowError>(py) {
        PyOverflowError::new_err(format!("override `{key}`: {}", message()))
    } else if e.is_instance_of::<PyTypeError>(py) {
        PyTypeError::new_err(format!("override `{key}`: {}", message()))
    } else {
        e
    }
}
