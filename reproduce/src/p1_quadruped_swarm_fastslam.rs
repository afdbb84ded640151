//! P1 (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, docs/protocols.md#p1): ISCSO-FastSLAM against FastSLAM (`fastslam1`), WOA- and
//! SCSO-FastSLAM on `pipeline_circular.toml` (N = 20) and `pipeline_noncircular.toml`
//! (N = 10, 50, 100), 20 runs each.

use super::protocol::{Protocol, estimator};
use super::report_model::{Outcome, PaperReport, Section, Table, Verdict};
use super::run_statistics::{fraction_above, index_of, pooled_position_errors, quantile};
use super::table_cells::{num, over_trials, percent, pooled, val};
use super::verdicts::{Part, chain, combine, less};
use super::{Measured, ReproduceError, p1_key_landmarks, swarm_ablation};
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::metrics::MetricSummary;

/// P1's runs per algorithm (docs/protocols.md#p1).
pub const TRIALS: u32 = 20;
/// Particles on the circular route (P1 Table 1).
pub const CIRCULAR_N: usize = 20;
/// Particle numbers on the non-circular route (P1 Table 2).
pub const NONCIRCULAR_N: [usize; 3] = [10, 50, 100];
/// Filter Q of docs/protocols.md#p1 (D): σ_v (m/s) and σ_ω (rad/s).
pub const FILTER_Q: (f64, f64) = (0.10, 0.08);

/// The four estimators, in P1's table order, with P1's names.
pub(super) const METHODS: [(&str, &str); 4] = [
    ("fastslam1", "FastSLAM"),
    ("woa_fastslam", "WOA-FastSLAM"),
    ("scso_fastslam", "SCSO-FastSLAM"),
    ("iscso_fastslam", "ISCSO-FastSLAM"),
];

/// P1 Table 1 (circular, N = 20): position and landmark RMSE, metres, in [`METHODS`] order.
const TABLE1: [(f64, f64); 4] = [
    (0.6406, 0.6771),
    (0.3491, 0.3411),
    (0.3142, 0.2987),
    (0.2088, 0.1921),
];

/// P1 Table 2 (non-circular), per N of [`NONCIRCULAR_N`], in [`METHODS`] order.
const TABLE2: [[(f64, f64); 4]; 3] = [
    TABLE1,
    [
        (0.4791, 0.5387),
        (0.2319, 0.2429),
        (0.2122, 0.2369),
        (0.1917, 0.1731),
    ],
    [
        (0.3773, 0.4276),
        (0.2127, 0.2205),
        (0.1916, 0.2103),
        (0.1764, 0.1691),
    ],
];

/// The four P1 estimators with `n` particles and the docs/protocols.md#p1 filter Q, and the
/// offline `smoother` (docs/estimators.md#smoother) as the reference they are read against.
fn estimators(s: &Scenario, n: usize) -> Result<Vec<EstimatorConfig>, ReproduceError> {
    let (qv, qw) = FILTER_Q;
    let mut list = METHODS
        .iter()
        .map(|(id, _)| {
            let snippet = if *id == "fastslam1" {
                format!("kind = \"fastslam1\"\nparticles = {n}\nq_sigma_v = {qv}\nq_sigma_w = {qw}")
            } else {
                swarm_snippet(id, n)
            };
            estimator(s, id, &snippet)
        })
        .collect::<Result<Vec<_>, _>>()?;
    list.push(estimator(s, "smoother", "kind = \"smoother\"")?);
    Ok(list)
}

/// The non-circular particle number whose run also carries the swarm options' ablation.
pub const ABLATION_N: usize = 50;

/// The entry of swarm estimator `id` with `n` particles and the docs/protocols.md#p1 filter Q.
fn swarm_snippet(id: &str, n: usize) -> String {
    let (qv, qw) = FILTER_Q;
    format!("kind = \"{id}\"\n[filter]\nparticles = {n}\nq_sigma_v = {qv}\nq_sigma_w = {qw}")
}

