//! The persistent landmark tree: an update after cloning (what every particle does after
//! resampling) costs O(log M), not O(M) (docs/estimators.md#particle-weights-and-resampling), and a whole `fastslam1` step
//! (N = 100, known association, 20 observations) with M = 100, 1 000 and 10 000 landmarks in
//! every particle's map (group `fastslam1_step_with_map`).
//!
//! `cargo bench -p swarmslam_estimators --bench fastslam_map -- --warm-up-time 1 --measurement-time 2`

use criterion::{BenchmarkId, Criterion, criterion_main};
use nalgebra::Matrix2;
use std::hint::black_box;
#[path = "../tests/fastslam_support/mod.rs"]
mod fastslam_support;

use fastslam_support::BaileyParams;
use swarmslam_core::{Control, LandmarkObservations, Point2, Pose2, SensorFrame, range_bearing};
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::slam::{Landmark, LandmarkMap};

fn map_of(m: usize) -> LandmarkMap<Landmark> {
    let mut map = LandmarkMap::new();
    for k in 0..m {
        map.push(Landmark {
            mean: Point2::new((k % 100) as f64 * 3.0, (k / 100) as f64 * 3.0),
            cov: Matrix2::identity(),
            id: Some(k as u32),
            counter: 1,
        });
    }
    map
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("landmark_map");
    for m in [100usize, 1_000, 10_000] {
        let base = map_of(m);
        // Resample-then-update: clone the root (O(1)) and write one landmark (path copy).
        g.bench_with_input(BenchmarkId::new("clone_and_update", m), &m, |b, &m| {
            let mut slot = 0usize;
            b.iter(|| {
                let mut p = base.clone();
                slot = (slot + 7919) % m;
                p.update(slot, |l| l.mean.x += 1e-3);
                black_box(p.len())
            })
        });
        // The O(N·M) alternative the tree replaces: deep-copying a flat array of landmarks.
        let flat: Vec<Landmark> = base.iter().map(|(_, l)| *l).collect();
        g.bench_with_input(BenchmarkId::new("flat_copy_and_update", m), &m, |b, &m| {
            let mut slot = 0usize;
            b.iter(|| {
                let mut p = flat.clone();
                slot = (slot + 7919) % m;
                p[slot].mean.x += 1e-3;
                black_box(p.len())
            })
        });
        g.bench_with_input(BenchmarkId::new("get", m), &m, |b, &m| {
            let mut slot = 0usize;
            b.iter(|| {
                slot = (slot + 7919) % m;
                black_box(base.get(slot).map(|l| l.mean.x))
            })
        });
        g.bench_with_input(BenchmarkId::new("range_query_33m", m), &m, |b, _| {
            b.iter(|| {
                let mut n = 0;
                base.for_each_within([150.0, 15.0], 33.0, |_, _| n += 1);
                black_box(n)
            })
        });
    }
    g.finish();
}

/// An observation frame of the landmarks `ids` (exact ranges and bearings from the origin pose).
fn frame_of(points: &[Point2], ids: impl Iterator<Item = usize>, dt: f64) -> SensorFrame {
    let mut obs = LandmarkObservations::default();
    let x0 = Pose2::default();
    for id in ids {
        obs.z.push(range_bearing::observe(&x0, &points[id]));
        obs.ids.buffer_mut().push(id as u32);
    }
    SensorFrame {
        dt,
        control: Control::new(0.0, 0.0),
        landmarks: Some(obs),
        ..Default::default()
    }
}

/// A standing vehicle (Bailey noise, so the particles still diffuse and resample) in a square
/// grid of M landmarks within 28 m: the first frame maps all of them, then each timed frame
/// observes 20 of them (a different 20 each time, ids in increasing order as docs/models.md#landmark-detector specifies).
fn filter_step(c: &mut Criterion) {
    let p = BaileyParams::default();
    let mut g = c.benchmark_group("fastslam1_step_with_map");
    for m in [100usize, 1_000, 10_000] {
        let k = (m as f64).sqrt().ceil() as usize;
        let spacing = 38.0 / k as f64;
        let points: Vec<Point2> = (0..m)
            .map(|i| {
                Point2::new(
                    -19.0 + spacing * ((i % k) as f64 + 0.5),
                    -19.0 + spacing * ((i / k) as f64 + 0.5),
                )
            })
            .collect();
        let cfg: EstimatorConfig =
            toml::from_str("kind = \"fastslam1\"\nparticles = 100").expect("bench config");
        let mut est = cfg
            .build(&p.context(1, "fastslam1"))
            .expect("bench estimator");
        est.step(&frame_of(&points, 0..m, p.dt));
        assert_eq!(est.landmarks().len(), m);
        let stride = m / 20;
        let frames: Vec<SensorFrame> = (0..stride.min(50))
            .map(|o| frame_of(&points, (0..20).map(|j| o + j * stride), p.dt))
            .collect();
        let mut i = 0usize;
        g.bench_with_input(BenchmarkId::from_parameter(m), &m, |b, _| {
            b.iter(|| {
                est.step(&frames[i % frames.len()]);
                i += 1;
                black_box(est.pose())
            })
        });
    }
    g.finish();
}

/// `criterion_group!` defines an undocumented `pub fn`; keep it in a private module.
mod group {
    criterion::criterion_group!(benches, super::bench, super::filter_step);
}
criterion_main!(group::benches);
