//! The active-SLAM tasks: the observation's shapes and masks, FastSLAM's map growing as the
//! agent drives, the native vector env matching single envs, and the errors for scenarios the
//! task cannot run on.

use swarmslam_envs::gym::{Env, EnvError, EnvOptions, TaskKind, VecEnv};

/// The slice of field `name` in `obs`.
fn field<'a>(env: &Env, obs: &'a [f32], name: &str) -> &'a [f32] {
    &obs[env
        .obs_spec()
        .range(name)
        .unwrap_or_else(|| panic!("no field {name}"))]
}

/// Checks the masks and padding of one observation; returns `(observations, map rows, map size)`.
fn check_masks(env: &Env, obs: &[f32], m: usize, k: usize) -> (usize, usize, usize) {
    let range = field(env, obs, "landmark_range");
    let bearing = field(env, obs, "landmark_bearing");
    let mask = field(env, obs, "landmark_mask");
    assert_eq!((range.len(), bearing.len(), mask.len()), (m, m, m));
    let n = mask.iter().filter(|&&v| v == 1.0).count();
    assert!(mask[..n].iter().all(|&v| v == 1.0) && mask[n..].iter().all(|&v| v == 0.0));
    assert!(
        range[n..].iter().chain(&bearing[n..]).all(|&v| v == 0.0),
        "padding is 0"
    );
    assert!(range[..n].iter().all(|&r| r > 0.0 && r <= 15.0));
    assert!(range[..n].windows(2).all(|w| w[0] <= w[1]), "nearest first");
    let size = field(env, obs, "map_size")[0] as usize;
    let pos = field(env, obs, "map_landmarks");
    let cov = field(env, obs, "map_landmark_cov");
    let map_mask = field(env, obs, "map_mask");
    assert_eq!((pos.len(), cov.len(), map_mask.len()), (2 * k, 3 * k, k));
    let rows = map_mask.iter().filter(|&&v| v == 1.0).count();
    assert_eq!(rows, size.min(k), "one row per mapped landmark, up to K");
    assert!(map_mask[rows..].iter().all(|&v| v == 0.0));
    assert!(
        pos[2 * rows..]
            .iter()
            .chain(&cov[3 * rows..])
            .all(|&v| v == 0.0)
    );
    let dist: Vec<f32> = pos.chunks(2).take(rows).map(|p| p[0].hypot(p[1])).collect();
    assert!(
        dist.windows(2).all(|w| w[0] <= w[1] + 1e-4),
        "nearest first: {dist:?}"
    );
    for c in cov.chunks(3).take(rows) {
        assert!(
            c[0] > 0.0 && c[2] > 0.0 && c[0] * c[2] >= c[1] * c[1] * 0.999,
            "{c:?}"
        );
    }
    (n, rows, size)
}

#[test]
fn observation_fields_have_the_documented_shapes_and_masks() {
    let opts = EnvOptions::default()
        .with_param("max_observations", 3.0)
        .with_param("nearest_landmarks", 3.0);
    let mut env = Env::new(TaskKind::ActiveSlam, opts).unwrap();
    let names: Vec<_> = env.obs_spec().fields().iter().map(|f| f.name).collect();
    assert_eq!(
        names,
        [
            "odometry",
            "estimate_pose",
            "estimate_cov",
            "landmark_range",
            "landmark_bearing",
            "landmark_mask",
            "map_size",
            "map_landmarks",
            "map_landmark_cov",
            "map_mask",
        ]
    );
    assert_eq!(env.obs_spec().field("map_landmarks").unwrap().shape, [3, 2]);
    assert_eq!(
        env.obs_spec().field("map_landmark_cov").unwrap().shape,
        [3, 3]
    );
    assert_eq!(env.obs_spec().flat_len(), 2 + 3 + 9 + 3 * 3 + 1 + 6 * 3);
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    env.reset(Some(3)).unwrap();
    env.write_obs(&mut obs);
    assert_eq!(
        check_masks(&env, &obs, 3, 3),
        (0, 0, 0),
        "nothing seen or mapped at reset"
    );
    let (mut seen, mut full) = (0, false);
    for _ in 0..150 {
        env.step([1.0, 0.1]).unwrap();
        env.write_obs(&mut obs);
        assert!(env.obs_spec().contains(&obs));
        let (n, rows, size) = check_masks(&env, &obs, 3, 3);
        seen = seen.max(n);
        full |= rows == 3 && size > 3;
    }
    assert_eq!(seen, 3, "more landmarks in range than M rows: all M used");
    assert!(full, "the map outgrew K");
}

