//! Per-step cost of `fastslam1`, `fastslam2`, `ekf_slam` and `dead_reckoning` on a Bailey-like
//! synthetic run at N = 20, 100, 300 particles, and one whole two-loop Bailey-example trial of
//! `fastslam1` at N = 100 (target ≤ 0.3 s on one core).
//!
//! The swarm-refined variants (`pso_fastslam`, `woa_fastslam`, `scso_fastslam`,
//! `iscso_fastslam`, docs/estimators.md#swarm-refined-fastslam) are timed the same way at N = 20, 100 and 300 (group
//! `swarm_slam_per_step`). The lidar estimators (`mcl`, `dpso_tracker`, `grid_scanmatch_slam`)
//! cannot run on the landmark-only Bailey example; they are timed in `benches/localisation.rs`.
//!
//! `cargo bench -p swarmslam_estimators --bench fastslam -- --warm-up-time 1 --measurement-time 3`
//!
//! Measured 2026-12-12 on the shared 2-core machine at load average 9–13 (so wall times are
//! inflated ~2×; criterion medians per block of 8 control steps): `fastslam1` 62 / 320 / 1041 µs
//! at N = 20 / 100 / 300, `fastslam2` 134 / 622 / 1800 µs, `ekf_slam` 49 µs, `dead_reckoning`
//! 1.9 µs. Whole two-loop trial of `fastslam1` at N = 100 (10 982 steps): 393 ms wall, 0.20 s
//! CPU (user time of repeated trials), inside the 0.3 s target on one core.

#[path = "../tests/fastslam_support/mod.rs"]
mod fastslam_support;

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_main};
use fastslam_support::*;
use std::hint::black_box;
use std::time::{Duration, Instant};
use swarmslam_estimators::{Estimator, EstimatorConfig};

fn build(kind: &str, n: usize, p: &BaileyParams) -> Box<dyn Estimator> {
    let src = if matches!(kind, "ekf_slam" | "dead_reckoning") {
        format!("kind = \"{kind}\"")
    } else {
        format!("kind = \"{kind}\"\nparticles = {n}")
    };
    let cfg: EstimatorConfig = toml::from_str(&src).expect("bench config");
    cfg.build(&p.context(1, kind)).expect("bench estimator")
}

/// Times blocks of 8 control steps (7 predictions and one observation update), reported per
/// control step, walking along the run from step 2000 (maps partly built) instead of repeating
/// one block, so the filter always sees consistent data. At the end of the run the estimator is
/// rebuilt and re-warmed outside the timed region.
fn time_along_run(
    b: &mut criterion::Bencher<'_>,
    make: &dyn Fn() -> Box<dyn Estimator>,
    frames: &[swarmslam_core::SensorFrame],
) {
    const WARM: usize = 2000;
    let warmed = || {
        let mut est = make();
        for f in &frames[..WARM] {
            est.step(f);
        }
        est
    };
    let mut est = warmed();
    let mut at = WARM;
    b.iter_custom(|iters| {
        let mut total = Duration::ZERO;
        for _ in 0..iters {
            if at + 8 > frames.len() {
                est = warmed();
                at = WARM;
            }
            let t = Instant::now();
            for f in &frames[at..at + 8] {
                est.step(f);
            }
            black_box(est.pose());
            total += t.elapsed();
            at += 8;
        }
        total
    });
}

fn per_step(c: &mut Criterion) {
    let p = BaileyParams::default();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 1);
    let mut g = c.benchmark_group("slam_per_step");
    g.throughput(criterion::Throughput::Elements(8));
    for kind in ["fastslam1", "fastslam2", "ekf_slam", "dead_reckoning"] {
        let single = matches!(kind, "ekf_slam" | "dead_reckoning");
        for n in [20usize, 100, 300] {
            if single && n != 20 {
                continue;
            }
            let label = if single {
                "-".to_string()
            } else {
                n.to_string()
            };
            g.bench_function(BenchmarkId::new(kind, label), |b| {
                time_along_run(b, &|| build(kind, n, &p), &run.frames)
            });
        }
    }
    g.finish();
}

fn swarm_per_step(c: &mut Criterion) {
    let p = BaileyParams::default();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 1);
    let mut g = c.benchmark_group("swarm_slam_per_step");
    g.throughput(criterion::Throughput::Elements(8));
    for kind in [
        "pso_fastslam",
        "woa_fastslam",
        "scso_fastslam",
        "iscso_fastslam",
    ] {
        for n in [20usize, 100, 300] {
            let make = || -> Box<dyn Estimator> {
                let src = format!("kind = \"{kind}\"\nfilter = {{ particles = {n} }}");
                let cfg: EstimatorConfig = toml::from_str(&src).expect("bench config");
                cfg.build(&p.context(1, kind)).expect("bench estimator")
            };
            g.bench_function(BenchmarkId::new(kind, n), |b| {
                time_along_run(b, &make, &run.frames)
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
