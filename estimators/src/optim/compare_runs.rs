//! [`compare_runs`]: the runs of a comparison one by one — skipping those already done, handing
//! each finished one to the caller (to store it) and stopping when asked — so that a long
//! comparison can be interrupted and resumed into the rows of an uninterrupted one.

use super::{
    ALGORITHMS, AnyOptimiser, Benchmark, ComparisonRow, OptimError, Optimiser, OptimiserConfig,
    Start,
};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;
use swarmslam_core::{stream_rng, trial_seed};

/// The shape of a comparison: agents, iterations and runs per optimiser, and the base seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CompareSettings {
    /// Agents per run.
    pub population: usize,
    /// Iterations per run.
    pub iterations: usize,
    /// Runs per optimiser; run `r` draws from seed `seed + r`.
    pub runs: usize,
    /// Base seed.
    pub seed: u64,
}

/// One finished run of a comparison: what its row needs, every number exact once stored (for
/// instance in CBOR), so that rows rebuilt from stored runs equal the uninterrupted ones.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    /// The row's label (the optimiser's name, or a sweep's label).
    pub algorithm: String,
    /// The run's index `r` (seed `seed + r`).
    pub run: usize,
    /// The final best value.
    pub best: f64,
    /// Objective evaluations of the run.
    pub evaluations: u64,
    /// Wall-clock time of the run, seconds (the one thing that varies between calls).
    pub time_s: f64,
}

/// Called with each newly finished run (e.g. to store it); an `Err` message stops the comparison
/// with [`OptimError::RunCallback`].
pub type OnRun<'a> = &'a (dyn Fn(&RunOutcome) -> Result<(), String> + 'a);

/// How [`compare_runs`] goes through its runs; the default runs every one.
#[derive(Default)]
pub struct RunControl<'a> {
    /// Runs already done (of an interrupted comparison): not run again, their outcomes enter the
    /// rows as they are.
    pub finished: Vec<RunOutcome>,
    /// Called with each newly finished run, as soon as it is done.
    pub on_run: Option<OnRun<'a>>,
    /// Set (from any thread, e.g. by a signal handler) to stop: no further run starts, and the
    /// run in flight stops at its next iteration and is dropped.
    pub cancel: Option<&'a AtomicBool>,
}

/// What [`compare_runs`] produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// One row per configuration with at least one finished run, over its finished runs (each
    /// row's `runs` says how many), in the order of the configurations.
    pub rows: Vec<ComparisonRow>,
    /// Whether every run of every configuration finished (false once cancelled part-way).
    pub complete: bool,
}

/// As [`super::compare_configs`], run by run under `control`: the runs in `control.finished` are
/// taken as they are, every other run is passed to `control.on_run` as it finishes, and
/// `control.cancel` stops the comparison, which then returns the rows over the runs finished
/// with [`Comparison::complete`] false. A comparison resumed from the stored runs of an
/// interrupted one gives the rows of an uninterrupted one, timings aside.
///
/// # Errors
/// As [`super::compare_configs`]; [`OptimError::InvalidParameter`] for a finished run that is
/// not one of the comparison's or is given twice; [`OptimError::RunCallback`] if `on_run` failed.
pub fn compare_runs(
    benchmark: &Benchmark,
    configs: &[(&str, OptimiserConfig)],
    settings: CompareSettings,
    control: RunControl<'_>,
) -> Result<Comparison, OptimError> {
    let mut optimisers = build_all(benchmark, configs, &settings)?;
    let done = finished_runs(configs, settings.runs, control.finished)?;
    let cancelled = || control.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
    let mut rows = Vec::with_capacity(optimisers.len());
    let mut complete = true;
    for (label, optimiser) in &mut optimisers {
        let mut outcomes = Vec::with_capacity(settings.runs);
        for run in 0..settings.runs {
            if let Some(outcome) = done.get(&(*label, run)) {
                outcomes.push(outcome.clone());
                continue;
            }
            let run_outcome = if cancelled() {
                None
            } else {
                one_run(optimiser, benchmark, &settings, run, &cancelled)?
            };
            let Some((best, evaluations, time_s)) = run_outcome else {
                complete = false;
                continue;
            };
            let outcome = RunOutcome {
                algorithm: (*label).to_owned(),
                run,
                best,
                evaluations,
                time_s,
            };
            if let Some(on_run) = control.on_run {
                on_run(&outcome).map_err(|message| OptimError::RunCallback { message })?;
            }
            outcomes.push(outcome);
        }
        if !outcomes.is_empty() {
            rows.push(ComparisonRow::of(benchmark, label, &settings, &outcomes));
        }
    }
    Ok(Comparison { rows, complete })
}

