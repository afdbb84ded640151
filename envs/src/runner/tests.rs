//! Tests of the runner on real simulations: frame sharing (D1), evaluation steps (D12), seeds
//! (docs/models.md#seeding-and-monte-carlo-trials), overrides and errors.

use super::synthetic::without_timings;
use super::{ControlTracks, RunError, RunOptions, run_scenario};
use crate::scenario::Scenario;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A kinematic-truth bicycle in a landmark field; `sensors` and `estimators` are appended.
fn scenario(extra: &str) -> Scenario {
    let text = swarmslam_testkit::bicycle_field("runner_test", 5, extra);
    Scenario::from_str(&text, "runner_test.toml").unwrap()
}

const LANDMARKS: &str = r#"
    [sensors.landmarks]
    max_range = 10.0
    dt = 0.2
"#;

fn run(s: &Scenario, options: RunOptions) -> super::RunResult {
    run_scenario(s, options).unwrap()
}

#[test]
fn noiseless_dead_reckoning_matches_the_kinematic_truth_at_every_stamp() {
    // Zero odometry noise: the estimate equals the truth, so any misalignment between the
    // recorded truth and estimate (an off-by-one step) would show up as an error.
    let s = scenario(&format!(
        "{LANDMARKS}\n[sensors.odometry]\nsigma_v = 0.0\nsigma_w = 0.0\n[[estimators]]\nkind = \"dead_reckoning\""
    ));
    let r = run(&s, RunOptions::default());
    let p = &r.summary().estimators[0].1.position_rmse_m;
    assert!(p.pooled.unwrap() < 1e-9, "{p:?}");
    let t = &r.trials[0];
    assert!(t.eval_truth.last().unwrap().x > 5.0, "the robot moved");
    for (truth, est) in t.control_truth.iter().zip(&t.estimators[0].control) {
        assert!(truth.distance(est) < 1e-9);
    }
}

#[test]
fn every_estimator_sees_the_same_frames_and_its_own_stream() {
    let two = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"dead_reckoning\"\nid = \"a\"\n\
         [[estimators]]\nkind = \"fastslam1\"\nparticles = 10\n\
         [[estimators]]\nkind = \"dead_reckoning\"\nid = \"b\""
    ));
    let r = run(&two, RunOptions::default());
    for t in &r.trials {
        // Two deterministic estimators fed the same frames agree exactly (D1).
        assert_eq!(t.estimators[0].eval, t.estimators[2].eval);
        assert_eq!(t.estimators[0].control, t.estimators[2].control);
    }
    // Removing the other estimators changes nothing for fastslam1: its stream is (s_m, id) and
    // the world stream does not depend on who listens (docs/models.md#seeding-and-monte-carlo-trials).
    let alone = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"fastslam1\"\nparticles = 10"
    ));
    let r1 = run(&alone, RunOptions::default());
    for (a, b) in r.trials.iter().zip(&r1.trials) {
        assert_eq!(a.estimators[1].eval, b.estimators[0].eval);
        assert_eq!(a.estimators[1].landmarks, b.estimators[0].landmarks);
        assert_eq!(a.eval_truth, b.eval_truth);
    }
}

#[test]
fn evaluation_steps_are_the_observation_steps() {
    let with_sensor = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"dead_reckoning\""
    ));
    let r = run(&with_sensor, RunOptions::default());
    let t = &r.trials[0];
    // 4 s of 0.05 s steps with an observation every 0.2 s: 80 steps, 20 evaluation steps.
    assert_eq!(t.steps, 80);
    assert_eq!(t.eval_t.len(), 20);
    for (k, stamp) in t.eval_t.iter().enumerate() {
        assert!((stamp - 0.2 * (k + 1) as f64).abs() < 1e-9, "{k}: {stamp}");
    }
    // Trial 0 keeps its control track (start + every step), the others do not.
    assert_eq!(t.control_t.len(), 81);
    assert_eq!(t.control_t[0], 0.0);
    assert!(r.trials[1].control_t.is_empty() && r.trials[1].estimators[0].control.is_empty());
    // The far landmark (40, 30) is never within 10 m; the two near ones are seen.
    let seen: Vec<u32> = t.seen_landmarks.iter().map(|l| l.id).collect();
    assert_eq!(seen, [0, 1]);
    assert!(!t.route_complete, "4 s is too short for the route");

    let no_sensor = scenario("[[estimators]]\nkind = \"dead_reckoning\"");
    let r = run(
        &no_sensor,
        RunOptions {
            control_tracks: ControlTracks::All,
            ..RunOptions::default()
        },
    );
    // Without an observation sensor every control step is evaluated.
    assert_eq!(r.trials[0].eval_t.len(), 80);
    assert!(r.trials[0].seen_landmarks.is_empty());
    assert_eq!(r.trials[1].control_t.len(), 81);
}

