//! P4 (docs/protocols.md#p4): the firefly algorithm against PSO — the benchmark table
//! (P4 Table I shape) and grid scan-matching SLAM on `scan_matching.toml` (case TR as shipped,
//! case T by override), with iteration and agent sweeps.

use super::protocol::{Protocol, estimator};
use super::report_model::{Outcome, PaperReport, Section, Table, Verdict};
use super::run_statistics::{index_of, mean_std};
use super::table_cells::{num, over_trials, pooled, sci, val};
use super::verdicts::{check, combine, less, not_measured};
use super::{Measured, ReproduceError};
use swarmslam_envs::scenario::{Scenario, ScenarioFile};
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::optim::{Benchmark, ComparisonRow, compare_on, render_table};
use swarmslam_sim::config::{RouteConfig, ScriptSegment};

/// Benchmark runs per optimiser and function (docs/protocols.md#p4, D25).
pub const BENCHMARK_RUNS: u32 = 30;
/// Agents and iterations of the benchmarks and of the scan matcher (docs/protocols.md#p4).
pub const AGENTS: usize = 100;
/// Iterations K (docs/protocols.md#p4).
pub const ITERATIONS: usize = 500;
/// Trials per scan-matching configuration (docs/protocols.md#p4, D).
pub const TRIALS: u32 = 10;
/// Trials of each sweep configuration (docs/protocols.md#p4, D: 10).
pub const SWEEP_TRIALS: u32 = 10;
/// Base seed of the benchmark runs (run r uses seed + r).
pub const BENCHMARK_SEED: u64 = 1;
/// Iteration sweep at 40 agents (docs/protocols.md#p4 grid).
pub const SWEEP_ITERATIONS: [usize; 7] = [5, 10, 20, 50, 100, 200, 500];
/// Agent sweep at 500 iterations (docs/protocols.md#p4 grid; m = 40, K = 500 is shared with the iteration sweep
/// and run once).
pub const SWEEP_AGENTS: [usize; 7] = [5, 10, 20, 40, 60, 80, 100];

/// The functions of P4 Table I with P4's execution time per run (s): PSO, FA.
const TABLE1: [(&str, f64, f64); 4] = [
    ("sphere", 0.1, 0.45),
    ("matyas", 0.4, 2.88),
    ("schaffer_n2", 0.5, 7.49),
    ("michalewicz", 0.16, 0.76),
];

