//! Checks shared by the optimisers' `validate` methods.

use super::OptimError;

/// `v` must be finite.
pub(super) fn finite(field: &str, v: f64) -> Result<(), OptimError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(OptimError::param(field, format!("must be finite, got {v}")))
    }
}

/// `v` must be finite and ≥ 0.
pub(super) fn non_negative(field: &str, v: f64) -> Result<(), OptimError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(OptimError::param(
            field,
            format!("must be finite and ≥ 0, got {v}"),
        ))
    }
}

/// `v` must be finite and > 0.
pub(super) fn positive(field: &str, v: f64) -> Result<(), OptimError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(OptimError::param(
            field,
            format!("must be finite and > 0, got {v}"),
        ))
    }
}
