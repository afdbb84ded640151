//! P3's experiments on recorded rounds (docs/protocols.md#p3): rounds in conditions S and C, round
//! pairs (training, test), and every method replayed from every `start_stride`-th scan of the test
//! round, in parallel and deterministically.

use super::methods::Method;
use crate::ReproduceError;
use crate::protocol::Protocol;
use crate::run_statistics::{mean_std, quantile};
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use swarmslam_core::{Real, trial_seed};
use swarmslam_envs::rounds::{Cycle, Kidnap, ReplayRun, Round, replay};
use swarmslam_envs::runner::recovery_index;
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::localisation::ReferenceDb;
use swarmslam_estimators::metrics::MetricSummary;

/// Condition of a round: P3's sunny (S, our condition A) or cloudy (C, condition B).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Condition {
    /// Sunny: the scenario as shipped.
    S,
    /// Cloudy: `world.condition = "cloudy"` and a noisier lidar.
    C,
}

/// One recorded round, its cycle and its reference database (when it serves as training round).
struct Recorded {
    round: Round,
    cycle: Cycle,
    db: Option<Arc<ReferenceDb>>,
    seed: u64,
}

/// The recorded rounds of both conditions.
pub struct Rounds {
    s: Vec<Recorded>,
    c: Vec<Recorded>,
}

impl Rounds {
    /// Records `n` rounds of `sunny` and `n` of `cloudy` (both without scripted events). Round `m`
    /// of S is driven with seed `trial_seed(seed, m)`, round `m` of C with `trial_seed(seed, n +
    /// m)`: every round has its own noise, as P3's six recorded rounds.
    ///
    /// # Errors
    /// [`ReproduceError::Setup`] if a round cannot be recorded or is too short to cycle.
    pub fn record(
        p: &Protocol<'_>,
        sunny: &Scenario,
        cloudy: &Scenario,
        n: u32,
        methods: &[Method],
    ) -> Result<Self, ReproduceError> {
        let configs: Vec<_> = methods.iter().map(|m| m.config.clone()).collect();
        let one = |s: &Scenario, m: u64| -> Result<Recorded, ReproduceError> {
            let seed = trial_seed(s.seed(), m);
            let mut round = Round::record(&s.sim_config(), seed).map_err(setup)?;
            round.prepare(&configs).map_err(setup)?;
            let cycle = Cycle::of(&round).ok_or_else(|| ReproduceError::Setup {
                message: format!(
                    "a round of {} has fewer than 3 scans; nothing to localise on",
                    s.name()
                ),
            })?;
            let db = round.reference_db().map_err(setup)?.map(Arc::new);
            Ok(Recorded {
                round,
                cycle,
                db,
                seed,
            })
        };
        let total = 2 * n as usize;
        p.progress("P3 rounds", 0, total);
        let done = AtomicUsize::new(0);
        let jobs: Vec<(Condition, u64)> = (0..u64::from(n))
            .map(|m| (Condition::S, m))
            .chain((0..u64::from(n)).map(|m| (Condition::C, u64::from(n) + m)))
            .collect();
        let recorded = pool(p)?.install(|| {
            jobs.par_iter()
                .map(|&(c, m)| {
                    p.stop_if_cancelled("the recorded rounds")?;
                    let r = one(if c == Condition::S { sunny } else { cloudy }, m);
                    p.progress("P3 rounds", done.fetch_add(1, Ordering::Relaxed) + 1, total);
                    r.map(|r| (c, r))
                })
                .collect::<Result<Vec<_>, _>>()
        })?;
        let mut out = Self {
            s: Vec::new(),
            c: Vec::new(),
        };
        for (c, r) in recorded {
            match c {
                Condition::S => out.s.push(r),
                Condition::C => out.c.push(r),
            }
        }
        Ok(out)
    }

    fn get(&self, c: Condition, m: usize) -> &Recorded {
        match c {
            Condition::S => &self.s[m],
            Condition::C => &self.c[m],
        }
    }

    /// Rounds per condition.
    pub fn per_condition(&self) -> usize {
        self.s.len()
    }

    /// Scans in the cycle of round `m` of `c` (P3's k).
    pub fn scans(&self, c: Condition, m: usize) -> usize {
        self.get(c, m).cycle.len()
    }

    /// The ordered pairs `(training, test)` of a pairing: all pairs of distinct rounds within one
    /// condition (S vs S, C vs C: n(n − 1)), every S round with every C round (S vs C: n²).
    pub fn pairs(&self, train: Condition, test: Condition) -> Vec<Pair> {
        let n = self.per_condition();
        let mut out = Vec::new();
        for i in 0..n {
            for j in 0..n {
                if train != test || i != j {
                    out.push(Pair {
                        train: (train, i),
                        test: (test, j),
                    });
                }
            }
        }
        out
    }
}

