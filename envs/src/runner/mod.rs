//! The trial runner: every trial of a scenario (simulation + estimators on the same frames),
//! in parallel, and the metric summary of the run.
//!
//! [`run_scenario`] is the entry point of the CLI, the Python package and the inspector; the
//! files it can produce are written by [`crate::output`].

mod consistency;
mod error;
mod extra;
mod frame_source;
mod health_summary;
mod map_counts;
#[cfg(test)]
mod metric_tests;
mod offline;
mod options;
mod record;
mod recovery;
mod result;
mod run;
#[cfg(test)]
mod stream_tests;
mod summary;
mod summary_builder;
#[cfg(test)]
pub(crate) mod synthetic;
#[cfg(test)]
mod tests;
mod trial;

pub use consistency::{NEES_CONFIDENCE, NEES_DOF, NeesSeries, NeesSummary};
pub use error::RunError;
pub use extra::{BuildFn, ExtraEstimator};
pub(crate) use frame_source::FrameSource;
pub use health_summary::ParticleHealthSummary;
pub use map_counts::{MapCounts, final_map_scores};
pub use options::{ControlTracks, ProgressFn, RecordFn, RunOptions};
pub use record::{EstimatorTrack, ParticleHealth, TrialRecord};
pub use recovery::{
    KidnapRecovery, RECOVERY_STEPS, RECOVERY_THRESHOLD_M, RecoverySummary, first_eval_from,
    kidnap_recoveries, recovery_index,
};
pub use result::RunResult;
pub use run::{StreamedRun, run_scenario, run_scenario_streamed, scenario_of_run};
pub(crate) use run::{check_extra, collect_trials, map_trials, not_a_trial_of_run};
pub use summary::{EstimatorSummary, RunSummary};
pub use summary_builder::{RunMeta, SummaryBuilder};
pub(crate) use trial::{Progress, TrialPlan, drive_trial, setup_trial};
