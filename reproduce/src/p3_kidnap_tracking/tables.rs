//! The P3 sections of the report: the PSO tracker against the particle filters (P3 Tables 2 and
//! 4), swarm size, φ0 and recovery (Tables 1–3), the kidnap (§6.1), and what is not reproduced.

use super::experiment::{Cell, Results};
use super::methods::{Method, PHI0_SWEEP, TABLE1, pso80_id};
use super::{BASELINE_IDS, PAIRINGS, SWARM_SIZE_IDS, TABLE4_IDS};
use crate::report_model::{Outcome, Section, Table, Verdict};
use crate::run_statistics::{Paired, mean_std};
use crate::table_cells::{MISSING, mean_sd, num, val};
use crate::verdicts::{check, combine, less, not_measured};
use swarmslam_envs::runner::{RECOVERY_STEPS, RECOVERY_THRESHOLD_M};
use swarmslam_estimators::metrics::MetricSummary;

/// P3 Table 2: average error (m) and comparisons per image, by method id.
const TABLE2: [(&str, f64, f64); 6] = [
    ("pso30", 3.34, 16.87),
    ("pso60", 2.51, 23.68),
    ("pso80", 2.42, 27.36),
    ("pso100", 2.39, 30.60),
    ("pf100", 3.95, 40.8),
    ("pf300", 3.39, 62.4),
];

/// One row of P3 Table 4: the pairing and `(error, sd, #Cm)` of PF-100, PF-300, PSO-80 φ0 =
/// 0.005 and PSO-80 φ0 = 1.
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

/// P3 Table 3: (recovery, φ0) → (average error, error variance), S vs C.
const TABLE3: [(bool, f64, f64, f64); 4] = [
    (true, 1.0, 2.87, 0.39),
    (false, 1.0, 3.55, 3.26),
    (true, 0.005, 2.91, 0.54),
    (false, 0.005, 3.46, 2.68),
];

fn err(r: &Results, batch: &str, id: &str) -> Option<MetricSummary> {
    r.cell(batch, id).map(Cell::error)
}

fn err_cell(r: &Results, batch: &str, id: &str) -> String {
    err(r, batch, id).map_or_else(|| MISSING.to_owned(), |e| mean_sd(e.mean, e.std, 2))
}

fn evals(r: &Results, batch: &str, id: &str) -> Option<f64> {
    r.cell(batch, id).and_then(Cell::evals)
}

fn variance(r: &Results, batch: &str, id: &str) -> Option<f64> {
    r.cell(batch, id).and_then(Cell::variance)
}

/// PSO trackers, particle filters and `amcl` on the exemplary pair (P3 Table 2), with P3's
/// numbers and the cost verdict.
pub fn comparison(r: &Results, batch: &str, methods: &[Method]) -> Section {
    let mut s = Section::new("PSO tracker against the particle filters (P3 Table 2)");
    let mut t = Table::new(
        format!(
            "{batch} (train sunny round 1, test cloudy round 1): mean error per run (mean ± sd \
             over runs), its variance, evaluations and median estimator time per scan, and P3's \
             numbers (SIFT comparisons per image)"
        ),
        &[
            "estimator",
            "P3 name",
            "error (m)",
            "variance (m²)",
            "evals / scan",
            "time / scan (ms)",
            "P3 error (m)",
            "P3 comparisons / image",
        ],
    );
    for id in SWARM_SIZE_IDS.into_iter().chain(BASELINE_IDS) {
        let paper = methods
            .iter()
            .find(|m| m.id == id)
            .map_or(MISSING, |m| m.paper.as_str());
        let p3 = TABLE2.iter().find(|row| row.0 == id);
        t.push(vec![
            id.to_owned(),
            paper.to_owned(),
            err_cell(r, batch, id),
            num(variance(r, batch, id), 3),
            num(evals(r, batch, id), 1),
            num(r.cell(batch, id).and_then(Cell::ms), 2),
            p3.map_or_else(|| "—".to_owned(), |row| val(row.1, 2)),
            p3.map_or_else(|| "—".to_owned(), |row| val(row.2, 2)),
        ]);
    }
    s.table(t);
    s.text(
        "The time per scan is the median over runs of the estimator's time in all its step calls \
         (the ten 0.1 s control steps and the scan) divided by the scans, on a shared machine. \
         Evaluations are reference-scan similarities for the PSO trackers and `mcl`, and \
         particle weightings (one per particle and update) for `amcl`, which is a different \
         unit: its cost is in the time column.",
    );
    let mut verdicts = vec![match (
        evals(r, batch, "pso80"),
        evals(r, batch, "pf100"),
        evals(r, batch, "pf300"),
    ) {
        (Some(p), Some(f1), Some(f3)) => check(
            "Cost: PSO-80 needs about half PF-100's similarity evaluations per scan and well \
                 under half PF-300's (P3: 0.6× and 0.4×)",
            p / f1 <= 0.75 && p / f3 < 0.5,
            format!("ratios {:.2}× PF-100, {:.2}× PF-300", p / f1, p / f3),
        ),
        _ => not_measured(
            "Cost: PSO-80 needs about half PF-100's similarity evaluations per scan",
            "no evaluation counts were recorded",
        ),
    }];
    let pf_first = less(
        "pf100",
        err(r, batch, "pf100").as_ref(),
        "pso80",
        err(r, batch, "pso80").as_ref(),
        2,
    );
    verdicts.push(Verdict {
        expectation: "PF odometry: if the PF's odometry makes `mcl` beat the PSO, `mcl` without \
                      odometry (random walk) is reported as well (P3's PSO uses no odometry)"
            .to_owned(),
        outcome: Outcome::Yes,
        reason: format!(
            "reported (pf100_randomwalk {} m); PF-100 with odometry beats PSO-80 clearly: {} \
             ({})",
            num(err(r, batch, "pf100_randomwalk").and_then(|e| e.mean), 2),
            if pf_first.outcome == Outcome::Yes {
                "yes"
            } else {
                "no"
            },
            pf_first.reason
        ),
    });
    s.verdicts(verdicts);
    s
}

