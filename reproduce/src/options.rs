//! [`ReproduceOptions`] and [`TrialCounts`]: what a caller may change about a reproduction.

use super::{Paper, ReproduceError};
use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use swarmslam_envs::output::Existing;
use swarmslam_envs::scenario::MAX_TRIALS;

/// Called with `(run label, trials done, trials in the run)` after each trial of each run, from a
/// worker thread; a run's first call has `done = 0` (so a progress bar can show the new label).
pub type ReproduceProgress = Arc<dyn Fn(&str, usize, usize) + Send + Sync>;

/// Trial counts instead of the protocols' own (docs/protocols.md), for quick runs or for papers
/// too slow for the machine at hand. The report states every count it used.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TrialCounts {
    /// For every paper without its own entry.
    pub all: Option<u32>,
    /// Per paper, indexed by [`Paper::index`]; wins over `all`.
    pub per_paper: [Option<u32>; Paper::ALL.len()],
}

impl TrialCounts {
    /// Parses `N` (every paper) or a comma list of `pK=N` entries, optionally with a plain `N` for
    /// the others: `"2"`, `"p3=1,p4=2"`, `"5,p3=1"`.
    ///
    /// # Errors
    /// [`ReproduceError::BadTrials`] for an unreadable entry or a count outside
    /// `1..=`[`MAX_TRIALS`]; [`ReproduceError::UnknownPaper`] for an unknown paper name.
    pub fn parse(text: &str) -> Result<Self, ReproduceError> {
        let bad = |message: String| ReproduceError::BadTrials {
            value: text.to_owned(),
            message,
        };
        let count = |s: &str| -> Result<u32, ReproduceError> {
            let n: u32 = s
                .trim()
                .parse()
                .map_err(|_| bad(format!("`{}` is not a whole number", s.trim())))?;
            if (1..=MAX_TRIALS).contains(&n) {
                Ok(n)
            } else {
                Err(bad(format!("must be between 1 and {MAX_TRIALS}, got {n}")))
            }
        };
        let mut out = Self::default();
        for entry in text.split(',').map(str::trim) {
            if entry.is_empty() {
                return Err(bad("empty entry".to_owned()));
            }
            match entry.split_once('=') {
                None => out.all = Some(count(entry)?),
                Some((paper, n)) => {
                    let papers = Paper::parse_selection(paper)?;
                    let n = count(n)?;
                    for p in papers {
                        out.per_paper[p.index()] = Some(n);
                    }
                }
            }
        }
        Ok(out)
    }

    /// The override for `paper`, if any.
    pub fn for_paper(&self, paper: Paper) -> Option<u32> {
        self.per_paper[paper.index()].or(self.all)
    }
}

/// Where a reproduction's runs keep their trials as they finish, so that an interrupted
/// reproduction can be resumed: each labelled run of paper `p` holds the folder
/// `dir/<p>/<run>/` ([`crate::run_dir_name`]) as a [`swarmslam_envs::output::RunDir`] — its lock,
/// `run.json` and `records/trial-NNN.cbor` — where its outputs go.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RunStore {
    /// The reproduction's output folder.
    pub dir: PathBuf,
    /// What to do with a run folder holding an earlier run's outputs (resuming: continue it).
    pub existing: Existing,
}

/// Settings of [`super::reproduce`].
#[derive(Clone)]
pub struct ReproduceOptions {
    /// The folder holding the shipped scenario files (`scenarios/`).
    pub scenarios_dir: PathBuf,
    /// Trial-count overrides (default: the protocols' counts).
    pub trials: TrialCounts,
    /// Time limit of every trial instead of the scenarios' `timing.max_time`, seconds (a
    /// shortened run for tests; the report says so).
    pub max_time: Option<f64>,
    /// P3's start stride instead of the protocol's 10 (docs/protocols.md#p3): localisation restarts
    /// at every `start_stride`-th scan of a test round (a larger stride for quick runs; the report
    /// says so).
    pub start_stride: Option<usize>,
    /// Worker threads of each run (see [`swarmslam_envs::runner::RunOptions::threads`]); results do not
    /// depend on it.
    pub threads: Option<usize>,
    /// Progress callback.
    pub progress: Option<ReproduceProgress>,
    /// Where each run stores its finished trials and resumes from (`None`: nowhere).
    pub store: Option<RunStore>,
    /// Set (from any thread, e.g. a signal handler's flag) to stop: the run in flight keeps its
    /// finished trials and writes their outputs, and [`super::reproduce`] returns
    /// [`ReproduceError::Interrupted`]; the protocols' work outside the runs (P3's recorded
    /// rounds and replays, P4's objective log) stops at its next job.
    pub cancel: Option<Arc<AtomicBool>>,
}

impl ReproduceOptions {
    /// The protocols' own trial counts, on the scenarios in `scenarios_dir`.
    pub fn new(scenarios_dir: impl Into<PathBuf>) -> Self {
        Self {
            scenarios_dir: scenarios_dir.into(),
            trials: TrialCounts::default(),
            max_time: None,
            start_stride: None,
            threads: None,
            progress: None,
            store: None,
            cancel: None,
        }
    }
}

impl fmt::Debug for ReproduceOptions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ReproduceOptions")
            .field("scenarios_dir", &self.scenarios_dir)
            .field("trials", &self.trials)
            .field("max_time", &self.max_time)
            .field("start_stride", &self.start_stride)
            .field("threads", &self.threads)
            .field("progress", &self.progress.as_ref().map(|_| "callback"))
            .field("store", &self.store)
            .field("cancel", &self.cancel)
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trial_counts_parse_plain_and_per_paper() {
        let t = TrialCounts::parse("2").unwrap();
        assert_eq!(t.for_paper(Paper::P3), Some(2));
        let t = TrialCounts::parse("5, p3=1,p4=2").unwrap();
        assert_eq!(
            (
                t.for_paper(Paper::P0),
                t.for_paper(Paper::P3),
                t.for_paper(Paper::P4)
            ),
            (Some(5), Some(1), Some(2))
        );
        let t = TrialCounts::parse("p1=3").unwrap();
        assert_eq!(
            (t.for_paper(Paper::P0), t.for_paper(Paper::P1)),
            (None, Some(3))
        );
        for bad in ["0", "x", "p3=", "", "p3=-1"] {
            assert!(
                matches!(
                    TrialCounts::parse(bad),
                    Err(ReproduceError::BadTrials { .. })
                ),
                "{bad}"
            );
        }
        assert!(matches!(
            TrialCounts::parse("p9=2"),
            Err(ReproduceError::UnknownPaper(_))
        ));
    }
}
