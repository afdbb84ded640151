//! P4's parameter sweeps on the sphere (ALGORITHMS.md §2.14): PSO over `(w, c1, c2)` and FA over
//! `(β0, γ, α)`, each configuration run like the Table I benchmarks, ranked by its median final
//! value, with the check that P4's chosen setting is at or near the best of its grid.

use super::ReproduceError;
use super::p4_firefly_scan_matching as p4;
use super::report_model::{Outcome, Section, Table, Verdict};
use super::table_cells::{sci, val};
use super::verdicts::combine;
use swarmslam_estimators::optim::{
    Benchmark, ComparisonRow, FaAlpha, FaConfig, OptimiserConfig, PsoConfig, compare_configs,
};

/// PSO grid (§2.14): w, c1, c2.
pub const PSO_W: [f64; 3] = [0.6, 0.7, 0.729];
/// PSO c1 values (§2.14).
pub const PSO_C1: [f64; 3] = [0.8, 2.8, 1.4955];
/// PSO c2 values (§2.14).
pub const PSO_C2: [f64; 3] = [0.8, 1.3, 1.4955];
/// FA β0 values (§2.14).
pub const FA_BETA0: [f64; 2] = [0.2, 1.0];
/// FA γ values (§2.14).
pub const FA_GAMMA: [f64; 6] = [0.8, 1.0, 2.5, 4.5, 6.5, 7.0];
/// FA α values (§2.14): 0.2 and `U(0,1)`.
pub const FA_ALPHA: [FaAlpha; 2] = [FaAlpha::Fixed(0.2), FaAlpha::Uniform];

/// The label P4's chosen PSO setting gets.
const PSO_P4: &str = "w=0.729 c1=1.4955 c2=1.4955";
/// The label P4's chosen FA setting gets.
const FA_P4: &str = "β0=0.2 γ=6.5 α=U(0,1)";

/// Both sweeps' rows (PSO, then FA), `runs` runs per configuration with the benchmark seeds.
///
/// # Errors
/// An optimiser error (none for these grids).
pub(crate) fn run(runs: usize) -> Result<(Vec<ComparisonRow>, Vec<ComparisonRow>), ReproduceError> {
    let sphere = Benchmark::by_name("sphere", 2)?;
    let mut pso = Vec::new();
    for w in PSO_W {
        for c1 in PSO_C1 {
            for c2 in PSO_C2 {
                let c = PsoConfig {
                    w,
                    c1,
                    c2,
                    ..PsoConfig::default()
                };
                pso.push((format!("w={w} c1={c1} c2={c2}"), OptimiserConfig::Pso(c)));
            }
        }
    }
    let mut fa = Vec::new();
    for beta0 in FA_BETA0 {
        for gamma in FA_GAMMA {
            for alpha in FA_ALPHA {
                let a = match alpha {
                    FaAlpha::Uniform => "U(0,1)".to_owned(),
                    FaAlpha::Fixed(v) => format!("{v}"),
                };
                let c = FaConfig {
                    beta0,
                    gamma,
                    alpha,
                    ..FaConfig::default()
                };
                fa.push((
                    format!("β0={beta0} γ={gamma} α={a}"),
                    OptimiserConfig::Fa(c),
                ));
            }
        }
    }
    let sweep = |grid: &[(String, OptimiserConfig)]| {
        let labelled: Vec<(&str, OptimiserConfig)> =
            grid.iter().map(|(l, c)| (l.as_str(), c.clone())).collect();
        compare_configs(
            &sphere,
            &labelled,
            p4::AGENTS,
            p4::ITERATIONS,
            runs,
            p4::BENCHMARK_SEED,
        )
    };
    Ok((sweep(&pso)?, sweep(&fa)?))
}

/// Rank of `label` by median final value (1 = best; ties share the better rank) and the grid
/// size.
fn rank(rows: &[ComparisonRow], label: &str) -> Option<(usize, usize)> {
    let me = rows.iter().find(|r| r.algorithm == label)?;
    let better = rows.iter().filter(|r| r.median < me.median).count();
    Some((better + 1, rows.len()))
}

