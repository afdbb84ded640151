//! The vector env's `SAME_STEP` and `DISABLED` autoreset modes, masked resets with arbitrary
//! seeds, and the single env's snapshot/restore.

use swarmslam_envs::gym::{AutoresetMode, Env, EnvError, EnvOptions, TaskKind, VecEnv};

const N: usize = 2;
const LIMIT: u32 = 6;

fn opts() -> EnvOptions {
    EnvOptions {
        max_episode_steps: Some(LIMIT),
        ..EnvOptions::default()
    }
}

fn buffers(venv: &VecEnv) -> (Vec<f32>, Vec<f64>, Vec<bool>, Vec<bool>) {
    let flat = venv.obs_spec().flat_len();
    (
        vec![0.0; N * flat],
        vec![0.0; N],
        vec![false; N],
        vec![false; N],
    )
}

#[test]
fn same_step_resets_in_the_ending_step_and_keeps_the_final_observation() {
    let task = TaskKind::TransformerTank;
    let mut venv = VecEnv::with_autoreset(task, opts(), N, AutoresetMode::SameStep).unwrap();
    assert_eq!(venv.autoreset_mode(), AutoresetMode::SameStep);
    let flat = venv.obs_spec().flat_len();
    let (mut obs, mut rew, mut term, mut trunc) = buffers(&venv);
    let seeds = [Some(31), Some(4)];
    venv.reset_each(&seeds, None, None).unwrap();
    let mut singles: Vec<Env> = seeds
        .iter()
        .map(|s| {
            let mut e = Env::new(task, opts()).unwrap();
            e.reset(*s).unwrap();
            e
        })
        .collect();
    let actions = [[0.4, 0.2], [0.8, -0.5]];
    let mut want = vec![0.0f32; flat];
    for step in 1..=LIMIT {
        venv.step(&actions, &mut obs, &mut rew, &mut term, &mut trunc)
            .unwrap();
        let ended = venv.ended();
        let mut finals = vec![0.0f32; N * flat];
        venv.write_final_obs(&mut finals).unwrap();
        let final_infos = venv.final_infos();
        for (i, env) in singles.iter_mut().enumerate() {
            let out = env.step(actions[i]).unwrap();
            assert_eq!(
                (rew[i], term[i], trunc[i]),
                (out.reward, out.terminated, out.truncated)
            );
            env.write_obs(&mut want);
            let done = out.terminated || out.truncated;
            assert_eq!(ended[i], done, "step {step}");
            if done {
                assert_eq!(&finals[i * flat..(i + 1) * flat], &want[..]);
                assert_eq!(final_infos[i], Some(env.info()));
                env.reset(None).unwrap();
                env.write_obs(&mut want);
            } else {
                assert_eq!(final_infos[i], None);
            }
            assert_eq!(&obs[i * flat..(i + 1) * flat], &want[..], "step {step}");
        }
    }
    assert!(
        trunc.iter().all(|&t| t),
        "the limit truncates both episodes"
    );
}

#[test]
fn disabled_mode_waits_for_a_masked_reset_with_any_seeds() {
    let task = TaskKind::LandmarkField;
    let mut venv = VecEnv::with_autoreset(task, opts(), N, AutoresetMode::Disabled).unwrap();
    let (mut obs, mut rew, mut term, mut trunc) = buffers(&venv);
    venv.reset_each(&[Some(900), Some(2)], None, None).unwrap();
    let infos = venv.infos();
    assert_eq!((infos[0].episode_seed, infos[1].episode_seed), (900, 2));
    let act = [[0.3, 0.0]; N];
    for _ in 0..LIMIT {
        venv.step(&act, &mut obs, &mut rew, &mut term, &mut trunc)
            .unwrap();
    }
    assert!(trunc.iter().all(|&t| t));
    assert!(matches!(
        venv.step(&act, &mut obs, &mut rew, &mut term, &mut trunc),
        Err(EnvError::NotReset)
    ));
    venv.reset_each(&[None, Some(77)], Some(&[false, true]), None)
        .unwrap();
    let infos = venv.infos();
    assert_eq!(infos[0].steps, LIMIT, "sub-env 0 was left out");
    assert_eq!((infos[1].steps, infos[1].episode_seed), (0, 77));
    for bad in [&[false, false][..], &[true][..]] {
        assert!(matches!(
            venv.reset_each(&[None, None], Some(bad), None),
            Err(EnvError::InvalidArgument(_))
        ));
    }
    assert!(matches!(
        venv.reset_each(&[None], None, None),
        Err(EnvError::InvalidArgument(_))
    ));
    venv.close();
    venv.close();
    venv.reset_each(&[None, None], None, None).unwrap();
    venv.step(&act, &mut obs, &mut rew, &mut term, &mut trunc)
        .unwrap();
}

#[test]
fn autoreset_names_round_trip_and_bad_ones_are_rejected() {
    for m in [
        AutoresetMode::NextStep,
        AutoresetMode::SameStep,
        AutoresetMode::Disabled,
    ] {
        assert_eq!(AutoresetMode::from_name(m.name()).unwrap(), m);
    }
    assert!(matches!(
        AutoresetMode::from_name("EVERY_STEP"),
        Err(EnvError::InvalidArgument(_))
    ));
}

#[test]
fn a_restored_snapshot_continues_bit_for_bit() {
    for task in [TaskKind::PipelineDistrict, TaskKind::LandmarkField] {
        let mut a = Env::new(task, opts()).unwrap();
        a.reset(Some(5)).unwrap();
        a.reset(None).unwrap();
        for k in 0..3 {
            a.step([0.5, 0.1 * f64::from(k)]).unwrap();
        }
        let snap = a.snapshot();
        let mut b = Env::new(task, opts()).unwrap();
        b.restore(&snap).unwrap();
        assert_eq!(b.info(), a.info());
        let flat = a.obs_spec().flat_len();
        let (mut oa, mut ob) = (vec![0.0f32; flat], vec![0.0f32; flat]);
        for _ in 0..2 {
            assert_eq!(a.step([1.0, -1.0]).unwrap(), b.step([1.0, -1.0]).unwrap());
            a.write_obs(&mut oa);
            b.write_obs(&mut ob);
            assert_eq!(oa, ob);
        }
        a.reset(None).unwrap();
        b.reset(None).unwrap();
        assert_eq!(a.info().episode_seed, b.info().episode_seed);
        // A snapshot whose episode is longer than this env allows is rejected.
        let mut long = snap.clone();
        if let Some((_, actions)) = &mut long.episode {
            actions.resize(LIMIT as usize + 2, [0.0, 0.0]);
        }
        assert!(matches!(
            Env::new(task, opts()).unwrap().restore(&long),
            Err(EnvError::InvalidArgument(_))
        ));
    }
}
