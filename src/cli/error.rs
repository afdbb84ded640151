//! [`CliError`]: every way a command can fail, each displayed as one line.

use swarmslam_envs::export::ExportError;
use swarmslam_envs::output::OutputError;
use swarmslam_envs::replay::ReplayError;
use swarmslam_envs::runner::RunError;
use swarmslam_envs::scenario::ScenarioError;
use swarmslam_reproduce::ReproduceError;
use thiserror::Error;

/// Why a command failed.
#[derive(Debug, Error)]
pub enum CliError {
    /// The scenario file could not be loaded.
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// The run failed.
    #[error("{0}")]
    Run(#[from] RunError),
    /// The export failed.
    #[error("{0}")]
    Export(#[from] ExportError),
    /// The replay failed.
    #[error("{0}")]
    Replay(#[from] ReplayError),
    /// The outputs could not be written.
    #[error("{0}")]
    Output(#[from] OutputError),
    /// `swarmslam reproduce` failed.
    #[error("{0}")]
    Reproduce(#[from] ReproduceError),
    /// `swarmslam reproduce --scenarios DIR` names no folder.
    #[error("the scenario folder {} does not exist (give the shipped scenarios/ with --scenarios DIR)", .0.display())]
    NoScenarios(std::path::PathBuf),
    /// `swarmslam optimize` failed (its one-line message).
    #[error("{0}")]
    Optimize(String),
    /// `swarmslam view` failed (its one-line message).
    #[error("{0}")]
    View(String),
    /// The command was stopped by a signal after keeping what had finished; exits with `code`.
    #[error("{message}")]
    Interrupted {
        /// The exit status (130 for SIGINT, 143 for SIGTERM).
        code: u8,
        /// One line: what was kept and how to resume.
        message: String,
    },
    /// The signal handlers could not be installed.
    #[error("cannot install the SIGINT/SIGTERM handlers: {0}")]
    Signals(std::io::Error),
    /// Standard output could not be written.
    #[error("cannot write to standard output: {0}")]
    Stdout(std::io::Error),
}
