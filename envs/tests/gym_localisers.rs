//! The P3 localisers in a Gym episode: `mcl` and `dpso_tracker` need the reference-scan database
//! of the trial's training round, which the episode gets from the same trial assembly as
//! `swarmslam run` ([`swarmslam_envs::TrialSetup`]). Each steps an episode of
//! `district_kidnap.toml` (cut to 35 s, past its kidnap at 30 s) to its end.

use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};

const KIDNAP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../scenarios/district_kidnap.toml"
);

fn run_episode(estimator: &str) {
    let mut env = Env::new(
        TaskKind::Scenario,
        EnvOptions::default()
            .with_scenario(KIDNAP)
            .with_override("timing.max_time", 35.0)
            .with_estimator(estimator),
    )
    .unwrap_or_else(|e| panic!("{estimator}: {e}"));
    env.reset(Some(3)).unwrap();
    let mut steps = 0u32;
    loop {
        let out = env.step([0.5, 0.0]).unwrap();
        steps += 1;
        let info = env.info();
        let estimate = info
            .estimate
            .expect("the localiser reports a pose every step");
        assert!(
            estimate.x.is_finite() && estimate.y.is_finite() && estimate.theta.is_finite(),
            "{estimator}: estimate {estimate:?} at step {steps}"
        );
        if out.terminated || out.truncated {
            assert!(
                out.truncated,
                "{estimator}: the scenario task ends by its time limit"
            );
            break;
        }
        assert!(steps < 1000, "{estimator}: the episode did not end");
    }
    // 35 s at dt_controls = 0.1 s.
    assert_eq!(steps, 350, "{estimator}");
    let info = env.info();
    assert_eq!(info.steps, 350);
    assert!(info.position_error.is_some_and(f64::is_finite));
}

#[test]
fn an_mcl_episode_steps_to_its_end() {
    run_episode("mcl");
}

#[test]
fn a_dpso_tracker_episode_steps_to_its_end() {
    run_episode("dpso_tracker");
}
