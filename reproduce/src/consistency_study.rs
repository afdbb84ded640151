//! The consistency study beside the five papers (docs/protocols.md#consistency), after Bailey,
//! Nieto and Nebot, "Consistency of the FastSLAM algorithm" (ICRA 2006): FastSLAM 1.0 and 2.0
//! with N = 10, 100 and 1 000 particles and EKF-SLAM on the same data of Bailey's example map,
//! the pose ANEES over time against its χ² band, and when each filter leaves the band for good.

use super::protocol::{Protocol, estimator};
use super::report_model::{Figure, Outcome, PaperReport, Section, Table, Verdict};
use super::run_statistics::index_of;
use super::table_cells::{num, percent, val};
use super::{Measured, ReproduceError};
use swarmslam_core::Real;
use swarmslam_envs::output::render_nees_figure;
use swarmslam_envs::runner::NeesSeries;

/// Points per curve of the committed ANEES figure (of about 2 200 evaluation steps).
const FIGURE_POINTS: usize = 600;

/// Monte Carlo trials of the study (docs/protocols.md#consistency: at least 20).
pub const TRIALS: u32 = 20;
/// The particle numbers of the two FastSLAM variants.
pub const PARTICLES: [usize; 3] = [10, 100, 1000];

/// The estimator ids, in table order: EKF-SLAM, then FastSLAM 1.0 and 2.0 by particle number.
fn ids() -> Vec<(String, String)> {
    let mut out = vec![("ekf_slam".to_owned(), "kind = \"ekf_slam\"".to_owned())];
    for kind in ["fastslam1", "fastslam2"] {
        for n in PARTICLES {
            out.push((
                format!("{kind}_n{n}"),
                format!("kind = \"{kind}\"\nparticles = {n}"),
            ));
        }
    }
    out
}

/// Runs the study.
pub(crate) fn run(p: &Protocol<'_>) -> Result<PaperReport, ReproduceError> {
    let scenario = p.load("bailey_example.toml")?;
    let estimators = ids()
        .iter()
        .map(|(id, snippet)| estimator(&scenario, id, snippet))
        .collect::<Result<Vec<_>, _>>()?;
    let m = p.run("bailey consistency", &scenario, estimators, TRIALS, |_| {})?;
    let protocol = format!(
        "`bailey_example.toml` (Tim Bailey's example map `webmap`, bicycle, two loops, kinematic \
         truth, known association, the filters' Q and R equal to the simulated noise), {} \
         trial{}{}. EKF-SLAM and FastSLAM 1.0 and 2.0 with N = 10, 100 \
         and 1 000 particles run on the same controls and measurements in each trial; \
         resampling at N_eff < 0.75 N as in Bailey's code. The figure is the ANEES panel of the \
         run's report.svg, {FIGURE_POINTS} points per curve.",
        m.trials,
        if m.trials == 1 { "" } else { "s" },
        if p.trials_overridden() {
            format!(" (the study's {TRIALS}{})", p.reduction_note())
        } else {
            String::new()
        },
    );
    let rows = ids()
        .iter()
        .filter_map(|(id, _)| Row::of(&m, id))
        .collect::<Vec<_>>();
    let mut s = Section::new("Pose ANEES against the χ² band, and when each filter leaves it");
    s.table(table(&rows, &m));
    s.verdicts(verdicts(&rows, &m));
    let figures = render_nees_figure(&m.result, FIGURE_POINTS)
        .map_err(|e| ReproduceError::Setup {
            message: e.to_string(),
        })?
        .map(|svg| Figure {
            file: "anees.svg".to_owned(),
            caption: format!(
                "Pose ANEES over time, averaged over {} trials, against the 95 % χ² band (grey), \
                 log scale",
                m.trials
            ),
            svg,
        })
        .into_iter()
        .collect();
    Ok(PaperReport {
        paper: p.paper,
        protocol,
        sections: vec![s],
        runs: vec![m],
        extra: serde_json::Value::Null,
        figures,
        data_files: Vec::new(),
        wall_s: 0.0,
    })
}

