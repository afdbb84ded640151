//! Benchmark functions for the optimisers (ALGORITHMS.md §2.14, P4): each with its domain, known
//! minimum and minimiser, looked up by name with [`Benchmark::by_name`].

mod benchmark;
mod function;

pub use benchmark::{BENCHMARKS, Benchmark, KnownOptimum};
pub use function::BenchmarkFunction;
