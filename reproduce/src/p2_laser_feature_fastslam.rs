//! P2 (docs/estimators.md#simple_fastslam, docs/protocols.md#p2): simple feature-based FastSLAM (`simple_fastslam`, N = 20,
//! ML association with p0 = 0.001, landmarks extracted from a 520-beam scan) on
//! `pioneer_line.toml`, 20 trials.

use super::protocol::{Protocol, estimator};
use super::report_model::Verdict;
use super::report_model::{PaperReport, Section, Table};
use super::run_statistics::{duplicates, index_of, world_landmarks};
use super::table_cells::{num, over_trials, pooled, val};
use super::verdicts::{check, less, not_measured};
use super::{Measured, ReproduceError};
use swarmslam_envs::runner::final_map_scores;
use swarmslam_estimators::metrics::{MetricSummary, SquaredErrorSum};

/// Trials of the P2 protocol (docs/protocols.md#p2, D: P2 gives none).
pub const TRIALS: u32 = 20;
/// P2's particle number.
pub const PARTICLES: usize = 20;
/// Filter Q of docs/protocols.md#p2 (D): σ_v (m/s), σ_ω (rad/s).
pub const FILTER_Q: (f64, f64) = (0.01, 0.02);
/// P2's duplicate radius (docs/estimators.md#simple_fastslam): two estimates within this distance of one object, metres.
pub const DUPLICATE_RADIUS: f64 = 0.5;
/// "Of the order of the extraction noise" (docs/estimators.md#simple_fastslam), metres.
pub const LANDMARK_RMSE_TARGET: f64 = 0.1;

/// The estimators: the P2 preset, its `exact` initialisation variant, and dead reckoning.
const IDS: [&str; 3] = ["simple_fastslam", "simple_fastslam_exact", "dead_reckoning"];

/// Runs the P2 protocol.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let s = p.load("pioneer_line.toml")?;
    let (qv, qw) = FILTER_Q;
    let estimators = vec![
        estimator(
            &s,
            IDS[0],
            &format!(
                "kind = \"simple_fastslam\"\nparticles = {PARTICLES}\nq_sigma_v = {qv}\nq_sigma_w = {qw}"
            ),
        )?,
        estimator(
            &s,
            IDS[1],
            &format!(
                "kind = \"simple_fastslam\"\nparticles = {PARTICLES}\nq_sigma_v = {qv}\nq_sigma_w = {qw}\ninit = \"exact\""
            ),
        )?,
        estimator(&s, IDS[2], "kind = \"dead_reckoning\"")?,
    ];
    // The map is scored with P2's 1 m gate (docs/estimators.md#simple_fastslam).
    let m = p.run("pioneer line", &s, estimators, TRIALS, |f| {
        f.evaluation.d_gate = 1.0;
    })?;
    let protocol = format!(
        "`pioneer_line.toml` (Pioneer 3-DX, 12 m straight line at 0.05 m/s, 520-beam laser, eight \
         objects whose centres are the landmarks), {} trial{} ({TRIALS} by D{}). `simple_fastslam` \
         is the P2 preset: N = {PARTICLES}, ML association with p0 = 0.001, resampling at every \
         scan, `uniform_box(0.5 m)` initialisation (D21), filter Q σ_v = {qv} m/s, σ_ω = {qw} \
         rad/s (docs/protocols.md#p2). `simple_fastslam_exact` is the `init = \"exact\"` variant; dead reckoning \
         is the reference. Maps are scored against all eight world objects with the gated \
         Hungarian assignment (d_gate = 1 m): the scenario carries no landmark detector, so the \
         runner's \"seen\" list is empty, and all eight objects lie within the laser's range of \
         the path.",
        m.trials,
        if m.trials == 1 { "" } else { "s" },
        p.reduction_note(),
    );
    let sections = vec![map_section(&m)];
    Ok(PaperReport {
        paper: p.paper,
        protocol,
        sections,
        runs: vec![m],
        extra: serde_json::Value::Null,
        figures: Vec::new(),
        data_files: Vec::new(),
        wall_s: 0.0,
    })
}