/// Yes when P4's setting ranks in the best quarter of its grid, partly in the best half, no
/// otherwise.
fn judge(rows: &[ComparisonRow], label: &str, name: &str) -> (Outcome, String) {
    let Some((r, n)) = rank(rows, label) else {
        return (
            Outcome::NotMeasured,
            format!("{name}: P4's setting did not run"),
        );
    };
    let best = rows
        .iter()
        .min_by(|a, b| a.median.total_cmp(&b.median))
        .map(|b| format!("{} ({})", b.algorithm, sci(b.median)))
        .unwrap_or_default();
    let me = rows
        .iter()
        .find(|x| x.algorithm == label)
        .map_or(f64::NAN, |x| x.median);
    let outcome = if 4 * r <= n.max(4) {
        Outcome::Yes
    } else if 2 * r <= n {
        Outcome::Partly
    } else {
        Outcome::No
    };
    (
        outcome,
        format!(
            "{name}: P4's {label} ranks {r} of {n} by median ({}); best {best}",
            sci(me)
        ),
    )
}

/// The sweep section: one table per optimiser sorted by median, and the verdict.
pub(crate) fn section(pso: &[ComparisonRow], fa: &[ComparisonRow]) -> Section {
    let mut s = Section::new("Parameter sweeps on the sphere (P4 §2.14 grids)");
    for (name, rows, p4_label) in [("PSO", pso, PSO_P4), ("FA", fa, FA_P4)] {
        let runs = rows.first().map_or(0, |r| r.runs);
        let mut t = Table::new(
            format!(
                "{name}: final best value over {runs} runs per setting (m = {}, K = {}, the \
                 benchmark seeds: every setting sees the same random numbers), best first; \
                 **bold** = P4's choice",
                p4::AGENTS,
                p4::ITERATIONS
            ),
            &[
                "rank",
                "setting",
                "median",
                "mean ± sd",
                "worst",
                "time / run (s)",
            ],
        );
        let mut sorted: Vec<&ComparisonRow> = rows.iter().collect();
        sorted.sort_by(|a, b| a.median.total_cmp(&b.median));
        for r in sorted {
            let (k, _) = rank(rows, &r.algorithm).unwrap_or((0, 0));
            let setting = if r.algorithm == p4_label {
                format!("**{}**", r.algorithm)
            } else {
                r.algorithm.clone()
            };
            t.push(vec![
                k.to_string(),
                setting,
                sci(r.median),
                format!("{} ± {}", sci(r.mean), sci(r.std)),
                sci(r.worst),
                val(r.mean_time_s, 4),
            ]);
        }
        s.table(t);
    }
    s.verdicts(vec![verdict(pso, fa)]);
    s
}

/// The §2.14 expectation on both grids.
fn verdict(pso: &[ComparisonRow], fa: &[ComparisonRow]) -> Verdict {
    combine(
        "In the parameter sweeps, P4's chosen settings are at or near the best of each grid on \
         the sphere (yes = P4's setting in the best quarter of its grid by median final value, \
         partly = in the best half)",
        vec![judge(pso, PSO_P4, "PSO"), judge(fa, FA_P4, "FA")],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn p4_settings_are_in_the_grids_and_ranked() {
        let (pso, fa) = run(1).unwrap();
        assert_eq!((pso.len(), fa.len()), (27, 24));
        for (rows, label) in [(&pso, PSO_P4), (&fa, FA_P4)] {
            let (r, n) = rank(rows, label).expect("P4's setting is in the grid");
            assert!((1..=n).contains(&r));
        }
        let v = verdict(&pso, &fa);
        assert_ne!(v.outcome, Outcome::NotMeasured, "{}", v.reason);
        let tables = section(&pso, &fa)
            .blocks
            .iter()
            .filter(|b| matches!(b, super::super::report_model::Block::Table(_)))
            .count();
        assert_eq!(tables, 2);
    }
}
