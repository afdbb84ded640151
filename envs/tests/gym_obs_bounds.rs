//! Observations stay finite and inside the spec's bounds under random actions over long
//! episodes, in every task; the spec lists exactly the fields the scenario provides.

use rand::Rng;
use swarmslam_core::stream_rng;
use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};

#[test]
fn random_actions_keep_observations_within_bounds() {
    for task in TaskKind::ALL {
        let mut env = Env::new(task, EnvOptions::default()).unwrap();
        let spec = env.obs_spec().clone();
        let mut obs = vec![0.0f32; spec.flat_len()];
        let mut rng = stream_rng(task as u64, "test/random-actions");
        let mut steps = 0;
        for episode in 0..2 {
            env.reset(Some(episode)).unwrap();
            env.write_obs(&mut obs);
            assert!(
                spec.contains(&obs),
                "{task:?}: reset observation out of bounds"
            );
            // Actions held for a random number of steps: long excursions into walls and corners.
            let mut a = [0.0, 0.0];
            for k in 0..1500 {
                if k % 20 == 0 {
                    a = [rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0)];
                }
                let out = env.step(a).unwrap();
                steps += 1;
                env.write_obs(&mut obs);
                for (f, r) in spec
                    .fields()
                    .iter()
                    .map(|f| (f, spec.range(f.name).unwrap()))
                {
                    for v in &obs[r] {
                        assert!(
                            v.is_finite() && *v >= f.low && *v <= f.high,
                            "{task:?} step {k}: {} = {v} outside [{}, {}]",
                            f.name,
                            f.low,
                            f.high
                        );
                    }
                }
                assert!(out.reward.is_finite(), "{task:?} step {k}");
                let info = env.info();
                assert!(info.true_pose.is_finite());
                assert!(info.position_error.is_none_or(f64::is_finite));
                if out.terminated || out.truncated {
                    break;
                }
            }
        }
        assert!(steps > 100, "{task:?}");
    }
}

#[test]
fn fields_follow_the_scenario() {
    let names = |env: &Env| -> Vec<&'static str> {
        env.obs_spec().fields().iter().map(|f| f.name).collect()
    };
    let district = Env::new(TaskKind::PipelineDistrict, EnvOptions::default()).unwrap();
    assert_eq!(
        names(&district),
        [
            "lidar",
            "odometry",
            "methane",
            "estimate_pose",
            "estimate_cov"
        ]
    );
    let spec = district.obs_spec();
    assert_eq!(spec.field("lidar").unwrap().shape, [360]);
    assert_eq!(spec.field("estimate_cov").unwrap().shape, [3, 3]);
    assert_eq!(spec.flat_len(), 360 + 2 + 1 + 3 + 9);
    let bare = Env::new(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_estimator("none"),
    )
    .unwrap();
    assert_eq!(names(&bare), ["lidar", "odometry", "methane"]);
    let tank = Env::new(TaskKind::TransformerTank, EnvOptions::default()).unwrap();
    assert_eq!(
        names(&tank),
        [
            "lidar",
            "odometry",
            "estimate_pose",
            "estimate_cov",
            "targets"
        ]
    );
    assert_eq!(tank.obs_spec().field("targets").unwrap().shape, [4, 3]);
    let field = Env::new(TaskKind::LandmarkField, EnvOptions::default()).unwrap();
    assert_eq!(
        names(&field),
        ["odometry", "estimate_pose", "estimate_cov", "targets"]
    );
    assert_eq!(field.obs_spec().field("targets").unwrap().shape, [4, 3]);
}
