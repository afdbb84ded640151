//! P3 (ALGORITHMS.md §2.11, §2.12, §3.4): the dynamic PSO tracker (`dpso_tracker`) against Monte
//! Carlo localisation (`mcl`) on `district_kidnap.toml`: swarm size, φ0, recovery and the PF
//! baselines without the kidnap in conditions A and B, then the kidnap itself.

use super::protocol::{Protocol, estimator};
use super::report_model::{Outcome, PaperReport, Section, Table, Verdict};
use super::run_statistics::{Paired, index_of, mean_error_per_trial, mean_std, recovery};
use super::table_cells::{MISSING, mean_sd, num, pooled, val};
use super::verdicts::{check, combine, less, not_measured};
use super::{Measured, ReproduceError};
use swarmslam_envs::runner::{RECOVERY_STEPS, RECOVERY_THRESHOLD_M};
use swarmslam_envs::scenario::{Scenario, ScenarioFile};
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::metrics::MetricSummary;
use swarmslam_sim::config::{EventConfig, WeatherCondition, WorldConfig};

/// Rounds per condition (§3.4: 3 per condition; the shipped scenario's trials).
pub const TRIALS: u32 = 3;
/// Condition B's lidar noise σ_0 (m) and dropout probability (§3.4).
pub const CONDITION_B_LIDAR: (f64, f64) = (0.06, 0.05);

/// One estimator of the protocol: id, TOML snippet, and the P3 column it corresponds to.
struct Method {
    id: &'static str,
    snippet: &'static str,
    paper: &'static str,
}

const METHODS: [Method; 9] = [
    Method {
        id: "pso30",
        snippet: "kind = \"dpso_tracker\"\nn_individuals = 30\nphi0 = 1.0",
        paper: "PSO-30",
    },
    Method {
        id: "pso60",
        snippet: "kind = \"dpso_tracker\"\nn_individuals = 60\nphi0 = 1.0",
        paper: "PSO-60",
    },
    Method {
        id: "pso80",
        snippet: "kind = \"dpso_tracker\"\nn_individuals = 80\nphi0 = 1.0",
        paper: "PSO-80, φ0 = 1",
    },
    Method {
        id: "pso100",
        snippet: "kind = \"dpso_tracker\"\nn_individuals = 100\nphi0 = 1.0",
        paper: "PSO-100",
    },
    Method {
        id: "pso80_phi0.005",
        snippet: "kind = \"dpso_tracker\"\nn_individuals = 80\nphi0 = 0.005",
        paper: "PSO-80, φ0 = 0.005",
    },
    Method {
        id: "pso80_norecovery",
        snippet: "kind = \"dpso_tracker\"\nn_individuals = 80\nphi0 = 1.0\nrecovery = false",
        paper: "PSO-80, recovery off",
    },
    Method {
        id: "pf100",
        snippet: "kind = \"mcl\"\nn_particles = 100\nmotion = \"odometry\"",
        paper: "PF-100",
    },
    Method {
        id: "pf300",
        snippet: "kind = \"mcl\"\nn_particles = 300\nmotion = \"odometry\"",
        paper: "PF-300",
    },
    Method {
        id: "pf100_randomwalk",
        snippet: "kind = \"mcl\"\nn_particles = 100\nmotion = \"random_walk\"",
        paper: "PF-100 without odometry (§2.12.6)",
    },
];

/// The estimators of the kidnap run.
const KIDNAP_IDS: [&str; 5] = [
    "pso80",
    "pso80_norecovery",
    "pso80_phi0.005",
    "pf100",
    "pf300",
];

/// P3 Table 2: average error (m) and comparisons per image, by method id.
const TABLE2: [(&str, f64, f64); 6] = [
    ("pso30", 3.34, 16.87),
    ("pso60", 2.51, 23.68),
    ("pso80", 2.42, 27.36),
    ("pso100", 2.39, 30.60),
    ("pf100", 3.95, 40.8),
    ("pf300", 3.39, 62.4),
];

