//! Checks shared by the optimisers' `validate` methods: [`swarmslam_core::check`]'s, each
//! violation wrapped in an [`OptimError::InvalidParameter`] naming the parameter.

use super::OptimError;
use swarmslam_core::check;

fn wrap(field: &str, result: check::Check) -> Result<(), OptimError> {
    result.map_err(|message| OptimError::param(field, message))
}

/// `v` must be finite.
pub(super) fn finite(field: &str, v: f64) -> Result<(), OptimError> {
    wrap(field, check::finite(v))
}

/// `v` must be finite and ≥ 0.
pub(super) fn non_negative(field: &str, v: f64) -> Result<(), OptimError> {
    wrap(field, check::non_negative(v))
}

/// `v` must be finite and > 0.
pub(super) fn positive(field: &str, v: f64) -> Result<(), OptimError> {
    wrap(field, check::positive(v))
}
