//! P4's scan-matching objective at the swarm's best point and at the true increment, per scan.
//!
//! The iteration sweep shows the PSO matcher's pose error growing with iterations. If the binary
//! objective's minimum sat at the true increment, more iterations could only help; so for every
//! scan this study logs `f(z*)`, the best value the swarm found, beside `f(z_true)`, the objective
//! at the true increment. `z_true` composes the true relative motion since the last scan onto the
//! estimator's own previous pose, so both are scored against the same map, the one the estimator
//! built. `f(z*) < f(z_true)` means the swarm found a point the objective prefers to the truth:
//! the objective's optimum is displaced from the true pose, and searching harder moves further
//! from it.
//!
//! The estimator never sees the truth; the study scores the true increment through
//! [`GridScanMatchSlam::cost_at`] before the estimator steps on the scan.

use super::ReproduceError;
use super::protocol::{Protocol, estimator};
use super::report_model::{Outcome, Section, Table};
use super::table_cells::{num, percent};
use super::verdicts::{Part, combine};
use rayon::prelude::*;
use swarmslam_core::{Pose2, Real, trial_seed, wrap_angle};
use swarmslam_envs::rounds::Round;
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::grid_slam::{GridScanMatchConfig, GridScanMatchSlam};
use swarmslam_estimators::{Estimator, EstimatorKind};

/// The matcher settings the study runs: each optimiser at 40 agents with few, some and P4's 500
/// iterations (the ends and middle of the iteration sweep).
pub const CONFIGS: [(&str, usize, usize); 6] = [
    ("pso", 40, 5),
    ("pso", 40, 50),
    ("pso", 40, 500),
    ("fa", 40, 5),
    ("fa", 40, 50),
    ("fa", 40, 500),
];

/// One scan of one trial of one matcher setting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanRecord {
    /// Index of the setting in [`CONFIGS`].
    pub config: usize,
    /// Trial number.
    pub trial: u32,
    /// Scan number within the trial (the first scan only builds the map and is not logged).
    pub scan: usize,
    /// `f(z*)`: the objective at the swarm's best increment.
    pub f_best: Real,
    /// `f(z_true)`: the objective at the true increment.
    pub f_true: Real,
    /// `z* − z_true`: x, y (metres, world frame) and heading (radians).
    pub dz: [Real; 3],
}

/// Runs every setting of [`CONFIGS`] on `trials` recorded rounds of `scenario` (seeded as the
/// runner seeds trials) and returns each scan's record, in (setting, trial, scan) order.
///
/// # Errors
/// [`ReproduceError::Setup`] if a round cannot be recorded or a matcher cannot be built.
pub fn run(
    p: &Protocol<'_>,
    scenario: &Scenario,
    trials: u32,
) -> Result<Vec<ScanRecord>, ReproduceError> {
    let setup = |e: String| ReproduceError::Setup { message: e };
    let configs: Vec<GridScanMatchConfig> = CONFIGS
        .iter()
        .map(|(o, m, k)| {
            let cfg = estimator(
                scenario,
                "objective_probe",
                &format!(
                    "kind = \"grid_scanmatch_slam\"\noptimizer = \"{o}\"\nagents = {m}\n\
                     iterations = {k}"
                ),
            )?;
            match cfg.kind {
                EstimatorKind::GridScanmatchSlam(c) => Ok(c),
                _ => Err(setup("the probe is not a grid_scanmatch_slam".to_owned())),
            }
        })
        .collect::<Result<_, _>>()?;
    p.progress("P4 objective log", 0, trials as usize);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let per_trial: Vec<Vec<ScanRecord>> = (0..trials)
        .into_par_iter()
        .map(|trial| {
            p.stop_if_cancelled("the objective log")?;
            let seed = trial_seed(scenario.seed(), u64::from(trial));
            let round =
                Round::record(&scenario.sim_config(), seed).map_err(|e| setup(e.to_string()))?;
            let mut out = Vec::new();
            for (c, cfg) in configs.iter().enumerate() {
                probe(&round, cfg, c, trial, seed, &mut out).map_err(setup)?;
            }
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            p.progress("P4 objective log", n, trials as usize);
            Ok(out)
        })
        .collect::<Result<_, ReproduceError>>()?;
    let mut records: Vec<ScanRecord> = per_trial.into_iter().flatten().collect();
    records.sort_by_key(|r| (r.config, r.trial, r.scan));
    Ok(records)
}