fn map_section(m: &Measured) -> Section {
    let mut s = Section::new("Map and pose (P2 gives no numbers, only plots)");
    s.text(
        "P2 shows that the initially scattered particles merge into one trajectory and that the \
         feature map resembles the world (hydrants, trees, fountain, bookshelf). It reports no \
         numbers, so the table has no paper column.",
    );
    let truth = world_landmarks(&m.result);
    let mut t = Table::new(
        "Final map per trial (means over trials) against the eight objects; RMSE pooled over trials",
        &[
            "estimator",
            "landmarks in map",
            "matched",
            "missed",
            "spurious",
            "duplicates (≥ 2 within 0.5 m)",
            "landmark RMSE (m)",
            "position RMSE (m)",
            "per trial (m)",
            "heading RMSE (°)",
        ],
    );
    let mut rows = Vec::new();
    for id in IDS {
        let Some(i) = index_of(&m.result, id) else {
            continue;
        };
        let scores = final_map_scores(&m.result, i, Some(&truth));
        let n = scores.len().max(1) as f64;
        let mean = |f: &dyn Fn(&swarmslam_estimators::metrics::MapScore) -> usize| {
            scores.iter().map(|s| f(s) as f64).sum::<f64>() / n
        };
        let size = m
            .result
            .trials
            .iter()
            .map(|t| t.estimators[i].landmarks.len() as f64)
            .sum::<f64>()
            / n;
        let squared: Vec<SquaredErrorSum> = scores.iter().map(|s| s.squared_error).collect();
        let lm = MetricSummary::from_squared_errors(&squared);
        let dup = duplicates(&m.result, i, &truth, DUPLICATE_RADIUS);
        let exact_size = m
            .result
            .trials
            .iter()
            .filter(|t| t.estimators[i].landmarks.len() == truth.len())
            .count();
        let e = m.summary.estimator(id);
        t.push(vec![
            id.to_owned(),
            val(size, 2),
            val(mean(&|s| s.matched()), 2),
            val(mean(&|s| s.missed), 2),
            val(mean(&|s| s.spurious), 2),
            val(dup, 2),
            num(lm.pooled, 3),
            pooled(e.map(|e| &e.position_rmse_m), 3),
            over_trials(e.map(|e| &e.position_rmse_m), 3),
            pooled(e.map(|e| &e.heading_rmse_deg), 2),
        ]);
        rows.push((id, size, mean(&|s| s.spurious), dup, lm.pooled, exact_size));
    }
    s.table(t);
    let Some(&(_, size, spurious, dup, lm_rmse, exact_size)) = rows.iter().find(|r| r.0 == IDS[0])
    else {
        return s;
    };
    let trials = m.result.trials.len();
    let pos = |id: &str| m.summary.estimator(id).map(|e| &e.position_rmse_m);
    let exact_first = less(IDS[1], pos(IDS[1]), IDS[0], pos(IDS[0]), 3);
    s.verdicts(vec![
        check(
            "Map size: the number of estimated landmarks equals the number of true objects \
             observed (8)",
            exact_size == trials,
            format!(
                "{exact_size} of {trials} trials end with exactly {} landmarks; mean map size \
                 {}, mean spurious {}",
                truth.len(),
                val(size, 2),
                val(spurious, 2)
            ),
        ),
        check(
            "No duplicates (two estimates within 0.5 m of one object; the objects are > 1 m apart)",
            dup == 0.0,
            format!("mean duplicates per trial {}", val(dup, 2)),
        ),
        check(
            "Landmark RMSE after Hungarian association (d_gate = 1 m) of the order of the \
             extraction noise (≲ 0.1 m)",
            lm_rmse.is_some_and(|v| v <= LANDMARK_RMSE_TARGET),
            format!("pooled landmark RMSE {} m", num(lm_rmse, 3)),
        ),
        ancestry(m),
        super::verdicts::combine(
            "Pose error: with uniform_box initialisation the unaligned RMSE contains the \
             surviving particle's initial offset (so exact initialisation has the lower \
             unaligned RMSE); the aligned ATE is not computed",
            vec![exact_first],
        ),
    ]);
    s
}

/// P2's ancestry expectation, from `simple_fastslam`'s particle-set health: at most 3 of the
/// initial particles still have heirs at the end (median over trials), and at least half of the
/// trials are down to one lineage within the first half of the run.
fn ancestry(m: &Measured) -> Verdict {
    let expectation = "Ancestry: the surviving lineages shrink to one or a few initial ancestors \
                       well before the end";
    let Some(h) = m
        .summary
        .estimator(IDS[0])
        .and_then(|e| e.particle_health.as_ref())
    else {
        return not_measured(
            expectation,
            "simple_fastslam reported no particle-set health",
        );
    };
    let median = h.final_lineages_median();
    let ends: Vec<f64> = m
        .result
        .trials
        .iter()
        .map(|t| t.eval_t.last().copied().unwrap_or(0.0))
        .collect();
    let early = h
        .single_lineage_t
        .iter()
        .zip(&ends)
        .filter(|(t, end)| t.is_some_and(|t| t <= 0.5 * **end))
        .count();
    let trials = ends.len();
    check(
        expectation,
        median.is_some_and(|n| n <= 3) && 2 * early >= trials,
        format!(
            "median surviving lineages at the end {} of {PARTICLES}; one lineage left within the \
             first half of the run in {early} of {trials} trials",
            median.map_or_else(|| "-".to_owned(), |n| n.to_string())
        ),
    )
}
