//! [`Protocol`]: how a paper's protocol builds its runs — a shipped scenario, its overrides and the
//! protocol's estimator entries — and runs them with [`run_scenario`].

use super::{Paper, ReproduceError, ReproduceOptions, run_dir_name};
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Instant;
use swarmslam_envs::output::{RunDir, RunIdentity, write_outputs};
use swarmslam_envs::runner::{
    ControlTracks, ProgressFn, RecordFn, RunError, RunOptions, RunResult, RunSummary, TrialRecord,
    run_scenario, scenario_of_run,
};
use swarmslam_envs::scenario::{Scenario, ScenarioFile};
use swarmslam_estimators::EstimatorConfig;

/// One finished run of a protocol: what was run and everything it produced.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The protocol's label of the run (e.g. `noncircular N=50`).
    pub label: String,
    /// The shipped scenario file it started from (file name).
    pub scenario_file: String,
    /// Trials run.
    pub trials: u32,
    /// The estimator entries as run (after merging with the scenario's entries).
    pub estimators: Vec<EstimatorConfig>,
    /// The records of every trial.
    pub result: RunResult,
    /// Their metric summary.
    pub summary: RunSummary,
    /// Wall-clock time of the whole run, seconds (machine- and load-dependent).
    pub wall_s: f64,
}

/// The runs of one paper: the shipped scenarios, the trial counts and the progress callback.
pub(crate) struct Protocol<'a> {
    /// The paper whose protocol this is.
    pub paper: Paper,
    options: &'a ReproduceOptions,
}

impl<'a> Protocol<'a> {
    /// The protocol of `paper` under `options`.
    pub fn new(paper: Paper, options: &'a ReproduceOptions) -> Self {
        Self { paper, options }
    }

    /// Loads the shipped scenario `file` (a name in the scenarios folder).
    pub fn load(&self, file: &str) -> Result<Scenario, ReproduceError> {
        Ok(Scenario::load(self.options.scenarios_dir.join(file))?)
    }

    /// The trial count to use where the paper's protocol says `protocol`.
    pub fn trials(&self, protocol: u32) -> u32 {
        self.options
            .trials
            .for_paper(self.paper)
            .unwrap_or(protocol)
    }

    /// True if the caller overrode the protocol's trial counts for this paper.
    pub fn trials_overridden(&self) -> bool {
        self.options.trials.for_paper(self.paper).is_some()
    }