/// Runs the P4 protocol.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let runs = p.trials(BENCHMARK_RUNS) as usize;
    let mut rows = Vec::new();
    for (f, _, _) in TABLE1 {
        p.stop_if_cancelled("the optimiser benchmarks")?;
        let b = Benchmark::by_name(f, 2)?;
        rows.push(compare_on(
            &b,
            &["pso", "fa"],
            AGENTS,
            ITERATIONS,
            runs,
            BENCHMARK_SEED,
        )?);
    }
    p.stop_if_cancelled("the parameter sweeps")?;
    let (pso_sweep, fa_sweep) = super::p4_parameter_sweeps::run(runs)?;
    let s = p.load("scan_matching.toml")?;
    let matchers = |s: &Scenario| -> Result<Vec<EstimatorConfig>, ReproduceError> {
        ["pso", "fa"]
            .iter()
            .map(|o| {
                estimator(
                    s,
                    &format!("grid_{o}"),
                    &format!(
                        "kind = \"grid_scanmatch_slam\"\noptimizer = \"{o}\"\nagents = {AGENTS}\niterations = {ITERATIONS}"
                    ),
                )
            })
            .collect()
    };
    let tr = p.run("case TR", &s, matchers(&s)?, TRIALS, |_| {})?;
    let t = p.run("case T", &s, matchers(&s)?, TRIALS, case_t)?;
    let mut sweep = Vec::new();
    for o in ["pso", "fa"] {
        for (m, k) in sweep_configs() {
            sweep.push(estimator(
                &s,
                &format!("{o}_m{m}_k{k}"),
                &format!(
                    "kind = \"grid_scanmatch_slam\"\noptimizer = \"{o}\"\nagents = {m}\niterations = {k}"
                ),
            )?);
        }
    }
    let sw = p.run("case T sweeps", &s, sweep, p.trials(SWEEP_TRIALS), case_t)?;
    let probe_trials = p.trials(SWEEP_TRIALS);
    let objective_log = super::p4_objective_bias::run(p, &p.edited(&s, case_t)?, probe_trials)?;
    let protocol = format!(
        "Benchmarks: sphere, Matyas (a = 0.26, D25), Schaffer N.2 and Michalewicz on [0, 10]² \
         (D25), d = 2, m = {AGENTS} agents, K = {ITERATIONS} iterations, {runs} runs per optimiser \
         (docs/protocols.md#p4: {BENCHMARK_RUNS}{}), PSO w = 0.729, c1 = c2 = 1.4955, FA β0 = 0.2, γ = 6.5, α = \
         U(0,1), timed one run at a time on one thread; parameter sweeps on the sphere over the docs/protocols.md#p4 \
         grids (PSO 27 settings of (w, c1, c2), FA 24 of (β0, γ, α)) with the same runs and \
         seeds. Scan matching: `scan_matching.toml` (room \
         10 × 8 m with four boxes, 360-beam lidar, σ = 0.02 m, 10 Hz, 2 cm grid, no odometry), \
         case TR as shipped and case T by override (start (2, 4, 0), 3 m along +x at 0.2 m/s), \
         PSO and FA with m = {AGENTS}, K = {ITERATIONS}, {} trial{} per case (docs/protocols.md#p4: {TRIALS}{}); \
         sweeps on case T with {} trial{} per configuration (docs/protocols.md#p4: {SWEEP_TRIALS}{}) over the \
         docs/protocols.md#p4 grids: iterations {SWEEP_ITERATIONS:?} at 40 agents and agents {SWEEP_AGENTS:?} at \
         500 iterations ({} distinct configurations per optimiser); the objective log on case T \
         with the same trial count for {} settings.",
        p.reduction_note(),
        tr.trials,
        if tr.trials == 1 { "" } else { "s" },
        p.reduction_note(),
        sw.trials,
        if sw.trials == 1 { "" } else { "s" },
        p.reduction_note(),
        sweep_configs().len(),
        super::p4_objective_bias::CONFIGS.len(),
    );
    let extra = serde_json::json!({
        "benchmarks": rows.iter().flatten().collect::<Vec<_>>(),
        "parameter_sweeps": { "pso": &pso_sweep, "fa": &fa_sweep },
    });
    let sections = vec![
        benchmarks(&rows),
        super::p4_parameter_sweeps::section(&pso_sweep, &fa_sweep),
        scan_matching(&t, &tr),
        sweeps(&sw),
        super::p4_objective_bias::section(&objective_log, probe_trials),
    ];
    Ok(PaperReport {
        paper: p.paper,
        protocol,
        sections,
        runs: vec![tr, t, sw],
        extra,
        figures: Vec::new(),
        data_files: vec![(
            "objective_log.csv".to_owned(),
            super::p4_objective_bias::csv(&objective_log),
        )],
        wall_s: 0.0,
    })
}

/// The distinct `(agents, iterations)` of both sweeps, iteration sweep first.
fn sweep_configs() -> Vec<(usize, usize)> {
    let mut c: Vec<(usize, usize)> = SWEEP_ITERATIONS.iter().map(|k| (40, *k)).collect();
    for m in SWEEP_AGENTS {
        if !c.contains(&(m, 500)) {
            c.push((m, 500));
        }
    }
    c
}

/// Case T (docs/protocols.md#p4): from (2, 4, 0) straight along +x for 3 m at 0.2 m/s.
fn case_t(f: &mut ScenarioFile) {
    f.start.position = [2.0, 4.0];
    f.start.heading_deg = 0.0;
    f.route = RouteConfig::Script {
        segments: vec![ScriptSegment {
            duration: 15.0,
            v: 0.2,
            w: 0.0,
        }],
    };
}

