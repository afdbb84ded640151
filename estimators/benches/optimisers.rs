//! Evaluations per second of each optimiser on the 2-D sphere and Rastrigin functions with the
//! P4 protocol size (m = 100 agents, K = 500 iterations): one benchmark iteration is one full
//! run, and criterion's throughput is the run's `m (K + 1)` (+ K for ISCSO) evaluations.
//!
//! `cargo bench -p swarmslam_estimators --bench optimisers -- --warm-up-time 1 --measurement-time 3`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_main};
use std::hint::black_box;
use swarmslam_core::stream_rng;
use swarmslam_estimators::optim::{ALGORITHMS, Benchmark, Optimiser, OptimiserConfig};

const AGENTS: usize = 100;
const ITERATIONS: usize = 500;

fn optimisers(c: &mut Criterion) {
    for function in ["sphere", "rastrigin"] {
        let benchmark = Benchmark::by_name(function, 2).expect("known benchmark");
        let mut group = c.benchmark_group(format!("optimisers/{function}"));
        group.sample_size(10);
        for name in ALGORITHMS {
            let mut optimiser = OptimiserConfig::by_name(name)
                .and_then(|cfg| cfg.build(AGENTS, benchmark.bounds().clone()))
                .expect("valid optimiser");
            // The evaluation count of one run is deterministic; measure it once.
            let mut probe = benchmark.clone();
            optimiser
                .run(ITERATIONS, &mut probe, &mut stream_rng(0, name))
                .expect("run");
            group.throughput(Throughput::Elements(optimiser.population().evaluations()));
            let mut seed = 0u64;
            group.bench_function(BenchmarkId::from_parameter(name), |b| {
                b.iter(|| {
                    seed += 1;
                    let mut rng = stream_rng(seed, name);
                    let mut f = benchmark.clone();
                    black_box(optimiser.run(ITERATIONS, &mut f, &mut rng).expect("run"))
                });
            });
        }
        group.finish();
    }
}

/// `criterion_group!` defines an undocumented `pub fn`; keep it in a private module.
mod group {
    criterion::criterion_group!(benches, super::optimisers);
}
criterion_main!(group::benches);
