//! `iterate` allocates nothing (the house rule for hot loops), and neither does a restart of an
//! already used optimiser, checked with a counting global allocator.
//!
//! This binary holds a single test, and the allocator counts only on the thread that asked for it:
//! the harness's own threads (its timer and output capture) allocate now and then, which made a
//! process-wide count fail under load.

use swarmslam_core::stream_rng;
use swarmslam_estimators::optim::{
    ALGORITHMS, Benchmark, FaConfig, FaEvalPolicy, Optimiser, OptimiserConfig, PerAgent, Start,
};
use swarmslam_testkit::alloc::{Counting, count_allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn start_and_iterate_allocate_nothing_once_built() {
    let mut configs: Vec<OptimiserConfig> = ALGORITHMS
        .iter()
        .map(|n| OptimiserConfig::by_name(n).unwrap())
        .collect();
    configs.push(OptimiserConfig::Fa(FaConfig {
        eval_policy: FaEvalPolicy::PerMove,
        ..FaConfig::default()
    }));
    let mut rastrigin = Benchmark::by_name("rastrigin", 2).unwrap();
    let mut per_agent =
        PerAgent(|i: usize, x: &[f64]| (x[0] - 0.01 * i as f64).powi(2) + x[1].powi(2));
    for cfg in configs {
        let mut opt = cfg.build(30, rastrigin.bounds().clone()).unwrap();
        let mut rng = stream_rng(1, cfg.name());
        // First run: the convergence curve gets its capacity.
        opt.run(50, &mut rastrigin, &mut rng).unwrap();
        let start_positions = opt.population().positions().to_vec();

        let (count, ()) = count_allocations(&[], || {
            opt.start(Start::Uniform, 50, &mut rastrigin, &mut rng)
                .unwrap();
            while !opt.is_finished() {
                opt.iterate(&mut rastrigin, &mut rng).unwrap();
            }
            opt.set_bounds(&[-1.0, -1.0], &[1.0, 1.0]).unwrap();
            opt.start(
                Start::Positions(&start_positions),
                20,
                &mut per_agent,
                &mut rng,
            )
            .unwrap();
            while !opt.is_finished() {
                opt.iterate(&mut per_agent, &mut rng).unwrap();
            }
        });
        // The counter itself works: a fresh vector is one allocation.
        let (probe, _) = count_allocations(&[], || drop(std::hint::black_box(vec![0u8; 16])));
        assert_eq!(probe, 1);
        assert_eq!(count, 0, "{}: {count} allocations", cfg.name());
    }
}
