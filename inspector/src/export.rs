//! "Write run outputs": the scenario run by `swarmslam_envs::runner::run_scenario` (all its
//! trials, as `swarmslam run` does) on a background thread, then the same files written.

use crate::InspectorError;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use swarmslam_envs::output::write_outputs;
use swarmslam_envs::runner::{RunOptions, run_scenario};
use swarmslam_envs::scenario::Scenario;

/// A background run writing its outputs.
pub struct ExportJob {
    rx: Receiver<Result<String, InspectorError>>,
    /// The folder being written.
    pub dir: PathBuf,
}

impl ExportJob {
    /// Starts running `scenario` and writing `summary.json`, `errors.csv`, `report.svg` and the
    /// TUM files to `dir`.
    pub fn start(scenario: Scenario, dir: PathBuf) -> Self {
        let (tx, rx) = channel();
        let out = dir.clone();
        std::thread::spawn(move || {
            // A send can only fail if the app is gone, and then nobody is waiting.
            let _ = tx.send(run_and_write(&scenario, out));
        });
        Self { rx, dir }
    }

    /// The outcome once finished: `Some(Ok(message))` or `Some(Err(..))`; `None` while running.
    pub fn poll(&self) -> Option<Result<String, InspectorError>> {
        match self.rx.try_recv() {
            Ok(r) => Some(r),
            Err(TryRecvError::Empty) => None,
            Err(TryRecvError::Disconnected) => Some(Err(InspectorError::Window(
                "the export thread stopped unexpectedly".to_owned(),
            ))),
        }
    }
}

/// Runs and writes, returning a one-line summary of what was written.
///
/// # Errors
/// [`InspectorError::Output`] for an unwritable folder,
/// [`InspectorError::Run`] if a trial cannot be built.
pub fn run_and_write(scenario: &Scenario, dir: PathBuf) -> Result<String, InspectorError> {
    let result = run_scenario(scenario, RunOptions::default())?;
    let written = write_outputs(&result, &dir)?;
    Ok(format!(
        "wrote {} files to {}",
        written.files.len(),
        written.dir.display()
    ))
}
