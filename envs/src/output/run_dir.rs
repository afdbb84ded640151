//! [`RunDir`]: an output folder held by one run — its lock, the run it belongs to (`run.json`),
//! and every finished trial's record (`records/trial-NNN.cbor`), stored as soon as the trial is
//! done so an interrupted run can be resumed from them.
//!
//! | file | what it holds |
//! |---|---|
//! | `run.lock` | locked (advisory, whole file) while a run writes into the folder |
//! | `run.json` | which run the folder's outputs belong to: scenario name, seed, trials, control tracks and a SHA-256 of the scenario as run (overrides applied) |
//! | `records/trial-NNN.cbor` | trial NNN's [`TrialRecord`] in CBOR, every number exact |

use super::held_dir::{Action, Existing, HeldDir, StoredIdentity, files_in, read_cbor_file};
use super::{OutputError, trial_dir_name};
use crate::runner::{ControlTracks, TrialRecord, not_a_trial_of_run};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// The run description's name.
pub const RUN_JSON: &str = "run.json";
/// The folder of the trial records.
pub const RECORDS_DIR: &str = "records";
/// The files of a run's outputs at the top of the folder, besides the `trial-NNN` folders.
const TOP_OUTPUTS: [&str; 3] = ["summary.json", "errors.csv", "report.svg"];

/// Which run an output folder's outputs belong to (`run.json`): resuming needs the same one.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunIdentity {
    /// Scenario name.
    pub scenario: String,
    /// Base seed.
    pub seed: u64,
    /// Trials of the run.
    pub trials: u32,
    /// Which trials keep their per-control-step tracks (`none`, `first_trial`, `all`).
    pub control_tracks: String,
    /// SHA-256 (hex) of the scenario as run, overrides applied (its JSON form).
    pub scenario_sha256: String,
}

impl RunIdentity {
    /// The identity of a run of `scenario` (overrides already applied, as
    /// [`crate::runner::scenario_of_run`] returns it) keeping `control_tracks`.
    pub fn of(scenario: &Scenario, control_tracks: ControlTracks) -> Self {
        // A validated scenario file is plain data (finite numbers): its JSON form cannot fail.
        let json = serde_json::to_vec(scenario.file()).unwrap_or_default();
        let digest = Sha256::digest(&json);
        Self {
            scenario: scenario.name().to_owned(),
            seed: scenario.seed(),
            trials: scenario.trials(),
            control_tracks: match control_tracks {
                ControlTracks::None => "none",
                ControlTracks::FirstTrial => "first_trial",
                ControlTracks::All => "all",
            }
            .to_owned(),
            scenario_sha256: digest.iter().map(|b| format!("{b:02x}")).collect(),
        }
    }

    /// Why a run of `self` cannot resume the run `stored`, or `None` if it can.
    fn mismatch(&self, stored: &Self) -> Option<String> {
        if self.scenario != stored.scenario || self.seed != stored.seed {
            Some(format!(
                "it holds a run of scenario '{}' with seed {}, not '{}' with seed {}",
                stored.scenario, stored.seed, self.scenario, self.seed
            ))
        } else if self.trials != stored.trials {
            Some(format!(
                "it holds a run of {} trials, not {}",
                stored.trials, self.trials
            ))
        } else if self.control_tracks != stored.control_tracks {
            Some(format!(
                "it holds a run keeping control tracks of {}, not {} (`--mcap` differs)",
                stored.control_tracks.replace('_', " "),
                self.control_tracks.replace('_', " ")
            ))
        } else if self.scenario_sha256 != stored.scenario_sha256 {
            Some("the scenario file or the time limit differs from the run it holds".to_owned())
        } else {
            None
        }
    }
}

/// An output folder held by one run: the lock is held until the value is dropped.
#[derive(Debug)]
pub struct RunDir {
    held: HeldDir,
}

impl RunDir {
    /// Takes `dir` (created if needed) for the run `identity`: locks it, deals with outputs of
    /// an earlier run there as `existing` says ([`Existing::decide`]), removes temporary files a
    /// killed writer left, writes `run.json`, and returns the folder with the trials whose records
    /// it already holds (empty unless resuming), in increasing order. Each of those records was
    /// read and checked (whole, naming its own trial, a trial of `identity` with its seed), then
    /// dropped: a resumed run of any length holds none of them in memory ([`Self::load`] reads
    /// one, [`Self::records`] all).
    ///
    /// # Errors
    /// [`OutputError::Locked`] if another run holds the folder, [`OutputError::Occupied`] if it
    /// holds another run's outputs (not this run's) and `existing` is [`Existing::Refuse`],
    /// [`OutputError::Resume`] if resuming a different run, [`OutputError::Record`] for a trial
    /// record that cannot be read, [`OutputError::Io`].
    pub fn open(
        dir: &Path,
        identity: &RunIdentity,
        existing: Existing,
    ) -> Result<(Self, Vec<u32>), OutputError> {
        let run_dir = Self {
            held: HeldDir::lock(dir)?,
        };
        run_dir.remove_temporary_files()?;
        let stored = match run_dir.held.read_json::<RunIdentity>(RUN_JSON)? {
            None => StoredIdentity::Absent,
            Some(stored) => identity
                .mismatch(&stored)
                .map_or(StoredIdentity::Same, StoredIdentity::Different),
        };
        let found = run_dir.earlier_outputs();
        let mut finished = Vec::new();
        match existing.decide(dir, RUN_JSON, found, stored)? {
            Action::Start => {}
            Action::Replace => run_dir.remove_outputs()?,
            Action::Resume => finished = run_dir.finished_trials(identity)?,
        }
        run_dir.held.write_json(RUN_JSON, identity)?;
        Ok((run_dir, finished))
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        self.held.path()
    }