/// Drives one matcher over one round, scoring the true increment before each scan's match.
fn probe(
    round: &Round,
    cfg: &GridScanMatchConfig,
    config: usize,
    trial: u32,
    seed: u64,
    out: &mut Vec<ScanRecord>,
) -> Result<(), String> {
    let ctx = round.context(0, seed, "objective_probe");
    let mut m = GridScanMatchSlam::new(cfg, &ctx).map_err(|e| e.to_string())?;
    let mut last_scan_truth: Option<Pose2> = None;
    let mut scan = 0usize;
    for (i, frame) in round.frames().iter().enumerate() {
        let truth = round.truth()[i];
        let Some(lidar) = &frame.lidar else {
            m.step(frame);
            continue;
        };
        let z_true = last_scan_truth.map(|prev| {
            let est = m.pose().pose;
            let target = est.compose(&prev.inverse().compose(&truth));
            [
                target.x - est.x,
                target.y - est.y,
                wrap_angle(target.theta - est.theta),
            ]
        });
        let f_true = z_true.map(|z| m.cost_at(lidar, z));
        let before = m.pose().pose;
        m.step(frame);
        if let (Some(z_true), Some(f_true), Some(f_best)) = (z_true, f_true, m.last_cost()) {
            let after = m.pose().pose;
            let z = [
                after.x - before.x,
                after.y - before.y,
                wrap_angle(after.theta - before.theta),
            ];
            out.push(ScanRecord {
                config,
                trial,
                scan,
                f_best,
                f_true,
                dz: [
                    z[0] - z_true[0],
                    z[1] - z_true[1],
                    wrap_angle(z[2] - z_true[2]),
                ],
            });
        }
        last_scan_truth = Some(truth);
        scan += 1;
    }
    Ok(())
}

/// The per-scan log as CSV: `optimizer,agents,iterations,trial,scan,f_best,f_true,dx,dy,dtheta`.
pub fn csv(records: &[ScanRecord]) -> String {
    let mut s = String::from("optimizer,agents,iterations,trial,scan,f_best,f_true,dx,dy,dtheta\n");
    for r in records {
        let (o, m, k) = CONFIGS[r.config];
        s.push_str(&format!(
            "{o},{m},{k},{},{},{},{},{},{},{}\n",
            r.trial, r.scan, r.f_best, r.f_true, r.dz[0], r.dz[1], r.dz[2]
        ));
    }
    s
}

/// One setting's summary over all its scans.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SettingSummary {
    scans: usize,
    f_best: Real,
    f_true: Real,
    below: Real,
    above: Real,
    offset_mm: Real,
    dx_mm: Real,
    dtheta_mrad: Real,
}

fn summarise(records: &[ScanRecord], config: usize) -> Option<SettingSummary> {
    let rs: Vec<&ScanRecord> = records.iter().filter(|r| r.config == config).collect();
    let n = rs.len();
    if n == 0 {
        return None;
    }
    let nf = n as Real;
    let mean = |f: &dyn Fn(&ScanRecord) -> Real| rs.iter().map(|r| f(r)).sum::<Real>() / nf;
    Some(SettingSummary {
        scans: n,
        f_best: mean(&|r| r.f_best),
        f_true: mean(&|r| r.f_true),
        below: rs.iter().filter(|r| r.f_best < r.f_true).count() as Real / nf,
        above: rs.iter().filter(|r| r.f_best > r.f_true).count() as Real / nf,
        offset_mm: 1e3 * mean(&|r| r.dz[0].hypot(r.dz[1])),
        dx_mm: 1e3 * mean(&|r| r.dz[0]),
        dtheta_mrad: 1e3 * mean(&|r| r.dz[2].abs()),
    })
}

