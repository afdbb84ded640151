//! Tests of [`run_scenario_streamed`]: the records go to `on_record` and nowhere else, trials
//! already done are skipped, and bad input is an error.

use super::synthetic::without_timings;
use super::{RunError, RunOptions, TrialRecord, run_scenario, run_scenario_streamed};
use crate::scenario::Scenario;
use std::sync::{Arc, Mutex};

fn scenario() -> Scenario {
    let extra = "[sensors.landmarks]\nmax_range = 10.0\ndt = 0.2\n\n[[estimators]]\nkind = \"dead_reckoning\"\n\n[[estimators]]\nkind = \"fastslam1\"\nparticles = 5\n";
    let text = swarmslam_testkit::bicycle_field("stream_test", 3, extra);
    Scenario::from_str(&text, "stream_test.toml").unwrap()
}

/// Options whose `on_record` collects the records in `into`.
fn collecting(into: &Arc<Mutex<Vec<TrialRecord>>>) -> RunOptions {
    let sink = Arc::clone(into);
    RunOptions {
        trials: Some(3),
        on_record: Some(Arc::new(move |r: &TrialRecord| {
            sink.lock().unwrap().push(r.clone());
            Ok(())
        })),
        ..RunOptions::default()
    }
}

#[test]
fn a_streamed_run_hands_over_every_record_it_runs_and_skips_the_done_ones() {
    let s = scenario();
    let whole = run_scenario(
        &s,
        RunOptions {
            trials: Some(3),
            ..RunOptions::default()
        },
    )
    .unwrap();
    let got = Arc::new(Mutex::new(Vec::new()));
    let run = run_scenario_streamed(&s, collecting(&got), &[1]).unwrap();
    assert_eq!(run.trials_done, [0, 1, 2]);
    assert!(run.is_complete());
    assert_eq!(run.meta, whole.meta());
    assert_eq!(format!("{:?}", run.world), format!("{:?}", whole.world));
    let mut got = got.lock().unwrap().clone();
    got.sort_by_key(|r| r.trial);
    let trials: Vec<u32> = got.iter().map(|r| r.trial).collect();
    assert_eq!(trials, [0, 2], "trial 1 was done already");
    let want = vec![whole.trials[0].clone(), whole.trials[2].clone()];
    assert_eq!(without_timings(got), without_timings(want));
}

#[test]
fn a_streamed_run_refuses_what_it_cannot_do() {
    let s = scenario();
    let got = Arc::new(Mutex::new(Vec::new()));
    let message = |e: RunError| e.to_string();
    let no_sink = RunOptions {
        on_record: None,
        ..collecting(&got)
    };
    let e = message(run_scenario_streamed(&s, no_sink, &[]).unwrap_err());
    assert!(e.contains("needs on_record"), "{e}");
    let e = message(run_scenario_streamed(&s, collecting(&got), &[3]).unwrap_err());
    assert!(
        e.contains("trial 3 is not one of the run's 3 trials"),
        "{e}"
    );
    let e = message(run_scenario_streamed(&s, collecting(&got), &[0, 0]).unwrap_err());
    assert!(e.contains("trial 0 is given twice"), "{e}");
    let with_records = RunOptions {
        finished: vec![TrialRecord::default()],
        ..collecting(&got)
    };
    let e = message(run_scenario_streamed(&s, with_records, &[]).unwrap_err());
    assert!(e.contains("not their records"), "{e}");
    assert!(got.lock().unwrap().is_empty(), "nothing ran");
}
