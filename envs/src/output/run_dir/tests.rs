//! Tests of [`RunDir`]: the lock, earlier outputs, resuming, and records stored exactly.

use super::*;
use crate::atomic_write::TEMP_PREFIX;
use crate::output::RUN_LOCK;
use crate::runner::synthetic::synthetic_result;

fn identity(seed: u64) -> RunIdentity {
    let text = swarmslam_testkit::bicycle_field("run_dir_test", seed, "");
    let scenario = Scenario::from_str(&text, "run_dir_test.toml").unwrap();
    RunIdentity::of(&scenario, ControlTracks::FirstTrial)
}

#[test]
fn a_second_run_into_the_folder_is_locked_out() {
    let tmp = tempfile::tempdir().unwrap();
    let (_first, _) = RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap();
    let e = RunDir::open(tmp.path(), &identity(1), Existing::Replace).unwrap_err();
    assert!(matches!(e, OutputError::Locked { .. }), "{e}");
    assert!(
        e.to_string().contains("in use by another swarmslam run"),
        "{e}"
    );
}

#[test]
fn the_lock_ends_with_the_run() {
    let tmp = tempfile::tempdir().unwrap();
    drop(RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap());
    RunDir::open(tmp.path(), &identity(1), Existing::Resume).unwrap();
}

#[test]
fn another_runs_outputs_are_refused_unless_replaced() {
    let tmp = tempfile::tempdir().unwrap();
    crate::output::write_outputs(&synthetic_result(), tmp.path()).unwrap();
    std::fs::write(tmp.path().join("notes.txt"), "mine").unwrap();
    let e = RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap_err();
    assert!(matches!(e, OutputError::Occupied { .. }), "{e}");
    assert!(e.to_string().contains("(summary.json)"), "{e}");

    let (dir, records) = RunDir::open(tmp.path(), &identity(1), Existing::Replace).unwrap();
    assert!(records.is_empty());
    let mut left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    left.sort();
    assert_eq!(left, ["notes.txt", RUN_JSON, RUN_LOCK]);
    dir.store(&synthetic_result().trials[0]).unwrap();
    drop(dir);
    // Now it holds this run's first record: another run is refused without a flag...
    let e = RunDir::open(tmp.path(), &identity(2), Existing::Refuse).unwrap_err();
    assert!(e.to_string().contains("(records/)"), "{e}");
    // ...and the same run again starts afresh: its own outputs are replaced, nothing is resumed.
    let (dir, records) = RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap();
    assert!(records.is_empty());
    assert!(files_in(&dir.path().join(RECORDS_DIR)).map_or(true, |f| f.is_empty()));
}

#[test]
fn a_run_that_left_no_outputs_does_not_block_the_folder() {
    let tmp = tempfile::tempdir().unwrap();
    drop(RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap());
    drop(RunDir::open(tmp.path(), &identity(2), Existing::Refuse).unwrap());
    let (_dir, records) = RunDir::open(tmp.path(), &identity(3), Existing::Resume).unwrap();
    assert!(records.is_empty());
}

#[test]
fn resuming_returns_the_stored_trials_and_their_records_exactly() {
    let tmp = tempfile::tempdir().unwrap();
    let mut result = synthetic_result();
    // Numbers JSON could not carry, and ones it might round: CBOR keeps every bit.
    result.trials[1].estimators[0].step_time_us = f64::NAN;
    result.trials[1].eval_truth[0].x = 0.1 + 0.2;
    result.trials[1].eval_truth[1].y = f64::MIN_POSITIVE / 3.0;
    // The synthetic records have the seeds of base seed 7.
    {
        let (dir, _) = RunDir::open(tmp.path(), &identity(7), Existing::Refuse).unwrap();
        for t in result.trials.iter().rev() {
            dir.store(t).unwrap();
        }
    }
    let (dir, finished) = RunDir::open(tmp.path(), &identity(7), Existing::Resume).unwrap();
    assert_eq!(finished, [0, 1]);
    let records = dir.records().unwrap();
    assert_eq!(records.len(), 2);
    assert_eq!(records[0], result.trials[0]);
    assert_eq!(dir.load(0).unwrap(), result.trials[0]);
    let (got, want) = (&records[1], &result.trials[1]);
    assert!(got.estimators[0].step_time_us.is_nan());
    assert_eq!(
        got.eval_truth[1].y.to_bits(),
        want.eval_truth[1].y.to_bits()
    );
    assert_eq!(got.eval_truth[0].x, 0.1 + 0.2);
    assert_eq!(got.estimators[1], want.estimators[1]);
    let e = dir.load(5).unwrap_err();
    assert!(e.to_string().contains("trial-005.cbor"), "{e}");
}