    /// `", reduced by --trials"` when the trial counts were overridden, else empty: the clause the
    /// protocol paragraphs append to every count they state.
    pub fn reduction_note(&self) -> &'static str {
        if self.trials_overridden() {
            ", reduced by --trials"
        } else {
            ""
        }
    }

    /// Worker threads (see [`swarmslam_envs::runner::RunOptions::threads`]); results do not
    /// depend on it.
    pub fn threads(&self) -> Option<usize> {
        self.options.threads
    }

    /// The start stride to use where the protocol says `protocol` (P3's replays).
    pub fn start_stride(&self, protocol: usize) -> usize {
        self.options.start_stride.unwrap_or(protocol).max(1)
    }

    /// Reports progress `(label, done, total)`, if the caller asked for it.
    pub fn progress(&self, label: &str, done: usize, total: usize) {
        if let Some(p) = &self.options.progress {
            p(label, done, total);
        }
    }

    /// `scenario` with `edit` applied to its file and the caller's time limit, re-validated: the
    /// physical side of a protocol's recorded rounds.
    ///
    /// # Errors
    /// [`ReproduceError::Scenario`] if the edited file is not valid.
    pub fn edited(
        &self,
        scenario: &Scenario,
        edit: impl FnOnce(&mut ScenarioFile),
    ) -> Result<Scenario, ReproduceError> {
        let mut file = scenario.file().clone();
        edit(&mut file);
        if let Some(t) = self.options.max_time {
            file.timing.max_time = t;
        }
        Ok(Scenario::from_file(file, scenario.path())?)
    }

    /// [`ReproduceError::Interrupted`] during `stage` if the caller asked the reproduction to
    /// stop ([`ReproduceOptions::cancel`]): what the protocols' work outside the runs checks
    /// before each of its jobs.
    pub fn stop_if_cancelled(&self, stage: &str) -> Result<(), ReproduceError> {
        let cancelled = self
            .options
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed));
        if cancelled {
            return Err(ReproduceError::Interrupted {
                paper: self.paper,
                stage: stage.to_owned(),
                run_dir: None,
            });
        }
        Ok(())
    }

    /// Runs `scenario` with `edit` applied to its file, the estimator list replaced by
    /// `estimators` and `protocol_trials` trials (or the override), keeping only the evaluation
    /// steps of every trial and the per-control-step tracks of trial 0 (for `report.svg`).
    ///
    /// With a [`crate::RunStore`], the run holds its folder (a [`RunDir`]), stores each trial's
    /// record as it finishes, resumes from the records there, and writes its outputs into it
    /// once done. Stopped part-way ([`ReproduceOptions::cancel`]), it writes the outputs of its
    /// finished trials (`summary.json` says `"complete": false`) and returns
    /// [`ReproduceError::Interrupted`].
    pub fn run(
        &self,
        label: &str,
        scenario: &Scenario,
        estimators: Vec<EstimatorConfig>,
        protocol_trials: u32,
        edit: impl FnOnce(&mut ScenarioFile),
    ) -> Result<Measured, ReproduceError> {
        let mut file = scenario.file().clone();
        edit(&mut file);
        file.estimators = estimators.clone();
        let trials = self.trials(protocol_trials);
        file.trials = trials;
        let prepared = Scenario::from_file(file, scenario.path())?;
        let base = RunOptions {
            threads: self.options.threads,
            max_time_override: self.options.max_time,
            control_tracks: ControlTracks::FirstTrial,
            cancel: self.options.cancel.clone(),
            ..RunOptions::default()
        };
        let (dir, finished) = match self.open_run_dir(label, &prepared, &base)? {
            Some((dir, finished)) => (Some(Arc::new(dir)), finished),
            None => (None, Vec::new()),
        };
        let progress = self.options.progress.clone();
        if let Some(p) = &progress {
            p(label, 0, trials as usize);
        }
        let run_label = label.to_owned();
        let on_record = dir.clone().map(|dir| {
            Arc::new(move |record: &TrialRecord| dir.store(record).map_err(|e| e.to_string()))
                as RecordFn
        });
        let options = RunOptions {
            progress: progress.map(|p| {
                Arc::new(move |done: usize, total: usize| p(&run_label, done, total)) as ProgressFn
            }),
            finished,
            on_record,
            ..base
        };
        let start = Instant::now();
        let result = run_scenario(&prepared, options).map_err(|e| run_error(label, e))?;
        let wall_s = start.elapsed().as_secs_f64();
        if let Some(dir) = &dir {
            write_outputs(&result, dir.path())?;
        }
        if !result.is_complete() {
            return Err(ReproduceError::Interrupted {
                paper: self.paper,
                stage: format!(
                    "run `{label}` after {} of {} trials",
                    result.trials.len(),
                    result.trials_planned
                ),
                run_dir: dir.map(|d| d.path().to_owned()),
            });
        }
        let summary = result.summary();
        Ok(Measured {
            label: label.to_owned(),
            scenario_file: scenario
                .path()
                .file_name()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            trials,
            estimators,
            result,
            summary,
            wall_s,
        })
    }

    /// The folder of run `label` of `prepared` under `base`, held, with the records of its
    /// trials already done, if the caller gave a [`crate::RunStore`].
    fn open_run_dir(
        &self,
        label: &str,
        prepared: &Scenario,
        base: &RunOptions,
    ) -> Result<Option<(RunDir, Vec<TrialRecord>)>, ReproduceError> {
        let Some(store) = &self.options.store else {
            return Ok(None);
        };
        let as_run = scenario_of_run(prepared, base).map_err(|e| run_error(label, e))?;
        let identity = RunIdentity::of(&as_run, base.control_tracks);
        let folder = store.dir.join(self.paper.name()).join(run_dir_name(label));
        let (dir, _) = RunDir::open(&folder, &identity, store.existing)?;
        let records = dir.records()?;
        Ok(Some((dir, records)))
    }
}

