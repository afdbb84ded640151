//! [`write_streamed_outputs`]: the outputs of a run whose records are on disk, written one record
//! at a time, so that a run of any length needs memory for one record and the summary's few
//! numbers per trial, not for every record (issue: a 10⁴-trial run held them all).
//!
//! The files are the same, byte for byte, as [`super::write_outputs`] of the same records in
//! memory: the summary comes from the same [`SummaryBuilder`], the report from the same
//! accumulators, and each trial's files from the same renderers.

use super::errors_csv::push_error_rows;
use super::mcap_run::write_trial_mcap;
use super::report::{ErrorBandAccumulator, ReportInputs};
use super::write::{trial_files, write_file};
use super::{ERRORS_CSV_HEADER, OutputError, io_error};
use crate::atomic_write::write_atomically;
use crate::runner::{RunMeta, RunSummary, SummaryBuilder, TrialRecord};
use std::io::Write;
use std::path::{Path, PathBuf};
use swarmslam_sim::WorldLayout;

/// What [`write_streamed_outputs`] wrote: the summary, and how many files (their paths are not
/// kept: a long run writes a few per trial).
#[derive(Clone, Debug, PartialEq)]
pub struct StreamedOutputs {
    /// The run's summary (`summary.json`).
    pub summary: RunSummary,
    /// The output folder.
    pub dir: PathBuf,
    /// The number of files written.
    pub files: usize,
}

/// What [`write_streamed_outputs`] writes besides the standard files.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StreamOptions {
    /// Also `trial-NNN/run.mcap` per trial ([`super::trial_mcap`]).
    pub mcap: bool,
}

/// Writes the outputs of the run `meta` describes (trial 0's world `world`) into `dir`: the
/// trials `trials` (in increasing order), each read with `load` when it is needed — twice: a
/// first pass finds which estimators return a map (that decides the per-trial files), the second
/// writes. Returns the summary and the number of files written.
///
/// # Errors
/// The first error of `load`, [`OutputError::Io`] naming a file that could not be written,
/// [`OutputError::Plot`].
pub fn write_streamed_outputs(
    dir: &Path,
    meta: RunMeta,
    world: &WorldLayout,
    trials: &[u32],
    mut load: impl FnMut(u32) -> Result<TrialRecord, OutputError>,
    options: StreamOptions,
) -> Result<StreamedOutputs, OutputError> {
    let n = meta.estimator_ids.len();
    let mut mapping = vec![false; n];
    let mut first = None;
    for &m in trials {
        let record = load(m)?;
        check_tracks(&record, n)?;
        for (flag, track) in mapping.iter_mut().zip(&record.estimators) {
            *flag |= !track.landmarks.is_empty();
        }
        if first.is_none() {
            first = Some(record);
        }
    }

    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, &e))?;
    let ids = meta.estimator_ids.clone();
    let d_gate = meta.d_gate;
    let mut summary = SummaryBuilder::new(meta.clone());
    let mut bands = vec![ErrorBandAccumulator::default(); n];
    let mut files = 0usize;
    let errors_path = dir.join("errors.csv");
    // The rows of one trial, reused from trial to trial.
    let mut rows = String::new();
    // An error of the inner writes (a record, a trial file), kept with its path for the message.
    let mut failure = None;
    let written = write_atomically(&errors_path, |mut w| {
        w.write_all(ERRORS_CSV_HEADER.as_bytes())?;
        for &m in trials {
            let record = match load(m) {
                Ok(r) => r,
                Err(e) => {
                    failure = Some(e);
                    return Err(std::io::Error::other("a record could not be read"));
                }
            };
            summary.add(&record);
            for (i, band) in bands.iter_mut().enumerate() {
                band.add(&record, i);
            }
            rows.clear();
            push_error_rows(&mut rows, &record, &ids);
            w.write_all(rows.as_bytes())?;
            let trial_written = trial_files(&record, &ids, &mapping, d_gate)
                .into_iter()
                .map(|(rel, text)| write_file(dir, &rel, &text))
                .chain(
                    options
                        .mcap
                        .then(|| write_trial_mcap(dir, &record, &ids, &mapping)),
                )
                .try_fold(0usize, |n, written| written.map(|_| n + 1));
            match trial_written {
                Ok(n) => files += n,
                Err(e) => {
                    failure = Some(e);
                    return Err(std::io::Error::other("a trial file could not be written"));
                }
            }
        }
        Ok(w)
    });
    if let Some(e) = failure {
        return Err(e);
    }
    written.map_err(|e| io_error(&errors_path, &e))?;
    let result = summary.finish();
    write_file(dir, Path::new("summary.json"), &result.to_json())?;
    let inputs = ReportInputs {
        scenario: &meta.scenario,
        world,
        estimator_ids: &ids,
        d_gate,
        trials: trials.len(),
        first: first.as_ref(),
        bands: bands
            .into_iter()
            .map(ErrorBandAccumulator::finish)
            .collect(),
        nees: (0..n)
            .filter_map(|i| summary.nees_series(i).map(|s| (i, s)))
            .collect(),
    };
    write_file(dir, Path::new("report.svg"), &inputs.render()?)?;
    Ok(StreamedOutputs {
        summary: result,
        dir: dir.to_owned(),
        // The trials' files, errors.csv, summary.json and report.svg.
        files: files + 3,
    })
}

