//! One physics step (100 Hz) of an empty-ish world: a 10 × 8 m room and one dynamic ball
//! pushed by a constant force against linear damping, bouncing off the walls; also in on-CPU
//! time (`physics_step_one_ball/cpu_time/step`, see `common/mod.rs`).
//!
//! `cargo bench -p swarmslam_sim --bench physics -- --warm-up-time 1 --measurement-time 3`

// criterion_group!/criterion_main! generate undocumented public functions.
#![allow(missing_docs)]

mod common;

use common::bench_on_cpu;
use criterion::{Criterion, criterion_group, criterion_main};
use rapier2d::prelude::*;
use std::hint::black_box;
use swarmslam_sim::config::{FieldConfig, ObstacleConfig, WorldConfig};
use swarmslam_sim::{World, build_layout};

fn physics(c: &mut Criterion) {
    let cfg = FieldConfig {
        objects: vec![ObstacleConfig::Room {
            min: [0.0, 0.0],
            max: [10.0, 8.0],
        }],
        ..FieldConfig::default()
    };
    let mut world = World::new(
        build_layout(&WorldConfig::LandmarkField(cfg)).expect("valid world"),
        100.0,
    );
    let body = RigidBodyBuilder::dynamic()
        .translation(Vector::new(5.0, 4.0))
        .linear_damping(1.0)
        .can_sleep(false);
    let (h, _) = world
        .physics
        .insert(body, ColliderBuilder::ball(0.2).restitution(0.5));
    // Forces persist until reset: a constant push of 5 N.
    world.physics.bodies[h].add_force(Vector::new(4.0, 3.0), true);
    c.bench_function("physics_step_one_ball", |b| {
        b.iter(|| {
            world.step();
            black_box(world.steps);
        })
    });
    bench_on_cpu(c, "physics_step_one_ball", "step", None, || {
        world.step();
        black_box(world.steps);
    });
}

criterion_group!(benches, physics);
criterion_main!(benches);
