//! Per-step cost of the lidar localisers and the grid scan matcher: one benchmark iteration is one
//! `Estimator::step` on a scan frame.
//!
//! * `mcl/{100,300}` and `dpso_tracker/80` on the synthetic 128 m loop (360 beams, 128 references,
//!   1 m apart), after 30 scans of tracking;
//! * `amcl/500x60`: one `amcl` filter update (odometry motion, likelihood-field weighting of 60
//!   beams, KLD resampling held at 500 particles, clustering) on the loop world's 5 cm map;
//! * `grid_scanmatch_slam/{pso,fa}` with P4's budget (m = 100, K = 500) on the P4-like room,
//!   stepping the same scan into a map built from the first one.
//!
//! `cargo bench -p swarmslam_estimators --bench localisation -- --warm-up-time 1 --measurement-time 3`

#[path = "../tests/mcl_support/mod.rs"]
mod mcl_support;

use criterion::{Criterion, criterion_main};
use mcl_support::{Round, World, database, frames, lidar_360, loop_world, route_pose};
use std::sync::Arc;
use swarmslam_core::{LidarScan, MotionModel, Pose2, SensorFrame, stream_rng};
use swarmslam_estimators::{ControlNoise, EstimatorConfig, EstimatorContext};

fn localisers(c: &mut Criterion) {
    let world = loop_world();
    let layout = lidar_360();
    let db = Arc::new(database(&world, &layout, 1.0, 11));
    let truth = |t: usize| route_pose(0.06 * t as f64, 0.0);
    let round = Round {
        steps: 400,
        dt: 0.1,
        scan_every: 10,
        sigma: 0.03,
        seed: 3,
    };
    let (fr, _) = frames(&world, &layout, &truth, round);
    let ctx = EstimatorContext {
        lidar_layout: Some(layout.clone()),
        reference_db: Some(db),
        control_noise: ControlNoise {
            sigma_v: 0.02,
            k_v: 0.1,
            sigma_w: 0.02,
            k_w: 0.1,
            k_wv: 0.0,
        },
        id: "bench".into(),
        ..EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, 1)
    };
    let mut group = c.benchmark_group("localisation");
    for (name, cfg) in [
        ("mcl/100", "kind = \"mcl\"\nn_particles = 100"),
        ("mcl/300", "kind = \"mcl\"\nn_particles = 300"),
        ("dpso_tracker/80", "kind = \"dpso_tracker\""),
    ] {
        let cfg: EstimatorConfig = toml::from_str(cfg).expect("valid entry");
        let mut est = cfg.build(&ctx).expect("builds");
        for f in &fr[..300] {
            est.step(f);
        }
        let scan = &fr[309];
        group.bench_function(name, |b| b.iter(|| est.step(std::hint::black_box(scan))));
    }
    group.finish();
}

fn grid(c: &mut Criterion) {
    let mut room = World::default();
    room.add_box(0.0, 0.0, 10.0, 8.0);
    room.add_box(2.0, 5.7, 3.0, 6.3);
    room.add_box(4.25, 0.75, 5.75, 1.25);
    let layout = Arc::new(swarmslam_core::ScanLayout {
        range_min: 0.03,
        ..(*lidar_360()).clone()
    });
    let mut rng = stream_rng(1, "bench_room");
    let scan = |p: Pose2, rng: &mut swarmslam_core::SimRng| SensorFrame {
        dt: 0.1,
        lidar: Some(LidarScan {
            layout: layout.clone(),
            ranges: room.scan(&p, &layout, 0.02, rng),
        }),
        ..Default::default()
    };
    let first = scan(
        Pose2 {
            x: 2.0,
            y: 4.0,
            theta: 0.0,
        },
        &mut rng,
    );
    let second = scan(
        Pose2 {
            x: 2.02,
            y: 4.0,
            theta: 0.0,
        },
        &mut rng,
    );
    let ctx = EstimatorContext {
        lidar_layout: Some(layout.clone()),
        id: "bench".into(),
        ..EstimatorContext::new(
            Pose2 {
                x: 2.0,
                y: 4.0,
                theta: 0.0,
            },
            MotionModel::Unicycle,
            0.1,
            1,
        )
    };
    let mut group = c.benchmark_group("grid_scanmatch_slam");
    group.sample_size(10);
    for opt in ["pso", "fa"] {
        let cfg: EstimatorConfig = toml::from_str(&format!(
            "kind = \"grid_scanmatch_slam\"\nextent = [-1.0, -1.0, 11.0, 9.0]\noptimizer = \"{opt}\""
        ))
        .expect("valid entry");
        let mut est = cfg.build(&ctx).expect("builds");
        est.step(&first);
        group.bench_function(opt, |b| b.iter(|| est.step(std::hint::black_box(&second))));
    }
    group.finish();
}

/// One `amcl` update per iteration: every frame carries a scan and 0.3 m of odometry, and with
/// `min_particles = max_particles = 500` and `resample_interval = 1` each iteration moves, weights,
/// resamples and clusters 500 particles over 60 beams.
fn amcl(c: &mut Criterion) {
    let (mut est, frames) = mcl_support::amcl_500x60(426);
    for f in &frames[..8] {
        est.step(f);
    }
    let mut k = 8;
    c.bench_function("amcl/500x60", |b| {
        b.iter(|| {
            est.step(std::hint::black_box(&frames[k % frames.len()]));
            k += 1;
        })
    });
}

fn benches() {
    let mut c = Criterion::default().configure_from_args();
    localisers(&mut c);
    amcl(&mut c);
    grid(&mut c);
}

criterion_main!(benches);
