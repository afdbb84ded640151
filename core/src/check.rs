//! Range checks of user-supplied numbers, shared by the simulator's configuration validation and
//! the estimators' parameter checks.
//!
//! Each check returns the one-line message of the violation (`must be > 0, got -1`); the caller
//! attaches the key path of the value and wraps it in its own error type. Every check but
//! [`finite`] and [`below`] first requires a finite number.
//!
//! ```
//! use swarmslam_core::check;
//! assert_eq!(check::positive(2.0), Ok(()));
//! assert_eq!(check::positive(0.0).unwrap_err(), "must be > 0, got 0");
//! assert_eq!(check::non_negative(f64::NAN).unwrap_err(), "must be a finite number, got NaN");
//! ```

/// The outcome of a check: the violation's message on failure.
pub type Check = Result<(), String>;

/// `x` is finite.
///
/// # Errors
/// `must be a finite number, got x`.
pub fn finite(x: f64) -> Check {
    if x.is_finite() {
        Ok(())
    } else {
        Err(format!("must be a finite number, got {x}"))
    }
}

/// `x` is finite and `> 0`.
///
/// # Errors
/// As [`finite`], else `must be > 0, got x`.
pub fn positive(x: f64) -> Check {
    finite(x)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(format!("must be > 0, got {x}"))
    }
}

/// `x` is finite and `≥ 0`.
///
/// # Errors
/// As [`finite`], else `must be ≥ 0, got x`.
pub fn non_negative(x: f64) -> Check {
    finite(x)?;
    if x >= 0.0 {
        Ok(())
    } else {
        Err(format!("must be ≥ 0, got {x}"))
    }
}

/// `x < max` (NaN fails).
///
/// # Errors
/// `must be < max, got x`.
pub fn below(x: f64, max: f64) -> Check {
    if x < max {
        Ok(())
    } else {
        Err(format!("must be < {max}, got {x}"))
    }
}

/// `x` is a probability, finite and in `[0, 1]`.
///
/// # Errors
/// As [`finite`], else `must be a probability in [0, 1], got x`.
pub fn probability(x: f64) -> Check {
    finite(x)?;
    if (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(format!("must be a probability in [0, 1], got {x}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_check_names_the_bound_and_the_value() {
        assert_eq!(
            finite(f64::INFINITY).unwrap_err(),
            "must be a finite number, got inf"
        );
        assert_eq!(positive(-1.5).unwrap_err(), "must be > 0, got -1.5");
        assert_eq!(non_negative(-0.1).unwrap_err(), "must be ≥ 0, got -0.1");
        assert_eq!(non_negative(0.0), Ok(()));
        assert_eq!(below(90.0, 90.0).unwrap_err(), "must be < 90, got 90");
        assert!(below(f64::NAN, 90.0).is_err());
        assert_eq!(probability(1.0), Ok(()));
        assert_eq!(
            probability(1.5).unwrap_err(),
            "must be a probability in [0, 1], got 1.5"
        );
        assert_eq!(
            probability(f64::NAN).unwrap_err(),
            "must be a finite number, got NaN"
        );
    }
}