#[test]
fn a_stored_record_that_is_no_trial_of_the_run_is_refused_on_resume() {
    let tmp = tempfile::tempdir().unwrap();
    let mut record = synthetic_result().trials[1].clone();
    {
        let (dir, _) = RunDir::open(tmp.path(), &identity(7), Existing::Refuse).unwrap();
        record.seed = 99;
        dir.store(&record).unwrap();
    }
    let e = RunDir::open(tmp.path(), &identity(7), Existing::Resume).unwrap_err();
    assert!(
        e.to_string()
            .contains("trial 1 has seed 99, the run's seed gives 8"),
        "{e}"
    );
}

#[test]
fn resuming_another_run_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let (dir, _) = RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap();
    dir.store(&synthetic_result().trials[0]).unwrap();
    drop(dir);
    let e = RunDir::open(tmp.path(), &identity(2), Existing::Resume).unwrap_err();
    assert!(matches!(e, OutputError::Resume { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("scenario 'run_dir_test' with seed 1, not 'run_dir_test' with seed 2"),
        "{e}"
    );
    // Outputs without run.json (an older run): nothing says what to resume.
    let other = tempfile::tempdir().unwrap();
    crate::output::write_outputs(&synthetic_result(), other.path()).unwrap();
    let e = RunDir::open(other.path(), &identity(1), Existing::Resume).unwrap_err();
    assert!(e.to_string().contains("no run.json"), "{e}");
}

#[test]
fn a_truncated_record_is_an_error_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    {
        let (dir, _) = RunDir::open(tmp.path(), &identity(1), Existing::Refuse).unwrap();
        dir.store(&synthetic_result().trials[0]).unwrap();
    }
    let path = tmp.path().join(RECORDS_DIR).join("trial-000.cbor");
    let bytes = std::fs::read(&path).unwrap();
    std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
    let e = RunDir::open(tmp.path(), &identity(1), Existing::Resume).unwrap_err();
    assert!(matches!(e, OutputError::Record { .. }), "{e}");
    assert!(e.to_string().contains("trial-000.cbor"), "{e}");
}

#[test]
fn temporary_files_of_a_killed_writer_are_removed() {
    let tmp = tempfile::tempdir().unwrap();
    let stale = [
        tmp.path().join(format!("{TEMP_PREFIX}abc")),
        tmp.path().join("trial-003").join(format!("{TEMP_PREFIX}x")),
        tmp.path().join(RECORDS_DIR).join(format!("{TEMP_PREFIX}y")),
    ];
    for p in &stale {
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, "half").unwrap();
    }
    RunDir::open(tmp.path(), &identity(1), Existing::Resume).unwrap();
    for p in &stale {
        assert!(!p.exists(), "{}", p.display());
    }
}

#[test]
fn a_replace_that_stops_part_way_leaves_a_folder_that_resumes() {
    // A removal that stops early (here: `summary.json` is a folder, which `remove_file` refuses;
    // in practice a kill) must not have removed `run.json` before the records it names.
    let tmp = tempfile::tempdir().unwrap();
    {
        let (dir, _) = RunDir::open(tmp.path(), &identity(7), Existing::Refuse).unwrap();
        dir.store(&synthetic_result().trials[0]).unwrap();
    }
    std::fs::create_dir(tmp.path().join("summary.json")).unwrap();
    let e = RunDir::open(tmp.path(), &identity(7), Existing::Replace).unwrap_err();
    assert!(matches!(e, OutputError::Io { .. }), "{e}");
    assert!(tmp.path().join(RUN_JSON).exists());
    std::fs::remove_dir(tmp.path().join("summary.json")).unwrap();
    let (_, finished) = RunDir::open(tmp.path(), &identity(7), Existing::Resume).unwrap();
    assert_eq!(finished, [0]);
}
