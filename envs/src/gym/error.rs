//! [`EnvError`]: everything that can go wrong building, resetting or stepping an environment.

use crate::scenario::ScenarioError;
use swarmslam_estimators::EstimatorError;
use swarmslam_sim::SimError;
use thiserror::Error;

/// Why an environment could not be built, reset or stepped. Displays as one line.
#[derive(Debug, Error)]
pub enum EnvError {
    /// The scenario file is missing, is not valid TOML, names an unknown key (also one injected
    /// by an override) or holds a bad value.
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// The simulator rejected the scenario while building the world, robot or sensors.
    #[error("cannot build the simulation: {0}")]
    Sim(#[from] SimError),
    /// The estimator selected for the loop could not be built.
    #[error("cannot build the estimator: {0}")]
    Estimator(#[from] EstimatorError),
    /// An action is NaN, infinite or outside `[-1, 1]` (with a tolerance of 1e-6).
    #[error("invalid action: {0}")]
    InvalidAction(String),
    /// `step()` was called before the first `reset()`, or after the episode ended.
    #[error("step() called before reset() or after the episode ended: call reset() first")]
    NotReset,
    /// An argument other than an action is invalid: unknown task id, estimator id or task
    /// parameter, a wrong buffer length, zero environments, ... (a malformed override key is a
    /// [`ScenarioError::Override`]).
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
    /// A bug: a sub-environment of a [`crate::gym::VecEnv`] panicked while stepping (the panic
    /// is caught so that it cannot cross into Python; that sub-env must be reset).
    #[error("internal error (please report it): {0}")]
    Internal(String),
}

impl EnvError {
    /// Shorthand for [`EnvError::InvalidArgument`].
    pub(crate) fn argument(message: impl Into<String>) -> Self {
        EnvError::InvalidArgument(message.into())
    }
}
