//! Benchmark functions for the optimisers (docs/estimators.md#benchmark-functions, P4): each with its domain, known
//! minimum and minimiser, looked up by name with [`Benchmark::by_name`].

mod benchmark;
mod function;

pub use benchmark::{BENCHMARKS, Benchmark, KnownOptimum};
pub use function::BenchmarkFunction;