/// P3 Table 4 (S vs S and C vs C rows): error mean, sd and #Cm for PF-100, PF-300, PSO-80 φ0 =
/// 0.005, PSO-80 φ0 = 1.
/// One row of P3 Table 4: the pairing and `(error, sd, #Cm)` of the four methods.
type Table4Row = (&'static str, [(f64, f64, f64); 4]);

const TABLE4: [Table4Row; 3] = [
    (
        "S vs S",
        [
            (3.16, 0.89, 40.0),
            (2.15, 0.29, 60.8),
            (2.03, 0.42, 21.0),
            (2.16, 0.63, 24.2),
        ],
    ),
    (
        "C vs C",
        [
            (3.46, 1.28, 36.5),
            (2.06, 0.56, 55.3),
            (1.45, 0.53, 19.3),
            (1.49, 0.35, 22.7),
        ],
    ),
    (
        "S vs C",
        [
            (3.93, 0.66, 40.4),
            (3.27, 0.27, 60.9),
            (2.91, 0.73, 22.8),
            (2.87, 0.62, 27.1),
        ],
    ),
];

fn configs(s: &Scenario, ids: &[&str]) -> Result<Vec<EstimatorConfig>, ReproduceError> {
    METHODS
        .iter()
        .filter(|m| ids.contains(&m.id))
        .map(|m| estimator(s, m.id, m.snippet))
        .collect()
}

fn no_kidnap(f: &mut ScenarioFile) {
    f.events
        .retain(|e| !matches!(e, EventConfig::Kidnap { .. }));
}

fn condition_b(f: &mut ScenarioFile) {
    no_kidnap(f);
    if let WorldConfig::BuildingLoop(w) = &mut f.world {
        w.condition = WeatherCondition::Cloudy;
    }
    if let Some(l) = &mut f.sensors.lidar {
        l.sigma0 = Some(CONDITION_B_LIDAR.0);
        l.p_drop = Some(CONDITION_B_LIDAR.1);
    }
}

fn kidnap_time(s: &Scenario) -> Option<f64> {
    s.file()
        .events
        .iter()
        .map(|e| match e {
            EventConfig::Kidnap { t, .. } => *t,
        })
        .next()
}

/// Runs the P3 protocol.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let s = p.load("district_kidnap.toml")?;
    let all: Vec<&str> = METHODS.iter().map(|m| m.id).collect();
    let a = p.run("condition A", &s, configs(&s, &all)?, TRIALS, no_kidnap)?;
    let b = p.run("condition B", &s, configs(&s, &all)?, TRIALS, condition_b)?;
    let k = p.run(
        "condition A kidnap",
        &s,
        configs(&s, &KIDNAP_IDS)?,
        TRIALS,
        |_| {},
    )?;
    let t_kidnap = kidnap_time(&s);
    let protocol = format!(
        "`district_kidnap.toml` (260 m loop round a building, 360-beam lidar at 1 Hz, Pioneer \
         3-DX at 0.6 m/s), {} round{} per run (P3: {TRIALS} per condition{}). Three runs: \
         condition A (\"sunny\", as shipped) and condition B (\"cloudy\": `world.condition = \
         \"cloudy\"`, lidar σ_0 = {} m, p_drop = {}) with the kidnap event removed, for the swarm \
         size, φ0, recovery and PF comparisons; then condition A with the shipped kidnap (t = {} \
         s, moved ≈ 50 m ahead on the same straight). The runner records one training round per \
         trial (the route without its events, in the same condition, with independent noise) as \
         the reference database, so condition A corresponds to P3's \"S vs S\" pairing and B to \
         \"C vs C\"; \"S vs C\" (train in A, test in B) is not run. Each estimator starts from \
         global initialisation once per trial, not at every 10th start index of §2.12.4, so a \
         trial's mean error includes one global localisation. P3's error is the mean position \
         error over a run's scans; its \"error variance\" is the variance of that mean over runs.",
        a.trials,
        if a.trials == 1 { "" } else { "s" },
        p.reduction_note(),
        CONDITION_B_LIDAR.0,
        CONDITION_B_LIDAR.1,
        t_kidnap.map_or_else(|| MISSING.to_owned(), |t| format!("{t}")),
    );
    let sections = vec![
        comparison(&a, &b),
        sweeps(&a, &b),
        kidnap(&k, t_kidnap),
        not_reproduced(),
    ];
    Ok(PaperReport {
        paper: p.paper,
        protocol,
        sections,
        runs: vec![a, b, k],
        extra: serde_json::Value::Null,
        wall_s: 0.0,
    })
}