/// Every option of [`swarm_ablation::OPTIONS`] for the three swarm variants.
fn ablation_estimators(s: &Scenario, n: usize) -> Result<Vec<EstimatorConfig>, ReproduceError> {
    let mut out = Vec::new();
    for (id, _) in &METHODS[1..] {
        out.extend(swarm_ablation::estimators(s, id, &swarm_snippet(id, n))?);
    }
    Ok(out)
}

/// Runs the P1 protocol.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let circ = p.load("pipeline_circular.toml")?;
    let non = p.load("pipeline_noncircular.toml")?;
    let c = p.run(
        &format!("circular N={CIRCULAR_N}"),
        &circ,
        estimators(&circ, CIRCULAR_N)?,
        TRIALS,
        |_| {},
    )?;
    let mut nc = Vec::new();
    for n in NONCIRCULAR_N {
        let mut list = estimators(&non, n)?;
        if n == ABLATION_N {
            list.extend(ablation_estimators(&non, n)?);
        }
        nc.push(p.run(&format!("non-circular N={n}"), &non, list, TRIALS, |_| {})?);
    }
    let protocol = format!(
        "`pipeline_circular.toml` with N = {CIRCULAR_N} and `pipeline_noncircular.toml` with \
         N = 10, 50 and 100 (quadruped, range-bearing landmarks, σ_r = 0.5 m, σ_b = 5°, known \
         association), {} run{} per configuration (P1: {TRIALS}{}). Every variant is on the \
         FastSLAM 1.0 base with filter Q σ_v = {} m/s, σ_ω = {} rad/s (docs/protocols.md#p1, D), T = 10 swarm \
         iterations, fitness covariance R (D20); only ISCSO-FastSLAM replaces resampling by LWPO. \
         The four estimators of a configuration see the same data in each run (D1), and the three \
         non-circular configurations use the same seeds, so they see the same data too. The \
         non-circular N = 50 run also carries each swarm variant with each option of \
         docs/estimators.md#particle-set-health (the ablation).",
        c.trials,
        if c.trials == 1 { "" } else { "s" },
        p.reduction_note(),
        FILTER_Q.0,
        FILTER_Q.1
    );
    let mut sections = vec![circular(&c), noncircular(&nc), profile(&nc)];
    sections.push(p1_key_landmarks::section(&c, &circ, &nc, &non));
    sections.push(super::p1_consistency::consistency(&c, &nc));
    if let Some(m) = nc
        .iter()
        .find(|m| m.label.ends_with(&format!("N={ABLATION_N}")))
    {
        sections.push(swarm_ablation::section(
            "The swarm step's options against the papers' reading (ablation)",
            m,
            &["fastslam1"],
            &["woa_fastslam", "scso_fastslam", "iscso_fastslam"],
        ));
    }
    let mut runs = vec![c];
    runs.extend(nc);
    Ok(PaperReport {
        paper: p.paper,
        protocol,
        sections,
        runs,
        extra: serde_json::Value::Null,
        figures: Vec::new(),
        data_files: Vec::new(),
        wall_s: 0.0,
    })
}

fn pos<'a>(m: &'a Measured, id: &str) -> Option<&'a MetricSummary> {
    m.summary.estimator(id).map(|e| &e.position_rmse_m)
}

fn lm<'a>(m: &'a Measured, id: &str) -> Option<&'a MetricSummary> {
    m.summary
        .estimator(id)
        .and_then(|e| e.landmark_rmse_m.as_ref())
}

/// The expected ordering iscso < scso < woa < fastslam1 on position and landmark RMSE.
fn ordering(m: &Measured, what: &str) -> Verdict {
    let order = [
        "iscso_fastslam",
        "scso_fastslam",
        "woa_fastslam",
        "fastslam1",
    ];
    let mut parts = Vec::new();
    for (name, f) in [
        (
            "position",
            &pos as &dyn for<'a> Fn(&'a Measured, &str) -> Option<&'a MetricSummary>,
        ),
        ("landmark", &lm),
    ] {
        parts.extend(
            chain(&order.map(|id| (id, f(m, id))), 3)
                .into_iter()
                .map(|p| p.labelled(name)),
        );
    }
    combine(
        format!(
            "{what}: iscso_fastslam < scso_fastslam < woa_fastslam < fastslam1 in pooled position and landmark RMSE"
        ),
        parts,
    )
}

