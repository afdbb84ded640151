//! Validation of scenario numbers: every user-supplied value goes through one of these before use.

use crate::SimError;

/// `value` if it is finite and `> 0`, else an error naming `field`.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, SimError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SimError::invalid(
            field,
            format!("must be finite and > 0, got {value}"),
        ))
    }
}

/// `value` if it is finite and `≥ 0`, else an error naming `field`.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64, SimError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SimError::invalid(
            field,
            format!("must be finite and ≥ 0, got {value}"),
        ))
    }
}

/// `value` if it is finite, else an error naming `field`.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, SimError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SimError::invalid(
            field,
            format!("must be finite, got {value}"),
        ))
    }
}
