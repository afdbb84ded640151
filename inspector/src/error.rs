//! [`InspectorError`]: why a session could not start or an export failed, one line each.

use std::path::PathBuf;
use swarmslam_envs::output::OutputError;
use swarmslam_envs::runner::RunError;
use swarmslam_envs::scenario::ScenarioError;
use swarmslam_estimators::EstimatorError;
use swarmslam_sim::SimError;
use thiserror::Error;

/// Everything that can go wrong in the inspector; shown in the UI (never a panic).
#[derive(Debug, Error)]
pub enum InspectorError {
    /// The scenario file could not be read, parsed or validated (located message).
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// The simulation could not be built.
    #[error("simulation: {0}")]
    Simulation(#[from] SimError),
    /// An estimator could not be built.
    #[error("estimator `{id}`: {source}")]
    Estimator {
        /// The estimator's id.
        id: String,
        /// Why.
        source: EstimatorError,
    },
    /// The edited parameters do not form a scenario.
    #[error("parameters: {0}")]
    Parameters(String),
    /// A kidnap was asked for while the view is scrubbed back in the history.
    #[error("the robot can only be moved at the newest recorded step (scrub to the end first)")]
    NotLive,
    /// The run behind "write run outputs" failed.
    #[error("{0}")]
    Run(#[from] RunError),
    /// The run's outputs could not be written.
    #[error("{0}")]
    Output(#[from] OutputError),
    /// A screenshot could not be written.
    #[error("cannot write screenshot {path}: {message}")]
    Screenshot {
        /// The PNG file.
        path: PathBuf,
        /// Why.
        message: String,
    },
    /// A simulation or estimator step panicked while the app ran; the session stopped at the
    /// last good step and the app goes on.
    #[error(
        "{what} failed at t = {t:.2} s: {message}; the session stopped here (scrub, re-run or open another scenario)"
    )]
    Step {
        /// What failed: `the simulation` or `estimator `id``.
        what: String,
        /// Simulated time of the last good step, seconds.
        t: f64,
        /// The panic's message.
        message: String,
    },
    /// The window could not be opened (no display, no OpenGL).
    #[error("cannot open the inspector window: {0}")]
    Window(String),
}
