//! Structure-aware fuzzing (proptest, on stable) of what users hand the library: mutated
//! shipped scenarios (deleted, duplicated and retyped keys; huge, tiny, negative and non-finite
//! numbers; deep nesting; truncation; invalid UTF-8; random bytes) with random override strings
//! into the scenario loader, and random overrides, parameters and actions into the Gym env.
//!
//! Property: a scenario error with a location, or a valid scenario that builds and runs for one
//! simulated second (kidnaps later than that dropped; a tenth of a second for grid scan
//! matching, whose shipped settings cost 12 s per simulated second in the debug build) — never a
//! panic or a hang (the watchdog fails a case after 120 s). The suite
//! runs a few thousand cases from a fixed seed; `scripts/fuzz.sh` runs the long campaign
//! (`SWARMSLAM_FUZZ_CASES`, `SWARMSLAM_FUZZ_SEED`; `SWARMSLAM_FUZZ_RUN=0` checks the loader and
//! the override parser only, without running the valid scenarios: far more cases an hour).

mod fuzz;

use fuzz::mutate::{self, Mutation};
use fuzz::{Key, assert_located, cases, config, overrides, shipped, watch};
use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use std::sync::atomic::{AtomicUsize, Ordering};
use swarmslam_envs::gym::{Env, EnvError, EnvOptions, TaskKind, registered_tasks};
use swarmslam_envs::runner::{ControlTracks, RunError, RunOptions, run_scenario};
use swarmslam_envs::scenario::Scenario;
use swarmslam_sim::config::EventConfig;
use toml_edit::Value;

/// A scenario case: which shipped file, its mutations and the overrides.
fn scenario_case() -> impl Strategy<Value = (usize, Vec<Mutation>, Vec<(Key, Value)>)> {
    (
        any::<usize>(),
        prop::collection::vec(mutate::mutation(), 0..4),
        overrides(),
    )
}

/// Outcomes of the scenario cases: located load errors, runs that failed with a message, runs.
static OUTCOMES: [AtomicUsize; 3] = [
    AtomicUsize::new(0),
    AtomicUsize::new(0),
    AtomicUsize::new(0),
];

fn count(outcome: usize) {
    OUTCOMES[outcome].fetch_add(1, Ordering::Relaxed);
}

/// Loads the mutated file with the overrides, and runs a valid result for one second.
fn check_scenario(file: usize, mutations: &[Mutation], keys: &[(Key, Value)]) {
    let (path, text) = &shipped()[file % shipped().len()];
    let bytes = mutate::apply(text, mutations);
    let names = mutate::override_keys(text);
    let overrides: Vec<(String, Value)> = keys
        .iter()
        .map(|(k, v)| (k.text(&names), v.clone()))
        .collect();
    let loaded = match std::str::from_utf8(&bytes) {
        // Beside the shipped file, so its data files resolve.
        Ok(text) => Scenario::from_str_with(text, path, &overrides),
        Err(_) => {
            let dir = tempfile::tempdir().unwrap();
            let file = dir.path().join("fuzz.toml");
            std::fs::write(&file, &bytes).unwrap();
            let r = Scenario::load_with(&file, &overrides);
            if let Err(e) = &r {
                assert_located(e, &file);
            }
            return count(0);
        }
    };
    let scenario = match loaded {
        Ok(s) => s,
        Err(e) => {
            assert_located(&e, path);
            return count(0);
        }
    };
    if !fuzz::runs_valid_scenarios() {
        return count(2);
    }
    // One simulated second (a tenth with grid scan matching, 100 agents × 500 iterations per
    // step: 12 s a simulated second in the debug build); kidnaps after it are dropped.
    let slow = scenario
        .estimators()
        .iter()
        .any(|e| e.kind.name() == "grid_scanmatch_slam");
    let horizon = if slow { 0.1 } else { 1.0 };
    let mut file = scenario.file().clone();
    file.events
        .retain(|e| matches!(e, EventConfig::Kidnap { t, .. } if *t <= horizon));
    let scenario = match Scenario::from_file(file, path) {
        Ok(s) => s,
        Err(e) => {
            assert_located(&e, path);
            return count(0);
        }
    };
    let options = RunOptions {
        trials: Some(1),
        max_time_override: Some(horizon),
        threads: Some(1),
        control_tracks: ControlTracks::None,
        ..RunOptions::default()
    };
    match run_scenario(&scenario, options) {
        Ok(result) => {
            assert_eq!(result.trials.len(), 1);
            count(2);
        }
        Err(RunError::Scenario(e)) => {
            assert_located(&e, path);
            count(0);
        }
        Err(e) => {
            let text = e.to_string();
            assert!(!text.contains('\n') && !text.is_empty(), "{text}");
            count(1);
        }
    }
}