/// One experimental run's rounds: the training round (the reference database) and the test
/// round (what the robot sees).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Pair {
    /// Training round.
    pub train: (Condition, usize),
    /// Test round.
    pub test: (Condition, usize),
}

/// What one replay gave, reduced to P3's figures.
#[derive(Clone, Copy, Debug)]
pub struct RunFigures {
    /// Mean position error over the run's scans, metres.
    pub mean_error: Real,
    /// Evaluations per scan.
    pub evals_per_scan: Real,
    /// Estimator time per scan, milliseconds.
    pub ms_per_scan: Real,
    /// The kidnap's figures, for a kidnapped run.
    pub kidnap: Option<KidnapFigures>,
}

/// A kidnapped run's figures (recovery as in docs/estimators.md#kidnap-recovery).
#[derive(Clone, Copy, Debug)]
pub struct KidnapFigures {
    /// Mean error over the 10 scans before the jump, metres.
    pub before_m: Real,
    /// Error at the first scan after the jump (P3's error jump), metres.
    pub jump_m: Real,
    /// Scans from the jump to the first of 5 consecutive scans below 5 m
    /// ([`recovery_index`]); `None`: not recovered before the run ended.
    pub recovery_scans: Option<usize>,
}

impl RunFigures {
    fn of(run: &ReplayRun, kidnap: Option<Kidnap>) -> Self {
        Self {
            mean_error: run.mean_error(),
            evals_per_scan: run.evaluations_per_scan(),
            ms_per_scan: run.ms_per_scan(),
            kidnap: kidnap.map(|k| kidnap_figures(&run.errors, k.after)),
        }
    }
}

fn kidnap_figures(errors: &[Real], after: usize) -> KidnapFigures {
    let before = &errors[after.saturating_sub(10)..after];
    let before_m = before.iter().sum::<Real>() / before.len().max(1) as Real;
    let window = &errors[after..];
    KidnapFigures {
        before_m,
        jump_m: window.first().copied().unwrap_or(Real::NAN),
        recovery_scans: recovery_index(window),
    }
}

/// The runs of one method over one set of pairs, every start of every pair, in pair order.
#[derive(Clone, Debug, Default)]
pub struct Cell {
    /// One entry per run (pair × start).
    pub runs: Vec<RunFigures>,
}

impl Cell {
    /// The runs' mean errors as a summary: mean and sample sd over runs, one value per run (for
    /// paired comparisons: the same pair and start across methods).
    pub fn error(&self) -> MetricSummary {
        let per: Vec<Real> = self.runs.iter().map(|r| r.mean_error).collect();
        let (mean, std) = mean_std(&per);
        MetricSummary {
            pooled: mean,
            mean,
            std,
            per_trial: per.iter().map(|v| v.is_finite().then_some(*v)).collect(),
        }
    }

    /// Variance over runs of the per-run mean error (P3's "error variance"), m².
    pub fn variance(&self) -> Option<Real> {
        self.error().std.map(|s| s * s)
    }

    /// Mean evaluations per scan over the runs.
    pub fn evals(&self) -> Option<Real> {
        let v: Vec<Real> = self.runs.iter().map(|r| r.evals_per_scan).collect();
        mean_std(&v).0
    }

    /// Median estimator time per scan over the runs, milliseconds (medians: the machine is shared).
    pub fn ms(&self) -> Option<Real> {
        let v: Vec<Real> = self.runs.iter().map(|r| r.ms_per_scan).collect();
        quantile(&v, 0.5)
    }
}

/// One batch of the protocol: these methods on these pairs, kidnapped or not.
pub struct Batch<'a> {
    /// Label (progress and the result's key).
    pub label: &'static str,
    /// The pairs.
    pub pairs: Vec<Pair>,
    /// Method ids.
    pub methods: Vec<&'a str>,
    /// P3's kidnap (half way, by half a loop) in every run.
    pub kidnap: bool,
}

/// The results: a [`Cell`] per (batch label, method id).
#[derive(Default)]
pub struct Results {
    cells: HashMap<(&'static str, String), Cell>,
}

impl Results {
    /// The cell of `method` in batch `label`.
    pub fn cell(&self, label: &str, method: &str) -> Option<&Cell> {
        self.cells
            .iter()
            .find(|((l, m), _)| *l == label && m == method)
            .map(|(_, c)| c)
    }

