//! [`compare`]: the P4 Table I experiment — several optimisers on one benchmark, many seeded
//! runs, best / mean / std of the final value, evaluations and wall-clock time per run.

use super::{
    Benchmark, CompareSettings, OptimError, OptimiserConfig, RunControl, RunOutcome, compare_runs,
};
use serde::Serialize;
use std::fmt::Write as _;

/// One optimiser's results over all runs of a [`compare`] call (serialises with the field names,
/// for `swarmslam optimize --json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// Benchmark name.
    pub function: String,
    /// Optimiser name.
    pub algorithm: String,
    /// Agents per run.
    pub population: usize,
    /// Iterations per run.
    pub iterations: usize,
    /// Number of runs.
    pub runs: usize,
    /// Lowest final best value over the runs.
    pub best: f64,
    /// Median final best value.
    pub median: f64,
    /// Mean final best value.
    pub mean: f64,
    /// Sample standard deviation (n − 1) of the final best values (0 for one run).
    pub std: f64,
    /// Highest final best value.
    pub worst: f64,
    /// The benchmark's known minimum, if documented.
    pub optimum: Option<f64>,
    /// Mean objective evaluations per run.
    pub evaluations_per_run: f64,
    /// Mean wall-clock time per run, in seconds: `start` plus all iterations, evaluations included.
    pub mean_time_s: f64,
    /// Sample standard deviation of the time per run, in seconds.
    pub std_time_s: f64,
}

/// Runs each of `algorithms` (default parameters, [`OptimiserConfig::by_name`]) `runs` times on
/// the 2-D benchmark `function` (the P4 protocol, docs/estimators.md#benchmark-functions: d = 2), with `population` agents and
/// `iterations` iterations per run.
///
/// Run `r` of algorithm `a` draws from `stream_rng(seed + r, a)` ([`trial_seed`](swarmslam_core::trial_seed)), so results are
/// reproducible and independent of the other algorithms. The runs execute sequentially on the
/// calling thread and each run is timed on its own with [`Instant`](std::time::Instant) (docs/estimators.md#numerics-truth-separation-and-timing: timings are compared
/// as ratios within one process, single-threaded); only the time varies between calls.
///
/// # Errors
/// [`OptimError::UnknownFunction`] / [`OptimError::UnknownAlgorithm`] listing the valid names,
/// [`OptimError::InvalidParameter`] for zero runs, an empty algorithm list or a bad population.
pub fn compare(
    function: &str,
    algorithms: &[&str],
    population: usize,
    iterations: usize,
    runs: usize,
    seed: u64,
) -> Result<Vec<ComparisonRow>, OptimError> {
    let benchmark = Benchmark::by_name(function, 2)?;
    compare_on(&benchmark, algorithms, population, iterations, runs, seed)
}

/// As [`compare`], on any [`Benchmark`] (any dimension, shifted or custom).
///
/// # Errors
/// As [`compare`].
pub fn compare_on(
    benchmark: &Benchmark,
    algorithms: &[&str],
    population: usize,
    iterations: usize,
    runs: usize,
    seed: u64,
) -> Result<Vec<ComparisonRow>, OptimError> {
    let configs = algorithms
        .iter()
        .map(|name| Ok((*name, OptimiserConfig::by_name(name)?)))
        .collect::<Result<Vec<_>, OptimError>>()?;
    compare_configs(benchmark, &configs, population, iterations, runs, seed)
}

/// As [`compare_on`], for optimisers with given parameters (a parameter sweep): each
/// `(label, config)` gives one row whose `algorithm` is `label`.
///
/// Run `r` of every configuration of one algorithm draws from the same stream,
/// `stream_rng(seed + r, name)` with `name` the algorithm's name (`"pso"`, `"fa"`, ...): the
/// configurations are compared on common random numbers, as the estimators of a trial are (D1),
/// and a configuration equal to the defaults reproduces [`compare_on`]'s row exactly.
///
/// # Errors
/// As [`compare`]; [`OptimError::InvalidParameter`] for an invalid configuration.
pub fn compare_configs(
    benchmark: &Benchmark,
    configs: &[(&str, OptimiserConfig)],
    population: usize,
    iterations: usize,
    runs: usize,
    seed: u64,
) -> Result<Vec<ComparisonRow>, OptimError> {
    let settings = CompareSettings {
        population,
        iterations,
        runs,
        seed,
    };
    compare_runs(benchmark, configs, settings, RunControl::default()).map(|c| c.rows)
}

