//! One full simulated control step of 0.1 s: the physical quadruped trotting the street loop of
//! the full pipeline district (10 physics steps at 100 Hz with its foot forces), then every sensor
//! firing (360-beam lidar at 10 Hz, landmark detector and methane sensor every step) and the
//! odometry. Target: ≥ 30 000 steps/s on one core (≤ 33 µs per step).
//!
//! Also the P0 step for comparison: Bailey's kinematic bicycle with landmark sensing every 8th
//! step of 0.025 s.
//!
//! `cargo bench -p swarmslam_sim --bench control_step -- --warm-up-time 2 --measurement-time 5`
//! (the median is in `target/criterion/<bench>/new/estimates.json`).
//!
//! Each simulation is also measured in on-CPU time (`<name>/cpu_time/step`, see
//! `common/mod.rs`), the one-core cost on a loaded machine. Instruction counts, independent of
//! load, come from callgrind:
//! `valgrind --tool=callgrind --toggle-collect='*Simulation*step*' <bench binary> --bench
//! --profile-time 2 control_step_quadruped` (divide the collected Ir by the number of
//! `Simulation::step` calls `callgrind_annotate --tree=caller` reports).
//!
//! Measured 2026-12-21 after the world began stepping once for all its bodies
//! (`World::step_with`), against the code before it, on the 2-core VM while other builds kept both
//! cores busy: the quadruped's step costs 243 k instructions before and after (callgrind, within
//! 0.1 %); criterion medians of four interleaved runs each, wall 32.1–70.9 µs after against
//! 41.8–72.1 µs before, on-CPU 37.5–62.8 µs against 36.9–70.9 µs. The target (≤ 33 µs) was met
//! in the best run only (32.1 µs, 31 200 steps/s); the load decides the spread, not the change.
//!
//! The quadruped driven through its feet (D28, `robot/legs.rs`) costs its robot 17.4 k
//! instructions per control step (apply_forces and after_step, inclusive; 10 physics steps) where
//! the old per-step force law cost 6.2 k: callgrind as above measured 240.0 k per step after
//! (990 steps) against 224.3 k before (825 steps; the windows cover different stretches of the
//! route, so the difference of the totals is only partly the change). Wall clock re-measured the
//! same evening on the quiet machine (load below 1, nothing else running), three runs of
//! `--warm-up-time 2 --measurement-time 5`: mean 30.2, 30.0 and 29.1 µs per step, the last run's
//! median 28.9 µs (34 600 steps/s) and 28.2 µs on-CPU: the ≥ 30 000 steps/s target holds.

// criterion_group!/criterion_main! generate undocumented public functions.
#![allow(missing_docs)]

mod common;

use common::bench_on_cpu;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;

fn district_quadruped() -> Simulation {
    let cfg: SimConfig = toml::from_str(
        r#"
        [timing]
        physics_hz = 100.0
        dt_controls = 0.1
        max_time = 100000.0
        [start]
        position = [2.5, 2.5]
        [robot]
        kind = "quadruped"
        [world]
        kind = "pipeline_district"
        [route]
        kind = "waypoints"
        points = [[2.5, 2.5], [17.5, 2.5], [17.5, 10.0], [10.0, 10.0], [10.0, 17.5],
                  [2.5, 17.5], [2.5, 2.5]]
        at_waypoint = 0.3
        loops = 10000
        [sensors.lidar]
        preset = "generic360"
        dt = 0.1
        [sensors.landmarks]
        max_range = 10.0
        sigma_r = 0.5
        sigma_b_deg = 5.0
        dt = 0.1
        [sensors.methane]
        dt = 0.1
        "#,
    )
    .expect("valid scenario");
    Simulation::new(&cfg, 1).expect("valid simulation")
}

fn bailey_bicycle() -> Simulation {
    let cfg: SimConfig = toml::from_str(
        r#"
        truth = "kinematic"
        [timing]
        dt_controls = 0.025
        max_time = 40000.0
        [robot]
        kind = "bicycle"
        [world]
        kind = "landmark_field"
        landmarks = [[0.1, 12.1], [11.0, -16.2], [27.3, 7.6], [31.1, -17.4], [46.8, -0.6],
                     [63.9, -28.1], [69.2, 5.7], [81.5, -14.3], [87.1, 9.8], [110.5, -15.2]]
        [route]
        kind = "waypoints"
        points = [[0.0, 0.0], [30.0, -5.0], [60.0, -10.0], [90.0, -5.0], [115.0, 10.0],
                  [125.0, 35.0], [120.0, 60.0], [100.0, 80.0], [70.0, 90.0], [40.0, 88.0],
                  [10.0, 80.0], [-15.0, 65.0], [-30.0, 40.0], [-30.0, 15.0], [-15.0, 3.0],
                  [0.0, 0.0]]
        loops = 10000
        [sensors.landmarks]
        dt = 0.2
        "#,
    )
    .expect("valid scenario");
    Simulation::new(&cfg, 1).expect("valid simulation")
}

fn bench_steps(c: &mut Criterion, name: &str, make: fn() -> Simulation) {
    let mut sim = make();
    // Past the start-up so that every buffer has its size.
    for _ in 0..100 {
        sim.step(None);
    }
    let mut step = move || {
        if sim.step(None).is_terminal() {
            sim = make();
        }
        black_box(sim.truth());
    };
    c.bench_function(name, |b| b.iter(&mut step));
    bench_on_cpu(c, name, "step", None, step);
}

fn control_step(c: &mut Criterion) {
    bench_steps(
        c,
        "control_step_quadruped_district_all_sensors",
        district_quadruped,
    );
    bench_steps(c, "control_step_bailey_kinematic_bicycle", bailey_bicycle);
}

criterion_group!(benches, control_step);
criterion_main!(benches);
