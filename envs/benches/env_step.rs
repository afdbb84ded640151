//! Speed of the Gym core (target: a single env's `step` + `write_obs` with a 360-beam lidar well
//! under 50 µs, i.e. ≥ 20 000 steps/s from Python on one core).
//!
//! Benches, each on the default scenario of its task with the time limits lifted so that no reset
//! falls inside the measurement:
//! - `sim_step/<task>`: `Simulation::step` alone (the floor the env adds to);
//! - `env_step/<task>`: `Env::step` + `Env::write_obs` (what one Python `step` costs in Rust);
//! - `write_obs/pipeline_district`, `render_rgb_400/<task>`, `reset/<task>`;
//! - `vec_env_step/pipeline_district_x16`: one batch step of 16 sub-envs (caller + workers).
//!
//! Actions are seeded random, held for 20 steps (excursions that meet walls, as agents do).
//! Run: `cargo bench -p swarmslam_envs --bench env_step`.

use criterion::{Criterion, criterion_main};
use rand::Rng;
use std::hint::black_box;
use swarmslam_core::{Control, stream_rng};
use swarmslam_envs::gym::{Env, EnvOptions, TaskKind, VecEnv};
use swarmslam_envs::scenario::Scenario;
use swarmslam_sim::Simulation;

/// Long episodes: no time limit, and a goal that cannot be met (so no reset inside a
/// measurement; one would still be handled).
fn opts(task: TaskKind) -> EnvOptions {
    let o = EnvOptions {
        max_episode_steps: Some(u32::MAX),
        ..EnvOptions::default()
    }
    .with_override("timing.max_time", 5.0e4);
    match task {
        TaskKind::PipelineDistrict => o.with_param("dwell_steps", 1e6),
        TaskKind::TransformerTank => o.with_param("visit_radius", 0.001),
        TaskKind::LandmarkField => o.with_param("reach_radius", 0.01),
        TaskKind::Scenario => o,
        TaskKind::ActiveSlam | TaskKind::ActiveSlamDistrict => {
            o.with_param("success_map_size", 1e6)
        }
    }
}

/// 4096 actions, each held for 20 steps.
fn actions() -> Vec<[f64; 2]> {
    let mut rng = stream_rng(11, "bench/actions");
    let mut out = Vec::with_capacity(4096);
    while out.len() < 4096 {
        let a = [rng.random_range(-0.2..=1.0), rng.random_range(-1.0..=1.0)];
        out.extend(std::iter::repeat_n(a, 20));
    }
    out.truncate(4096);
    out
}

fn env_step(c: &mut Criterion) {
    let acts = actions();
    let tasks = [
        ("pipeline_district", TaskKind::PipelineDistrict),
        ("transformer_tank", TaskKind::TransformerTank),
        ("landmark_field", TaskKind::LandmarkField),
        ("active_slam", TaskKind::ActiveSlam),
    ];
    for (name, task) in tasks {
        let info = task.info();
        let text = info
            .default_scenario_text()
            .replace("max_time = 600.0", "max_time = 5.0e4");
        let scenario = Scenario::from_str(&text, info.default_scenario).unwrap();
        let cfg = scenario.sim_config();
        let mut sim = Simulation::new(&cfg, 0).unwrap();
        let (v, w) = sim.command_limits();
        let mut k = 0;
        c.bench_function(&format!("sim_step/{name}"), |b| {
            b.iter(|| {
                let a = acts[k % acts.len()];
                k += 1;
                if sim.is_done() {
                    // Only the kinematic field is fast enough to reach its time limit here.
                    sim = Simulation::new(&cfg, k as u64).unwrap();
                }
                black_box(sim.step(Some(Control::new(a[0] * v, a[1] * w))))
            })
        });

        let mut env = Env::new(task, opts(task)).unwrap();
        env.reset(Some(0)).unwrap();
        let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
        let mut k = 0;
        c.bench_function(&format!("env_step/{name}"), |b| {
            b.iter(|| {
                let out = env.step(acts[k % acts.len()]).unwrap();
                k += 1;
                env.write_obs(&mut obs);
                if out.terminated || out.truncated {
                    env.reset(None).unwrap();
                }
                black_box((out, obs[0]))
            })
        });

        let mut img = Vec::new();
        c.bench_function(&format!("render_rgb_400/{name}"), |b| {
            b.iter(|| black_box(env.render_rgb(&mut img)))
        });

        let mut seed = 0;
        c.bench_function(&format!("reset/{name}"), |b| {
            b.iter(|| {
                seed += 1;
                env.reset(Some(seed)).unwrap();
            })
        });
    }

    let mut env = Env::new(TaskKind::PipelineDistrict, opts(TaskKind::PipelineDistrict)).unwrap();
    env.reset(Some(0)).unwrap();
    env.step([1.0, 0.0]).unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    c.bench_function("write_obs/pipeline_district", |b| {
        b.iter(|| {
            env.write_obs(&mut obs);
            black_box(obs[0])
        })
    });

    const N: usize = 16;
    let mut venv = VecEnv::new(
        TaskKind::PipelineDistrict,
        opts(TaskKind::PipelineDistrict),
        N,
    )
    .unwrap();
    venv.reset(Some(0)).unwrap();
    let flat = venv.obs_spec().flat_len();
    let mut batch = vec![0.0f32; N * flat];
    let (mut rew, mut term, mut trunc) = (vec![0.0; N], vec![false; N], vec![false; N]);
    let mut k = 0;
    c.bench_function("vec_env_step/pipeline_district_x16", |b| {
        b.iter(|| {
            let batch_actions: Vec<[f64; 2]> =
                (0..N).map(|i| acts[(k + 97 * i) % acts.len()]).collect();
            k += 1;
            venv.step(&batch_actions, &mut batch, &mut rew, &mut term, &mut trunc)
                .unwrap();
            black_box(batch[0])
        })
    });
}

/// `criterion_group!` defines an undocumented `pub fn`; keep it in a private module.
mod group {
    criterion::criterion_group!(benches, super::env_step);
}
criterion_main!(group::benches);