/// Checks a comparison as [`compare_runs`] does before its first run (the settings, and every
/// optimiser built), without running it: for a caller that writes nothing for bad settings.
///
/// # Errors
/// As [`super::compare_configs`].
pub fn check_comparison(
    benchmark: &Benchmark,
    configs: &[(&str, OptimiserConfig)],
    settings: &CompareSettings,
) -> Result<(), OptimError> {
    build_all(benchmark, configs, settings).map(drop)
}

/// Every optimiser of the comparison, built before anything runs, with its label.
fn build_all<'c>(
    benchmark: &Benchmark,
    configs: &[(&'c str, OptimiserConfig)],
    settings: &CompareSettings,
) -> Result<Vec<(&'c str, AnyOptimiser)>, OptimError> {
    if settings.runs == 0 {
        return Err(OptimError::param("runs", "needs at least one run"));
    }
    if configs.is_empty() {
        return Err(OptimError::param(
            "algorithms",
            format!("name at least one of: {}", ALGORITHMS.join(", ")),
        ));
    }
    configs
        .iter()
        .map(|(label, c)| {
            Ok((
                *label,
                c.build(settings.population, benchmark.bounds().clone())?,
            ))
        })
        .collect()
}

/// The finished runs by (label, run), each checked to be a run of the comparison. A label that
/// stands twice in `configs` (the same optimiser twice) shares its runs: they are the same.
fn finished_runs<'c>(
    configs: &[(&'c str, OptimiserConfig)],
    runs: usize,
    finished: Vec<RunOutcome>,
) -> Result<HashMap<(&'c str, usize), RunOutcome>, OptimError> {
    let mut by_run = HashMap::new();
    for outcome in finished {
        let label = configs
            .iter()
            .map(|(label, _)| *label)
            .find(|l| *l == outcome.algorithm);
        let Some(label) = label.filter(|_| outcome.run < runs) else {
            return Err(OptimError::param(
                "finished",
                format!(
                    "run {} of `{}` is not one of the comparison's",
                    outcome.run, outcome.algorithm
                ),
            ));
        };
        let key = (label, outcome.run);
        if by_run.contains_key(&key) {
            return Err(OptimError::param(
                "finished",
                format!("run {} of `{label}` is given twice", outcome.run),
            ));
        }
        by_run.insert(key, outcome);
    }
    Ok(by_run)
}

/// Run `run` of `optimiser` ([`Optimiser::run`], stopping if `cancelled()` turns true between
/// iterations): its final best value, evaluations and wall-clock seconds, or `None` if stopped.
fn one_run<O: Optimiser>(
    optimiser: &mut O,
    benchmark: &Benchmark,
    settings: &CompareSettings,
    run: usize,
    cancelled: &dyn Fn() -> bool,
) -> Result<Option<(f64, u64, f64)>, OptimError> {
    let mut rng = stream_rng(trial_seed(settings.seed, run as u64), optimiser.name());
    let mut fitness = benchmark.clone();
    let t0 = Instant::now();
    optimiser.start(Start::Uniform, settings.iterations, &mut fitness, &mut rng)?;
    while !optimiser.is_finished() {
        if cancelled() {
            return Ok(None);
        }
        optimiser.iterate(&mut fitness, &mut rng)?;
    }
    let best = optimiser.population().best_cost();
    let time_s = t0.elapsed().as_secs_f64();
    Ok(Some((best, optimiser.population().evaluations(), time_s)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    const SETTINGS: CompareSettings = CompareSettings {
        population: 8,
        iterations: 15,
        runs: 4,
        seed: 3,
    };

    fn configs() -> Vec<(&'static str, OptimiserConfig)> {
        ["pso", "fa"]
            .into_iter()
            .map(|n| (n, OptimiserConfig::by_name(n).unwrap()))
            .collect()
    }

    fn sphere() -> Benchmark {
        Benchmark::by_name("sphere", 2).unwrap()
    }

    /// `rows` without their timings.
    fn untimed(mut rows: Vec<ComparisonRow>) -> Vec<ComparisonRow> {
        for r in &mut rows {
            (r.mean_time_s, r.std_time_s) = (0.0, 0.0);
        }
        rows
    }

    /// Every run of a full comparison, as `on_run` sees them.
    fn all_runs() -> (Comparison, Vec<RunOutcome>) {
        let seen = Mutex::new(Vec::new());
        let keep = |o: &RunOutcome| {
            seen.lock().unwrap().push(o.clone());
            Ok(())
        };
        let control = RunControl {
            on_run: Some(&keep),
            ..RunControl::default()
        };
        let full = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap();
        (full, seen.into_inner().unwrap())
    }

    #[test]
    fn a_comparison_resumed_from_some_runs_has_the_rows_of_a_full_one() {
        let (full, seen) = all_runs();
        assert!(full.complete);
        assert_eq!(seen.len(), 8);
        let plain = super::super::compare_configs(&sphere(), &configs(), 8, 15, 4, 3).unwrap();
        assert_eq!(untimed(full.rows.clone()), untimed(plain));
        // Resume from every other run: only the others run again.
        let finished: Vec<RunOutcome> = seen.iter().step_by(2).cloned().collect();
        let count = Mutex::new(0);
        let counting = |_: &RunOutcome| {
            *count.lock().unwrap() += 1;
            Ok(())
        };
        let control = RunControl {
            finished,
            on_run: Some(&counting),
            cancel: None,
        };
        let resumed = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap();
        assert!(resumed.complete);
        assert_eq!(*count.lock().unwrap(), 4);
        assert_eq!(untimed(resumed.rows), untimed(full.rows));
    }

    #[test]
    fn a_cancelled_comparison_keeps_the_runs_finished() {
        let cancel = AtomicBool::new(false);
        let stop_after_three = |o: &RunOutcome| {
            if o.run == 2 {
                cancel.store(true, Ordering::Relaxed);
            }
            Ok(())
        };
        let control = RunControl {
            on_run: Some(&stop_after_three),
            cancel: Some(&cancel),
            ..RunControl::default()
        };
        let partial = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap();
        assert!(!partial.complete);
        assert_eq!(partial.rows.len(), 1, "fa never started");
        assert_eq!(
            (partial.rows[0].algorithm.as_str(), partial.rows[0].runs),
            ("pso", 3)
        );
        let control = RunControl {
            cancel: Some(&cancel),
            ..RunControl::default()
        };
        let none = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap();
        assert_eq!((none.rows.len(), none.complete), (0, false));
    }

    #[test]
    fn foreign_or_repeated_runs_and_a_failing_handler_are_errors() {
        let (_, seen) = all_runs();
        for bad in [
            RunOutcome {
                algorithm: "woa".into(),
                ..seen[0].clone()
            },
            RunOutcome {
                run: 4,
                ..seen[0].clone()
            },
        ] {
            let control = RunControl {
                finished: vec![bad],
                ..RunControl::default()
            };
            let e = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap_err();
            assert!(e.to_string().contains("not one of the comparison's"), "{e}");
        }
        let control = RunControl {
            finished: vec![seen[1].clone(), seen[1].clone()],
            ..RunControl::default()
        };
        let e = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap_err();
        assert!(e.to_string().contains("given twice"), "{e}");
        let full_disk = |_: &RunOutcome| Err("disk full".to_owned());
        let control = RunControl {
            on_run: Some(&full_disk),
            ..RunControl::default()
        };
        let e = compare_runs(&sphere(), &configs(), SETTINGS, control).unwrap_err();
        assert_eq!(
            e,
            OptimError::RunCallback {
                message: "disk full".into()
            }
        );
    }
}
