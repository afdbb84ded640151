//! Errors of building or running a simulation.

use thiserror::Error;

/// Why a simulation could not be built. `field` is the scenario key path, e.g. `route.points[3]`.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// A configuration value is invalid.
    #[error("{field}: {message}")]
    Invalid {
        /// Scenario key path of the offending value.
        field: String,
        /// What is wrong.
        message: String,
    },
}

impl SimError {
    /// Shorthand for [`SimError::Invalid`].
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        SimError::Invalid {
            field: field.into(),
            message: message.into(),
        }
    }
}
