//! [`ReplayError`]: why a log could not be replayed.

use crate::export::LogError;
use crate::runner::RunError;
use crate::scenario::ScenarioError;
use std::path::PathBuf;
use thiserror::Error;

/// Why [`super::replay_log`] failed.
#[derive(Debug, Error)]
pub enum ReplayError {
    /// The log could not be read (missing, another format or version, malformed).
    #[error("{0}")]
    Log(#[from] LogError),
    /// The scenario given for its estimators does not combine with the log's.
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// A bad option, or an estimator that cannot be built on the log's context.
    #[error("{0}")]
    Run(#[from] RunError),
    /// The log lacks something an estimator needs.
    #[error("trial {trial}: {message}")]
    Missing {
        /// The trial.
        trial: u32,
        /// What is missing, and for whom.
        message: String,
    },
    /// A trial archive disagrees with the scenario stored with the log.
    #[error("{path}: does not match the log's scenario: {message}")]
    Mismatch {
        /// The archive.
        path: PathBuf,
        /// What differs.
        message: String,
    },
}
