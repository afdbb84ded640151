//! P1's key-landmark analogue of its Table 3 (docs/protocols.md#p1): the final error of the
//! landmarks a pipeline scenario designates as key, per method, against the paper's real-site
//! figures, of which only the ordering is comparable.

use super::Measured;
use super::p1_quadruped_swarm_fastslam::METHODS;
use super::report_model::{Outcome, Section, Table};
use super::run_statistics::{index_of, key_landmark_errors, mean_std};
use super::table_cells::{mean_sd, val};
use super::verdicts::combine;
use swarmslam_envs::scenario::Scenario;
use swarmslam_sim::config::WorldConfig;

/// P1 Table 3 (real site, against RTK-GNSS): FastSLAM, WOA-FastSLAM, ISCSO-FastSLAM, metres.
const TABLE3: [(&str, [f64; 3]); 3] = [
    ("regulator box #1", [1.05, 1.01, 0.92]),
    ("regulator box #2", [1.31, 1.23, 1.17]),
    ("valve well #3", [1.58, 1.24, 1.18]),
];

/// The key landmarks a pipeline scenario designates (`world.key_landmarks`).
fn key_ids(s: &Scenario) -> Vec<u32> {
    match &s.file().world {
        WorldConfig::PipelineDistrict(d) => d
            .key_landmarks
            .clone()
            .unwrap_or_default()
            .into_iter()
            .filter_map(|k| u32::try_from(k).ok())
            .collect(),
        _ => Vec::new(),
    }
}

/// The key-landmark section: P1 Table 3 beside the final error of each designated key landmark
/// of the circular run and the last non-circular run, with its ordering verdict.
pub(super) fn section(c: &Measured, circ: &Scenario, nc: &[Measured], non: &Scenario) -> Section {
    let mut s = Section::new("Key landmarks (analogue of P1 Table 3)");
    s.text(
        "P1 Table 3 is a real 60 m × 100 m site measured against RTK-GNSS; the testbed only \
         simulates. Its analogue is the final error of three designated key landmarks per route \
         (docs/protocols.md#p1). The absolute values are not comparable (different site, sensor and scale); only \
         the ordering between the methods is.",
    );
    let mut paper = Table::new(
        "P1 Table 3 (real site), metres",
        &["location", "FastSLAM", "WOA-FastSLAM", "ISCSO-FastSLAM"],
    );
    for (name, v) in TABLE3 {
        paper.push(vec![
            name.to_owned(),
            val(v[0], 2),
            val(v[1], 2),
            val(v[2], 2),
        ]);
    }
    s.table(paper);
    let mut t = Table::new(
        "Ours: final error of each key landmark, mean ± sd over runs, metres",
        &[
            "run",
            "key landmark",
            "fastslam1",
            "woa_fastslam",
            "scso_fastslam",
            "iscso_fastslam",
        ],
    );
    let mut parts = Vec::new();
    let mut runs: Vec<(&Measured, &Scenario)> = vec![(c, circ)];
    if let Some(last) = nc.last() {
        runs.push((last, non));
    }
    for (m, sc) in runs {
        let mut sums = [0.0; 4];
        for id in key_ids(sc) {
            let pos_of = sc_landmark(sc, id);
            let mut row = vec![m.label.clone(), format!("#{id} {pos_of}")];
            for (k, (est, _)) in METHODS.iter().enumerate() {
                let e = index_of(&m.result, est)
                    .map(|i| key_landmark_errors(&m.result, i, id))
                    .unwrap_or_default();
                let vals: Vec<f64> = e.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect();
                let (mean, sd) = mean_std(&vals);
                sums[k] += mean.unwrap_or(f64::NAN);
                row.push(mean_sd(mean, sd, 3));
            }
            t.push(row);
        }
        let holds = sums[3] < sums[1] && sums[1] < sums[0];
        parts.push((
            if holds { Outcome::Yes } else { Outcome::No },
            format!(
                "{}: sum over the key landmarks fastslam1 {} m, woa {} m, iscso {} m",
                m.label,
                val(sums[0], 3),
                val(sums[1], 3),
                val(sums[3], 3)
            ),
        ));
    }
    s.table(t);
    s.verdicts(vec![combine(
        "Key landmarks: ISCSO-FastSLAM < WOA-FastSLAM < FastSLAM (P1 Table 3's ordering; \
         summed over the three key landmarks)",
        parts,
    )]);
    s
}

/// `(x, y)` of landmark `id` in a pipeline scenario's landmark list, as text.
fn sc_landmark(s: &Scenario, id: u32) -> String {
    match &s.file().world {
        WorldConfig::PipelineDistrict(d) => d
            .landmarks
            .as_ref()
            .and_then(|l| l.get(id as usize))
            .map(|p| format!("({}, {})", p[0], p[1]))
            .unwrap_or_default(),
        _ => String::new(),
    }
}
