//! `iterate` allocates nothing (the house rule for hot loops), and neither does a restart of an
//! already used optimiser, checked with a counting global allocator.
//!
//! This binary holds a single test, and the allocator counts only on the thread that asked for it:
//! the harness's own threads (its timer and output capture) allocate now and then, which made a
//! process-wide count fail under load.
// The counting allocator must implement the `unsafe` `GlobalAlloc` trait; it only forwards to
// the system allocator and counts. This is test-only code.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};
use swarmslam_core::stream_rng;
use swarmslam_estimators::optim::{
    ALGORITHMS, Benchmark, FaConfig, FaEvalPolicy, Optimiser, OptimiserConfig, PerAgent, Start,
};

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// Whether allocations on this thread are counted (a `const` initialiser: no allocation).
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

/// Counts one allocation if the current thread is counted.
fn count() {
    if COUNTED.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

// SAFETY: forwards every call unchanged to `System`, which upholds the `GlobalAlloc` contract.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: same layout as given to us.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: forwarded unchanged.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.load(Ordering::SeqCst)
}

#[test]
fn start_and_iterate_allocate_nothing_once_built() {
    COUNTED.with(|c| c.set(true));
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

        let before = allocations();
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
        let after = allocations();
        // The counter itself works: a fresh vector is one allocation.
        let probe = std::hint::black_box(vec![0u8; 16]);
        assert_eq!(allocations(), after + 1);
        drop(probe);
        assert_eq!(
            after - before,
            0,
            "{}: {} allocations",
            cfg.name(),
            after - before
        );
    }
}