/// Relative difference of a's pooled value against b's, percent.
fn rel(a: Option<&MetricSummary>, b: Option<&MetricSummary>) -> Option<f64> {
    let (a, b) = (a?.pooled?, b?.pooled?);
    Some(100.0 * (a - b) / b)
}

fn accuracy_table(caption: &str, m: &Measured, paper: &[(f64, f64); 4]) -> Table {
    let mut t = Table::new(
        caption,
        &[
            "estimator",
            "P1 name",
            "position RMSE (m)",
            "per run (m)",
            "P1 position (m)",
            "landmark RMSE (m)",
            "P1 landmark (m)",
            "position vs FastSLAM (ours / P1)",
        ],
    );
    for (k, (id, name)) in METHODS.iter().enumerate() {
        let ours = rel(pos(m, id), pos(m, "fastslam1"));
        let theirs = 100.0 * (paper[k].0 - paper[0].0) / paper[0].0;
        t.push(vec![
            (*id).to_owned(),
            (*name).to_owned(),
            pooled(pos(m, id), 4),
            over_trials(pos(m, id), 4),
            val(paper[k].0, 4),
            pooled(lm(m, id), 4),
            val(paper[k].1, 4),
            format!("{} % / {:.0} %", num(ours, 0), theirs),
        ]);
    }
    let ours = rel(pos(m, "smoother"), pos(m, "fastslam1"));
    t.push(vec![
        "smoother".to_owned(),
        "offline reference (not in P1)".to_owned(),
        pooled(pos(m, "smoother"), 4),
        over_trials(pos(m, "smoother"), 4),
        "–".to_owned(),
        pooled(lm(m, "smoother"), 4),
        "–".to_owned(),
        format!("{} % / –", num(ours, 0)),
    ]);
    t
}

fn gap_verdict(runs: &[&Measured]) -> Verdict {
    let mut parts = Vec::new();
    for m in runs {
        for (id, _) in &METHODS[1..] {
            let r = rel(pos(m, id), pos(m, "fastslam1"));
            let o = match r {
                Some(r) if r <= -40.0 => Outcome::Yes,
                Some(r) if r < 0.0 => Outcome::Partly,
                Some(_) => Outcome::No,
                None => Outcome::NotMeasured,
            };
            parts.push((o, format!("{} {id}: {} %", m.label, num(r, 0))));
        }
    }
    combine(
        "Gap size: the swarm variants' position RMSE is well below FastSLAM's (P1: about 40–70 % \
         lower); yes = at least 40 % lower, partly = lower by less",
        parts,
    )
}

fn circular(c: &Measured) -> Section {
    let mut s = Section::new("Circular route, N = 20 (P1 Table 1)");
    s.table(accuracy_table(
        &format!(
            "{}: pooled RMSE over all runs and steps; per run mean ± sd",
            c.label
        ),
        c,
        &TABLE1,
    ));
    s.verdicts(vec![ordering(c, "Circular, N = 20"), gap_verdict(&[c])]);
    s
}

