//! The persistent landmark tree: an update after cloning (what every particle does after
//! resampling) costs O(log M), not O(M) (ALGORITHMS.md §1.6).

use criterion::{BenchmarkId, Criterion, criterion_main};
use nalgebra::Matrix2;
use std::hint::black_box;
use swarmslam_core::Point2;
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

/// `criterion_group!` defines an undocumented `pub fn`; keep it in a private module.
mod group {
    criterion::criterion_group!(benches, super::bench);
}
criterion_main!(group::benches);
