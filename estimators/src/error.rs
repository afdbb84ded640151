//! Errors of building an estimator, or of an offline estimator's solve.

use thiserror::Error;

/// Why an estimator could not be built from its configuration, or an offline estimator failed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum EstimatorError {
    /// A parameter is out of its valid range; `field` names it relative to the estimator entry.
    #[error("{field}: {message}")]
    InvalidParameter {
        /// The offending key, e.g. `particles`.
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// The estimator needs a sensor the scenario does not have.
    #[error(
        "estimator `{estimator}` needs the `{sensor}` sensor, which the scenario does not configure"
    )]
    MissingSensor {
        /// Estimator id.
        estimator: String,
        /// Sensor section name, e.g. `sensors.landmarks`.
        sensor: String,
    },
    /// The estimator has no model of a sensor mount (`sensors.offset`, docs/models.md#frames-poses-and-angles) and
    /// refuses a non-zero one rather than run silently biased.
    #[error("estimator `{estimator}`: sensor offset is not supported by {kind}")]
    UnsupportedSensorOffset {
        /// Estimator id.
        estimator: String,
        /// Estimator kind, e.g. `mcl`.
        kind: String,
    },
    /// An offline estimator's solve after the run failed ([`crate::Estimator::finish`]).
    #[error("estimator `{estimator}` failed after the run: {message}")]
    Failed {
        /// Estimator id.
        estimator: String,
        /// What went wrong.
        message: String,
    },
}