/// One estimator's figures.
struct Row {
    id: String,
    /// Median of the ANEES over the steps.
    median: Option<Real>,
    /// Fraction of the steps with the ANEES inside the band.
    inside: Real,
    /// The time from which the ANEES stays outside the band to the end; `None`: it ends inside.
    leaves_t: Option<Real>,
    /// The share of the run before `leaves_t`.
    leaves_share: Option<Real>,
    /// Median over trials of the final surviving lineages (particle filters).
    lineages: Option<Real>,
}

impl Row {
    fn of(m: &Measured, id: &str) -> Option<Self> {
        let i = index_of(&m.result, id)?;
        let series = NeesSeries::of(&m.result, i)?;
        let e = m.summary.estimator(id)?;
        let nees = e.nees.as_ref()?;
        let leaves = leaves_for_good(&series);
        let end = series.t.last().copied().unwrap_or(0.0);
        let lineages = e
            .particle_health
            .as_ref()
            .and_then(|h| h.final_lineages_median())
            .map(Real::from);
        Some(Self {
            id: id.to_owned(),
            median: nees.median,
            inside: nees.inside,
            leaves_t: leaves,
            leaves_share: leaves.filter(|_| end > 0.0).map(|t| t / end),
            lineages,
        })
    }
}

/// The time of the first step of the final run of steps outside the band (a NaN step counts as
/// outside); `None` if the last step is inside.
pub(crate) fn leaves_for_good(series: &NeesSeries) -> Option<Real> {
    let inside = |v: Real| v >= series.band.lower && v <= series.band.upper;
    let last_inside = series.average.iter().rposition(|&v| inside(v));
    match last_inside {
        Some(k) if k + 1 == series.average.len() => None,
        Some(k) => series.t.get(k + 1).copied(),
        None => series.t.first().copied(),
    }
}

fn table(rows: &[Row], m: &Measured) -> Table {
    let band = index_of(&m.result, "ekf_slam")
        .and_then(|i| NeesSeries::of(&m.result, i))
        .map(|s| format!("[{}, {}]", val(s.band.lower, 2), val(s.band.upper, 2)))
        .unwrap_or_default();
    let mut t = Table::new(
        format!(
            "Pose ANEES (3 dof, averaged over the trials at each step) against its 95 % band {band}; \
             the time from which it stays outside the band to the end of the run (\"never\": it \
             ends inside); the median over trials of the initial set's surviving lineages at the end"
        ),
        &[
            "estimator",
            "ANEES median",
            "steps in band",
            "leaves the band for good at",
            "lineages at the end",
        ],
    );
    for r in rows {
        t.push(vec![
            r.id.clone(),
            num(r.median, 2),
            percent(r.inside),
            match (r.leaves_t, r.leaves_share) {
                (Some(t), Some(f)) => format!("{} s ({} of the run)", val(t, 1), percent(f)),
                (Some(t), None) => format!("{} s", val(t, 1)),
                _ => "never".to_owned(),
            },
            r.lineages.map_or_else(|| "-".to_owned(), |v| val(v, 0)),
        ]);
    }
    t
}

