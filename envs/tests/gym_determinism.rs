//! Seeding: the same seed gives bit-identical episodes; `reset(None)` continues the env's seed
//! stream (a different episode, itself reproducible); an unseeded env is deterministic too.

use rand::Rng;
use swarmslam_core::stream_rng;
use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};

/// Runs `steps` steps of seeded pseudo-random actions, returning every observation and reward.
fn rollout(env: &mut Env, action_seed: u64, steps: usize) -> (Vec<Vec<f32>>, Vec<f64>) {
    let mut rng = stream_rng(action_seed, "test/actions");
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    env.write_obs(&mut obs);
    let (mut all, mut rewards) = (vec![obs.clone()], Vec::new());
    for _ in 0..steps {
        let a = [rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0)];
        let out = env.step(a).unwrap();
        env.write_obs(&mut obs);
        all.push(obs.clone());
        rewards.push(out.reward);
        if out.terminated || out.truncated {
            break;
        }
    }
    (all, rewards)
}

#[test]
fn same_seed_gives_identical_episodes_in_every_task() {
    for task in TaskKind::ALL {
        let mut a = Env::new(task, EnvOptions::default()).unwrap();
        let mut b = Env::new(task, EnvOptions::default()).unwrap();
        a.reset(Some(42)).unwrap();
        b.reset(Some(42)).unwrap();
        let (oa, ra) = rollout(&mut a, 3, 60);
        let (ob, rb) = rollout(&mut b, 3, 60);
        assert_eq!(oa, ob, "{task:?}: observations differ");
        assert_eq!(ra, rb, "{task:?}: rewards differ");
        assert_eq!(a.info(), b.info(), "{task:?}");
        // Re-seeding the same env replays the episode.
        a.reset(Some(42)).unwrap();
        assert_eq!(rollout(&mut a, 3, 60).0, oa, "{task:?}: replay differs");
    }
}

#[test]
fn unseeded_reset_continues_the_stream_reproducibly() {
    let task = TaskKind::PipelineDistrict;
    let mut a = Env::new(task, EnvOptions::default()).unwrap();
    a.reset(Some(5)).unwrap();
    let first = rollout(&mut a, 1, 40).0;
    a.reset(None).unwrap();
    let seed2 = a.info().episode_seed;
    let second = rollout(&mut a, 1, 40).0;
    assert_ne!(seed2, 5);
    assert_ne!(
        first, second,
        "the continued stream must give a different episode"
    );

    let mut b = Env::new(task, EnvOptions::default()).unwrap();
    b.reset(Some(5)).unwrap();
    rollout(&mut b, 1, 40);
    b.reset(None).unwrap();
    assert_eq!(b.info().episode_seed, seed2);
    assert_eq!(
        rollout(&mut b, 1, 40).0,
        second,
        "same seed history, same episode"
    );

    // A never-seeded env is deterministic: its first episode uses the scenario's seed (1).
    let mut c = Env::new(task, EnvOptions::default()).unwrap();
    c.reset(None).unwrap();
    assert_eq!(c.info().episode_seed, 1);
    let unseeded = rollout(&mut c, 1, 40).0;
    let mut d = Env::new(task, EnvOptions::default()).unwrap();
    d.reset(Some(1)).unwrap();
    assert_eq!(rollout(&mut d, 1, 40).0, unseeded);
}

/// The leak search's methane readings of the robot standing still at its start (2 m off the
/// plume's axis, 7 m downwind) for 300 steps, in an env whose plume is `model`.
fn standing_methane(model: &str, seeds: &[u64]) -> Vec<Vec<f32>> {
    let opts = EnvOptions::default().with_override("world.leak.plume.model", model);
    let mut env = Env::new(TaskKind::PipelineDistrict, opts).unwrap();
    let at = env.obs_spec().range("methane").unwrap().start;
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    seeds
        .iter()
        .map(|&seed| {
            env.reset(Some(seed)).unwrap();
            (0..300)
                .map(|_| {
                    env.step([0.0, 0.0]).unwrap();
                    env.write_obs(&mut obs);
                    obs[at]
                })
                .collect()
        })
        .collect()
}

#[test]
fn a_meandering_plume_restarts_with_each_episode_seed() {
    // Reset with the same seed replays the plume; another seed gives another meander.
    let m = standing_methane("meandering", &[42, 43, 42]);
    assert_eq!(m[0], m[2], "same seed, same plume");
    let differ = m[0].iter().zip(&m[1]).filter(|(a, b)| a != b).count();
    assert!(
        differ > 200,
        "another seed: {differ} of 300 readings differ"
    );
    // Standing still, the steady plume's readings vary by the sensor noise only (σ = 0.5 mg/m³);
    // the meandering plume's by much more.
    let spread = |v: &[f32]| {
        let mean = v.iter().sum::<f32>() / v.len() as f32;
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f32>() / v.len() as f32).sqrt()
    };
    let steady = standing_methane("steady", &[42]);
    eprintln!(
        "standing still 300 steps: methane sd steady {:.2}, meandering {:.2} mg/m³",
        spread(&steady[0]),
        spread(&m[0])
    );
    assert!(
        spread(&steady[0]) < 1.0,
        "steady: sd {}",
        spread(&steady[0])
    );
    assert!(spread(&m[0]) > 5.0, "meandering: sd {}", spread(&m[0]));
}