/// P3 Table 4 beside ours over all ordered pairs of each pairing, and the accuracy verdict.
pub fn table4(r: &Results) -> Section {
    let mut s = Section::new("All round pairs (P3 Table 4)");
    let mut paper4 = Table::new(
        "P3 Table 4 (mean ± sd; #Cm = comparisons per image)",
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
    let mut head = vec!["pairing".to_owned()];
    for id in TABLE4_IDS {
        head.push(format!("{id} err (m)"));
        head.push("evals".to_owned());
    }
    let head: Vec<&str> = head.iter().map(String::as_str).collect();
    let mut ours = Table::new(
        "Ours: mean error per run (mean ± sd over all runs of the pairing) and evaluations per scan",
        &head,
    );
    for (label, _, _) in PAIRINGS {
        let mut cells = vec![label.to_owned()];
        for id in TABLE4_IDS {
            cells.push(err_cell(r, label, id));
            cells.push(num(evals(r, label, id), 1));
        }
        ours.push(cells);
    }
    s.table(ours);
    s.text(
        "A paired comparison below is over runs (pair × start): runs that share a test round are \
         correlated, so its standard error is optimistic.",
    );
    let mut acc = Vec::new();
    for (label, _, _) in PAIRINGS {
        acc.push(
            less(
                "pso80",
                err(r, label, "pso80").as_ref(),
                "pf100",
                err(r, label, "pf100").as_ref(),
                2,
            )
            .labelled(label),
        );
        let mut at_most = less(
            "pso80",
            err(r, label, "pso80").as_ref(),
            "pf300",
            err(r, label, "pf300").as_ref(),
            2,
        )
        .labelled(&format!("{label} (at most)"));
        // "At most PF-300's": a tie within the noise satisfies it.
        if at_most.outcome == Outcome::Partly {
            at_most.outcome = Outcome::Yes;
        }
        acc.push(at_most);
    }
    s.verdicts(vec![combine(
        "PSO-80's average error is at most PF-300's and clearly below PF-100's in every pairing",
        acc,
    )]);
    s
}

/// Swarm size, the φ0 sweep and the recovery ablation on the exemplary pair (P3 Tables 1–3).
pub fn sweeps(r: &Results, batch: &str) -> Section {
    let mut s = Section::new("Swarm size, φ0 and recovery (P3 Tables 1–3)");
    let mut phi = Table::new(
        format!("φ0 sweep with recovery, N = 80, {batch} (P3 Table 1)"),
        &[
            "φ0",
            "error (m)",
            "variance (m²)",
            "evals / scan",
            "P3 error (m)",
            "P3 variance",
        ],
    );
    for (&v, (pe, pv)) in PHI0_SWEEP.iter().zip(TABLE1) {
        let id = pso80_id(v, true);
        phi.push(vec![
            format!("{v}"),
            err_cell(r, batch, &id),
            num(variance(r, batch, &id), 3),
            num(evals(r, batch, &id), 1),
            val(pe, 2),
            val(pv, 2),
        ]);
    }
    phi.push(vec![
        "1 (pso80)".to_owned(),
        err_cell(r, batch, "pso80"),
        num(variance(r, batch, "pso80"), 3),
        num(evals(r, batch, "pso80"), 1),
        "—".to_owned(),
        "—".to_owned(),
    ]);
    s.table(phi);
    let mut rec = Table::new(
        format!("Recovery on/off, N = 80, {batch} (P3 Table 3)"),
        &[
            "recovery / φ0",
            "error (m)",
            "variance (m²)",
            "P3 error (m)",
            "P3 variance",
        ],
    );
    for (on, v, pe, pv) in TABLE3 {
        let id = pso80_id(v, on);
        rec.push(vec![
            format!("{}/{v}", if on { "+" } else { "−" }),
            err_cell(r, batch, &id),
            num(variance(r, batch, &id), 3),
            val(pe, 2),
            val(pv, 2),
        ]);
    }
    s.table(rec);

    let mut size = Vec::new();
    let e = |id: &str| err(r, batch, id);
    size.push(less(
        "pso60",
        e("pso60").as_ref(),
        "pso30",
        e("pso30").as_ref(),
        2,
    ));
    let e60 = e("pso60").and_then(|x| x.mean);
    let flat = ["pso80", "pso100"]
        .iter()
        .all(|id| match (e(id).and_then(|x| x.mean), e60) {
            (Some(x), Some(y)) => (x - y).abs() <= 0.15 * y,
            _ => false,
        });
    size.push(
        (
            if flat { Outcome::Yes } else { Outcome::No },
            format!(
                "flat beyond 60 (pso80 {} m, pso100 {} m within 15 % of pso60 {} m): {}",
                num(e("pso80").and_then(|x| x.mean), 2),
                num(e("pso100").and_then(|x| x.mean), 2),
                num(e60, 2),
                if flat { "yes" } else { "no" }
            ),
        )
            .into(),
    );
    // The φ0 whose runs vary least, and whether it lies near 1 (0.64 … 1.6).
    let vars: Vec<(f64, Option<f64>)> = PHI0_SWEEP
        .iter()
        .map(|&v| (v, variance(r, batch, &pso80_id(v, true))))
        .collect();
    let best = vars
        .iter()
        .filter_map(|(v, x)| x.map(|x| (*v, x)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let phi_verdict = match best {
        Some((v, x)) => check(
            "φ0: values near 1 minimise the error variance (P3 Table 1: least at 1.28, 0.07 m²)",
            (0.64..=1.6).contains(&v),
            format!("least variance at φ0 = {v} ({x:.3} m²)"),
        ),
        None => not_measured(
            "φ0: values near 1 minimise the error variance",
            "no variances",
        ),
    };
    let easy = match err(r, "S vs S", "pso80")
        .as_ref()
        .zip(err(r, "S vs S", "pso80_phi0.005").as_ref())
        .and_then(|(a, b)| Paired::of(a, b))
    {
        Some(p) => (
            if p.significant() {
                Outcome::No
            } else {
                Outcome::Yes
            },
            format!(
                "S vs S: pso80 {:.2} m vs pso80_phi0.005 {:.2} m, paired diff {:.2} ± {:.2} (2 SE): {}",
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
        None => (Outcome::NotMeasured, "S vs S: no values".to_owned()),
    };
    let hard = match (
        variance(r, batch, "pso80"),
        variance(r, batch, "pso80_phi0.005"),
    ) {
        (Some(a), Some(b)) => (
            if b > a { Outcome::Yes } else { Outcome::No },
            format!("{batch}: variance φ0 = 0.005 {b:.3} vs φ0 = 1 {a:.3} m²"),
        ),
        _ => (Outcome::NotMeasured, format!("{batch}: no variances")),
    };
    let mean_rec = less(
        "pso80",
        e("pso80").as_ref(),
        "pso80_norecovery",
        e("pso80_norecovery").as_ref(),
        2,
    )
    .labelled("mean error");
    let var_rec = match (
        variance(r, batch, "pso80"),
        variance(r, batch, "pso80_norecovery"),
    ) {
        (Some(a), Some(b)) => (
            if a < b { Outcome::Yes } else { Outcome::No },
            format!("variance with recovery {a:.3} vs without {b:.3} m²"),
        ),
        _ => (Outcome::NotMeasured, "no variances".to_owned()),
    };
    s.verdicts(vec![
        combine(
            "Swarm size: the error falls with N and flattens beyond about 60",
            size,
        ),
        match (evals(r, batch, "pso30"), evals(r, batch, "pso100")) {
            (Some(a), Some(b)) => check(
                "Evaluations per step grow sub-linearly with N (P3: 17 → 31 for N = 30 → 100)",
                b / a < 100.0 / 30.0,
                format!(
                    "{a:.1} → {b:.1} evaluations per scan, ×{:.2} for ×3.33 individuals",
                    b / a
                ),
            ),
            _ => not_measured(
                "Evaluations per step grow sub-linearly with N",
                "no evaluation counts were recorded",
            ),
        },
        phi_verdict,
        combine(
            "φ0: very small φ0 is as accurate in simple rounds (S vs S) but varies more on the \
             hard pairing (S vs C)",
            vec![easy, hard],
        ),
        combine(
            "Recovery: with recovery on, the mean error and especially the error variance are \
             lower (P3 Table 3: variance 0.39 vs 3.26)",
            vec![mean_rec, var_rec.into()],
        ),
    ]);
    s
}

/// The kidnapped runs: error before the jump, the jump, and recovery.
pub fn kidnap(r: &Results, batch: &str, k: usize) -> Section {
    let mut s = Section::new("Kidnapping (P3 §6.1)");
    let mut t = Table::new(
        format!(
            "After k/2 = {} scans the test index jumps by k/2 (half the loop), exemplary pair; \
             recovery = error below {RECOVERY_THRESHOLD_M} m for {RECOVERY_STEPS} consecutive \
             scans (docs/estimators.md#kidnap-recovery), counted in scans from the jump",
            k / 2
        ),
        &[
            "estimator",
            "error before (m)",
            "error jump (m)",
            "recovered runs",
            "recovery (scans)",
            "mean error whole run (m)",
        ],
    );
    let mut pso = None;
    let mut pso_off = None;
    for id in super::KIDNAP_IDS {
        let Some(cell) = r.cell(batch, id) else {
            continue;
        };
        let ks: Vec<_> = cell.runs.iter().filter_map(|x| x.kidnap).collect();
        let before: Vec<f64> = ks.iter().map(|x| x.before_m).collect();
        let jump: Vec<f64> = ks.iter().map(|x| x.jump_m).collect();
        let steps: Vec<f64> = ks
            .iter()
            .filter_map(|x| x.recovery_scans.map(|v| v as f64))
            .collect();
        let (bm, bs) = mean_std(&before);
        let (jm, js) = mean_std(&jump);
        let (sm, ss) = mean_std(&steps);
        let n = ks.len();
        if id == "pso80" {
            pso = Some((steps.len(), n, sm, jm));
        }
        if id == "pso80_norecovery" {
            pso_off = Some((steps.len(), n, sm));
        }
        let e = cell.error();
        t.push(vec![
            id.to_owned(),
            mean_sd(bm, bs, 2),
            mean_sd(jm, js, 1),
            format!("{} / {n}", steps.len()),
            mean_sd(sm, ss, 1),
            mean_sd(e.mean, e.std, 2),
        ]);
    }
    s.table(t);
    s.text(
        "P3 reports an average error jump of about 68 m, roughly the cross-loop distance of its \
         route. Half of this 253 m loop round an 80 m × 50 m block is also across the loop.",
    );
    let mut verdicts = Vec::new();
    match pso {
        Some((recovered, n, steps, jump)) => verdicts.push(combine(
            "Kidnapping: the error jumps to about the cross-loop distance, then returns within \
             tens of steps (pso80, recovery on)",
            vec![
                (
                    if jump.is_some_and(|j| j > 25.0) {
                        Outcome::Yes
                    } else {
                        Outcome::No
                    },
                    format!("jump {} m", num(jump, 1)),
                ),
                (
                    if n > 0 && recovered == n && steps.is_some_and(|s| s <= 100.0) {
                        Outcome::Yes
                    } else {
                        Outcome::No
                    },
                    format!(
                        "recovered in {recovered} of {n} runs, after {} scans on average \
                         (\"tens of steps\": ≤ 100)",
                        num(steps, 1)
                    ),
                ),
            ],
        )),
        None => verdicts.push(not_measured("Kidnapping recovery", "pso80 was not run")),
    }
    if let Some((recovered, n, steps)) = pso_off {
        verdicts.push(Verdict {
            expectation: "Without recovery the tracker may never return".to_owned(),
            outcome: Outcome::Yes,
            reason: format!(
                "a \"may\" statement: {recovered} of {n} runs recovered without the recovery \
                 phase (mean {} scans)",
                num(steps, 1)
            ),
        });
    }
    s.verdicts(verdicts);
    s
}

/// What P3 did that this reproduction does not.
pub fn not_reproduced() -> Section {
    let mut s = Section::new("Not reproduced here");
    s.verdicts(vec![not_measured(
        "Virtual speed: adaptive v0 keeps the error roughly flat for speed factors ¼ to 4; \
         fixed v0 fails at 3–4×",
        "needs test scans presented repeatedly or decimated (docs/protocols.md#p3); the replays \
         present each scan once",
    )]);
    s
}
