//! The reader against the writer: an export reads back into the frames it was recorded from, bit
//! for bit; another version, a truncated or corrupted archive, or an array that contradicts its
//! description is a [`LogError`], never a panic.

use super::npz::NpzWriter;
use super::*;
use std::sync::Arc;
use swarmslam_core::trial_seed;
use swarmslam_sim::LidarSpec;

fn scenario() -> Scenario {
    let text = swarmslam_testkit::bicycle_field(
        "read_test",
        5,
        "[sensors.landmarks]\nmax_range = 30.0\n[sensors.lidar]\npreset = \"generic360\"\n\
         beams = 36\n[sensors.methane]\n[[estimators]]\nkind = \"dead_reckoning\"",
    );
    Scenario::from_str(&text, "read_test.toml").unwrap()
}

fn lidar(s: &Scenario) -> Option<Arc<swarmslam_core::ScanLayout>> {
    let sim = s.sim_config();
    sim.sensors
        .lidar
        .as_ref()
        .map(|l| LidarSpec::from_config(l, sim.timing.dt_controls).layout())
}

#[test]
fn an_export_reads_back_into_the_recorded_frames_bit_for_bit() {
    let s = scenario();
    let tmp = tempfile::tempdir().unwrap();
    export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    let log = read_log(tmp.path()).unwrap();
    assert_eq!(log.scenario.file(), s.file());
    assert_eq!(log.trials.len(), 2);
    for t in &log.trials {
        let seed = trial_seed(s.seed(), u64::from(t.trial));
        assert_eq!(t.seed, seed);
        let round = Round::record(&s.sim_config(), seed).unwrap();
        let back = read_trial(&t.file, lidar(&s).as_ref()).unwrap();
        assert_eq!(back.frames.len(), round.frames().len());
        assert_eq!(t.steps, round.frames().len());
        assert!(round.frames().iter().any(|f| f.lidar.is_some()));
        assert!(round.frames().iter().any(|f| f.methane.is_some()));
        assert!(round.frames().iter().any(|f| f.landmarks.is_some()));
        // Debug prints every f64 in its shortest exact form, so equal text is equal bits.
        for (a, b) in back.frames.iter().zip(round.frames()) {
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
        }
        assert_eq!(back.truth, round.truth());
        assert_eq!(back.truth_initial, round.truth_before(0));
        assert!(back.reference_db.is_none());
    }
}

#[test]
fn another_format_or_version_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let write = |json: &str| std::fs::write(tmp.path().join("log.json"), json).unwrap();
    assert!(matches!(read_log(tmp.path()), Err(LogError::Io { .. })));
    write(r#"{"format": "swarmslam-log", "version": 99}"#);
    let e = read_log(tmp.path()).unwrap_err();
    assert!(matches!(e, LogError::Version { .. }), "{e}");
    assert!(e.to_string().contains("log version 99"), "{e}");
    write(r#"{"format": "other", "version": 2}"#);
    assert!(matches!(read_log(tmp.path()), Err(LogError::Format { .. })));
    write("{not json");
    assert!(matches!(read_log(tmp.path()), Err(LogError::Json { .. })));
    write(r#"{"format": "swarmslam-log", "version": 2, "scenario_file": "../x.toml"}"#);
    let e = read_log(tmp.path()).unwrap_err();
    assert!(e.to_string().contains("not a file name"), "{e}");
}

#[test]
fn truncated_or_corrupted_archives_are_errors_not_panics() {
    let s = scenario();
    let tmp = tempfile::tempdir().unwrap();
    export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    let file = tmp.path().join(trial_file_name(0));
    let bytes = std::fs::read(&file).unwrap();
    let bad = tmp.path().join("bad.npz");
    let layout = lidar(&s);
    // Every truncation (in coarse steps) and a corrupted byte at many offsets.
    let step = (bytes.len() / 97).max(1);
    for cut in (0..bytes.len()).step_by(step) {
        std::fs::write(&bad, &bytes[..cut]).unwrap();
        let e = read_trial(&bad, layout.as_ref()).unwrap_err();
        assert!(matches!(e, LogError::Malformed { .. }), "cut {cut}: {e}");
    }
    let mut corrupted = 0;
    for at in (0..bytes.len()).step_by(step) {
        let mut b = bytes.clone();
        b[at] ^= 0xA5;
        std::fs::write(&bad, &b).unwrap();
        // Flipping a data byte gives a readable but different archive; only the outcome "no
        // panic" is checked for those, and that some flips are caught.
        if read_trial(&bad, layout.as_ref()).is_err() {
            corrupted += 1;
        }
    }
    assert!(corrupted > 0);
    // Scans without a lidar to fit them to.
    let e = read_trial(&file, None).unwrap_err();
    assert!(e.to_string().contains("no lidar"), "{e}");
}

/// An archive holding the per-step arrays of `s` steps and the given landmark arrays.
fn archive(path: &Path, steps: usize, landmark_frames: &[u64], t_as_u64: bool) {
    let file = std::fs::File::create(path).unwrap();
    let mut z = NpzWriter::new(file);
    let s = steps;
    z.add("step", &[s], &(0..s as u64).collect::<Vec<_>>())
        .unwrap();
    if t_as_u64 {
        z.add("t", &[s], &vec![1u64; s]).unwrap();
    } else {
        z.add("t", &[s], &vec![0.1; s]).unwrap();
    }
    z.add("dt", &[s], &vec![0.1; s]).unwrap();
    z.add("control", &[s, 2], &vec![0.0; 2 * s]).unwrap();
    z.add("truth", &[s, 3], &vec![0.0; 3 * s]).unwrap();
    z.add("truth_initial", &[3], &[0.0; 3]).unwrap();
    z.add("landmark_frames", &[landmark_frames.len()], landmark_frames)
        .unwrap();
    for name in ["landmark_frame", "scan_frame", "methane_frame"] {
        z.add::<u64>(name, &[0], &[]).unwrap();
    }
    for name in ["landmark_range", "landmark_bearing", "methane"] {
        z.add::<f64>(name, &[0], &[]).unwrap();
    }
    z.add::<i64>("landmark_id", &[0], &[]).unwrap();
    z.add::<f64>("scan_ranges", &[0, 0], &[]).unwrap();
    z.finish().unwrap();
}

#[test]
fn arrays_that_contradict_the_format_are_named() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("t.npz");
    archive(&path, 3, &[1], false);
    let back = read_trial(&path, None).unwrap();
    assert_eq!(back.frames.len(), 3);
    assert!(back.frames[1].landmarks.is_some() && back.frames[0].landmarks.is_none());
    archive(&path, 3, &[7], false);
    let e = read_trial(&path, None).unwrap_err().to_string();
    assert!(
        e.contains("`landmark_frames` names step 7, the log has 3"),
        "{e}"
    );
    archive(&path, 3, &[], true);
    let e = read_trial(&path, None).unwrap_err().to_string();
    assert!(e.contains("array `t`: dtype <u8, expected <f8"), "{e}");
}