/// [`OutputError::Record`] unless `record` has a track for each of the run's `n` estimators.
fn check_tracks(record: &TrialRecord, n: usize) -> Result<(), OutputError> {
    if record.estimators.len() == n {
        return Ok(());
    }
    Err(OutputError::Record {
        path: PathBuf::from(super::trial_dir_name(record.trial)),
        message: format!(
            "it holds {} estimator tracks, the run has {n} estimators",
            record.estimators.len()
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::write_outputs;
    use crate::runner::synthetic::synthetic_result;

    fn files_of(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
        let mut out = Vec::new();
        let mut stack = vec![dir.to_owned()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else {
                    let rel = p.strip_prefix(dir).unwrap().to_owned();
                    out.push((rel, std::fs::read(&p).unwrap()));
                }
            }
        }
        out.sort();
        out
    }

    #[test]
    fn streamed_outputs_equal_the_outputs_of_the_records_in_memory() {
        let mut result = synthetic_result();
        // Unequal trial lengths exercise the growing per-step accumulators.
        result.trials[0].eval_t.pop();
        result.trials[0].eval_truth.pop();
        for track in &mut result.trials[0].estimators {
            track.eval.pop();
        }
        let memory = tempfile::tempdir().unwrap();
        write_outputs(&result, memory.path()).unwrap();
        let streamed = tempfile::tempdir().unwrap();
        let trials: Vec<u32> = result.trials.iter().map(|t| t.trial).collect();
        let mut loads = 0;
        let written = write_streamed_outputs(
            streamed.path(),
            result.meta(),
            &result.world,
            &trials,
            |m| {
                loads += 1;
                Ok(result.trials.iter().find(|t| t.trial == m).unwrap().clone())
            },
            StreamOptions::default(),
        )
        .unwrap();
        assert_eq!(written.summary, result.summary());
        assert_eq!(loads, 2 * trials.len());
        let want = files_of(memory.path());
        assert_eq!(files_of(streamed.path()), want);
        assert_eq!(written.files, want.len());
    }

    #[test]
    fn a_record_that_cannot_be_read_is_the_error_and_no_summary_is_written() {
        let result = synthetic_result();
        let dir = tempfile::tempdir().unwrap();
        let mut calls = 0;
        let e = write_streamed_outputs(
            dir.path(),
            result.meta(),
            &result.world,
            &[0, 1],
            |m| {
                calls += 1;
                if calls == 4 {
                    return Err(OutputError::Record {
                        path: PathBuf::from("records/trial-001.cbor"),
                        message: "truncated".to_owned(),
                    });
                }
                Ok(result.trials[m as usize].clone())
            },
            StreamOptions::default(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("trial-001.cbor"), "{e}");
        assert!(!dir.path().join("summary.json").exists());
        assert!(!dir.path().join("errors.csv").exists());
    }
}
