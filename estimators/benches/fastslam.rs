//! Per-step cost of `fastslam1`, `fastslam2` and `ekf_slam` on a Bailey-like synthetic run at
//! N = 20, 100, 300 particles, and one whole two-loop Bailey-example trial of `fastslam1` at
//! N = 100 (target ≤ 0.3 s on one core).
//!
//! The swarm-refined variants (`pso_fastslam`, `woa_fastslam`, `scso_fastslam`,
//! `iscso_fastslam`, §2.7–§2.9) are timed the same way at N = 20 and 100 (group
//! `swarm_slam_per_step`).
//!
//! `cargo bench -p swarmslam_estimators --bench fastslam -- --warm-up-time 1 --measurement-time 3`

#[path = "../tests/fastslam_support/mod.rs"]
mod fastslam_support;

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_main};
use fastslam_support::*;
use std::hint::black_box;
use swarmslam_estimators::{Estimator, EstimatorConfig};

fn build(kind: &str, n: usize, p: &BaileyParams) -> Box<dyn Estimator> {
    let src = if kind == "ekf_slam" {
        format!("kind = \"{kind}\"")
    } else {
        format!("kind = \"{kind}\"\nparticles = {n}")
    };
    let cfg: EstimatorConfig = toml::from_str(&src).expect("bench config");
    cfg.build(&p.context(1, kind)).expect("bench estimator")
}

fn per_step(c: &mut Criterion) {
    let p = BaileyParams::default();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 1);
    // Warm state: the first 2000 steps (maps partly built), then time blocks of 8 control steps
    // (7 predictions and one observation update), reported per control step.
    let warm = 2000;
    let block = &run.frames[warm..warm + 8];
    let mut g = c.benchmark_group("slam_per_step");
    for kind in ["fastslam1", "fastslam2", "ekf_slam"] {
        for n in [20usize, 100, 300] {
            if kind == "ekf_slam" && n != 20 {
                continue;
            }
            let mut est = build(kind, n, &p);
            for f in &run.frames[..warm] {
                est.step(f);
            }
            g.throughput(criterion::Throughput::Elements(8));
            let label = if kind == "ekf_slam" {
                "-".to_string()
            } else {
                n.to_string()
            };
            g.bench_function(BenchmarkId::new(kind, label), |b| {
                b.iter(|| {
                    for f in block {
                        est.step(f);
                    }
                    black_box(est.pose())
                })
            });
        }
    }
    g.finish();
}

fn swarm_per_step(c: &mut Criterion) {
    let p = BaileyParams::default();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 1);
    let warm = 2000;
    let block = &run.frames[warm..warm + 8];
    let mut g = c.benchmark_group("swarm_slam_per_step");
    for kind in [
        "pso_fastslam",
        "woa_fastslam",
        "scso_fastslam",
        "iscso_fastslam",
    ] {
        for n in [20usize, 100] {
            let src = format!("kind = \"{kind}\"\nfilter = {{ particles = {n} }}");
            let cfg: EstimatorConfig = toml::from_str(&src).expect("bench config");
            let mut est = cfg.build(&p.context(1, kind)).expect("bench estimator");
            for f in &run.frames[..warm] {
                est.step(f);
            }
            g.throughput(criterion::Throughput::Elements(8));
            g.bench_function(BenchmarkId::new(kind, n), |b| {
                b.iter(|| {
                    for f in block {
                        est.step(f);
                    }
                    black_box(est.pose())
                })
            });
        }
    }
    g.finish();
}

fn whole_trial(c: &mut Criterion) {
    let p = BaileyParams::default();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 1);
    let mut g = c.benchmark_group("slam_whole_trial");
    g.sample_size(10);
    g.bench_function(
        format!("fastslam1_N100_two_loops_{}_steps", run.frames.len()),
        |b| {
            b.iter_batched(
                || build("fastslam1", 100, &p),
                |mut est| {
                    for f in &run.frames {
                        est.step(f);
                    }
                    black_box(est.pose())
                },
                BatchSize::LargeInput,
            )
        },
    );
    g.finish();
}

/// `criterion_group!` defines an undocumented `pub fn`; keep it in a private module.
mod group {
    criterion::criterion_group!(
        benches,
        super::per_step,
        super::swarm_per_step,
        super::whole_trial
    );
}
criterion_main!(group::benches);
