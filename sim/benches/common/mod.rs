//! Shared by the benches: timing in on-CPU time of the bench thread.
//!
//! On a shared machine wall-clock figures include the time the bench thread waits for a core.
//! The on-CPU time (`/proc/thread-self/schedstat`, Linux only) leaves that out: the cost on one
//! core, less only the cache sharing with the other load. The kernel advances this clock at
//! scheduler ticks and switches (~1–4 ms), so the groups use flat sampling, every sample the same
//! ~measurement-time/100 long.

use criterion::{Criterion, SamplingMode, Throughput};
use std::time::Duration;

/// Time the calling thread has spent on a CPU (the first field of
/// `/proc/thread-self/schedstat`, nanoseconds); `None` where that file does not exist.
pub fn thread_cpu_time() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns = stat.split_whitespace().next()?.parse::<u64>().ok()?;
    Some(Duration::from_nanos(ns))
}

/// Benchmarks `routine` as `<group>/cpu_time/<id>` in on-CPU time, with `elements` per call as
/// its throughput if given. Does nothing where the thread's CPU time cannot be read.
pub fn bench_on_cpu(
    c: &mut Criterion,
    group: &str,
    id: &str,
    elements: Option<u64>,
    mut routine: impl FnMut(),
) {
    if thread_cpu_time().is_none_or(|t| t == Duration::ZERO) {
        return;
    }
    let mut g = c.benchmark_group(format!("{group}/cpu_time"));
    g.sampling_mode(SamplingMode::Flat);
    if let Some(n) = elements {
        g.throughput(Throughput::Elements(n));
    }
    g.bench_function(id, |b| {
        b.iter_custom(|iters| {
            let start = thread_cpu_time().unwrap_or_default();
            for _ in 0..iters {
                routine();
            }
            thread_cpu_time().unwrap_or_default().saturating_sub(start)
        })
    });
    g.finish();
}
