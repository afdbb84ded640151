//! [`ReproduceError`]: every way a reproduction can fail, each displayed as one line.

use super::Paper;
use std::path::PathBuf;
use swarmslam_envs::output::OutputError;
use swarmslam_envs::runner::RunError;
use swarmslam_envs::scenario::ScenarioError;
use swarmslam_estimators::optim::OptimError;
use thiserror::Error;

/// Why a reproduction could not be run.
#[derive(Debug, Error)]
pub enum ReproduceError {
    /// The paper name is not one of `p0`…`p4` or `all`.
    #[error("unknown paper `{0}`: expected one of p0, p1, p2, p3, p4 or all")]
    UnknownPaper(String),
    /// A `--trials` value could not be read.
    #[error("bad trial count `{value}`: {message}")]
    BadTrials {
        /// The text given.
        value: String,
        /// What is wrong with it.
        message: String,
    },
    /// A shipped scenario could not be loaded, or a protocol override made it invalid.
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// An estimator entry of a protocol could not be built from its TOML.
    #[error("protocol estimator `{id}`: {message}")]
    Estimator {
        /// The estimator id in the protocol.
        id: String,
        /// The parser's message.
        message: String,
    },
    /// A run of a protocol failed.
    #[error("run `{label}`: {source}")]
    Run {
        /// The protocol's label for the run.
        label: String,
        /// The runner's error (boxed: it is large).
        source: Box<RunError>,
    },
    /// A protocol's recorded rounds or replays could not be set up (P3).
    #[error("{message}")]
    Setup {
        /// What failed.
        message: String,
    },
    /// A run's folder could not be taken, read or written ([`crate::RunStore`]).
    #[error("{0}")]
    Output(#[from] OutputError),
    /// The reproduction was stopped through [`crate::ReproduceOptions::cancel`].
    #[error("{paper} was interrupted during {stage}")]
    Interrupted {
        /// The paper being reproduced.
        paper: Paper,
        /// What was under way, e.g. ``run `bailey N=100` after 3 of 50 trials``.
        stage: String,
        /// The folder of the interrupted run, holding its finished trials and their outputs
        /// (`summary.json` says `"complete": false`), if it was a stored run.
        run_dir: Option<PathBuf>,
    },
    /// The optimiser benchmark (P4) failed.
    #[error("optimiser benchmark: {0}")]
    Optim(#[from] OptimError),
}