#[test]
fn mutated_scenarios_load_as_located_errors_or_run() {
    let mut runner = TestRunner::new(config(cases(600), 14));
    runner
        .run(&scenario_case(), |(file, mutations, keys)| {
            let _watch = watch(&(file, &mutations, &keys));
            check_scenario(file, &mutations, &keys);
            Ok(())
        })
        .unwrap();
    let [errors, failed, ran] = OUTCOMES.each_ref().map(|n| n.load(Ordering::Relaxed));
    eprintln!("scenario cases: {errors} located errors, {failed} failed runs, {ran} runs");
    assert!(errors > 0 && ran > 0, "the cases reach both outcomes");
}

/// A Gym case: task, overrides, parameters, episode limit and actions.
type GymCase = (
    usize,
    Vec<(Key, Value)>,
    Vec<(usize, f64)>,
    Option<u32>,
    Vec<[f64; 2]>,
);

fn gym_case() -> impl Strategy<Value = GymCase> {
    let number = prop_oneof![
        3 => -1.5..1.5f64,
        1 => mutate::extreme_number(),
    ];
    (
        any::<usize>(),
        prop::collection::vec((fuzz::key(), mutate::any_value()), 0..2),
        prop::collection::vec((any::<usize>(), mutate::extreme_number()), 0..2),
        prop::option::of(prop_oneof![Just(0u32), Just(1), 2..50u32, Just(u32::MAX)]),
        prop::collection::vec([number.clone(), number], 0..30),
    )
}

/// Builds the task's env with the case's options and steps it with the case's actions: every
/// failure must be an [`EnvError`].
fn check_gym((task, keys, params, max_steps, actions): &GymCase) -> Result<(), EnvError> {
    let tasks = registered_tasks();
    let info = &tasks[task % tasks.len()];
    let names = mutate::override_keys(info.default_scenario_text());
    let opts = EnvOptions {
        overrides: keys
            .iter()
            .map(|(k, v)| (k.text(&names), v.clone()))
            .collect(),
        params: params
            .iter()
            .map(|(n, v)| {
                let name = info
                    .params
                    .get(n % (info.params.len() + 1))
                    .map_or("no_such_param", |p| p.name);
                (name.to_owned(), *v)
            })
            .collect(),
        max_episode_steps: *max_steps,
        ..EnvOptions::default()
    };
    let mut env = Env::new(info.kind, opts)?;
    env.reset(Some(1))?;
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    for a in actions {
        if !env.is_running() {
            env.reset(None)?;
        }
        match env.step(*a) {
            Ok(_) => {
                env.write_obs(&mut obs);
                assert!(obs.iter().all(|x| x.is_finite()), "non-finite observation");
            }
            Err(EnvError::InvalidAction(_)) => {
                assert!(!(a[0].abs() <= 1.0 && a[1].abs() <= 1.0), "{a:?} refused")
            }
            Err(e) => return Err(e),
        }
    }
    Ok(())
}

#[test]
fn gym_envs_take_random_options_and_actions_without_panicking() {
    let mut runner = TestRunner::new(config(cases(3_000), 140));
    runner
        .run(&gym_case(), |case| {
            let _watch = watch(&case);
            match check_gym(&case) {
                Ok(()) => GYM_STEPPED.fetch_add(1, Ordering::Relaxed),
                Err(e) => {
                    let text = e.to_string();
                    assert!(!text.contains('\n') && !text.is_empty(), "{text}");
                    0
                }
            };
            Ok(())
        })
        .unwrap();
    let stepped = GYM_STEPPED.load(Ordering::Relaxed);
    eprintln!("gym cases: {stepped} envs built and stepped");
    assert!(stepped > 0, "no case built an env");
}

/// Gym cases whose env was built and stepped through all its actions.
static GYM_STEPPED: AtomicUsize = AtomicUsize::new(0);

/// Found by the fuzz campaign (seed 1000): an odometry noise of 4.7e224 m/s is valid, and the
/// observation's odometry bound, cast to f32, was infinite, so the clamped reading became -inf.
#[test]
fn regression_huge_odometry_noise_keeps_observations_finite() {
    let opts =
        EnvOptions::default().with_override("sensors.odometry.sigma_v", 4.681461529933418e224);
    let mut env = Env::new(TaskKind::PipelineDistrict, opts).unwrap();
    env.reset(Some(1)).unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    for _ in 0..3 {
        env.step([0.0, 0.0]).unwrap();
        env.write_obs(&mut obs);
        assert!(obs.iter().all(|x| x.is_finite()), "{obs:?}");
    }
}
