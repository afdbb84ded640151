//! Determinism of whole runs: the same seed gives byte-identical outputs, and the
//! number of worker threads changes nothing. Timings are the only values allowed to differ.

use std::path::{Path, PathBuf};
use swarmslam_envs::output::render_outputs;
use swarmslam_envs::runner::{ControlTracks, RunOptions, RunResult, run_scenario};
use swarmslam_envs::scenario::Scenario;

fn fixture() -> Scenario {
    Scenario::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/tiny_field.toml"
    ))
    .unwrap()
}

fn run(options: RunOptions) -> RunResult {
    run_scenario(&fixture(), options).unwrap()
}

/// Every output file, with the wall-clock timings removed from `summary.json`.
fn outputs_without_timings(result: &RunResult) -> Vec<(PathBuf, String)> {
    render_outputs(result)
        .unwrap()
        .into_iter()
        .map(|(path, text)| {
            if path != Path::new("summary.json") {
                return (path, text);
            }
            let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
            for (_, est) in v["estimators"].as_object_mut().unwrap() {
                est.as_object_mut()
                    .unwrap()
                    .remove("time_per_step_us")
                    .unwrap();
            }
            (path, serde_json::to_string_pretty(&v).unwrap())
        })
        .collect()
}

/// The records with the timings zeroed, for comparing every recorded number.
fn records_without_timings(result: &RunResult) -> Vec<swarmslam_envs::runner::TrialRecord> {
    let mut trials = result.trials.clone();
    for t in &mut trials {
        for e in &mut t.estimators {
            e.step_time_us = 0.0;
        }
    }
    trials
}

fn assert_same(a: &RunResult, b: &RunResult) {
    assert_eq!(records_without_timings(a), records_without_timings(b));
    let (fa, fb) = (outputs_without_timings(a), outputs_without_timings(b));
    assert_eq!(fa.len(), fb.len());
    for ((pa, ta), (pb, tb)) in fa.iter().zip(&fb) {
        assert_eq!(pa, pb);
        assert!(ta == tb, "{} differs", pa.display());
    }
}

#[test]
fn the_same_seed_gives_identical_outputs() {
    let a = run(RunOptions::default());
    let b = run(RunOptions::default());
    assert_eq!(a.trials.len(), 3);
    assert!(a.trials.iter().all(|t| !t.eval_t.is_empty()));
    assert_same(&a, &b);
}

#[test]
fn the_thread_count_changes_nothing() {
    let in_pool = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run(RunOptions::default()))
    };
    let one = in_pool(1);
    let two = in_pool(2);
    assert_same(&one, &two);
    let serial = run(RunOptions {
        threads: Some(1),
        ..RunOptions::default()
    });
    assert_same(&one, &serial);
    let own_pool = run(RunOptions {
        threads: Some(2),
        ..RunOptions::default()
    });
    assert_same(&one, &own_pool);
}

#[test]
fn another_seed_gives_other_data() {
    let a = run(RunOptions {
        trials: Some(1),
        ..RunOptions::default()
    });
    let b = run(RunOptions {
        trials: Some(1),
        seed: Some(12),
        ..RunOptions::default()
    });
    // Trial 0 of seed 12 is trial 1 of seed 11 (s_m = seed + m). Its noise differs from trial 0
    // of seed 11 (the physical truth of this route may not: it has no process noise), so the
    // dead-reckoning track, which integrates the noisy odometry, differs.
    assert_ne!(
        a.trials[0].estimators[0].eval,
        b.trials[0].estimators[0].eval
    );
    let full = run(RunOptions {
        control_tracks: ControlTracks::None,
        ..RunOptions::default()
    });
    assert_eq!(full.trials[1].eval_truth, b.trials[0].eval_truth);
    for e in 0..2 {
        assert_eq!(
            full.trials[1].estimators[e].eval,
            b.trials[0].estimators[e].eval
        );
    }
}