/// The section: the table per setting and the verdict on the objective's bias.
pub fn section(records: &[ScanRecord], trials: u32) -> Section {
    let mut s = Section::new("The objective at the optimum and at the truth (case T)");
    let mut t = Table::new(
        format!(
            "Per scan over {trials} trial(s): the objective f at the swarm's best increment z* and \
             at the true increment z_true (the true motion since the last scan composed onto \
             the estimator's own pose, so both are scored on the estimator's map); the share of \
             scans where z* scores strictly better / worse than the truth; the mean distance \
             |z* − z_true| and its mean along-track (x) part, and the mean heading offset \
             |δθ* − δθ_true|. The per-scan log is `p4/objective_log.csv`."
        ),
        &[
            "optimiser",
            "agents",
            "iterations",
            "scans",
            "mean f(z*)",
            "mean f(z_true)",
            "f(z*) < f(z_true)",
            "f(z*) > f(z_true)",
            "|z* − z_true| (mm)",
            "mean x offset (mm)",
            "|δθ offset| (mrad)",
        ],
    );
    let summaries: Vec<Option<SettingSummary>> =
        (0..CONFIGS.len()).map(|c| summarise(records, c)).collect();
    for ((o, m, k), su) in CONFIGS.iter().zip(&summaries) {
        let cell = |f: fn(&SettingSummary) -> Real, d: usize| num(su.map(|x| f(&x)), d);
        t.push(vec![
            (*o).to_owned(),
            m.to_string(),
            k.to_string(),
            su.map_or_else(|| "0".to_owned(), |x| x.scans.to_string()),
            cell(|x| x.f_best, 4),
            cell(|x| x.f_true, 4),
            su.map_or_else(|| "n/a".to_owned(), |x| percent(x.below)),
            su.map_or_else(|| "n/a".to_owned(), |x| percent(x.above)),
            cell(|x| x.offset_mm, 1),
            cell(|x| x.dx_mm, 1),
            cell(|x| x.dtheta_mrad, 2),
        ]);
    }
    s.table(t);
    s.text(
        "Reading the table: where f(z*) < f(z_true) in most scans, the swarm finds increments \
         the objective prefers to the true one, so the objective's minimum is not at the truth \
         and searching harder cannot recover it. A mean along-track offset near zero beside a \
         larger mean distance says the displacement has no preferred direction: the objective \
         counts binary cell hits, so it is flat within a cell and its minimising set, a few \
         millimetres to a cell wide, rarely contains the truth. Each scan's displacement is \
         then built into the map and the next scan is matched against it, so the errors \
         accumulate along the run.",
    );
    // PSO at 500 iterations is the setting whose error grew; compare it with PSO at 5.
    let (few, many) = (summaries[0], summaries[2]);
    let parts = match (few, many) {
        (Some(a), Some(b)) => vec![
            Part::new(
                if b.below > 0.5 {
                    Outcome::Yes
                } else {
                    Outcome::No
                },
                format!(
                    "pso at 500 iterations: f(z*) < f(z_true) in {} of {} scans",
                    percent(b.below),
                    b.scans
                ),
            ),
            Part::new(
                if b.offset_mm >= a.offset_mm && b.f_best <= a.f_best {
                    Outcome::Yes
                } else {
                    Outcome::No
                },
                format!(
                    "z* at 500 iterations lies {:.1} mm from z_true against {:.1} mm at 5, \
                     scoring mean f {:.4} against {:.4}; mean along-track offset {:.1} mm",
                    b.offset_mm, a.offset_mm, b.f_best, a.f_best, b.dx_mm
                ),
            ),
        ],
        _ => vec![Part::new(Outcome::NotMeasured, "no scans were logged")],
    };
    s.verdicts(vec![combine(
        "The binary objective's optimum is displaced from the true increment: with more \
         iterations PSO finds points that score better than the truth and lie no nearer to it \
         (a reason the error does not fall with iterations)",
        parts,
    )]);
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round(max_time: Real) -> (Round, u64) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../scenarios/scan_matching.toml");
        let s = Scenario::load(&path).expect("the shipped scenario loads");
        let mut file = s.file().clone();
        file.timing.max_time = max_time;
        let s = Scenario::from_file(file, &path).expect("a shorter run is valid");
        let seed = trial_seed(s.seed(), 0);
        (
            Round::record(&s.sim_config(), seed).expect("the round records"),
            seed,
        )
    }

    #[test]
    fn the_true_increment_fits_the_map_and_the_swarm_lands_near_it() {
        let (round, seed) = round(14.0);
        let cfg = GridScanMatchConfig {
            agents: 20,
            iterations: 30,
            ..GridScanMatchConfig::default()
        };
        let mut out = Vec::new();
        probe(&round, &cfg, 1, 0, seed, &mut out).expect("the probe runs");
        let scans = round.scans().len();
        // Every scan but the first (which only builds the map) is logged.
        assert_eq!(out.len(), scans - 1);
        assert!(out.iter().all(|r| (0.0..=1.0).contains(&r.f_best)
            && (0.0..=1.0).contains(&r.f_true)
            && r.config == 1));
        // The true increment, composed onto the estimator's own pose, scores close to the
        // swarm's best (within 0.2 of the beams), also through the turn that starts at 10 s; a
        // wrong frame would miss the map.
        let n = out.len() as Real;
        let gap = out.iter().map(|r| r.f_true - r.f_best).sum::<Real>() / n;
        assert!(gap < 0.2, "mean f(z_true) - f(z*) = {gap}");
        let offset = out.iter().map(|r| r.dz[0].hypot(r.dz[1])).sum::<Real>() / n;
        assert!(offset < 0.05, "mean |z* - z_true| = {offset} m");
        let text = csv(&out);
        assert_eq!(text.lines().count(), out.len() + 1);
        assert!(text.starts_with("optimizer,agents,iterations,trial,scan,"));
    }

    #[test]
    fn the_section_judges_the_pso_ends_of_the_sweep() {
        let rec = |config: usize, f_best: Real, f_true: Real, d: Real| ScanRecord {
            config,
            trial: 0,
            scan: 1,
            f_best,
            f_true,
            dz: [d, 0.0, 0.0],
        };
        let records = vec![rec(0, 0.2, 0.25, 0.010), rec(2, 0.1, 0.3, 0.012)];
        let s = section(&records, 1);
        let verdict = s
            .blocks
            .iter()
            .find_map(|b| match b {
                super::super::report_model::Block::Verdicts(v) => v.first().cloned(),
                _ => None,
            })
            .expect("a verdict");
        assert_eq!(verdict.outcome, Outcome::Yes, "{}", verdict.reason);
        let none = section(&[], 1);
        assert!(none.blocks.iter().any(|b| matches!(
            b,
            super::super::report_model::Block::Verdicts(v) if v[0].outcome == Outcome::NotMeasured
        )));
    }
}
