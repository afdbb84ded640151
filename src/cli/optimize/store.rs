//! The output folder of `swarmslam optimize --out DIR`, held for the command: its lock,
//! `optimize.json` naming the comparison it belongs to, each finished run's outcome
//! (`records/<algorithm>-run-NNN.cbor`, stored the moment the run ends, every number exact) and
//! `summary.json` (the rows, with `"complete": false` when the comparison was interrupted).

use super::super::CliError;
use serde::{Deserialize, Serialize};
use std::path::Path;
use swarmslam_envs::output::{Action, Existing, HeldDir, OutputError, StoredIdentity};
use swarmslam_estimators::optim::{Comparison, RunOutcome};

/// The file naming the comparison in the folder.
pub const OPTIMIZE_JSON: &str = "optimize.json";
/// The comparison's rows.
pub const SUMMARY_JSON: &str = "summary.json";
/// The folder of the finished runs' outcomes.
pub const RECORDS_DIR: &str = "records";

/// Which comparison a folder's outputs belong to (`optimize.json`): every argument that shapes
/// the numbers.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct OptimizeIdentity {
    /// Benchmark function.
    pub function: String,
    /// Its dimension.
    pub dim: usize,
    /// The optimisers, in row order.
    pub algorithms: Vec<String>,
    /// Agents per run.
    pub population: usize,
    /// Iterations per run.
    pub iterations: usize,
    /// Runs per optimiser.
    pub runs: usize,
    /// Base seed.
    pub seed: u64,
}

impl OptimizeIdentity {
    /// The comparison as `optimize` arguments, for messages.
    fn describe(&self) -> String {
        format!(
            "--function {} --dim {} --algorithms {} --population {} --iterations {} --runs {} \
             --seed {}",
            self.function,
            self.dim,
            self.algorithms.join(","),
            self.population,
            self.iterations,
            self.runs,
            self.seed
        )
    }
}

/// The output folder, held by one comparison until dropped.
#[derive(Debug)]
pub struct OptimizeDir {
    held: HeldDir,
}

impl OptimizeDir {
    /// Takes `dir` (created if needed) for the comparison `identity`: locks it, deals with an
    /// earlier comparison's outputs there as `existing` says ([`Existing::decide`]), writes
    /// `optimize.json`, and returns the folder with the outcomes of the runs already done
    /// (empty unless resuming).
    ///
    /// # Errors
    /// [`CliError::Output`]: the folder is locked, holds another comparison's outputs (refused,
    /// or resumed), or a stored outcome cannot be read.
    pub fn open(
        dir: &Path,
        identity: &OptimizeIdentity,
        existing: Existing,
    ) -> Result<(Self, Vec<RunOutcome>), CliError> {
        let held = HeldDir::lock(dir)?;
        held.remove_temporary_files_in(&dir.join(RECORDS_DIR))?;
        let stored = held.read_json::<OptimizeIdentity>(OPTIMIZE_JSON)?;
        let stored = StoredIdentity::compare(stored, identity, |stored| {
            format!(
                "it holds the comparison {}, not {}",
                stored.describe(),
                identity.describe()
            )
        });
        let store = Self { held };
        let found = if dir.join(SUMMARY_JSON).exists() {
            Some(SUMMARY_JSON.to_owned())
        } else {
            std::fs::read_dir(dir.join(RECORDS_DIR))
                .is_ok_and(|mut entries| entries.next().is_some())
                .then(|| format!("{RECORDS_DIR}/"))
        };
        let finished = match existing.decide(dir, OPTIMIZE_JSON, found, stored)? {
            Action::Start => Vec::new(),
            Action::Replace => {
                store.held.remove_file(SUMMARY_JSON)?;
                store.held.remove_folder(&dir.join(RECORDS_DIR))?;
                store.held.remove_file(OPTIMIZE_JSON)?;
                Vec::new()
            }
            Action::Resume => store.outcomes()?,
        };
        store.held.write_json(OPTIMIZE_JSON, identity)?;
        Ok((store, finished))
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        self.held.path()
    }

    /// Stores `outcome` as `records/<algorithm>-run-NNN.cbor`, atomically.
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn store(&self, outcome: &RunOutcome) -> Result<(), OutputError> {
        self.held
            .store_cbor(RECORDS_DIR, &record_name(outcome), outcome)
    }