    /// Stores `record` as `records/trial-NNN.cbor` (atomically: a killed run never leaves a
    /// partial record).
    ///
    /// # Errors
    /// [`OutputError::Io`].
    pub fn store(&self, record: &TrialRecord) -> Result<(), OutputError> {
        let name = format!("{}.cbor", trial_dir_name(record.trial));
        self.held.store_cbor(RECORDS_DIR, &name, record)
    }

    /// Every stored record, in trial order (for a caller that wants them all in memory).
    ///
    /// # Errors
    /// [`OutputError::Record`] for a record that cannot be read, [`OutputError::Io`].
    pub fn records(&self) -> Result<Vec<TrialRecord>, OutputError> {
        self.record_paths()?
            .into_iter()
            .map(|(_, path)| read_record(&path))
            .collect()
    }

    /// The stored record of trial `trial`.
    ///
    /// # Errors
    /// [`OutputError::Record`] if it is missing or cannot be read.
    pub fn load(&self, trial: u32) -> Result<TrialRecord, OutputError> {
        let path = self
            .path()
            .join(RECORDS_DIR)
            .join(format!("{}.cbor", trial_dir_name(trial)));
        read_record(&path)
    }

    /// The stored records' trials and paths, in trial order; a record whose name is no trial's
    /// is an error.
    fn record_paths(&self) -> Result<Vec<(u32, PathBuf)>, OutputError> {
        let mut found = Vec::new();
        for path in files_in(&self.path().join(RECORDS_DIR))? {
            if path.extension().is_none_or(|e| e != "cbor") {
                continue;
            }
            let trial = path
                .file_stem()
                .and_then(|s| s.to_str())
                .and_then(|s| s.strip_prefix("trial-"))
                .and_then(|n| n.parse::<u32>().ok());
            match trial {
                Some(m) => found.push((m, path)),
                None => {
                    return Err(OutputError::Record {
                        path,
                        message: "its name is not trial-NNN.cbor".to_owned(),
                    });
                }
            }
        }
        found.sort();
        Ok(found)
    }

    /// The trials of the stored records, each read and checked against `identity`, in order.
    fn finished_trials(&self, identity: &RunIdentity) -> Result<Vec<u32>, OutputError> {
        let mut trials = Vec::new();
        for (m, path) in self.record_paths()? {
            let record = read_record(&path)?;
            let problem = not_a_trial_of_run(m, Some(record.seed), identity.seed, identity.trials);
            if let Some(message) = problem {
                return Err(OutputError::Record { path, message });
            }
            trials.push(m);
        }
        Ok(trials)
    }

    /// The first output of an earlier run found in the folder, named for the message: its
    /// `summary.json` or a stored record. (`run.json` alone is no output: a run that failed before
    /// its first trial finished leaves nothing to lose.)
    fn earlier_outputs(&self) -> Option<String> {
        let records = self.path().join(RECORDS_DIR);
        [TOP_OUTPUTS[0]]
            .into_iter()
            .find(|f| self.path().join(f).exists())
            .map(str::to_owned)
            .or_else(|| {
                files_in(&records)
                    .is_ok_and(|f| !f.is_empty())
                    .then(|| format!("{RECORDS_DIR}/"))
            })
    }

    /// Removes the outputs of an earlier run ([`Existing::Replace`]). `run.json` goes last: a
    /// run killed part-way through the removal leaves records that `run.json` still names, so
    /// the folder can always be resumed (a removal in the other order left records with no
    /// `run.json`, which nothing can resume).
    fn remove_outputs(&self) -> Result<(), OutputError> {
        for name in TOP_OUTPUTS {
            self.held.remove_file(name)?;
        }
        for path in self
            .trial_dirs()?
            .into_iter()
            .chain([self.path().join(RECORDS_DIR)])
        {
            self.held.remove_folder(&path)?;
        }
        self.held.remove_file(RUN_JSON)
    }

    /// The `trial-NNN` folders.
    fn trial_dirs(&self) -> Result<Vec<PathBuf>, OutputError> {
        Ok(files_in(self.path())?
            .into_iter()
            .filter(|p| {
                p.is_dir()
                    && p.file_name()
                        .and_then(|n| n.to_str())
                        .and_then(|n| n.strip_prefix("trial-"))
                        .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
            })
            .collect())
    }

    /// Removes what [`crate::atomic_write::write_atomically`] left behind when its writer was
    /// killed, in the
    /// records and the trial folders ([`HeldDir::lock`] did the folder itself).
    fn remove_temporary_files(&self) -> Result<(), OutputError> {
        let folders = [self.path().join(RECORDS_DIR)]
            .into_iter()
            .chain(self.trial_dirs()?);
        for folder in folders {
            self.held.remove_temporary_files_in(&folder)?;
        }
        Ok(())
    }
}

/// The record stored at `path`, checked to name the trial its file name says.
fn read_record(path: &Path) -> Result<TrialRecord, OutputError> {
    let bad = |message: String| OutputError::Record {
        path: path.to_owned(),
        message,
    };
    let record: TrialRecord = read_cbor_file(path)?;
    if path.file_stem() != Some(trial_dir_name(record.trial).as_ref()) {
        return Err(bad(format!("it holds trial {}", record.trial)));
    }
    Ok(record)
}

#[cfg(test)]
mod tests;