fn benchmarks(rows: &[Vec<ComparisonRow>]) -> Section {
    let mut s = Section::new("Optimiser benchmarks (P4 Table I)");
    let mut t = Table::new(
        "Final best value over the runs and mean execution time per run; P4 Table I gives only \
         the times",
        &[
            "function",
            "algorithm",
            "best",
            "median",
            "mean ± sd",
            "evals / run",
            "time / run (s)",
            "P4 time / run (s)",
            "FA / PSO time (ours)",
            "FA / PSO time (P4)",
        ],
    );
    let mut faster = Vec::new();
    let mut quality = Vec::new();
    let mut michalewicz = None;
    for (f, r) in TABLE1.iter().zip(rows) {
        let (Some(pso), Some(fa)) = (
            r.iter().find(|x| x.algorithm == "pso"),
            r.iter().find(|x| x.algorithm == "fa"),
        ) else {
            continue;
        };
        let ratio = fa.mean_time_s / pso.mean_time_s;
        for (row, paper) in [(pso, f.1), (fa, f.2)] {
            t.push(vec![
                f.0.to_owned(),
                row.algorithm.clone(),
                sci(row.best),
                sci(row.median),
                format!("{} ± {}", sci(row.mean), sci(row.std)),
                val(row.evaluations_per_run, 0),
                val(row.mean_time_s, 4),
                val(paper, 2),
                val(ratio, 1),
                val(f.2 / f.1, 1),
            ]);
        }
        faster.push((
            if ratio >= 2.0 {
                Outcome::Yes
            } else if ratio > 1.0 {
                Outcome::Partly
            } else {
                Outcome::No
            },
            format!("{}: FA/PSO = {:.1}× (P4 {:.1}×)", f.0, ratio, f.2 / f.1),
        ));
        if f.0 == "michalewicz" {
            michalewicz = Some((pso.median, fa.median));
        } else {
            quality.push((
                if pso.median <= fa.median {
                    Outcome::Yes
                } else {
                    Outcome::No
                },
                format!(
                    "{}: median PSO {} vs FA {}",
                    f.0,
                    sci(pso.median),
                    sci(fa.median)
                ),
            ));
        }
    }
    s.table(t);
    let mut text = String::from("The library's own rendering (`swarmslam optimize`):\n\n```text\n");
    for r in rows {
        text.push_str(&render_table(r));
        text.push('\n');
    }
    text.push_str("```");
    s.text(text);
    let mut verdicts = vec![
        combine(
            "PSO is faster than FA on every function, by a factor of several (P4: 4.5–15×); yes \
             = at least 2×, partly = faster by less",
            faster,
        ),
        combine(
            "PSO's best value after K iterations (median over runs) is better than or equal to \
             FA's on sphere, Matyas and Schaffer N.2",
            quality,
        ),
    ];
    verdicts.push(match michalewicz {
        Some((p, f)) => check(
            "On Michalewicz, FA's median best value is better than or equal to PSO's",
            f <= p,
            format!("median FA {} vs PSO {}", sci(f), sci(p)),
        ),
        None => not_measured("On Michalewicz, FA ≤ PSO", "the benchmark did not run"),
    });
    s.verdicts(verdicts);
    s
}

/// Final position error of estimator `id` per trial, metres.
fn final_errors(m: &Measured, id: &str) -> Vec<f64> {
    let Some(i) = index_of(&m.result, id) else {
        return Vec::new();
    };
    m.result
        .trials
        .iter()
        .filter_map(|t| t.position_errors(i).last())
        .collect()
}

/// Time per scan of `id` in milliseconds (10 Hz scans, one per control step).
fn ms_per_scan(m: &Measured, id: &str) -> Option<f64> {
    m.summary
        .estimator(id)
        .and_then(|e| e.time_per_step_us.pooled)
        .map(|us| us / 1000.0)
}

