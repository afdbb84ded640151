//! P0 (docs/estimators.md#pso_fastslam, docs/protocols.md#p0): PSO-FastSLAM against "PF SLAM" (`fastslam1`) and "FastSLAM"
//! (`fastslam2`, D19) on `bailey_example.toml`, N = 100, 50 trials.

use super::protocol::{Protocol, estimator};
use super::report_model::{Outcome, PaperReport, Section, Table};
use super::run_statistics::{index_of, map_counts, run_time_s};
use super::table_cells::{nees_cells, num, over_trials, pooled, val};
use super::verdicts::{Part, chain, check, combine, less, nees_higher};
use super::{Measured, ReproduceError, swarm_ablation};
use swarmslam_envs::runner::NeesSummary;

/// P0's Monte Carlo trials (docs/protocols.md#p0).
pub const TRIALS: u32 = 50;
/// P0's particle number (docs/protocols.md#p0).
pub const PARTICLES: usize = 100;

/// The three estimators, their P0 names, and P0 Table II's mean running time.
const METHODS: [(&str, &str, f64); 3] = [
    ("fastslam1", "PF SLAM", 0.16),
    ("fastslam2", "FastSLAM", 0.31),
    ("pso_fastslam", "PSO-FastSLAM", 0.25),
];

/// Runs the P0 protocol.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let scenario = p.load("bailey_example.toml")?;
    let pso = format!("kind = \"pso_fastslam\"\n[filter]\nparticles = {PARTICLES}");
    let mut estimators = vec![
        estimator(
            &scenario,
            "fastslam1",
            &format!("kind = \"fastslam1\"\nparticles = {PARTICLES}"),
        )?,
        estimator(
            &scenario,
            "fastslam2",
            &format!("kind = \"fastslam2\"\nparticles = {PARTICLES}"),
        )?,
        estimator(&scenario, "pso_fastslam", &pso)?,
        // The offline reference the filters' errors are read against (no verdict uses it).
        estimator(&scenario, "smoother", "kind = \"smoother\"")?,
    ];
    estimators.extend(swarm_ablation::estimators(&scenario, "pso_fastslam", &pso)?);
    let m = p.run("bailey N=100", &scenario, estimators, TRIALS, |_| {})?;
    let protocol = format!(
        "`bailey_example.toml` (bicycle, two loops of the 35-landmark map, kinematic truth, known \
         association), {} trial{} (P0: {TRIALS}{}), N = {PARTICLES} particles for all three \
         filters, every filter on the same controls and measurements in each trial (D1). \
         P0's \"PF SLAM\" is run as `fastslam1` and its \"FastSLAM\" as `fastslam2` (D19); \
         PSO-FastSLAM is `pso_fastslam` on the FastSLAM 1.0 base with the docs/estimators.md#pso_fastslam parameters. \
         The map is not P0's own (its §3.1 environment) but Tim Bailey's example map `webmap` \
         (`scenarios/data/bailey_example_webmap.toml`: the landmark and waypoint arrays of \
         `example_webmap.mat` in OpenSLAM-org/openslam_bailey-slam, whose repository states no \
         licence, so only the numbers are copied, no code), so that the run can be compared with \
         Bailey's simulators. The ablation runs `pso_fastslam` with each option of \
         docs/estimators.md#particle-set-health beside it in the same trials.",
        m.trials,
        if m.trials == 1 { "" } else { "s" },
        p.reduction_note(),
    );
    let sections = vec![
        accuracy(&m),
        runtime(&m),
        swarm_ablation::section(
            "The swarm step's options against the papers' reading (ablation)",
            &m,
            &["fastslam1", "fastslam2"],
            &["pso_fastslam"],
        ),
    ];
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

