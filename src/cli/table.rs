//! The summary table printed after a run: one row per estimator.

use swarmslam_envs::runner::RunSummary;
use swarmslam_estimators::metrics::MetricSummary;

/// Column headers.
const HEADER: [&str; 6] = [
    "estimator",
    "pos RMSE [m]",
    "mean ± sd [m]",
    "heading RMSE [deg]",
    "landmark RMSE [m]",
    "time/step [µs]",
];

/// The table of `summary`: pooled RMSEs (position also as mean ± sd of the per-trial values),
/// landmark RMSE or `-`, and the pooled time per control step. Missing values print as `-`.
pub fn summary_table(summary: &RunSummary) -> String {
    let rows: Vec<[String; 6]> = summary
        .estimators
        .iter()
        .map(|(id, s)| {
            [
                id.clone(),
                num(s.position_rmse_m.pooled, 3),
                mean_sd(&s.position_rmse_m),
                num(s.heading_rmse_deg.pooled, 2),
                s.landmark_rmse_m
                    .as_ref()
                    .map_or_else(|| "-".to_owned(), |l| num(l.pooled, 3)),
                num(s.time_per_step_us.pooled, 1),
            ]
        })
        .collect();
    if rows.is_empty() {
        return "(the scenario has no estimators)\n".to_owned();
    }
    render(&HEADER.map(str::to_owned), &rows)
}

/// Aligned columns: the first left-aligned, the others right-aligned (widths in characters).
fn render(header: &[String; 6], rows: &[[String; 6]]) -> String {
    let width = |c: usize| {
        rows.iter()
            .map(|r| r[c].chars().count())
            .chain([header[c].chars().count()])
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..6).map(width).collect();
    let line = |cells: &[String; 6]| {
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
    out.push_str(&"-".repeat(widths.iter().sum::<usize>() + 2 * (widths.len() - 1)));
    out.push('\n');
    for r in rows {
        out.push_str(&line(r));
    }
    out
}

fn num(v: Option<f64>, decimals: usize) -> String {
    v.map_or_else(|| "-".to_owned(), |x| format!("{x:.decimals$}"))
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
    use swarmslam_envs::runner::EstimatorSummary;

    fn metric(pooled: Option<f64>, mean: Option<f64>, std: Option<f64>) -> MetricSummary {
        MetricSummary {
            pooled,
            mean,
            std,
            per_trial: Vec::new(),
        }
    }

    #[test]
    fn rows_are_aligned_and_missing_values_are_dashes() {
        let s = RunSummary {
            scenario: "x".into(),
            seed: 1,
            trials: 2,
            estimators: vec![
                (
                    "fastslam1".into(),
                    EstimatorSummary {
                        position_rmse_m: metric(Some(1.23456), Some(1.2), Some(0.05)),
                        heading_rmse_deg: metric(Some(2.5), None, None),
                        landmark_rmse_m: Some(metric(None, None, None)),
                        time_per_step_us: metric(Some(812.34), None, None),
                    },
                ),
                (
                    "dr".into(),
                    EstimatorSummary {
                        position_rmse_m: metric(Some(10.0), Some(10.0), None),
                        heading_rmse_deg: metric(None, None, None),
                        landmark_rmse_m: None,
                        time_per_step_us: metric(Some(0.4), None, None),
                    },
                ),
            ],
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
        // Right-aligned numeric columns end at the same character position.
        let len = |l: &str| l.chars().count();
        assert_eq!(len(lines[0]), len(lines[2]), "{t}");
        assert_eq!(len(lines[2]), len(lines[3]), "{t}");
    }
}
