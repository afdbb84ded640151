//! [`SetupError`]: why a trial could not be built.

use swarmslam_estimators::EstimatorError;
use swarmslam_sim::SimError;
use thiserror::Error;

/// Why [`super::TrialSetup::new`] failed. Callers wrap it with their own context (the trial
/// index in a run, the episode in a Gym env, the session in the inspector).
#[derive(Debug, Error)]
pub enum SetupError {
    /// The simulation (of the trial, or of its training round) could not be built.
    #[error("{0}")]
    Simulation(#[source] SimError),
    /// An estimator could not be built, or the reference-scan database it needs
    /// (id `reference_db`) could not be recorded.
    #[error("estimator `{id}`: {source}")]
    Estimator {
        /// The estimator id (`reference_db` for the training round's database).
        id: String,
        /// The estimator's error.
        #[source]
        source: EstimatorError,
    },
}