fn accuracy(m: &Measured) -> Section {
    let mut s = Section::new("Accuracy and consistency (P0 Fig. 5 has plots only, no numbers)");
    let mut t = Table::new(
        "Pooled RMSE over all trials and observation steps; mean ± sd of the per-trial RMSE; \
         average pose NEES (3 dof) over trials at each step, its median over the steps, and the steps inside / above its 95 % χ² band",
        &[
            "estimator",
            "P0 name",
            "position RMSE (m)",
            "per trial (m)",
            "heading RMSE (°)",
            "landmark RMSE (m)",
            "map matched / missed / spurious",
            "median NEES",
            "median of trial medians",
            "NEES steps inside / above band",
        ],
    );
    let mut nees: Vec<Option<NeesSummary>> = Vec::new();
    let reference = [("smoother", "offline reference (not in P0)", 0.0)];
    for (id, name, _) in METHODS.iter().chain(&reference) {
        let e = m.summary.estimator(id);
        let st = index_of(&m.result, id).and_then(|i| NeesSummary::of(&m.result, i));
        let mut row = vec![
            (*id).to_owned(),
            (*name).to_owned(),
            pooled(e.map(|e| &e.position_rmse_m), 3),
            over_trials(e.map(|e| &e.position_rmse_m), 3),
            pooled(e.map(|e| &e.heading_rmse_deg), 2),
            pooled(e.and_then(|e| e.landmark_rmse_m.as_ref()), 3),
            index_of(&m.result, id).map_or_else(
                || "n/a".to_owned(),
                |i| {
                    let [_, matched, missed, spurious] = map_counts(&m.result, i);
                    format!("{matched:.1} / {missed:.1} / {spurious:.1}")
                },
            ),
        ];
        row.extend(nees_cells(st.as_ref()));
        t.push(row);
        nees.push(st);
    }
    s.table(t);
    s.text(
        "`smoother` is the batch-optimal reference (docs/estimators.md#smoother): full-SLAM least \
         squares over the whole run, after it, on the same data. It is offline, so it bounds what \
         an online filter could reach on these trials rather than competing with them.",
    );
    let get = |id: &str| m.summary.estimator(id);
    let pos = |id: &str| get(id).map(|e| &e.position_rmse_m);
    let lm = |id: &str| get(id).and_then(|e| e.landmark_rmse_m.as_ref());
    let hd = |id: &str| get(id).map(|e| &e.heading_rmse_deg);
    let ids = ["pso_fastslam", "fastslam2", "fastslam1"];
    let mut full = Vec::new();
    for (metric, f) in [
        ("position", &pos as &dyn Fn(&str) -> _),
        ("landmark", &lm),
        ("heading", &hd),
    ] {
        full.extend(
            chain(&ids.map(|id| (id, f(id))), 3)
                .into_iter()
                .map(|p| p.labelled(metric)),
        );
    }
    let minimum = vec![
        less(
            "pso_fastslam",
            pos("pso_fastslam"),
            "fastslam1",
            pos("fastslam1"),
            3,
        )
        .labelled("position"),
        less(
            "pso_fastslam",
            lm("pso_fastslam"),
            "fastslam1",
            lm("fastslam1"),
            3,
        )
        .labelled("landmark"),
    ];
    // METHODS lists fastslam1, fastslam2, pso_fastslam.
    let nees_part = match (&nees[2], &nees[1]) {
        (Some(pso), Some(fs2)) => nees_higher("pso_fastslam", pso, "fastslam2", fs2),
        _ => Part::new(Outcome::NotMeasured, "a NEES summary is missing"),
    };
    s.verdicts(vec![
        combine(
            "P0's claim: pso_fastslam < fastslam2 < fastslam1 in position RMSE, also in landmark \
             and heading RMSE",
            full,
        ),
        combine(
            "Minimum acceptable result: pso_fastslam < fastslam1 in pooled position and landmark \
             RMSE",
            minimum,
        ),
        combine(
            "Side effect to watch: pso_fastslam's NEES is higher (more overconfident) than \
             fastslam2's, judged per trial",
            vec![nees_part],
        ),
    ]);
    s
}

fn runtime(m: &Measured) -> Section {
    let mut s = Section::new("Runtime (P0 Table II)");
    let times: Vec<f64> = METHODS
        .iter()
        .map(|(id, _, _)| index_of(&m.result, id).map_or(f64::NAN, |i| run_time_s(&m.result, i)))
        .collect();
    let per_step: Vec<Option<f64>> = METHODS
        .iter()
        .map(|(id, _, _)| {
            m.summary
                .estimator(id)
                .and_then(|e| e.time_per_step_us.pooled)
        })
        .collect();
    let mut t = Table::new(
        "Time inside the estimator only (docs/estimators.md#numerics-truth-separation-and-timing), single-threaded per trial; ratios to fastslam2. \
         P0's units are not stated",
        &[
            "estimator",
            "P0 name",
            "time per control step (µs)",
            "time per trial (s)",
            "ratio (ours)",
            "P0 mean running time",
            "ratio (P0)",
        ],
    );
    for (k, (id, name, paper)) in METHODS.iter().enumerate() {
        t.push(vec![
            (*id).to_owned(),
            (*name).to_owned(),
            num(per_step[k], 1),
            val(times[k], 3),
            val(times[k] / times[1], 2),
            val(*paper, 2),
            val(paper / METHODS[1].2, 2),
        ]);
    }
    s.table(t);
    let holds = times[0] < times[2] && times[2] < times[1];
    s.verdicts(vec![check(
        "Runtime ordering fastslam1 < pso_fastslam < fastslam2 (P0 ratios ≈ 0.52 : 0.81 : 1)",
        holds,
        format!(
            "ours {} : {} : 1 (time per trial {} s, {} s, {} s)",
            val(times[0] / times[1], 2),
            val(times[2] / times[1], 2),
            val(times[0], 3),
            val(times[2], 3),
            val(times[1], 3)
        ),
    )]);
    s
}
