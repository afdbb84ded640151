//! P1's consistency section: the swarm variants' pose NEES against FastSLAM 1.0's, per run, judged
//! trial by trial.

use super::Measured;
use super::p1_quadruped_swarm_fastslam::METHODS;
use super::report_model::{Outcome, Section, Table};
use super::run_statistics::index_of;
use super::table_cells::nees_cells;
use super::verdicts::{Part, combine, nees_higher};
use swarmslam_envs::runner::NeesSummary;

/// The consistency section of P1: per run and estimator, the NEES figures, and the verdict.
pub(super) fn consistency(c: &Measured, nc: &[Measured]) -> Section {
    let mut s = Section::new("Consistency (NEES; reported, not an acceptance criterion)");
    let mut t = Table::new(
        "Average pose NEES (3 dof) per step over runs: its median over the steps, the median over \
         the trials of each trial's median, and the steps inside / above its 95 % χ² band",
        &[
            "run",
            "estimator",
            "median NEES",
            "median of trial medians",
            "steps inside / above band",
        ],
    );
    let mut parts = Vec::new();
    for m in std::iter::once(c).chain(nc) {
        let mut nees = Vec::new();
        for (id, _) in &METHODS {
            let st = index_of(&m.result, id).and_then(|i| NeesSummary::of(&m.result, i));
            let mut row = vec![m.label.clone(), (*id).to_owned()];
            row.extend(nees_cells(st.as_ref()));
            t.push(row);
            nees.push(st);
        }
        // METHODS lists fastslam1 first, then the swarm variants.
        for ((id, _), st) in METHODS.iter().zip(&nees).skip(1) {
            parts.push(match (st, &nees[0]) {
                (Some(a), Some(b)) => nees_higher(id, a, "fastslam1", b).labelled(&m.label),
                _ => Part::new(
                    Outcome::NotMeasured,
                    format!("{}: {id} or fastslam1 has no NEES", m.label),
                ),
            });
        }
    }
    s.table(t);
    s.verdicts(vec![combine(
        "NEES: the swarm variants are likely overconfident (a higher NEES than fastslam1's, \
         judged per trial on the same data)",
        parts,
    )]);
    s
}
