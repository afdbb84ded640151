//! One lidar scan by the angular sweep and by Rapier's ray casts, in the full pipeline district
//! (10 m range), the transformer tank (3 m range) and the cloudy building loop (30 m, movers).
//! Throughput is in rays (beams) per second; each is also measured in on-CPU time
//! (`<world>/cpu_time/<method>`, see `common/mod.rs`).
//!
//! `cargo bench -p swarmslam_sim --bench lidar -- --warm-up-time 1 --measurement-time 3`

// criterion_group!/criterion_main! generate undocumented public functions.
#![allow(missing_docs)]

mod common;

use common::bench_on_cpu;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::Rng;
use std::hint::black_box;
use swarmslam_core::{Point2, Pose2, stream_rng};
use swarmslam_sim::config::*;
use swarmslam_sim::{Lidar, LidarSpec, World, build_layout};

/// 64 free poses, fixed by the seed.
fn poses(world: &World) -> Vec<Pose2> {
    let mut rng = stream_rng(42, "bench poses");
    let (lo, hi) = world.layout.bounds;
    let mut out = Vec::new();
    while out.len() < 64 {
        let p = Point2::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
        if world.is_free(p, 0.1) {
            out.push(Pose2::new(p.x, p.y, rng.random_range(-3.1..3.1)));
        }
    }
    out
}

fn bench_world(c: &mut Criterion, name: &str, cfg: WorldConfig, range_max: f64) {
    let mut world = World::new(build_layout(&cfg).expect("valid world"), 100.0);
    for _ in 0..10 {
        world.step();
    }
    let lidar_cfg = LidarConfig {
        range_max: Some(range_max),
        ..LidarConfig::default()
    };
    let mut lidar = Lidar::new(LidarSpec::from_config(&lidar_cfg, 0.1), &world);
    let poses = poses(&world);
    let mut out = vec![0.0; lidar.beams()];
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(lidar.beams() as u64));
    let mut k = 0;
    group.bench_function("sweep", |b| {
        b.iter(|| {
            k = (k + 1) % poses.len();
            lidar.cast_sweep(&world, &poses[k], None, &mut out);
            black_box(&out);
        })
    });
    group.bench_function("reference", |b| {
        b.iter(|| {
            k = (k + 1) % poses.len();
            lidar.cast_reference(&world, &poses[k], None, &mut out);
            black_box(&out);
        })
    });
    group.finish();
    let beams = Some(lidar.beams() as u64);
    bench_on_cpu(c, name, "sweep", beams, || {
        k = (k + 1) % poses.len();
        lidar.cast_sweep(&world, &poses[k], None, &mut out);
        black_box(&out);
    });
    bench_on_cpu(c, name, "reference", beams, || {
        k = (k + 1) % poses.len();
        lidar.cast_reference(&world, &poses[k], None, &mut out);
        black_box(&out);
    });
}

fn lidar(c: &mut Criterion) {
    bench_world(
        c,
        "district_full",
        WorldConfig::PipelineDistrict(DistrictConfig::default()),
        10.0,
    );
    bench_world(
        c,
        "tank",
        WorldConfig::TransformerTank(TankConfig::default()),
        3.0,
    );
    let cloudy = BuildingLoopConfig {
        condition: WeatherCondition::Cloudy,
        ..BuildingLoopConfig::default()
    };
    bench_world(
        c,
        "building_loop_cloudy",
        WorldConfig::BuildingLoop(cloudy),
        30.0,
    );
}

criterion_group!(benches, lidar);
criterion_main!(benches);
