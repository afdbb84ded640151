//! Fresh observation objects from the flat observation: the flat `float32` array itself, or the
//! `Dict` form `{field: array of the field's shape}` in spec order (each array a new object, so
//! no two observations share memory, as Gymnasium's checker requires).

use crate::tasks::ObsField;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use std::ops::Range;

/// Where each field sits in the flat observation, with its name as a Python string made once.
pub struct ObsLayout {
    fields: Vec<(Py<PyString>, Range<usize>, Vec<usize>)>,
}

impl ObsLayout {
    /// The layout of `fields` (in flat order).
    pub fn new(py: Python<'_>, fields: &[ObsField]) -> Self {
        let mut at = 0;
        let fields = fields
            .iter()
            .map(|f| {
                let len: usize = f.shape.iter().product();
                let range = at..at + len;
                at += len;
                (
                    PyString::intern(py, &f.name).unbind(),
                    range,
                    f.shape.clone(),
                )
            })
            .collect();
        Self { fields }
    }

    /// The observation of `flat`: a new flat array, or a new dict of new arrays.
    pub fn to_py<'py>(
        &self,
        py: Python<'py>,
        flat: &[f32],
        flatten: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        if flatten {
            return Ok(PyArray1::from_slice(py, flat).into_any());
        }
        let d = PyDict::new(py);
        for (name, range, shape) in &self.fields {
            let arr = PyArray1::from_slice(py, &flat[range.clone()]);
            if shape.len() == 1 {
                d.set_item(name.bind(py), arr)?;
            } else {
                d.set_item(name.bind(py), arr.reshape(shape.as_slice())?)?;
            }
        }
        Ok(d.into_any())
    }
}