    /// Every cell as JSON (per run: mean error, evaluations and time per scan, kidnap figures).
    pub fn to_json(&self) -> serde_json::Value {
        let mut keys: Vec<_> = self.cells.keys().collect();
        keys.sort();
        let cells: Vec<serde_json::Value> = keys
            .into_iter()
            .map(|k| {
                let c = &self.cells[k];
                serde_json::json!({
                    "batch": k.0,
                    "method": k.1,
                    "runs": c.runs.len(),
                    "mean_error_m": c.error().mean,
                    "error_variance_m2": c.variance(),
                    "evals_per_scan": c.evals(),
                    "median_ms_per_scan": c.ms(),
                    "per_run_mean_error_m": c.runs.iter().map(|r| r.mean_error).collect::<Vec<_>>(),
                    "per_run_recovery_scans": c.runs.iter()
                        .filter_map(|r| r.kidnap.map(|k| k.recovery_scans))
                        .collect::<Vec<_>>(),
                })
            })
            .collect();
        serde_json::Value::Array(cells)
    }
}

/// One replay to do.
#[derive(Clone, Copy)]
struct Job {
    batch: usize,
    pair: Pair,
    method: usize,
    start: usize,
}

/// Runs every batch: each method on each pair from every `stride`-th start. A replay that two
/// batches share (the same method, pair, start and kidnap) runs once; a method that needs no
/// reference database (`amcl`) gives the same run for every training round of a test round, so it
/// is replayed once per test round and start and the figures shared.
///
/// # Errors
/// [`ReproduceError::Setup`] if an estimator cannot be built.
pub fn run_batches(
    p: &Protocol<'_>,
    rounds: &Rounds,
    methods: &[Method],
    batches: &[Batch<'_>],
    stride: usize,
) -> Result<Results, ReproduceError> {
    let index = |id: &str| methods.iter().position(|m| m.id == id);
    let mut jobs = Vec::new();
    for (b, batch) in batches.iter().enumerate() {
        for id in &batch.methods {
            let method = index(id).ok_or_else(|| ReproduceError::Setup {
                message: format!("P3 names an unknown method `{id}`"),
            })?;
            for &pair in &batch.pairs {
                let cycle = &rounds.get(pair.test.0, pair.test.1).cycle;
                for start in cycle.starts(stride) {
                    jobs.push(Job {
                        batch: b,
                        pair,
                        method,
                        start,
                    });
                }
            }
        }
    }
    // The training round matters only to the localisers of the reference database.
    let key = |j: &Job| {
        let uses_db = methods[j.method].config.kind.needs_reference_db();
        (
            j.method,
            uses_db.then_some(j.pair.train),
            j.pair.test,
            j.start,
            batches[j.batch].kidnap,
        )
    };
    let mut unique: Vec<Job> = Vec::new();
    let mut seen = HashMap::new();
    for j in &jobs {
        seen.entry(key(j)).or_insert_with(|| {
            unique.push(*j);
            unique.len() - 1
        });
    }
    let total = unique.len();
    let done = AtomicUsize::new(0);
    p.progress("P3 replays", 0, total);
    let figures: Vec<RunFigures> = pool(p)?.install(|| {
        unique
            .par_iter()
            .map(|j| {
                p.stop_if_cancelled("the replays")?;
                let train = rounds.get(j.pair.train.0, j.pair.train.1);
                let test = rounds.get(j.pair.test.0, j.pair.test.1);
                let kidnap = batches[j.batch]
                    .kidnap
                    .then(|| Kidnap::half_way(test.cycle.len()));
                let m = &methods[j.method];
                let run = replay(
                    &test.round,
                    &test.cycle,
                    &m.config,
                    j.start,
                    kidnap,
                    trial_seed(test.seed, j.start as u64),
                    train.db.clone(),
                )
                .map_err(setup)?;
                p.progress(
                    "P3 replays",
                    done.fetch_add(1, Ordering::Relaxed) + 1,
                    total,
                );
                Ok(RunFigures::of(&run, kidnap))
            })
            .collect::<Result<Vec<_>, ReproduceError>>()
    })?;
    let mut results = Results::default();
    for j in &jobs {
        let f = figures[seen[&key(j)]];
        results
            .cells
            .entry((batches[j.batch].label, methods[j.method].id.clone()))
            .or_default()
            .runs
            .push(f);
    }
    Ok(results)
}

fn pool(p: &Protocol<'_>) -> Result<rayon::ThreadPool, ReproduceError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(p.threads().unwrap_or(0))
        .build()
        .map_err(|e| ReproduceError::Setup {
            message: format!("cannot start the worker threads: {e}"),
        })
}

fn setup(e: swarmslam_envs::trial_setup::SetupError) -> ReproduceError {
    ReproduceError::Setup {
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kidnap_figures_count_scans_from_the_jump() {
        let mut e = vec![1.0; 20];
        e.extend([60.0, 40.0, 3.0, 2.0, 6.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
        let k = kidnap_figures(&e, 20);
        assert_eq!(k.jump_m, 60.0);
        assert_eq!(k.before_m, 1.0);
        assert_eq!(
            k.recovery_scans,
            Some(5),
            "the run of 5 below 5 m starts 5 scans in"
        );
        let never = kidnap_figures(&[1.0, 1.0, 50.0, 50.0], 2);
        assert_eq!(never.recovery_scans, None);
    }
}