#[test]
fn overrides_apply_and_progress_is_reported() {
    let s = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"dead_reckoning\""
    ));
    let calls = Arc::new(AtomicUsize::new(0));
    let last = Arc::new(AtomicUsize::new(0));
    let (c, l) = (calls.clone(), last.clone());
    let r = run(
        &s,
        RunOptions {
            trials: Some(3),
            seed: Some(100),
            max_time_override: Some(1.0),
            progress: Some(Arc::new(move |done, total| {
                assert_eq!(total, 3);
                c.fetch_add(1, Ordering::SeqCst);
                l.fetch_max(done, Ordering::SeqCst);
            })),
            ..RunOptions::default()
        },
    );
    assert_eq!(r.trials.len(), 3);
    assert_eq!((r.seed, r.trials[2].seed), (100, 102));
    assert_eq!(r.trials[0].steps, 20);
    assert_eq!(r.trials[0].estimators[0].steps, 20);
    assert_eq!(
        (calls.load(Ordering::SeqCst), last.load(Ordering::SeqCst)),
        (3, 3)
    );
    assert_eq!(r.summary().trials, 3);
}

#[test]
fn bad_options_are_errors_not_panics() {
    let s = scenario("[[estimators]]\nkind = \"dead_reckoning\"");
    let err = |o: RunOptions| run_scenario(&s, o).unwrap_err();
    let e = err(RunOptions {
        threads: Some(0),
        ..RunOptions::default()
    });
    assert!(
        matches!(
            e,
            RunError::Option {
                option: "threads",
                ..
            }
        ),
        "{e}"
    );
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = err(RunOptions {
            max_time_override: Some(bad),
            ..RunOptions::default()
        });
        assert!(e.to_string().starts_with("max_time: "), "{e}");
    }
    let e = err(RunOptions {
        trials: Some(0),
        ..RunOptions::default()
    });
    assert_eq!(
        e.to_string(),
        format!(
            "trials: must be between 1 and {}, got 0",
            crate::scenario::MAX_TRIALS
        )
    );
}

/// `s` with the P4 matcher's iterations per scan capped at 20: its cost is per iteration
/// (m = 100 agents × K = 500 iterations per scan would take most of a minute here), and what
/// this test checks, that every estimator builds and runs, does not depend on K.
fn trimmed(s: &Scenario) -> Scenario {
    let mut file = s.file().clone();
    for e in &mut file.estimators {
        if let swarmslam_estimators::EstimatorKind::GridScanmatchSlam(c) = &mut e.kind {
            c.iterations = c.iterations.min(20);
        }
    }
    file.name = Some(s.name().to_owned());
    Scenario::from_file(file, s.path()).unwrap()
}

/// Every shipped `scenarios/*.toml` builds and steps all of its estimators (the P3 localisers
/// with their training-round database) for a short time without a NaN estimate: one trial,
/// 1.5 s of simulated time, or until 2 s after the last scripted event (a time limit before an
/// event is refused), with [`trimmed`] matcher iterations.
#[test]
fn every_shipped_scenario_runs_its_estimators_briefly() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 8, "{files:?}");
    for path in files {
        let s = trimmed(&Scenario::load(&path).unwrap());
        let last_event = s
            .sim_config()
            .events
            .iter()
            .map(|e| match e {
                swarmslam_sim::config::EventConfig::Kidnap { t, .. } => *t + 2.0,
            })
            .fold(1.5, f64::max);
        let r = run(
            &s,
            RunOptions {
                trials: Some(1),
                max_time_override: Some(last_event),
                control_tracks: ControlTracks::None,
                ..RunOptions::default()
            },
        );
        let t = &r.trials[0];
        assert!(!t.eval_t.is_empty(), "{}", path.display());
        for (id, track) in r.estimator_ids.iter().zip(&t.estimators) {
            assert_eq!(track.eval.len(), t.eval_t.len(), "{id}");
            assert!(
                track.eval.iter().all(|e| e.pose.is_finite()),
                "{}: {id} reported a non-finite pose",
                path.display()
            );
        }
    }
}