fn scan_matching(t: &Measured, tr: &Measured) -> Section {
    let mut s = Section::new("Grid scan-matching SLAM (P4 Figs. 12–14: plots only, no numbers)");
    let mut tab = Table::new(
        "Pooled trajectory RMSE over trials and scans; final position error mean ± sd; time per \
         scan inside the estimator",
        &[
            "case",
            "optimiser",
            "position RMSE (m)",
            "per trial (m)",
            "final error (m)",
            "heading RMSE (°)",
            "evals / scan",
            "time / scan (ms)",
        ],
    );
    let mut drift = Vec::new();
    let mut speed = Vec::new();
    let mut acc = Vec::new();
    for (m, length) in [(t, 3.0), (tr, 4.0)] {
        for id in ["grid_pso", "grid_fa"] {
            let e = m.summary.estimator(id);
            let fe = final_errors(m, id);
            let (fm, fs) = mean_std(&fe);
            tab.push(vec![
                m.label.clone(),
                id.trim_start_matches("grid_").to_owned(),
                pooled(e.map(|e| &e.position_rmse_m), 4),
                over_trials(e.map(|e| &e.position_rmse_m), 4),
                super::table_cells::mean_sd(fm, fs, 4),
                pooled(e.map(|e| &e.heading_rmse_deg), 3),
                pooled(e.and_then(|e| e.evals_per_step.as_ref()), 0),
                num(ms_per_scan(m, id), 2),
            ]);
            let small = fm.is_some_and(|f| f <= 0.05 * length);
            drift.push((
                if small { Outcome::Yes } else { Outcome::No },
                format!(
                    "{} {id}: final error {} m over {length} m of path",
                    m.label,
                    num(fm, 3)
                ),
            ));
        }
        let (p, f) = (ms_per_scan(m, "grid_pso"), ms_per_scan(m, "grid_fa"));
        let ratio = p.zip(f).map(|(p, f)| f / p);
        speed.push((
            match ratio {
                Some(r) if r >= 2.0 => Outcome::Yes,
                Some(r) if r > 1.0 => Outcome::Partly,
                Some(_) => Outcome::No,
                None => Outcome::NotMeasured,
            },
            format!("{}: FA/PSO time per scan {}×", m.label, num(ratio, 1)),
        ));
        let pos = |id: &str| m.summary.estimator(id).map(|e| &e.position_rmse_m);
        let p = less("grid_pso", pos("grid_pso"), "grid_fa", pos("grid_fa"), 4);
        acc.push(format!(
            "{}: {} — {}",
            m.label,
            p.reason,
            match p.outcome {
                Outcome::Yes => "PSO more accurate",
                _ if p.clearly_reversed => "FA more accurate",
                _ => "no clear difference",
            }
        ));
    }
    s.table(tab);
    s.verdicts(vec![
        combine(
            "Both optimisers track the translation runs with small drift (final error ≤ 5 % of \
             the path length)",
            drift,
        ),
        combine(
            "PSO's time per scan is several times lower than FA's at equal m and K (yes = at \
             least 2×)",
            speed,
        ),
        Verdict {
            expectation: "No accuracy ordering is required (P4's own results conflict): report \
                          which one is more accurate in each case"
                .to_owned(),
            outcome: Outcome::Yes,
            reason: acc.join("; "),
        },
        not_measured(
            "Whether FA's accuracy advantage (if any) survives at an equal wall-clock budget",
            "needs runs with iteration counts matched to equal time; the sweeps below give \
             accuracy against iterations and agents, and the table above the time per scan",
        ),
    ]);
    s
}

fn sweeps(sw: &Measured) -> Section {
    let mut s = Section::new("Iteration and agent sweeps (case T)");
    let mut tab = Table::new(
        format!(
            "Pooled position RMSE over {} trial(s) and time per scan",
            sw.trials
        ),
        &[
            "optimiser",
            "agents",
            "iterations",
            "position RMSE (m)",
            "final error (m)",
            "time / scan (ms)",
        ],
    );
    let mut parts = Vec::new();
    for o in ["pso", "fa"] {
        let mut series = Vec::new();
        let configs = SWEEP_ITERATIONS
            .iter()
            .map(|k| (40, *k))
            .chain(SWEEP_AGENTS.iter().map(|m| (*m, 500)));
        for (m, k) in configs {
            let id = format!("{o}_m{m}_k{k}");
            let e = sw.summary.estimator(&id);
            let (fm, _) = mean_std(&final_errors(sw, &id));
            tab.push(vec![
                o.to_owned(),
                m.to_string(),
                k.to_string(),
                pooled(e.map(|e| &e.position_rmse_m), 4),
                num(fm, 4),
                num(ms_per_scan(sw, &id), 2),
            ]);
            series.push(((m, k), e.and_then(|e| e.position_rmse_m.pooled)));
        }
        let value = |m: usize, k: usize| series.iter().find(|s| s.0 == (m, k)).and_then(|s| s.1);
        let its = (value(40, 5), value(40, 500));
        let ags = (value(5, 500), value(100, 500));
        for (what, (lo, hi)) in [
            ("iterations 5 → 500 at 40 agents", its),
            ("agents 5 → 100 at 500 iterations", ags),
        ] {
            parts.push((
                match (lo, hi) {
                    (Some(a), Some(b)) if b < a => Outcome::Yes,
                    (Some(_), Some(_)) => Outcome::No,
                    _ => Outcome::NotMeasured,
                },
                format!("{o}, {what}: RMSE {} → {} m", num(lo, 4), num(hi, 4)),
            ));
        }
    }
    s.table(tab);
    s.verdicts(vec![combine(
        "The pose error falls with iterations and with agents, and saturates (judged on the \
             ends of each sweep; f(z*) against the objective at the true increment is in the next section)",
        parts,
    )]);
    s
}
