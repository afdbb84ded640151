//! [`OptimError`]: everything that can go wrong when building or running an optimiser.

use thiserror::Error;

/// Why an optimiser, a benchmark or a comparison could not be built or run.
///
/// Every user-facing input (bounds, population size, parameters, names, start positions) is
/// validated and reported through this type; nothing in [`crate::optim`] panics on user input.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum OptimError {
    /// The search box is invalid in dimension `dim` (non-finite, `lo ≥ hi`, or an empty box).
    #[error("invalid bounds in dimension {dim}: {message}")]
    InvalidBounds {
        /// The offending dimension (0-based; 0 also for whole-box problems such as `d = 0`).
        dim: usize,
        /// What is wrong.
        message: String,
    },
    /// A parameter is out of its valid range; `field` is its config key, e.g. `pso.w`.
    #[error("{field}: {message}")]
    InvalidParameter {
        /// The offending key.
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// A slice has the wrong length for the problem's dimension or population.
    #[error("{what}: expected length {expected}, got {found}")]
    DimensionMismatch {
        /// What was passed, e.g. `start positions`.
        what: &'static str,
        /// Required length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// No benchmark function has this name.
    #[error("unknown benchmark function `{name}`; valid names: {valid}")]
    UnknownFunction {
        /// The name asked for.
        name: String,
        /// Comma-separated list of valid names.
        valid: String,
    },
    /// No optimiser has this name.
    #[error("unknown optimiser `{name}`; valid names: {valid}")]
    UnknownAlgorithm {
        /// The name asked for.
        name: String,
        /// Comma-separated list of valid names.
        valid: String,
    },
    /// `iterate` was called before `start`.
    #[error("the optimiser has not been started (call `start` first)")]
    NotStarted,
    /// `iterate` was called after the horizon given to `start` was reached (or the target met).
    #[error(
        "the optimiser has finished (horizon of {iterations} iterations reached, or its target met)"
    )]
    Finished {
        /// The horizon given to `start`.
        iterations: usize,
    },
    /// The caller's handler of a finished run failed (e.g. storing it): its message.
    #[error("{message}")]
    RunCallback {
        /// The handler's message.
        message: String,
    },
    /// Memory for the population or the convergence curve could not be reserved.
    #[error("cannot allocate {what} ({elements} values)")]
    Allocation {
        /// The buffer that could not be reserved.
        what: &'static str,
        /// Number of values asked for.
        elements: usize,
    },
}

impl OptimError {
    /// Shorthand for [`OptimError::InvalidParameter`].
    pub(crate) fn param(field: &str, message: impl Into<String>) -> Self {
        Self::InvalidParameter {
            field: field.to_owned(),
            message: message.into(),
        }
    }
}
