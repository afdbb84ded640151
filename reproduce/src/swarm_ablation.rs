//! The swarm step's principled options against the papers' reading, on P0's and P1's data
//! (docs/estimators.md#particle-set-health): a per-particle search box, the motion prior in the
//! fitness, and the Laplace proposal with its importance weight. Each option runs beside the
//! faithful default in the same run, so every estimator sees the same data (D1).

use super::Measured;
use super::ReproduceError;
use super::protocol::estimator;
use super::report_model::{Outcome, Section, Table};
use super::run_statistics::index_of;
use super::table_cells::{nees_value, percent, pooled};
use super::verdicts::{Part, combine, less, nees_higher};
use swarmslam_envs::runner::NeesSummary;
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::EstimatorConfig;

/// The options: id suffix, the `[swarm]` keys, and the name in the report.
pub const OPTIONS: [(&str, &str, &str); 3] = [
    (
        "box",
        "box_centre = \"particle\"",
        "per-particle box (`box_centre = \"particle\"`)",
    ),
    (
        "prior",
        "fitness_prior = true",
        "motion prior in the fitness (`fitness_prior = true`)",
    ),
    (
        "laplace",
        "fitness_prior = true\nproposal = \"laplace\"",
        "motion prior + Laplace proposal (`proposal = \"laplace\"`)",
    ),
];

/// The id of `base` with option `suffix`.
pub fn option_id(base: &str, suffix: &str) -> String {
    format!("{base}.{suffix}")
}

/// The estimator entries of every option for a swarm estimator `base` whose entry is `snippet`
/// (a TOML fragment with the kind and its `[filter]` table, and no `[swarm]` table).
///
/// # Errors
/// [`ReproduceError::Scenario`] if an entry is not valid.
pub fn estimators(
    scenario: &Scenario,
    base: &str,
    snippet: &str,
) -> Result<Vec<EstimatorConfig>, ReproduceError> {
    OPTIONS
        .iter()
        .map(|(suffix, keys, _)| {
            estimator(
                scenario,
                &option_id(base, suffix),
                &format!("{snippet}\n[swarm]\n{keys}"),
            )
        })
        .collect()
}

/// The ablation section for the swarm estimators `bases` of run `m`, with the baselines
/// `references` (e.g. `fastslam1`) as the first rows: per estimator, the pooled
/// position and heading RMSE, the per-trial NEES, and the particle-set health; then, per base and
/// option, whether the option lowers the per-trial NEES without raising the position RMSE.
pub fn section(heading: &str, m: &Measured, references: &[&str], bases: &[&str]) -> Section {
    let mut s = Section::new(heading);
    let mut t = Table::new(
        format!(
            "{}: each swarm estimator as the papers read it and with each option, on the same \
             data. NEES: the median over trials of each trial's median pose NEES, and the trials \
             whose median lies in the one-trial 95 % band; distinct poses: median over the \
             observation steps; box face: share of the written-back personal bests on a face of \
             the search box",
            m.label
        ),
        &[
            "estimator",
            "position RMSE (m)",
            "heading RMSE (°)",
            "landmark RMSE (m)",
            "NEES (median of trial medians)",
            "trials in band",
            "distinct poses",
            "single-pose steps",
            "box face",
        ],
    );
    let rows = references
        .iter()
        .map(|r| (*r).to_owned())
        .chain(bases.iter().flat_map(|b| {
            std::iter::once((*b).to_owned()).chain(OPTIONS.iter().map(|(x, _, _)| option_id(b, x)))
        }));
    for id in rows {
        let e = m.summary.estimator(&id);
        let n = nees(m, &id);
        let h = e.and_then(|e| e.particle_health.as_ref());
        let trials = n
            .as_ref()
            .map_or(0, |n| n.per_trial_median.iter().flatten().count());
        t.push(vec![
            id.clone(),
            pooled(e.map(|e| &e.position_rmse_m), 3),
            pooled(e.map(|e| &e.heading_rmse_deg), 2),
            pooled(e.and_then(|e| e.landmark_rmse_m.as_ref()), 3),
            n.as_ref()
                .and_then(NeesSummary::trial_median)
                .map_or_else(|| "n/a".to_owned(), nees_value),
            n.as_ref().and_then(|n| n.trials_inside).map_or_else(
                || "n/a".to_owned(),
                |f| format!("{} of {trials}", (f * trials as f64).round()),
            ),
            h.map_or_else(
                || "n/a".to_owned(),
                |h| format!("{:.1}", h.distinct_poses_median),
            ),
            h.map_or_else(|| "n/a".to_owned(), |h| percent(h.single_pose_fraction)),
            h.and_then(|h| h.on_box_face_fraction)
                .map_or_else(|| "n/a".to_owned(), percent),
        ]);
    }
    let mut verdicts = Vec::new();
    for base in bases {
        let faithful = nees(m, base);
        let pos = |id: &str| m.summary.estimator(id).map(|e| &e.position_rmse_m);
        for (suffix, _, name) in OPTIONS {
            let id = option_id(base, suffix);
            let nees_part = match (faithful.as_ref(), nees(m, &id)) {
                (Some(f), Some(o)) => nees_higher(base, f, &id, &o),
                _ => Part::new(Outcome::NotMeasured, format!("{base} or {id} has no NEES")),
            };
            // "Without raising the RMSE": a tie within the noise satisfies it.
            let mut rmse = less(&id, pos(&id), base, pos(base), 3).labelled("position");
            if rmse.outcome == Outcome::Partly
                || (rmse.outcome == Outcome::No && !rmse.clearly_reversed)
            {
                rmse.outcome = Outcome::Yes;
            }
            verdicts.push(combine(
                format!(
                    "{base} with the {name}: a lower per-trial NEES than the papers' reading, \
                     without a clearly higher position RMSE"
                ),
                vec![nees_part, rmse],
            ));
        }
    }
    s.table(t);
    s.verdicts(verdicts);
    s
}

fn nees(m: &Measured, id: &str) -> Option<NeesSummary> {
    index_of(&m.result, id).and_then(|i| NeesSummary::of(&m.result, i))
}
