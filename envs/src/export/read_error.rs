//! [`LogError`]: why an exported log could not be read.

use std::path::PathBuf;
use thiserror::Error;

/// Why [`super::read_log`] or [`super::read_trial`] refused a log: every malformed input is one
/// of these, never a panic.
#[derive(Debug, Error)]
pub enum LogError {
    /// A file could not be opened or read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// `log.json` is not JSON of the expected shape.
    #[error("{path}: {message}")]
    Json {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// `log.json` names another format.
    #[error("{path}: not a swarmslam log (format {found:?}, expected \"swarmslam-log\")")]
    Format {
        /// The file.
        path: PathBuf,
        /// The format it names.
        found: String,
    },
    /// `log.json` has a version this build does not read.
    #[error(
        "{path}: log version {found}; this build reads version {supported} (re-export the scenario with this build)"
    )]
    Version {
        /// The file.
        path: PathBuf,
        /// The version it names.
        found: String,
        /// The version this build reads.
        supported: u32,
    },
    /// A trial archive (or one of its arrays) is malformed.
    #[error("{path}: {message}")]
    Malformed {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The scenario stored with the log is invalid.
    #[error("the scenario stored with the log: {0}")]
    Scenario(#[from] crate::scenario::ScenarioError),
}