/// P3's error of `id` in `m` as a summary: per trial the mean error over the scans; "pooled" is
/// the mean over trials.
fn err(m: &Measured, id: &str) -> Option<MetricSummary> {
    let i = index_of(&m.result, id)?;
    let per: Vec<f64> = mean_error_per_trial(&m.result, i);
    let (mean, std) = mean_std(&per);
    Some(MetricSummary {
        pooled: mean,
        mean,
        std,
        per_trial: per.iter().map(|v| v.is_finite().then_some(*v)).collect(),
    })
}

/// Variance over trials of the per-trial mean error.
fn variance(m: &Measured, id: &str) -> Option<f64> {
    err(m, id).and_then(|s| s.std).map(|s| s * s)
}

/// Similarity evaluations per scan (per evaluation step) of `id` in `m`, pooled over trials.
fn evals(m: &Measured, id: &str) -> Option<f64> {
    m.summary
        .estimator(id)
        .and_then(|e| e.evals_per_step.as_ref())
        .and_then(|s| s.pooled)
}

fn comparison(a: &Measured, b: &Measured) -> Section {
    let mut s = Section::new("PSO tracker against the particle filter (P3 Tables 2 and 4)");
    let mut t = Table::new(
        "Mean position error per round (mean ± sd over rounds), similarity evaluations per scan, \
         and P3's numbers (SIFT comparisons per image)",
        &[
            "estimator",
            "P3 name",
            "error A (m)",
            "error B (m)",
            "evals / scan A",
            "time / scan A (ms)",
            "P3 error (m)",
            "P3 comparisons / image",
        ],
    );
    for m in &METHODS {
        let paper = TABLE2.iter().find(|r| r.0 == m.id);
        let ea = err(a, m.id);
        let eb = err(b, m.id);
        let time_ms = a
            .summary
            .estimator(m.id)
            .and_then(|e| e.time_per_step_us.pooled)
            .map(|us| us * 10.0 / 1000.0);
        t.push(vec![
            m.id.to_owned(),
            m.paper.to_owned(),
            ea.as_ref()
                .map_or_else(|| MISSING.to_owned(), |e| mean_sd(e.mean, e.std, 2)),
            eb.as_ref()
                .map_or_else(|| MISSING.to_owned(), |e| mean_sd(e.mean, e.std, 2)),
            num(evals(a, m.id), 1),
            num(time_ms, 2),
            paper.map_or_else(|| "—".to_owned(), |r| val(r.1, 2)),
            paper.map_or_else(|| "—".to_owned(), |r| val(r.2, 2)),
        ]);
    }
    s.table(t);
    s.text(
        "The time per scan is the estimator's time per control step × 10 (ten 0.1 s control \
         steps per 1 s scan), so it includes the odometry steps between scans.",
    );
    let mut paper4 = Table::new(
        "P3 Table 4 (mean ± sd over round pairs; #Cm = comparisons per image)",
        &[
            "pairing",
            "PF-100 err (m)",
            "#Cm",
            "PF-300 err (m)",
            "#Cm",
            "PSO-80 φ0 = 0.005 err (m)",
            "#Cm",
            "PSO-80 φ0 = 1 err (m)",
            "#Cm",
        ],
    );
    for (name, row) in TABLE4 {
        let mut cells = vec![name.to_owned()];
        for (e, sd, c) in row {
            cells.push(format!("{e:.2} ± {sd:.2}"));
            cells.push(val(c, 1));
        }
        paper4.push(cells);
    }
    s.table(paper4);
    let mut ours4 = Table::new(
        "Ours in the shape of P3 Table 4 (mean ± sd over rounds; evaluations per scan)",
        &[
            "condition",
            "pf100 err (m)",
            "evals",
            "pf300 err (m)",
            "evals",
            "pso80_phi0.005 err (m)",
            "evals",
            "pso80 err (m)",
            "evals",
        ],
    );
    for (m, name) in [(a, "A (≈ S vs S)"), (b, "B (≈ C vs C)")] {
        let mut cells = vec![name.to_owned()];
        for id in ["pf100", "pf300", "pso80_phi0.005", "pso80"] {
            cells.push(
                err(m, id)
                    .as_ref()
                    .map_or_else(|| MISSING.to_owned(), |e| mean_sd(e.mean, e.std, 2)),
            );
            cells.push(num(evals(m, id), 1));
        }
        ours4.push(cells);
    }
    s.table(ours4);
    let mut acc = Vec::new();
    for m in [a, b] {
        let (o, r) = less(
            "pso80",
            err(m, "pso80").as_ref(),
            "pf100",
            err(m, "pf100").as_ref(),
            2,
        );
        acc.push((o, format!("{}: {r}", m.label)));
        let (o, r) = less(
            "pso80",
            err(m, "pso80").as_ref(),
            "pf300",
            err(m, "pf300").as_ref(),
            2,
        );
        // "At most PF-300's": a tie within the noise satisfies it.
        let o = if o == Outcome::Partly {
            Outcome::Yes
        } else {
            o
        };
        acc.push((o, format!("{} (at most): {r}", m.label)));
    }
    let mut verdicts = vec![combine(
        "PSO-80's average error is at most PF-300's and clearly below PF-100's in every condition",
        acc,
    )];
    verdicts.push(
        match (evals(a, "pso80"), evals(a, "pf100"), evals(a, "pf300")) {
            (Some(p), Some(f1), Some(f3)) => check(
                "Cost: PSO-80 needs about half PF-100's similarity evaluations per scan and well \
             under half PF-300's (P3: 0.6× and 0.4×)",
                p / f1 <= 0.75 && p / f3 < 0.5,
                format!("ratios {:.2}× PF-100, {:.2}× PF-300", p / f1, p / f3),
            ),
            _ => not_measured(
                "Cost: PSO-80 needs about half PF-100's similarity evaluations per scan and well \
             under half PF-300's",
                "no evaluation counts were recorded; the time per scan in the table is the proxy",
            ),
        },
    );
    let pf_beats = |m: &Measured| {
        let (o, _) = less(
            "pf100",
            err(m, "pf100").as_ref(),
            "pso80",
            err(m, "pso80").as_ref(),
            2,
        );
        o == Outcome::Yes
    };
    let rw_text = format!(
        "PF-100 with odometry beats PSO-80 clearly: A {}, B {}; PF-100 without odometry \
         (random walk): A {} m, B {} m against PSO-80 A {} m, B {} m",
        if pf_beats(a) { "yes" } else { "no" },
        if pf_beats(b) { "yes" } else { "no" },
        pooled(err(a, "pf100_randomwalk").as_ref(), 2),
        pooled(err(b, "pf100_randomwalk").as_ref(), 2),
        pooled(err(a, "pso80").as_ref(), 2),
        pooled(err(b, "pso80").as_ref(), 2),
    );
    verdicts.push(Verdict {
        expectation: "PF odometry: if the PF's odometry makes `mcl` beat the PSO, `mcl` without \
                      odometry (random walk) is reported as well (P3's PSO uses no odometry)"
            .to_owned(),
        outcome: Outcome::Yes,
        reason: format!("reported in the table (pf100_randomwalk); {rw_text}"),
    });
    s.verdicts(verdicts);
    s
}