fn noncircular(nc: &[Measured]) -> Section {
    let mut s = Section::new("Non-circular route, N = 10, 50, 100 (P1 Table 2)");
    s.text(
        "P1's N = 10 rows are identical to its Table 1 (circular), probably a copy error in P1; \
         docs/protocols.md treats them as unreliable.",
    );
    for (k, m) in nc.iter().enumerate() {
        s.table(accuracy_table(
            &format!("{}: pooled RMSE; per run mean ± sd", m.label),
            m,
            &TABLE2[k],
        ));
    }
    let mut verdicts: Vec<Verdict> = nc
        .iter()
        .map(|m| ordering(m, &format!("Non-circular, {}", m.label)))
        .collect();
    // Every method improves as N grows: pos(N=100) < pos(N=50) < pos(N=10), same data per run.
    let mut improve = Vec::new();
    for (id, _) in &METHODS {
        for w in [(2usize, 1usize), (1, 0)] {
            let (a, b) = (&nc[w.0], &nc[w.1]);
            improve.push(
                less(
                    &format!("{id}@{}", NONCIRCULAR_N[w.0]),
                    pos(a, id),
                    &format!("{id}@{}", NONCIRCULAR_N[w.1]),
                    pos(b, id),
                    4,
                )
                .labelled("position"),
            );
        }
    }
    verdicts.push(combine(
        "Every method improves as N grows (non-circular, position RMSE N = 100 < 50 < 10)",
        improve,
    ));
    let beat = vec![
        less(
            "iscso_fastslam@10",
            pos(&nc[0], "iscso_fastslam"),
            "fastslam1@100",
            pos(&nc[2], "fastslam1"),
            4,
        )
        .labelled("position"),
        less(
            "iscso_fastslam@10",
            lm(&nc[0], "iscso_fastslam"),
            "fastslam1@100",
            lm(&nc[2], "fastslam1"),
            4,
        )
        .labelled("landmark"),
    ];
    verdicts.push(combine(
        "ISCSO-FastSLAM with N = 10 beats FastSLAM with N = 100",
        beat,
    ));
    verdicts.push(gap_verdict(&nc.iter().collect::<Vec<_>>()));
    let iscso_scso: Vec<Part> = nc
        .iter()
        .map(|m| {
            less(
                "iscso_fastslam",
                pos(m, "iscso_fastslam"),
                "scso_fastslam",
                pos(m, "scso_fastslam"),
                4,
            )
            .labelled(&m.label)
        })
        .collect();
    verdicts.push(combine(
        "ISCSO vs SCSO is the smallest gap (P1: 8–20 % at N = 100); a tie within the noise is \
         inconclusive (partly), not failed",
        iscso_scso,
    ));
    s.verdicts(verdicts);
    s
}

fn profile(nc: &[Measured]) -> Section {
    let mut s = Section::new(
        "Per-step position error on the non-circular route (P1's spikes in the turns)",
    );
    let mut t = Table::new(
        "Per-step position error pooled over runs and steps",
        &[
            "N",
            "estimator",
            "median (m)",
            "95th percentile (m)",
            "max (m)",
            "steps above 0.5 m",
        ],
    );
    let mut parts = Vec::new();
    for (k, m) in nc.iter().enumerate() {
        let mut p95 = Vec::new();
        for (id, _) in &METHODS {
            let errors = index_of(&m.result, id)
                .map(|i| pooled_position_errors(&m.result, i))
                .unwrap_or_default();
            let q95 = quantile(&errors, 0.95);
            p95.push((id, q95, fraction_above(&errors, 0.5)));
            t.push(vec![
                NONCIRCULAR_N[k].to_string(),
                (*id).to_owned(),
                num(quantile(&errors, 0.5), 3),
                num(q95, 3),
                num(quantile(&errors, 1.0), 3),
                percent(fraction_above(&errors, 0.5)),
            ]);
        }
        let iscso = p95[3];
        let others_worse = p95[..3]
            .iter()
            .all(|o| matches!((o.1, iscso.1), (Some(a), Some(b)) if a > b) && o.2 >= iscso.2);
        parts.push((
            if others_worse {
                Outcome::Yes
            } else {
                Outcome::No
            },
            format!(
                "N = {}: iscso p95 {} m, {} steps > 0.5 m; others p95 {}",
                NONCIRCULAR_N[k],
                num(iscso.1, 3),
                percent(iscso.2),
                p95[..3]
                    .iter()
                    .map(|o| format!("{} {}", o.0, num(o.1, 3)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    s.table(t);
    s.verdicts(vec![combine(
        "Error profile: ISCSO's per-step position error has fewer and smaller spikes (lowest 95th \
         percentile and fewest steps above 0.5 m of the four)",
        parts,
    )]);
    s
}
