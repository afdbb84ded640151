//! Actions from NumPy: a float64 or float32 array of shape `(2,)` (any strides).
//!
//! Other inputs (lists, integer arrays) are converted by the Python layer
//! (`swarmslam._spaces.as_actions`), which raises `TypeError` for non-numeric ones.

use crate::errors::value_err;
use numpy::{Element, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

/// The two components of `obj`.
///
/// # Errors
/// `TypeError` if `obj` is not a float64/float32 NumPy array, `ValueError` if its shape is not
/// `(2,)` or it is being written by another thread.
pub fn action_from_py(obj: &Bound<'_, PyAny>) -> PyResult<[f64; 2]> {
    // `is_instance_of` first: a failed `cast` builds an error object, which costs more than
    // the step of a simple task.
    if obj.is_instance_of::<PyArrayDyn<f32>>() {
        return pair(obj.cast::<PyArrayDyn<f32>>()?, f64::from);
    }
    if obj.is_instance_of::<PyArrayDyn<f64>>() {
        return pair(obj.cast::<PyArrayDyn<f64>>()?, |x| x);
    }
    Err(PyTypeError::new_err(
        "the native step takes a float64 or float32 NumPy array of shape (2,) \
         (swarmslam.SwarmslamEnv.step converts other numeric inputs)",
    ))
}

fn pair<T: Element + Copy>(
    a: &Bound<'_, PyArrayDyn<T>>,
    to_f64: fn(T) -> f64,
) -> PyResult<[f64; 2]> {
    if a.shape() != [2] {
        return Err(value_err(format!(
            "an action must have shape (2,), got {:?}",
            a.shape()
        )));
    }
    let view = a
        .try_readonly()
        .map_err(|e| value_err(format!("the action array cannot be read: {e}")))?;
    let v = view.as_array();
    Ok([to_f64(v[0]), to_f64(v[1])])
}
