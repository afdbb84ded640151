//! The checks the configuration types' `validate` methods are written with: each names the key
//! path of the offending value (built only when a check fails) in a [`SimError::Invalid`].
//!
//! The number checks themselves are [`swarmslam_core::check`]'s, shared with the estimators.

use super::TimingConfig;
use super::limits::{MAX_LIST, MAX_LOOPS, MULTIPLE_TOLERANCE};
use crate::SimError;
use swarmslam_core::check as number;

/// The outcome of a validation.
pub(crate) type Check = Result<(), SimError>;

/// `path.name`, or `name` at the top level.
pub(crate) fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_owned()
    } else {
        format!("{path}.{name}")
    }
}

/// The values of one table, at key path `path` (e.g. `sensors.lidar`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Table<'a>(pub &'a str);

impl Table<'_> {
    /// The key path of field `name` of this table.
    pub(crate) fn key(self, name: &str) -> String {
        join(self.0, name)
    }

    /// An error on field `name`.
    pub(crate) fn invalid(self, name: &str, message: impl Into<String>) -> SimError {
        SimError::invalid(self.key(name), message)
    }

    fn wrap(self, name: &str, check: number::Check) -> Check {
        check.map_err(|m| self.invalid(name, m))
    }

    /// Field `name` is finite.
    pub(crate) fn finite(self, name: &str, x: f64) -> Check {
        self.wrap(name, number::finite(x))
    }

    /// Field `name` is finite and `> 0`.
    pub(crate) fn positive(self, name: &str, x: f64) -> Check {
        self.wrap(name, number::positive(x))
    }

    /// Field `name` is finite and `≥ 0`.
    pub(crate) fn non_negative(self, name: &str, x: f64) -> Check {
        self.wrap(name, number::non_negative(x))
    }

    /// Field `name` is `< max`.
    pub(crate) fn below(self, name: &str, x: f64, max: f64) -> Check {
        self.wrap(name, number::below(x, max))
    }

    /// Field `name` is a probability.
    pub(crate) fn probability(self, name: &str, x: f64) -> Check {
        self.wrap(name, number::probability(x))
    }

    /// Field `name` is a field of view in (0, 360] degrees.
    pub(crate) fn fov(self, name: &str, deg: f64) -> Check {
        self.positive(name, deg)?;
        if deg <= 360.0 {
            Ok(())
        } else {
            Err(self.invalid(name, format!("must be in (0, 360] degrees, got {deg}")))
        }
    }

    /// Field `name` is a point `[x, y]` of finite coordinates.
    pub(crate) fn point(self, name: &str, p: [f64; 2]) -> Check {
        for (i, x) in p.iter().enumerate() {
            if let Err(m) = number::finite(*x) {
                return Err(self.invalid(&format!("{name}[{i}]"), m));
            }
        }
        Ok(())
    }

    /// Field `name` is a list of at most [`MAX_LIST`] finite points.
    pub(crate) fn points(self, name: &str, p: &[[f64; 2]]) -> Check {
        self.list_len(name, p.len())?;
        for (i, q) in p.iter().enumerate() {
            self.point(&format!("{name}[{i}]"), *q)?;
        }
        Ok(())
    }

    /// Field `name` is a list of at most [`MAX_LIST`] entries.
    pub(crate) fn list_len(self, name: &str, n: usize) -> Check {
        if n <= MAX_LIST {
            Ok(())
        } else {
            Err(self.invalid(name, format!("{n} entries exceed the limit of {MAX_LIST}")))
        }
    }

    /// Field `name` is a loop count in `1..=MAX_LOOPS`.
    pub(crate) fn loops(self, name: &str, n: u32) -> Check {
        if (1..=MAX_LOOPS).contains(&n) {
            Ok(())
        } else {
            Err(self.invalid(name, format!("must be between 1 and {MAX_LOOPS}, got {n}")))
        }
    }

    /// Fields `min_name`, `max_name` are the finite corners of a non-empty rectangle.
    pub(crate) fn rectangle(
        self,
        min_name: &str,
        max_name: &str,
        min: [f64; 2],
        max: [f64; 2],
    ) -> Check {
        self.point(min_name, min)?;
        self.point(max_name, max)?;
        if min[0] < max[0] && min[1] < max[1] {
            Ok(())
        } else {
            Err(self.invalid(
                max_name,
                format!(
                    "must be above and right of {} = {min:?}, got {max:?}",
                    self.key(min_name)
                ),
            ))
        }
    }

    /// Field `name` is a sensor period: positive and a whole multiple (≥ 1) of
    /// `timing.dt_controls`.
    pub(crate) fn period(self, name: &str, dt: f64, t: &TimingConfig) -> Check {
        self.positive(name, dt)?;
        let n = dt / t.dt_controls;
        if !is_whole(n) || n.round() < 1.0 {
            return Err(self.invalid(
                name,
                format!(
                    "must be a whole multiple of timing.dt_controls = {} s, got {dt} s ({n} steps)",
                    t.dt_controls
                ),
            ));
        }
        Ok(())
    }
}

/// Whether `n` is within [`MULTIPLE_TOLERANCE`] (relative) of a whole number.
pub(crate) fn is_whole(n: f64) -> bool {
    n.is_finite() && (n - n.round()).abs() <= MULTIPLE_TOLERANCE * n.abs().max(1.0)
}