fn verdicts(rows: &[Row], m: &Measured) -> Vec<Verdict> {
    let row = |id: &str| rows.iter().find(|r| r.id == id);
    let mut out = Vec::new();
    // FastSLAM leaves the band early: within the first half of the run at N = 100.
    let early: Vec<(Outcome, String)> = ["fastslam1_n100", "fastslam2_n100"]
        .iter()
        .map(
            |id| match row(id).and_then(|r| r.leaves_share.map(|f| (r, f))) {
                Some((r, f)) => (
                    if f < 0.5 { Outcome::Yes } else { Outcome::No },
                    format!(
                        "{} leaves at {} s ({} of the run)",
                        r.id,
                        val(r.leaves_t.unwrap_or(0.0), 1),
                        percent(f)
                    ),
                ),
                None => (Outcome::No, format!("{id} ends inside the band")),
            },
        )
        .collect();
    out.push(super::verdicts::combine(
        "FastSLAM's pose ANEES leaves the band early (here: in the first half of the run, N = 100)",
        early,
    ));
    // More particles delay the departure.
    let delay: Vec<(Outcome, String)> = ["fastslam1", "fastslam2"]
        .iter()
        .map(|kind| {
            let t: Vec<Option<Real>> = PARTICLES
                .iter()
                .map(|n| row(&format!("{kind}_n{n}")).map(|r| r.leaves_t.unwrap_or(Real::INFINITY)))
                .collect();
            let text = PARTICLES
                .iter()
                .zip(&t)
                .map(|(n, t)| match t {
                    Some(t) if t.is_finite() => format!("N = {n}: {} s", val(*t, 1)),
                    Some(_) => format!("N = {n}: never"),
                    None => format!("N = {n}: -"),
                })
                .collect::<Vec<_>>()
                .join(", ");
            let ok = t
                .windows(2)
                .all(|w| matches!((w[0], w[1]), (Some(a), Some(b)) if b >= a));
            (
                if ok { Outcome::Yes } else { Outcome::No },
                format!("{kind}: {text}"),
            )
        })
        .collect();
    out.push(super::verdicts::combine(
        "More particles delay the departure from the band",
        delay,
    ));
    let prevented: Vec<(Outcome, String)> = ["fastslam1_n1000", "fastslam2_n1000"]
        .iter()
        .map(|id| match row(id) {
            Some(r) => (
                if r.leaves_t.is_some() {
                    Outcome::Yes
                } else {
                    Outcome::No
                },
                format!(
                    "{}: {}",
                    r.id,
                    r.leaves_t.map_or_else(
                        || "ends inside".to_owned(),
                        |t| format!("leaves at {} s", val(t, 1))
                    )
                ),
            ),
            None => (Outcome::NotMeasured, format!("{id} not run")),
        })
        .collect();
    out.push(super::verdicts::combine(
        "… without preventing it (N = 1 000 still leaves the band before the end)",
        prevented,
    ));
    let ekf = row("ekf_slam");
    out.push(Verdict {
        expectation: "EKF-SLAM stays near the band over this short run (most steps inside), which \
                      also shows that the filters' noise models match the simulator"
            .to_owned(),
        outcome: match ekf {
            Some(r) if r.inside >= 0.5 => Outcome::Yes,
            Some(_) => Outcome::No,
            None => Outcome::NotMeasured,
        },
        reason: ekf.map_or_else(
            || "ekf_slam not run".to_owned(),
            |r| {
                format!(
                    "ekf_slam: {} of {} steps inside, ANEES median {}",
                    percent(r.inside),
                    m.result.trials.first().map_or(0, |t| t.eval_t.len()),
                    num(r.median, 2)
                )
            },
        ),
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_estimators::metrics::NeesBand;

    fn series(average: Vec<Real>) -> NeesSeries {
        NeesSeries {
            t: (0..average.len()).map(|k| k as Real).collect(),
            average,
            band: NeesBand {
                lower: 2.0,
                upper: 4.0,
            },
            regularised: 0,
        }
    }

    #[test]
    fn the_departure_is_the_start_of_the_last_excursion() {
        assert_eq!(
            leaves_for_good(&series(vec![3.0, 9.0, 3.0, 9.0, 9.0])),
            Some(3.0)
        );
        assert_eq!(leaves_for_good(&series(vec![9.0, 3.0])), None);
        assert_eq!(leaves_for_good(&series(vec![9.0, Real::NAN])), Some(0.0));
        assert_eq!(leaves_for_good(&series(vec![])), None);
    }

    #[test]
    fn the_estimators_are_ekf_and_both_fastslams_at_three_sizes() {
        let ids: Vec<String> = ids().into_iter().map(|(id, _)| id).collect();
        assert_eq!(ids.len(), 7);
        assert_eq!(ids[0], "ekf_slam");
        assert_eq!(ids[6], "fastslam2_n1000");
    }
}
