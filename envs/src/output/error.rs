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
    /// The report could not be drawn.
    #[error("cannot draw report.svg: {0}")]
    Plot(String),
}
