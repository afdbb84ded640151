//! The vector env: sub-env i seeded s + i matches a single env seeded s + i step for step,
//! including Gymnasium's NEXT_STEP autoreset; bad batches are rejected before anything steps.

use rand::Rng;
use swarmslam_core::stream_rng;
use swarmslam_envs::gym::{Env, EnvError, EnvOptions, MAX_ENVS, TaskKind, VecEnv};

const N: usize = 3;

fn opts() -> EnvOptions {
    // Short episodes so that truncation and autoreset happen inside the test.
    EnvOptions {
        max_episode_steps: Some(25),
        ..EnvOptions::default()
    }
}

/// One step of a single env under NEXT_STEP semantics: `(obs, reward, terminated, truncated)`.
fn single_step(env: &mut Env, ended: &mut bool, a: [f64; 2], obs: &mut [f32]) -> (f64, bool, bool) {
    if *ended {
        env.reset(None).unwrap();
        *ended = false;
        env.write_obs(obs);
        return (0.0, false, false);
    }
    let out = env.step(a).unwrap();
    *ended = out.terminated || out.truncated;
    env.write_obs(obs);
    (out.reward, out.terminated, out.truncated)
}

#[test]
fn sub_envs_match_singles_through_autoresets() {
    for task in [TaskKind::PipelineDistrict, TaskKind::TransformerTank] {
        let mut venv = VecEnv::new(task, opts(), N).unwrap();
        let flat = venv.obs_spec().flat_len();
        let mut singles: Vec<Env> = (0..N).map(|_| Env::new(task, opts()).unwrap()).collect();
        venv.reset(Some(100)).unwrap();
        for (i, e) in singles.iter_mut().enumerate() {
            e.reset(Some(100 + i as u64)).unwrap();
        }
        let mut batch = vec![0.0f32; N * flat];
        venv.write_obs(&mut batch).unwrap();
        let mut one = vec![0.0f32; flat];
        for (i, e) in singles.iter().enumerate() {
            e.write_obs(&mut one);
            assert_eq!(
                &batch[i * flat..(i + 1) * flat],
                &one[..],
                "reset obs of sub-env {i}"
            );
        }
        let mut rng = stream_rng(9, "test/actions");
        let (mut rew, mut term, mut trunc) = (vec![0.0; N], vec![false; N], vec![false; N]);
        let mut ended = [false; N];
        let mut autoresets = 0;
        for step in 0..60 {
            let actions: Vec<[f64; 2]> = (0..N)
                .map(|_| [rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0)])
                .collect();
            let was_ended = ended;
            venv.step(&actions, &mut batch, &mut rew, &mut term, &mut trunc)
                .unwrap();
            for i in 0..N {
                let (r, te, tr) = single_step(&mut singles[i], &mut ended[i], actions[i], &mut one);
                assert_eq!(
                    &batch[i * flat..(i + 1) * flat],
                    &one[..],
                    "{task:?} step {step} env {i}"
                );
                assert_eq!(
                    (rew[i], term[i], trunc[i]),
                    (r, te, tr),
                    "{task:?} step {step} env {i}"
                );
                if was_ended[i] {
                    autoresets += 1;
                    assert_eq!((rew[i], term[i], trunc[i]), (0.0, false, false));
                }
            }
            for (i, info) in venv.infos().iter().enumerate() {
                assert_eq!(*info, singles[i].info(), "{task:?} step {step} env {i}");
            }
        }
        assert!(
            autoresets >= N,
            "{task:?}: expected autoresets, got {autoresets}"
        );
        assert_ne!(
            batch[..flat],
            batch[flat..2 * flat],
            "sub-envs must not be clones"
        );
    }
}

#[test]
fn bad_batches_are_rejected_before_stepping() {
    let mut venv = VecEnv::new(TaskKind::TransformerTank, opts(), N).unwrap();
    let flat = venv.obs_spec().flat_len();
    let (mut obs, mut rew, mut term, mut trunc) = (
        vec![0.0f32; N * flat],
        vec![0.0; N],
        vec![false; N],
        vec![false; N],
    );
    let ok = vec![[0.1, 0.1]; N];
    assert!(matches!(
        venv.step(&ok, &mut obs, &mut rew, &mut term, &mut trunc),
        Err(EnvError::NotReset)
    ));
    venv.reset(Some(0)).unwrap();
    let mut bad = ok.clone();
    bad[2] = [f64::NAN, 0.0];
    match venv.step(&bad, &mut obs, &mut rew, &mut term, &mut trunc) {
        Err(EnvError::InvalidAction(m)) => assert!(m.contains("sub-env 2"), "{m}"),
        other => panic!("{other:?}"),
    }
    assert!(
        venv.infos().iter().all(|i| i.steps == 0),
        "nothing may step"
    );
    let e = venv
        .step(&ok[..2], &mut obs, &mut rew, &mut term, &mut trunc)
        .unwrap_err();
    assert!(e.to_string().contains("actions"), "{e}");
    let e = venv
        .step(&ok, &mut obs[1..], &mut rew, &mut term, &mut trunc)
        .unwrap_err();
    assert!(e.to_string().contains("obs"), "{e}");
    assert!(venv.write_obs(&mut obs[..flat]).is_err());
    assert!(matches!(
        VecEnv::new(TaskKind::TransformerTank, opts(), 0),
        Err(EnvError::InvalidArgument(_))
    ));
    // Refused before a single sub-env is built (the batch's claim word packs u32 indices).
    match VecEnv::new(TaskKind::TransformerTank, opts(), MAX_ENVS + 1) {
        Err(EnvError::InvalidArgument(m)) => assert!(m.contains("at most"), "{m}"),
        other => panic!("{:?}", other.err()),
    }
    venv.step(&ok, &mut obs, &mut rew, &mut term, &mut trunc)
        .unwrap();
    assert!(venv.infos().iter().all(|i| i.steps == 1));
}

/// The batch a vector env of `workers + 1` threads produces over 80 steps (autoresets included).
fn batch_trace(threads: usize) -> Vec<(Vec<f32>, Vec<f64>)> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let n = 5;
    let mut venv = pool
        .install(|| VecEnv::new(TaskKind::PipelineDistrict, opts(), n))
        .unwrap();
    let flat = venv.obs_spec().flat_len();
    let mut batch = vec![0.0f32; n * flat];
    let (mut rew, mut term, mut trunc) = (vec![0.0; n], vec![false; n], vec![false; n]);
    venv.reset(Some(7)).unwrap();
    let mut rng = stream_rng(3, "test/threads");
    (0..80)
        .map(|_| {
            let actions: Vec<[f64; 2]> = (0..n)
                .map(|_| [rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0)])
                .collect();
            venv.step(&actions, &mut batch, &mut rew, &mut term, &mut trunc)
                .unwrap();
            (batch.clone(), rew.clone())
        })
        .collect()
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let one = batch_trace(1);
    assert_eq!(one, batch_trace(2), "1 vs 2 threads");
    assert_eq!(
        one,
        batch_trace(4),
        "1 vs 4 threads (more workers than cores)"
    );
}