fn sweeps(a: &Measured, b: &Measured) -> Section {
    let mut s = Section::new("Swarm size, φ0 and recovery (P3 Tables 1–3)");
    let mut t = Table::new(
        "Mean error per round and its variance over rounds",
        &[
            "estimator",
            "error A (m)",
            "variance A (m²)",
            "error B (m)",
            "variance B (m²)",
        ],
    );
    for id in [
        "pso30",
        "pso60",
        "pso80",
        "pso100",
        "pso80_phi0.005",
        "pso80_norecovery",
    ] {
        t.push(vec![
            id.to_owned(),
            pooled(err(a, id).as_ref(), 2),
            num(variance(a, id), 3),
            pooled(err(b, id).as_ref(), 2),
            num(variance(b, id), 3),
        ]);
    }
    s.table(t);
    let mut paper = Table::new(
        "P3's numbers: Table 1 (φ0 sweep, sunny vs cloudy; nearest φ0 to ours), Table 3 \
         (recovery ± at N = 80, sunny vs cloudy)",
        &["setting", "P3 avg. error (m)", "P3 error variance"],
    );
    for (name, e, v) in [
        ("φ0 = 0.005 (Table 1)", 2.64, 0.26),
        ("φ0 = 0.96 (Table 1)", 2.41, 0.09),
        ("φ0 = 1.28 (Table 1)", 2.44, 0.07),
        ("recovery on, φ0 = 1 (Table 3)", 2.87, 0.39),
        ("recovery off, φ0 = 1 (Table 3)", 3.55, 3.26),
        ("recovery on, φ0 = 0.005 (Table 3)", 2.91, 0.54),
        ("recovery off, φ0 = 0.005 (Table 3)", 3.46, 2.68),
    ] {
        paper.push(vec![name.to_owned(), val(e, 2), val(v, 2)]);
    }
    s.table(paper);
    let mut size = Vec::new();
    for m in [a, b] {
        let (o, r) = less(
            "pso60",
            err(m, "pso60").as_ref(),
            "pso30",
            err(m, "pso30").as_ref(),
            2,
        );
        size.push((o, format!("{}: {r}", m.label)));
        let e60 = err(m, "pso60").and_then(|e| e.pooled);
        let flat =
            ["pso80", "pso100"]
                .iter()
                .all(|id| match (err(m, id).and_then(|e| e.pooled), e60) {
                    (Some(x), Some(y)) => (x - y).abs() <= 0.15 * y,
                    _ => false,
                });
        size.push((
            if flat { Outcome::Yes } else { Outcome::No },
            format!(
                "{}: flat beyond 60 (pso80 {} m, pso100 {} m within 15 % of pso60 {} m): {}",
                m.label,
                pooled(err(m, "pso80").as_ref(), 2),
                pooled(err(m, "pso100").as_ref(), 2),
                num(e60, 2),
                if flat { "yes" } else { "no" }
            ),
        ));
    }
    let var_cmp = |m: &Measured, x: &str, y: &str| -> (Outcome, String) {
        match (variance(m, x), variance(m, y)) {
            (Some(vx), Some(vy)) => (
                if vx < vy { Outcome::Yes } else { Outcome::No },
                format!("{}: variance {x} {vx:.3} vs {y} {vy:.3} m²", m.label),
            ),
            _ => (
                Outcome::NotMeasured,
                format!("{}: needs at least two rounds for a variance", m.label),
            ),
        }
    };
    let (o_eq, r_eq) = match err(a, "pso80")
        .as_ref()
        .zip(err(a, "pso80_phi0.005").as_ref())
        .and_then(|(x, y)| Paired::of(x, y))
    {
        Some(p) => (
            if p.significant() {
                Outcome::No
            } else {
                Outcome::Yes
            },
            format!(
                "{}: pso80 {:.2} m vs pso80_phi0.005 {:.2} m, paired diff {:.2} ± {:.2} (2 SE): {}",
                a.label,
                p.a,
                p.b,
                p.mean_diff,
                2.0 * p.se,
                if p.significant() {
                    "a clear difference"
                } else {
                    "no clear difference"
                }
            ),
        ),
        None => (Outcome::NotMeasured, format!("{}: no values", a.label)),
    };
    let (o_rec, r_rec) = less(
        "pso80",
        err(b, "pso80").as_ref(),
        "pso80_norecovery",
        err(b, "pso80_norecovery").as_ref(),
        2,
    );
    s.verdicts(vec![
        combine(
            "Swarm size: the error falls with N and flattens beyond about 60",
            size,
        ),
        match (evals(a, "pso30"), evals(a, "pso100")) {
            (Some(e30), Some(e100)) => check(
                "Evaluations per step grow sub-linearly with N (P3: 17 → 31 for N = 30 → 100)",
                e100 / e30 < 100.0 / 30.0,
                format!(
                    "condition A: {e30:.1} → {e100:.1} evaluations per scan, ×{:.2} for ×3.33 \
                     individuals",
                    e100 / e30
                ),
            ),
            _ => not_measured(
                "Evaluations per step grow sub-linearly with N (P3: 17 → 31 for N = 30 → 100)",
                "no evaluation counts were recorded",
            ),
        },
        combine(
            "φ0: values near 1 minimise the error variance; very small φ0 is as accurate on the \
             easy pairing (A) but has the higher variance on the hard one (B)",
            vec![var_cmp(b, "pso80", "pso80_phi0.005"), (o_eq, r_eq)],
        ),
        combine(
            "Recovery: with recovery on, the mean error and especially the error variance are \
             clearly lower on the hard condition (P3: variance 0.39 vs 3.26)",
            vec![
                (o_rec, format!("mean error: {r_rec}")),
                var_cmp(b, "pso80", "pso80_norecovery"),
            ],
        ),
    ]);
    s
}