    /// Writes `summary.json`: the settings (`identity`) and the rows of `comparison`, with
    /// `"complete": false` if it was interrupted.
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn write_summary(
        &self,
        identity: &OptimizeIdentity,
        comparison: &Comparison,
    ) -> Result<(), OutputError> {
        let mut summary = serde_json::json!(identity);
        if let Some(fields) = summary.as_object_mut() {
            if !comparison.complete {
                fields.insert("complete".to_owned(), false.into());
            }
            fields.insert("rows".to_owned(), serde_json::json!(comparison.rows));
        }
        self.held.write_json(SUMMARY_JSON, &summary)
    }

    /// Every stored outcome, each checked to be in the file named for it.
    fn outcomes(&self) -> Result<Vec<RunOutcome>, OutputError> {
        let mut outcomes = Vec::new();
        for (path, outcome) in self.held.read_cbor::<RunOutcome>(RECORDS_DIR)? {
            let name = record_name(&outcome);
            if path.file_name().and_then(|n| n.to_str()) != Some(name.as_str()) {
                return Err(OutputError::Record {
                    path,
                    message: format!("it holds run {} of {}", outcome.run, outcome.algorithm),
                });
            }
            outcomes.push(outcome);
        }
        Ok(outcomes)
    }
}

/// The record file of `outcome`: `<algorithm>-run-NNN.cbor`.
fn record_name(outcome: &RunOutcome) -> String {
    format!("{}-run-{:03}.cbor", outcome.algorithm, outcome.run)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn identity(seed: u64) -> OptimizeIdentity {
        OptimizeIdentity {
            function: "sphere".into(),
            dim: 2,
            algorithms: vec!["pso".into(), "fa".into()],
            population: 10,
            iterations: 20,
            runs: 3,
            seed,
        }
    }

    fn outcome(run: usize) -> RunOutcome {
        RunOutcome {
            algorithm: "pso".into(),
            run,
            best: 0.1 + 0.2,
            evaluations: 210,
            time_s: f64::MIN_POSITIVE / 3.0,
        }
    }

    #[test]
    fn outcomes_resume_exactly_and_another_comparison_is_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        {
            let (store, finished) = OptimizeDir::open(dir, &identity(1), Existing::Refuse).unwrap();
            assert!(finished.is_empty());
            let e = OptimizeDir::open(dir, &identity(1), Existing::Resume).unwrap_err();
            assert!(
                matches!(e, CliError::Output(OutputError::Locked { .. })),
                "{e}"
            );
            store.store(&outcome(0)).unwrap();
            store.store(&outcome(2)).unwrap();
        }
        let e = OptimizeDir::open(dir, &identity(2), Existing::Refuse).unwrap_err();
        assert!(e.to_string().contains("(records/)"), "{e}");
        let e = OptimizeDir::open(dir, &identity(2), Existing::Resume).unwrap_err();
        assert!(
            e.to_string().contains("--runs 3 --seed 1, not --function"),
            "{e}"
        );
        let (_, finished) = OptimizeDir::open(dir, &identity(1), Existing::Resume).unwrap();
        assert_eq!(finished, [outcome(0), outcome(2)]);
        assert_eq!(finished[1].time_s.to_bits(), outcome(2).time_s.to_bits());
        let (store, finished) = OptimizeDir::open(dir, &identity(2), Existing::Replace).unwrap();
        assert!(finished.is_empty() && !dir.join(RECORDS_DIR).exists());
        drop(store);
        // A record in a file named for another run is not taken.
        let (store, _) = OptimizeDir::open(dir, &identity(2), Existing::Resume).unwrap();
        store.store(&outcome(1)).unwrap();
        drop(store);
        let records = dir.join(RECORDS_DIR);
        std::fs::rename(
            records.join("pso-run-001.cbor"),
            records.join("pso-run-002.cbor"),
        )
        .unwrap();
        let e = OptimizeDir::open(dir, &identity(2), Existing::Resume).unwrap_err();
        assert!(e.to_string().contains("it holds run 1 of pso"), "{e}");
    }

    #[test]
    fn the_summary_says_when_it_is_incomplete() {
        let tmp = tempfile::tempdir().unwrap();
        let (store, _) = OptimizeDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap();
        let read = || -> serde_json::Value {
            let text = std::fs::read_to_string(tmp.path().join(SUMMARY_JSON)).unwrap();
            serde_json::from_str(&text).unwrap()
        };
        let mut comparison = Comparison {
            rows: Vec::new(),
            complete: false,
        };
        store.write_summary(&identity(1), &comparison).unwrap();
        assert_eq!(
            (read()["complete"].clone(), read()["runs"].clone()),
            (false.into(), 3.into())
        );
        comparison.complete = true;
        store.write_summary(&identity(1), &comparison).unwrap();
        assert!(read().get("complete").is_none());
        assert_eq!(read()["rows"], serde_json::json!([]));
    }
}
