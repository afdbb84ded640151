//! [`RunError`]: why a run failed.

use crate::scenario::ScenarioError;
use swarmslam_estimators::EstimatorError;
use swarmslam_sim::SimError;
use thiserror::Error;

/// Why [`crate::runner::run_scenario`] failed. Every variant displays as one line.
#[derive(Debug, Error)]
pub enum RunError {
    /// An override in [`crate::runner::RunOptions`] makes the scenario invalid (e.g. a time limit
    /// before a scripted event); the message names the scenario key it conflicts with.
    #[error("with the run's overrides, {0}")]
    Scenario(#[from] ScenarioError),
    /// A [`crate::runner::RunOptions`] value is out of range.
    #[error("{option}: {message}")]
    Option {
        /// The option, e.g. `threads`.
        option: &'static str,
        /// What is wrong with it.
        message: String,
    },
    /// The simulation of a trial could not be built.
    #[error("trial {trial}: {source}")]
    Simulation {
        /// Trial index.
        trial: u32,
        /// The simulator's error.
        #[source]
        source: SimError,
    },
    /// An estimator could not be built for a trial.
    #[error("trial {trial}: estimator `{id}`: {source}")]
    Estimator {
        /// Trial index.
        trial: u32,
        /// Estimator id.
        id: String,
        /// The estimator's error.
        #[source]
        source: EstimatorError,
    },
    /// The worker thread pool could not be created.
    #[error("cannot start {threads} worker threads: {message}")]
    ThreadPool {
        /// Requested thread count.
        threads: usize,
        /// The underlying error.
        message: String,
    },
    /// A finished trial's record could not be stored ([`crate::runner::RunOptions::on_record`]).
    #[error("trial {trial}: {message}")]
    Record {
        /// Trial index.
        trial: u32,
        /// What the store said.
        message: String,
    },
    /// The trial was stopped by [`crate::runner::RunOptions::cancel`] before it finished; a run
    /// drops such trials and returns the finished ones, so this never leaves `run_scenario`.
    #[error("trial {trial}: cancelled")]
    Cancelled {
        /// Trial index.
        trial: u32,
    },
}