impl ComparisonRow {
    /// The row of `label` on `benchmark` over the finished runs `outcomes` (not empty, in run
    /// order): `runs` is their number.
    pub(super) fn of(
        benchmark: &Benchmark,
        label: &str,
        settings: &CompareSettings,
        outcomes: &[RunOutcome],
    ) -> Self {
        let runs = outcomes.len();
        let finals: Vec<f64> = outcomes.iter().map(|o| o.best).collect();
        let times: Vec<f64> = outcomes.iter().map(|o| o.time_s).collect();
        let evaluations: u64 = outcomes.iter().map(|o| o.evaluations).sum();
        let (mean, std) = mean_std(&finals);
        let (mean_time_s, std_time_s) = mean_std(&times);
        let mut sorted = finals;
        sorted.sort_by(f64::total_cmp);
        Self {
            function: benchmark.name().to_owned(),
            algorithm: label.to_owned(),
            population: settings.population,
            iterations: settings.iterations,
            runs,
            best: sorted[0],
            median: median(&sorted),
            mean,
            std,
            worst: sorted[runs - 1],
            optimum: benchmark.optimum().map(|o| o.value),
            evaluations_per_run: evaluations as f64 / runs as f64,
            mean_time_s,
            std_time_s,
        }
    }
}

/// A plain-text table of `rows`, one line per algorithm: the final-value statistics, then P4
/// Table I's execution time per run and its ratio to the first row's (`rel time`; docs/estimators.md#numerics-truth-separation-and-timing checks
/// runtime claims as ratios within one process).
///
/// ```
/// use swarmslam_estimators::optim::{compare, render_table};
/// let rows = compare("sphere", &["pso", "fa"], 10, 20, 2, 7).unwrap();
/// let table = render_table(&rows);
/// assert!(table.contains("pso") && table.contains("time/run"));
/// ```
pub fn render_table(rows: &[ComparisonRow]) -> String {
    let mut out = String::new();
    if let Some(first) = rows.first() {
        let optimum = first
            .optimum
            .map_or_else(|| "unknown".to_owned(), |v| format!("{v}"));
        let _ = writeln!(
            out,
            "{}: {} agents, {} iterations, {} runs (known minimum {optimum})",
            first.function, first.population, first.iterations, first.runs
        );
    }
    let _ = writeln!(
        out,
        "{:<10} {:>13} {:>13} {:>13} {:>13} {:>13} {:>10} {:>13} {:>9}",
        "algorithm",
        "best",
        "median",
        "mean",
        "std",
        "worst",
        "evals/run",
        "time/run [s]",
        "rel time"
    );
    let reference = rows.first().map_or(f64::NAN, |r| r.mean_time_s);
    for r in rows {
        let _ = writeln!(
            out,
            "{:<10} {:>13.5e} {:>13.5e} {:>13.5e} {:>13.5e} {:>13.5e} {:>10.0} {:>13.5} {:>9.2}",
            r.algorithm,
            r.best,
            r.median,
            r.mean,
            r.std,
            r.worst,
            r.evaluations_per_run,
            r.mean_time_s,
            r.mean_time_s / reference
        );
    }
    out
}

/// Mean and sample standard deviation (n − 1; 0 for one value). The deviations are scaled by
/// their largest magnitude before squaring, so that tiny values (1e-270 is common for the
/// origin-biased optimisers) do not underflow to a zero spread. Infinite values propagate.
fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    if v.len() < 2 {
        return (mean, 0.0);
    }
    let scale = v.iter().map(|x| (x - mean).abs()).fold(0.0, f64::max);
    if scale == 0.0 || !scale.is_finite() {
        return (mean, if scale == 0.0 { 0.0 } else { f64::NAN });
    }
    let var = v.iter().map(|x| ((x - mean) / scale).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, scale * var.sqrt())
}

/// Median of an ascending, non-empty slice.
fn median(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_are_the_textbook_ones() {
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(m, 2.5);
        assert!((s - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(mean_std(&[3.0]), (3.0, 0.0));
        assert_eq!(mean_std(&[2.0, 2.0]), (2.0, 0.0));
        let (m, s) = mean_std(&[1e-270, 3e-270]);
        assert!((m - 2e-270).abs() < 1e-284 && (s - 2f64.sqrt() * 1e-270).abs() < 1e-283);
        assert_eq!(median(&[1.0, 2.0, 10.0]), 2.0);
        assert_eq!(median(&[1.0, 2.0, 10.0, 20.0]), 6.0);
    }
}
