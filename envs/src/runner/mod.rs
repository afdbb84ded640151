//! The trial runner: every trial of a scenario (simulation + estimators on the same frames),
//! in parallel, and the metric summary of the run.
//!
//! [`run_scenario`] is the entry point of the CLI, the Python package and the inspector; the
//! files it can produce are written by [`crate::output`].

mod context;
mod error;
mod options;
mod record;
mod result;
mod run;
mod summary;
#[cfg(test)]
pub(crate) mod synthetic;
#[cfg(test)]
mod tests;
mod trial;

pub use context::estimator_context;
pub use error::RunError;
pub use options::{ControlTracks, ProgressFn, RunOptions};
pub use record::{EstimatorTrack, TrialRecord};
pub use result::RunResult;
pub use run::run_scenario;
pub use summary::{EstimatorSummary, RunSummary};