#[test]
fn extra_estimators_run_beside_the_scenarios_on_the_same_frames() {
    use super::ExtraEstimator;
    use std::sync::Mutex;
    use swarmslam_estimators::{DeadReckoning, Estimator, EstimatorContext, EstimatorError};

    let s = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"dead_reckoning\""
    ));
    let built = Arc::new(Mutex::new(Vec::new()));
    let log = Arc::clone(&built);
    let extra = ExtraEstimator {
        id: "mine".to_owned(),
        build: Arc::new(
            move |ctx: &EstimatorContext| -> Result<Box<dyn Estimator>, EstimatorError> {
                log.lock().unwrap().push((ctx.id.clone(), ctx.trial_seed));
                Ok(Box::new(DeadReckoning::new(ctx)))
            },
        ),
    };
    let options = |extra: Vec<ExtraEstimator>| RunOptions {
        trials: Some(2),
        seed: Some(4),
        threads: Some(1),
        extra_estimators: extra,
        ..RunOptions::default()
    };
    let r = run(&s, options(vec![extra.clone()]));
    assert_eq!(r.estimator_ids, ["dead_reckoning", "mine"]);
    // Built once per trial, in trial order, on the trial's context under its own id.
    assert_eq!(
        *built.lock().unwrap(),
        [("mine".to_owned(), 4), ("mine".to_owned(), 5)]
    );
    for t in &r.trials {
        assert_eq!(t.estimators.len(), 2);
        assert_eq!(t.estimators[0].eval, t.estimators[1].eval);
        assert_eq!(t.estimators[0].control, t.estimators[1].control);
    }
    // The scenario's own estimators are untouched by the extra one.
    let alone = run(&s, options(Vec::new()));
    let (a, b) = (&alone.trials[1].estimators[0], &r.trials[1].estimators[0]);
    assert_eq!((&a.eval, &a.control), (&b.eval, &b.control));
    let summary = r.summary();
    assert_eq!(
        summary.estimator("mine").unwrap().position_rmse_m.per_trial,
        summary
            .estimator("dead_reckoning")
            .unwrap()
            .position_rmse_m
            .per_trial
    );
    for (id, expected) in [
        ("dead_reckoning", "used twice"),
        ("truth", "reserved"),
        ("a b", "file names"),
    ] {
        let bad = ExtraEstimator {
            id: id.to_owned(),
            ..extra.clone()
        };
        let e = run_scenario(&s, options(vec![bad])).unwrap_err();
        assert!(
            matches!(
                e,
                RunError::Option {
                    option: "extra_estimators",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains(expected), "{e}");
    }
}

#[test]
fn a_cancelled_run_keeps_the_finished_trials_and_a_resumed_one_completes_it() {
    let s = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"dead_reckoning\"\n[[estimators]]\nkind = \"ekf_slam\""
    ));
    let whole = run(
        &s,
        RunOptions {
            trials: Some(5),
            threads: Some(3),
            ..Default::default()
        },
    );
    assert!(whole.is_complete());

    // Cancel once two trials are stored; serially, so exactly two finish.
    let cancel = Arc::new(std::sync::atomic::AtomicBool::new(false));
    let stored = Arc::new(std::sync::Mutex::new(Vec::new()));
    let (flag, sink) = (Arc::clone(&cancel), Arc::clone(&stored));
    let partial = run(
        &s,
        RunOptions {
            trials: Some(5),
            threads: Some(1),
            cancel: Some(Arc::clone(&cancel)),
            on_record: Some(Arc::new(move |record: &super::TrialRecord| {
                let mut stored = sink.lock().unwrap();
                stored.push(record.clone());
                if stored.len() == 2 {
                    flag.store(true, Ordering::Relaxed);
                }
                Ok(())
            })),
            ..Default::default()
        },
    );
    assert!(!partial.is_complete());
    assert_eq!((partial.trials.len(), partial.trials_planned), (2, 5));
    let summary = partial.summary();
    assert!(!summary.complete);
    assert_eq!(summary.trials_done, Some(vec![0, 1]));
    let json: serde_json::Value = serde_json::from_str(&partial.summary_json()).unwrap();
    assert_eq!(
        (&json["complete"], &json["trials"], &json["trials_planned"]),
        (
            &serde_json::json!(false),
            &serde_json::json!(2),
            &serde_json::json!(5)
        )
    );
    assert!(whole.summary_json().find("complete").is_none());

    let finished = stored.lock().unwrap().clone();
    let resumed = run(
        &s,
        RunOptions {
            trials: Some(5),
            threads: Some(2),
            finished,
            ..Default::default()
        },
    );
    assert!(resumed.is_complete());
    assert_eq!(
        without_timings(resumed.trials.clone()),
        without_timings(whole.trials.clone())
    );
    assert_eq!(resumed.world.landmarks.len(), whole.world.landmarks.len());
}

#[test]
fn a_finished_record_of_another_run_is_refused() {
    let s = scenario(&format!(
        "{LANDMARKS}\n[[estimators]]\nkind = \"dead_reckoning\""
    ));
    let r = run(
        &s,
        RunOptions {
            trials: Some(1),
            ..Default::default()
        },
    );
    let e = run_scenario(
        &s,
        RunOptions {
            trials: Some(1),
            seed: Some(99),
            finished: r.trials,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            RunError::Option {
                option: "finished",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("trial 0 has seed 5"), "{e}");
}
