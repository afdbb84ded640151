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

#[test]
fn a_landmark_seed_draws_one_field_whatever_the_episode_seed() {
    let mut env = Env::new(TaskKind::ActiveSlam, EnvOptions::default()).unwrap();
    env.reset(Some(1)).unwrap();
    let scenario = env.true_landmarks();
    assert_eq!(scenario.len(), 26, "gym_active_slam.toml's field");
    let seeded = |k| ResetOptions {
        landmark_seed: Some(k),
        ..ResetOptions::default()
    };
    env.reset_with(Some(1), &seeded(7)).unwrap();
    let field = env.true_landmarks();
    env.reset_with(Some(2), &seeded(7)).unwrap();
    assert_eq!(
        env.true_landmarks(),
        field,
        "the field depends on landmark_seed only"
    );
    env.reset_with(Some(1), &seeded(8)).unwrap();
    assert_ne!(env.true_landmarks(), field);
    assert_eq!(field.len(), scenario.len());
    assert_ne!(field, scenario);
    // Inside the bounds shrunk by the 1 m margin ([[-15, -35], [100, 35]]), 1 m apart.
    for (i, p) in field.iter().enumerate() {
        assert!(
            (-14.0..=99.0).contains(&p[0]) && (-34.0..=34.0).contains(&p[1]),
            "{p:?}"
        );
        for q in &field[..i] {
            assert!((p[0] - q[0]).hypot(p[1] - q[1]) >= 1.0, "{p:?} {q:?}");
        }
    }
    // A plain reset goes back to the scenario's field.
    env.reset(Some(1)).unwrap();
    assert_eq!(env.true_landmarks(), scenario);
}

#[test]
fn given_landmarks_replace_the_field_and_bad_ones_are_rejected() {
    let mut env = Env::new(TaskKind::LandmarkField, EnvOptions::default()).unwrap();
    let given = vec![[10.0, 5.0], [30.0, -5.0], [50.0, 10.0]];
    env.reset_with(
        Some(1),
        &ResetOptions {
            landmarks: Some(given.clone()),
            ..ResetOptions::default()
        },
    )
    .unwrap();
    assert_eq!(env.true_landmarks(), given);
    for (bad, says) in [
        (
            ResetOptions {
                landmarks: Some(vec![]),
                ..ResetOptions::default()
            },
            "needs 1 to",
        ),
        (
            ResetOptions {
                landmarks: Some(vec![[1e4, 0.0]]),
                ..ResetOptions::default()
            },
            "reset option `landmarks[0]`: (10000, 0) is outside the world",
        ),
        (
            ResetOptions {
                landmarks: Some(vec![[f64::NAN, 0.0]]),
                ..ResetOptions::default()
            },
            "reset option `landmarks[0]`: (NaN, 0) is outside the world",
        ),
        (
            ResetOptions {
                landmarks: Some(given.clone()),
                landmark_seed: Some(1),
                ..ResetOptions::default()
            },
            "exclude each other",
        ),
    ] {
        let e = env.reset_with(Some(1), &bad).unwrap_err();
        assert!(matches!(e, EnvError::InvalidArgument(_)), "{bad:?}: {e}");
        assert!(e.to_string().contains(says), "{e}");
    }
    let mut district = Env::new(TaskKind::ActiveSlamDistrict, EnvOptions::default()).unwrap();
    let e = district
        .reset_with(
            Some(1),
            &ResetOptions {
                landmark_seed: Some(1),
                ..ResetOptions::default()
            },
        )
        .unwrap_err();
    assert!(e.to_string().contains("need a landmark_field world"), "{e}");
}

#[test]
fn randomize_draws_the_landmark_field_from_the_episode_seed() {
    let opts = EnvOptions {
        reset_options: ResetOptions {
            randomize: true,
            ..ResetOptions::default()
        },
        ..EnvOptions::default()
    };
    let mut a = Env::new(TaskKind::ActiveSlam, opts.clone()).unwrap();
    let mut b = Env::new(TaskKind::ActiveSlam, opts).unwrap();
    a.reset(Some(3)).unwrap();
    b.reset(Some(3)).unwrap();
    assert_eq!(a.true_landmarks(), b.true_landmarks());
    b.reset(Some(4)).unwrap();
    assert_ne!(a.true_landmarks(), b.true_landmarks());
    assert_eq!(a.true_landmarks().len(), b.true_landmarks().len());
}

#[test]
fn targets_move_the_tanks_inspection_points_and_bad_ones_are_rejected() {
    let mut env = Env::new(TaskKind::TransformerTank, EnvOptions::default()).unwrap();
    let targets = vec![[0.6, 2.0], [1.5, 2.0], [2.5, 2.0], [3.4, 2.0]];
    let opts = ResetOptions {
        targets: Some(targets.clone()),
        ..ResetOptions::default()
    };
    env.reset_with(Some(1), &opts).unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    env.write_obs(&mut obs);
    // The observation's last 12 numbers are the targets' (x, y, visited) rows.
    let rows: Vec<[f32; 3]> = obs[obs.len() - 12..]
        .chunks_exact(3)
        .map(|r| [r[0], r[1], r[2]])
        .collect();
    let expected: Vec<[f32; 3]> = targets
        .iter()
        .map(|p| [p[0] as f32, p[1] as f32, 0.0])
        .collect();
    assert_eq!(rows, expected);
    for (bad, says) in [
        (vec![[0.6, 2.0]], "needs 4 points"),
        (
            vec![[2.0, 1.25], [1.5, 2.0], [2.5, 2.0], [3.4, 2.0]],
            "reset option `targets[0]`: (2, 1.25) is inside the winding",
        ),
        (
            vec![[9.0, 2.0], [1.5, 2.0], [2.5, 2.0], [3.4, 2.0]],
            "reset option `targets[0]`: (9, 2) is outside the world",
        ),
    ] {
        let e = env
            .reset_with(
                Some(1),
                &ResetOptions {
                    targets: Some(bad),
                    ..ResetOptions::default()
                },
            )
            .unwrap_err();
        assert!(e.to_string().contains(says), "{e}");
    }
}
