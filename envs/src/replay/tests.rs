//! A replay against the live run it replays: the same trial records (timings aside), and the
//! options a log fixes refused.

use super::*;
use crate::export::export_scenario;
use crate::runner::synthetic::without_timings;
use crate::runner::{ControlTracks, run_scenario};

fn scenario() -> Scenario {
    let text = swarmslam_testkit::bicycle_field(
        "replay_test",
        7,
        "[sensors.landmarks]\nmax_range = 30.0\n[sensors.lidar]\npreset = \"generic360\"\n\
         beams = 36\n[[estimators]]\nkind = \"dead_reckoning\"\n[[estimators]]\n\
         kind = \"fastslam1\"\n[[estimators]]\nkind = \"ekf_slam\"",
    );
    Scenario::from_str(&text, "replay_test.toml").unwrap()
}

#[test]
fn a_replay_returns_the_records_of_the_live_run() {
    let s = scenario();
    let tmp = tempfile::tempdir().unwrap();
    export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    let all = || RunOptions {
        control_tracks: ControlTracks::All,
        ..RunOptions::default()
    };
    let live = run_scenario(&s, all()).unwrap();
    let replayed = replay_log(tmp.path(), None, all()).unwrap();
    assert_eq!(replayed.estimator_ids, live.estimator_ids);
    assert_eq!(
        (replayed.scenario.as_str(), replayed.seed),
        (live.scenario.as_str(), live.seed)
    );
    assert_eq!(replayed.trials.len(), 2);
    assert!(live.trials.iter().all(|t| !t.eval_t.is_empty()));
    assert_eq!(
        without_timings(replayed.trials),
        without_timings(live.trials)
    );
    assert_eq!(format!("{:?}", replayed.world), format!("{:?}", live.world));
}

#[test]
fn a_replay_refuses_what_the_log_fixes() {
    let tmp = tempfile::tempdir().unwrap();
    let e = replay_log(
        tmp.path(),
        None,
        RunOptions {
            seed: Some(3),
            ..RunOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("seed"), "{e}");
    let e = replay_log(tmp.path(), None, RunOptions::default()).unwrap_err();
    assert!(matches!(e, ReplayError::Log(_)), "{e}");
}
