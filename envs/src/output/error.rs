//! [`OutputError`]: why the outputs of a run could not be written.

use std::path::PathBuf;
use thiserror::Error;

/// Why [`crate::output::write_outputs`] failed. Every variant displays as one line.
#[derive(Debug, Error)]
pub enum OutputError {
    /// A file or folder could not be created or written.
    #[error("cannot write {}: {message}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The underlying error.
        message: String,
    },
    /// Another run holds the output folder's lock.
    #[error(
        "{} is in use by another swarmslam run (it holds run.lock); wait for that run to end or write elsewhere",
        dir.display()
    )]
    Locked {
        /// The output folder.
        dir: PathBuf,
    },
    /// The output folder holds the outputs of an earlier run.
    #[error(
        "{} holds the outputs of another run ({what}); replace them with --force, continue an interrupted run with the same settings with --resume, or write elsewhere",
        dir.display()
    )]
    Occupied {
        /// The output folder.
        dir: PathBuf,
        /// The output found, e.g. `summary.json`.
        what: String,
    },
    /// The run in the output folder cannot be resumed by this one.
    #[error("cannot resume the run in {}: {message}", dir.display())]
    Resume {
        /// The output folder.
        dir: PathBuf,
        /// Why not.
        message: String,
    },
    /// A stored trial record or `run.json` cannot be read.
    #[error("cannot read {}: {message}", path.display())]
    Record {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// The report could not be drawn.
    #[error("cannot draw report.svg: {0}")]
    Plot(String),
}
