//! `Env::reset_with`: reset options change one episode, are checked like scenario values, and
//! `randomize` draws from the episode seed.

use swarmslam_envs::gym::{Env, EnvError, EnvOptions, ResetOptions, TaskKind};

fn start_of(env: &Env) -> [f64; 3] {
    let p = env.info().true_pose;
    [p.x, p.y, p.theta]
}

#[test]
fn a_start_option_moves_the_start_and_bad_ones_are_rejected() {
    let mut env = Env::new(TaskKind::PipelineDistrict, EnvOptions::default()).unwrap();
    env.reset(Some(1)).unwrap();
    let default = start_of(&env);
    let moved = ResetOptions {
        start: Some([12.0, 10.0, 90.0]),
        ..ResetOptions::default()
    };
    env.reset_with(Some(1), &moved).unwrap();
    assert_ne!(start_of(&env), default);
    // The physical base starts on the asked heading; the tolerance would also admit the
    // kinematic truth's gait wobble.
    assert!((start_of(&env)[2] - 90f64.to_radians()).abs() < 0.05);
    for bad in [
        ResetOptions {
            start: Some([500.0, 10.0, 0.0]),
            ..ResetOptions::default()
        },
        ResetOptions {
            wind: Some([-1.0, 0.0]),
            ..ResetOptions::default()
        },
        ResetOptions {
            targets: Some(vec![[1.0, 1.0]]),
            ..ResetOptions::default()
        },
        ResetOptions {
            leak_source: Some([1e4, 0.0]),
            ..ResetOptions::default()
        },
    ] {
        let e = env.reset_with(Some(1), &bad).unwrap_err();
        assert!(matches!(e, EnvError::InvalidArgument(_)), "{bad:?}: {e}");
        assert!(e.to_string().contains("reset option"), "{e}");
        assert!(!env.is_running());
    }
}

#[test]
fn randomize_is_a_function_of_the_episode_seed() {
    let opts = EnvOptions {
        reset_options: ResetOptions {
            randomize: true,
            ..ResetOptions::default()
        },
        ..EnvOptions::default()
    };
    let mut a = Env::new(TaskKind::TransformerTank, opts.clone()).unwrap();
    let mut b = Env::new(TaskKind::TransformerTank, opts).unwrap();
    a.reset(Some(3)).unwrap();
    b.reset(Some(3)).unwrap();
    assert_eq!(start_of(&a), start_of(&b));
    b.reset(Some(4)).unwrap();
    assert_ne!(start_of(&a), start_of(&b));
}
