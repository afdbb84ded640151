//! The summary table printed after a run: one row per estimator.

use swarmslam_envs::runner::{EstimatorSummary, RunSummary};
use swarmslam_estimators::metrics::MetricSummary;

/// A column: its header, whether it is always shown, and how a row fills it.
struct Column {
    header: &'static str,
    always: bool,
    cell: fn(&EstimatorSummary) -> Option<String>,
}

/// The columns, in order. Optional columns appear only when some estimator has the metric.
const COLUMNS: &[Column] = &[
    Column {
        header: "pos RMSE [m]",
        always: true,
        cell: |s| Some(num(s.position_rmse_m.pooled, 3)),
    },
    Column {
        header: "mean ± sd [m]",
        always: true,
        cell: |s| Some(mean_sd(&s.position_rmse_m)),
    },
    Column {
        header: "heading RMSE [deg]",
        always: true,
        cell: |s| Some(num(s.heading_rmse_deg.pooled, 2)),
    },
    Column {
        header: "landmark RMSE [m]",
        always: false,
        cell: |s| s.landmark_rmse_m.as_ref().map(|l| num(l.pooled, 3)),
    },
    Column {
        header: "map ok/miss/spur",
        always: false,
        cell: |s| {
            s.map_counts.as_ref().map(|c| {
                format!(
                    "{}/{}/{}",
                    num(c.matched.mean, 1),
                    num(c.missed.mean, 1),
                    num(c.spurious.mean, 1)
                )
            })
        },
    },
    Column {
        header: "NEES med (steps/trials in band, reg.)",
        always: false,
        cell: |s| {
            s.nees.as_ref().map(|n| {
                format!(
                    "{} ({:.0}%/{}, {})",
                    compact(n.median),
                    100.0 * n.inside,
                    n.trials_inside
                        .map_or_else(|| "n/a".to_owned(), |f| format!("{:.0}%", 100.0 * f)),
                    n.regularised
                )
            })
        },
    },
    Column {
        header: "evals/step",
        always: false,
        cell: |s| s.evals_per_step.as_ref().map(|e| num(e.pooled, 1)),
    },
    Column {
        header: "recovery [s] (ok)",
        always: false,
        cell: |s| {
            s.recovery_s
                .as_ref()
                .map(|r| format!("{} ({}/{})", num(r.pooled, 1), r.recovered, r.kidnaps))
        },
    },
    Column {
        header: "time/step [µs]",
        always: true,
        cell: |s| Some(num(s.time_per_step_us.pooled, 1)),
    },
];

/// The table of `summary`: pooled RMSEs (position also as mean ± sd of the per-trial values),
/// landmark RMSE, the mean map counts per trial (matched/missed/spurious), the median over steps
/// of the trial-averaged NEES with the fraction of steps inside its 95 % χ² band, evaluations per step,
/// the mean recovery time after kidnaps with recovered/kidnaps, and the pooled time per control
/// step. Optional columns appear only when some estimator has the metric; missing values print
/// as `-`.
pub fn summary_table(summary: &RunSummary) -> String {
    if summary.estimators.is_empty() {
        return "(the scenario has no estimators)\n".to_owned();
    }
    let shown: Vec<&Column> = COLUMNS
        .iter()
        .filter(|c| {
            c.always
                || summary
                    .estimators
                    .iter()
                    .any(|(_, s)| (c.cell)(s).is_some())
        })
        .collect();
    let mut header = vec!["estimator".to_owned()];
    header.extend(shown.iter().map(|c| c.header.to_owned()));
    let rows: Vec<Vec<String>> = summary
        .estimators
        .iter()
        .map(|(id, s)| {
            let mut row = vec![if s.offline {
                format!("{id} (offline)")
            } else {
                id.clone()
            }];
            row.extend(
                shown
                    .iter()
                    .map(|c| (c.cell)(s).unwrap_or_else(|| "-".to_owned())),
            );
            row
        })
        .collect();
    render(&header, &rows)
}

/// Aligned columns: the first left-aligned, the others right-aligned (widths in characters).
fn render(header: &[String], rows: &[Vec<String>]) -> String {
    let n = header.len();
    let width = |c: usize| {
        rows.iter()
            .map(|r| r[c].chars().count())
            .chain([header[c].chars().count()])
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..n).map(width).collect();
    let line = |cells: &[String]| {
        let mut s = String::new();
        for (c, cell) in cells.iter().enumerate() {
            let pad = " ".repeat(widths[c] - cell.chars().count());
            if c == 0 {
                s.push_str(cell);
                s.push_str(&pad);
            } else {
                s.push_str("  ");
                s.push_str(&pad);
                s.push_str(cell);
            }
        }
        s.truncate(s.trim_end().len());
        s.push('\n');
        s
    };
    let mut out = line(header);
    out.push_str(&"-".repeat(widths.iter().sum::<usize>() + 2 * (n - 1)));
    out.push('\n');
    for r in rows {
        out.push_str(&line(r));
    }
    out
}

fn num(v: Option<f64>, decimals: usize) -> String {
    v.map_or_else(|| "-".to_owned(), |x| format!("{x:.decimals$}"))
}

