//! [`RunOptions`]: what a caller may change about a run without editing the scenario file.

use super::{ExtraEstimator, TrialRecord};
use std::fmt;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Called once per finished trial with `(trials done, trials in the run)`, from a worker thread.
pub type ProgressFn = Arc<dyn Fn(usize, usize) + Send + Sync>;

/// Called with each trial's record as soon as the trial is done, from a worker thread (e.g. to
/// store it on disk); an `Err` message fails the run.
pub type RecordFn = Arc<dyn Fn(&TrialRecord) -> Result<(), String> + Send + Sync>;

/// Which trials keep their per-control-step tracks (truth and every estimator's pose after each
/// control step, for plots). The evaluation steps are always kept for every trial.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ControlTracks {
    /// No trial: the least memory.
    None,
    /// Trial 0 only: what `report.svg` draws (default).
    #[default]
    FirstTrial,
    /// Every trial (for callers that plot all of them).
    All,
}

/// Overrides and execution settings of [`crate::runner::run_scenario`].
///
/// Every field defaults to "as the scenario says" / "rayon's current pool".
#[derive(Clone, Default)]
pub struct RunOptions {
    /// Number of trials instead of the scenario's `trials`.
    pub trials: Option<u32>,
    /// Base seed instead of the scenario's `seed`; trial m uses `seed + m`.
    pub seed: Option<u64>,
    /// Time limit of each trial instead of `timing.max_time`, seconds.
    pub max_time_override: Option<f64>,
    /// Worker threads. `None`: rayon's current pool (the global one, or the one a caller
    /// `install`ed); `Some(1)`: serially in the calling thread; `Some(n)`: a new pool of `n` threads.
    /// Results are identical whatever the choice.
    pub threads: Option<usize>,
    /// Which trials keep per-control-step tracks.
    pub control_tracks: ControlTracks,
    /// Progress callback (e.g. a progress bar), called after each trial.
    pub progress: Option<ProgressFn>,
    /// Estimators added beside the scenario's, built for every trial and stepped on the same
    /// frames; their tracks follow the scenario's in every record and in
    /// [`crate::runner::RunResult::estimator_ids`]. Estimators that are not thread-safe in
    /// practice (e.g. holding Python objects shared by all trials) need `threads: Some(1)`.
    pub extra_estimators: Vec<ExtraEstimator>,
    /// Set (from any thread, e.g. a signal handler's flag) to stop the run: trials not started
    /// are skipped, trials in flight stop at their next control step and are dropped, and the
    /// result holds the finished trials only ([`crate::runner::RunResult::is_complete`] is false).
    pub cancel: Option<Arc<AtomicBool>>,
    /// Records of trials already done (a resumed run): these trials are not run again, and their
    /// records enter the result as they are. Each must be a trial of this run with its seed.
    pub finished: Vec<TrialRecord>,
    /// Called with each newly finished trial's record, as soon as it is done.
    pub on_record: Option<RecordFn>,
}

impl fmt::Debug for RunOptions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("RunOptions")
            .field("trials", &self.trials)
            .field("seed", &self.seed)
            .field("max_time_override", &self.max_time_override)
            .field("threads", &self.threads)
            .field("control_tracks", &self.control_tracks)
            .field("progress", &self.progress.as_ref().map(|_| "callback"))
            .field("extra_estimators", &self.extra_estimators)
            .field("cancel", &self.cancel)
            .field("finished", &self.finished.len())
            .field("on_record", &self.on_record.as_ref().map(|_| "callback"))
            .finish()
    }
}