#[test]
fn driving_through_the_field_maps_landmarks_and_pays_for_them() {
    let mut env = Env::new(TaskKind::ActiveSlam, EnvOptions::default()).unwrap();
    env.reset(Some(1)).unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    let mut ret = 0.0;
    for _ in 0..300 {
        let out = env.step([1.0, 0.0]).unwrap();
        assert!(out.reward.is_finite());
        ret += out.reward;
    }
    env.write_obs(&mut obs);
    let (_, _, size) = check_masks(&env, &obs, 16, 8);
    // 90 m along y = 0 with a 15 m detector: most of the field's central band.
    assert!(size >= 10, "mapped {size}");
    assert!(ret > 5.0, "return {ret}");
    assert!((env.info().episode_return - ret).abs() < 1e-9);
}

#[test]
fn the_vector_env_matches_single_envs_and_every_estimator_runs() {
    let mut venv = VecEnv::new(TaskKind::ActiveSlam, EnvOptions::default(), 3).unwrap();
    venv.reset(Some(10)).unwrap();
    let len = venv.obs_spec().flat_len();
    let mut batch = vec![0.0f32; 3 * len];
    let (mut rew, mut term, mut trunc) = (vec![0.0; 3], vec![false; 3], vec![false; 3]);
    let actions: Vec<[f64; 2]> = vec![[1.0, 0.3], [0.5, -0.5], [0.8, 0.0]];
    let mut singles: Vec<Env> = (0..3)
        .map(|i| {
            let mut e = Env::new(TaskKind::ActiveSlam, EnvOptions::default()).unwrap();
            e.reset(Some(10 + i)).unwrap();
            e
        })
        .collect();
    let mut one = vec![0.0f32; len];
    for _ in 0..40 {
        venv.step(&actions, &mut batch, &mut rew, &mut term, &mut trunc)
            .unwrap();
        for (i, e) in singles.iter_mut().enumerate() {
            let out = e.step(actions[i]).unwrap();
            e.write_obs(&mut one);
            assert_eq!(out.reward, rew[i]);
            assert_eq!(&batch[i * len..(i + 1) * len], &one[..], "sub-env {i}");
        }
    }
    for id in ["ekf_slam", "dead_reckoning"] {
        let mut env = Env::new(
            TaskKind::ActiveSlam,
            EnvOptions::default().with_estimator(id),
        )
        .unwrap();
        env.reset(Some(2)).unwrap();
        let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
        for _ in 0..60 {
            assert!(env.step([1.0, 0.2]).unwrap().reward.is_finite());
        }
        env.write_obs(&mut obs);
        let (_, _, size) = check_masks(&env, &obs, 16, 8);
        assert_eq!(size > 0, id == "ekf_slam", "{id}: map of {size}");
    }
}

#[test]
fn scenarios_without_a_belief_or_a_landmark_sensor_are_refused() {
    let e = Env::new(
        TaskKind::ActiveSlam,
        EnvOptions::default().with_estimator("none"),
    );
    assert!(
        matches!(&e, Err(EnvError::InvalidArgument(m)) if m.contains("estimator")),
        "{:?}",
        e.err()
    );
    let district = EnvOptions {
        scenario_path: Some(
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../scenarios/gym_pipeline_district.toml"
            )
            .into(),
        ),
        ..EnvOptions::default()
    };
    let e = Env::new(TaskKind::ActiveSlam, district);
    assert!(
        matches!(&e, Err(EnvError::InvalidArgument(m)) if m.contains("sensors.landmarks")),
        "{:?}",
        e.err()
    );
}

#[test]
fn the_district_variant_maps_with_a_lidar() {
    let mut env = Env::new(TaskKind::ActiveSlamDistrict, EnvOptions::default()).unwrap();
    assert_eq!(env.obs_spec().fields()[0].name, "lidar");
    env.reset(Some(4)).unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    for _ in 0..50 {
        assert!(env.step([0.6, 0.0]).unwrap().reward.is_finite());
    }
    env.write_obs(&mut obs);
    assert!(env.obs_spec().contains(&obs));
    let size = field(&env, &obs, "map_size")[0];
    assert!(size >= 1.0, "mapped {size}");
}