/// Three significant figures for values spanning many decades (NEES), `-` if missing.
fn compact(v: Option<f64>) -> String {
    match v {
        None => "-".to_owned(),
        Some(x) if x.abs() >= 1e4 => format!("{x:.1e}"),
        Some(x) if x.abs() >= 100.0 => format!("{x:.0}"),
        Some(x) if x.abs() >= 10.0 => format!("{x:.1}"),
        Some(x) => format!("{x:.2}"),
    }
}

fn mean_sd(s: &MetricSummary) -> String {
    match (s.mean, s.std) {
        (Some(m), Some(sd)) => format!("{m:.3} ± {sd:.3}"),
        (Some(m), None) => format!("{m:.3}"),
        _ => "-".to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_envs::runner::{MapCounts, NeesSummary};

    fn metric(pooled: Option<f64>, mean: Option<f64>, std: Option<f64>) -> MetricSummary {
        MetricSummary {
            pooled,
            mean,
            std,
            per_trial: Vec::new(),
        }
    }

    fn summary(
        position: MetricSummary,
        heading: MetricSummary,
        time: MetricSummary,
    ) -> EstimatorSummary {
        EstimatorSummary {
            offline: false,
            position_rmse_m: position,
            heading_rmse_deg: heading,
            landmark_rmse_m: None,
            map_counts: None,
            nees: None,
            evals_per_step: None,
            recovery_s: None,
            particle_health: None,
            time_per_step_us: time,
        }
    }

    #[test]
    fn rows_are_aligned_and_missing_values_are_dashes() {
        let mut slam = summary(
            metric(Some(1.23456), Some(1.2), Some(0.05)),
            metric(Some(2.5), None, None),
            metric(Some(812.34), None, None),
        );
        slam.landmark_rmse_m = Some(metric(None, None, None));
        let dr = summary(
            metric(Some(10.0), Some(10.0), None),
            metric(None, None, None),
            metric(Some(0.4), None, None),
        );
        let s = RunSummary {
            scenario: "x".into(),
            seed: 1,
            trials: 2,
            complete: true,
            trials_planned: None,
            trials_done: None,
            estimators: vec![("fastslam1".into(), slam), ("dr".into(), dr)],
        };
        let t = summary_table(&s);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 4, "{t}");
        assert!(lines[2].starts_with("fastslam1"), "{t}");
        assert!(
            lines[2].contains("1.235") && lines[2].contains("1.200 ± 0.050"),
            "{t}"
        );
        assert!(lines[2].ends_with("812.3"), "{t}");
        let cells: Vec<&str> = lines[3].split_whitespace().collect();
        assert_eq!(cells, ["dr", "10.000", "10.000", "-", "-", "0.4"], "{t}");
        assert!(lines[0].contains("landmark RMSE"), "{t}");
        // No optional metric anywhere: no optional column.
        assert!(!t.contains("NEES") && !t.contains("evals"), "{t}");
        // Right-aligned numeric columns end at the same character position.
        let len = |l: &str| l.chars().count();
        assert_eq!(len(lines[0]), len(lines[2]), "{t}");
        assert_eq!(len(lines[2]), len(lines[3]), "{t}");
    }

    #[test]
    fn optional_columns_show_map_counts_and_nees_where_present() {
        let mut slam = summary(
            metric(Some(0.5), Some(0.5), None),
            metric(Some(1.0), None, None),
            metric(Some(100.0), None, None),
        );
        slam.landmark_rmse_m = Some(metric(Some(0.2), Some(0.2), None));
        let count = |x: f64| metric(Some(x), Some(x), None);
        slam.map_counts = Some(MapCounts {
            matched: count(30.0),
            missed: count(1.5),
            spurious: count(0.0),
        });
        slam.nees = Some(NeesSummary {
            dof: 3,
            lower: 2.0,
            upper: 4.2,
            mean: Some(1e40),
            median: Some(3.25),
            inside: 0.875,
            above: 0.125,
            below: 0.0,
            nan_steps: 0,
            regularised: 0,
            per_trial: Vec::new(),
            per_trial_median: vec![Some(3.0), Some(40.0)],
            trial_lower: 0.22,
            trial_upper: 9.35,
            trials_inside: Some(0.5),
        });
        let dr = summary(
            metric(Some(9.0), None, None),
            metric(None, None, None),
            metric(Some(1.0), None, None),
        );
        let s = RunSummary {
            scenario: "x".into(),
            seed: 1,
            trials: 1,
            complete: true,
            trials_planned: None,
            trials_done: None,
            estimators: vec![("slam".into(), slam), ("dr".into(), dr)],
        };
        let t = summary_table(&s);
        let lines: Vec<&str> = t.lines().collect();
        assert!(
            lines[0].contains("map ok/miss/spur") && lines[0].contains("NEES"),
            "{t}"
        );
        assert!(
            !lines[0].contains("evals") && !lines[0].contains("recovery"),
            "{t}"
        );
        assert!(lines[2].contains("30.0/1.5/0.0"), "{t}");
        assert!(lines[2].contains("3.25 (88%/50%, 0)"), "{t}");
        let cells: Vec<&str> = lines[3].split_whitespace().collect();
        assert_eq!(
            cells,
            ["dr", "9.000", "-", "-", "-", "-", "-", "1.0"],
            "{t}"
        );
    }
}