/// [`ReproduceError::Run`] of run `label`.
fn run_error(label: &str, source: RunError) -> ReproduceError {
    ReproduceError::Run {
        label: label.to_owned(),
        source: Box::new(source),
    }
}

/// An estimator entry of a protocol: the TOML `snippet` (with its `kind`) merged over the first
/// entry of the same kind in `scenario` (if the shipped file has one), with id `id`.
///
/// **Decision:** a protocol starts from the shipped scenario's own entry of a kind, so that
/// `swarmslam run` on the file and `swarmslam reproduce` use the same filter settings (noise,
/// gates, swarm box); the snippet then sets what the paper's protocol fixes (population, the
/// variant's switches, the docs/protocols.md filter noise), key by key, nested tables merged.
///
/// # Errors
/// [`ReproduceError::Estimator`] if the merged entry is not a valid estimator entry.
pub(crate) fn estimator(
    scenario: &Scenario,
    id: &str,
    snippet: &str,
) -> Result<EstimatorConfig, ReproduceError> {
    let err = |message: String| ReproduceError::Estimator {
        id: id.to_owned(),
        message,
    };
    let overlay: toml::Table = toml::from_str(snippet).map_err(|e| err(e.message().to_owned()))?;
    let kind = overlay
        .get("kind")
        .and_then(toml::Value::as_str)
        .ok_or_else(|| err("the protocol entry has no `kind`".to_owned()))?;
    let mut base = match scenario.estimators().iter().find(|e| e.kind.name() == kind) {
        Some(entry) => toml::Table::try_from(entry).map_err(|e| err(e.to_string()))?,
        None => toml::Table::new(),
    };
    base.remove("id");
    merge(&mut base, overlay);
    base.insert("id".to_owned(), toml::Value::String(id.to_owned()));
    let config: EstimatorConfig = toml::Value::Table(base)
        .try_into()
        .map_err(|e: toml::de::Error| err(e.message().to_owned()))?;
    config.validate().map_err(|e| err(e.to_string()))?;
    Ok(config)
}

/// Writes every key of `overlay` into `base`, merging nested tables.
fn merge(base: &mut toml::Table, overlay: toml::Table) {
    for (k, v) in overlay {
        match (base.get_mut(&k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            (_, v) => {
                base.insert(k, v);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_estimators::EstimatorKind;

    /// The shipped P0 scenario with only a `fastslam1` entry (id `fs`, 7 particles, p0 0.01).
    fn scenario_with_fastslam1() -> Scenario {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/bailey_example.toml"
        );
        let mut file = Scenario::load(path).unwrap().into_file();
        let entry: EstimatorConfig =
            toml::from_str("kind = \"fastslam1\"\nid = \"fs\"\nparticles = 7\np0 = 0.01").unwrap();
        file.estimators = vec![entry];
        Scenario::from_file(file, path).unwrap()
    }

    #[test]
    fn protocol_keys_override_the_scenario_entry_and_keep_the_rest() {
        let s = scenario_with_fastslam1();
        let e = estimator(&s, "fs-100", "kind = \"fastslam1\"\nparticles = 100").unwrap();
        assert_eq!(e.id(), "fs-100");
        let EstimatorKind::Fastslam1(c) = &e.kind else {
            panic!("kind changed")
        };
        assert_eq!((c.particles, c.p0), (100, 0.01));
        let w = estimator(
            &s,
            "woa",
            "kind = \"woa_fastslam\"\n[filter]\nparticles = 20\nq_sigma_v = 0.1",
        )
        .unwrap();
        let EstimatorKind::WoaFastslam(c) = &w.kind else {
            panic!("kind changed")
        };
        assert_eq!((c.filter.particles, c.filter.q_sigma_v), (20, Some(0.1)));
        assert!(matches!(
            estimator(&s, "x", "kind = \"fastslam1\"\nparticles = 0"),
            Err(ReproduceError::Estimator { .. })
        ));
        assert!(matches!(
            estimator(&s, "x", "particles = 3"),
            Err(ReproduceError::Estimator { .. })
        ));
    }
}