fn kidnap(k: &Measured, t_kidnap: Option<f64>) -> Section {
    let mut s = Section::new("Kidnapping (P3 §6.1)");
    let Some(tk) = t_kidnap else {
        s.text("The shipped scenario has no kidnap event; nothing to measure.");
        return s;
    };
    let mut t = Table::new(
        format!(
            "Kidnap at t = {tk} s; recovery = error below {RECOVERY_THRESHOLD_M} m for \
             {RECOVERY_STEPS} consecutive scans (§2.12.4), counted in scans from the kidnap"
        ),
        &[
            "estimator",
            "error before (m)",
            "error jump (m)",
            "recovered rounds",
            "recovery (scans)",
            "recovery (s)",
            "mean error whole run (m)",
        ],
    );
    let mut rec_on = None;
    let mut rec_off = None;
    for id in KIDNAP_IDS {
        let Some(i) = index_of(&k.result, id) else {
            continue;
        };
        let r = recovery(&k.result, i);
        let n = r.len();
        let got: Vec<_> = r.iter().flatten().collect();
        let before: Vec<f64> = got.iter().map(|x| x.before_m).collect();
        let jump: Vec<f64> = got.iter().map(|x| x.kidnap.jump_m).collect();
        let steps: Vec<f64> = got
            .iter()
            .filter_map(|x| x.kidnap.steps.map(|v| v as f64))
            .collect();
        let secs: Vec<f64> = got.iter().filter_map(|x| x.kidnap.recovery_s).collect();
        let (bm, bs) = mean_std(&before);
        let (jm, js) = mean_std(&jump);
        let (sm, ss) = mean_std(&steps);
        let (tm, ts) = mean_std(&secs);
        let recovered = steps.len();
        if id == "pso80" {
            rec_on = Some((recovered, n, sm, bm, jm));
        }
        if id == "pso80_norecovery" {
            rec_off = Some((recovered, n, sm));
        }
        t.push(vec![
            id.to_owned(),
            mean_sd(bm, bs, 2),
            mean_sd(jm, js, 1),
            format!("{recovered} / {n}"),
            mean_sd(sm, ss, 1),
            mean_sd(tm, ts, 1),
            pooled(err(k, id).as_ref(), 2),
        ]);
    }
    s.table(t);
    s.text(
        "P3 reports an average error jump of about 68 m (roughly the cross-loop distance of its \
         route). The shipped kidnap moves the robot about 50 m ahead on the same straight, so the \
         expected jump here is about 50 m.",
    );
    let mut verdicts = Vec::new();
    match rec_on {
        Some((recovered, n, steps, _before, jump)) => {
            let jump_ok = jump.is_some_and(|j| j > 25.0);
            let back = recovered == n && n > 0 && steps.is_some_and(|s| s <= 100.0);
            verdicts.push(combine(
                "Kidnapping: the error jumps to about the kidnap distance, then returns to the \
                 pre-kidnap level within tens of steps (pso80, recovery on)",
                vec![
                    (
                        if jump_ok { Outcome::Yes } else { Outcome::No },
                        format!("jump {} m (expected ≈ 50 m)", num(jump, 1)),
                    ),
                    (
                        if back { Outcome::Yes } else { Outcome::No },
                        format!(
                            "recovered in {recovered} of {n} rounds, after {} scans on average \
                             (\"tens of steps\": ≤ 100)",
                            num(steps, 1)
                        ),
                    ),
                ],
            ));
        }
        None => verdicts.push(not_measured("Kidnapping recovery", "pso80 was not run")),
    }
    if let Some((recovered, n, steps)) = rec_off {
        verdicts.push(Verdict {
            expectation: "Without recovery the tracker may never return".to_owned(),
            outcome: Outcome::Yes,
            reason: format!(
                "a \"may\" statement: observed {recovered} of {n} rounds recovered without the \
                 recovery phase (mean {} scans)",
                num(steps, 1)
            ),
        });
    }
    s.verdicts(verdicts);
    s
}

fn not_reproduced() -> Section {
    let mut s = Section::new("Not reproduced here");
    s.verdicts(vec![
        not_measured(
            "Virtual speed: adaptive v0 keeps the error roughly flat for speed factors ¼ to 4; \
             fixed v0 fails at 3–4×",
            "needs scans presented repeatedly or decimated (§2.12.4), which the runner does not \
             do; the shipped scenario runs at 1×",
        ),
        not_measured(
            "Full φ0 sweep {0.005 … 1.60} (Table 1)",
            "only φ0 = 0.005 and 1 are run, to keep the protocol within the time budget",
        ),
    ]);
    s
}
