//! Judging orderings: is estimator A below B in a metric, clearly (paired difference beyond two
//! standard errors), only within the noise, or not at all — and chains and combinations of such
//! judgements.

use super::report_model::{Outcome, Verdict};
use super::run_statistics::Paired;
use super::table_cells::val;
use swarmslam_estimators::metrics::MetricSummary;

/// The judgement of `a < b` on one metric, with its one-line reason.
pub fn less(
    a_label: &str,
    a: Option<&MetricSummary>,
    b_label: &str,
    b: Option<&MetricSummary>,
    digits: usize,
) -> (Outcome, String) {
    let Some(p) = a.zip(b).and_then(|(a, b)| Paired::of(a, b)) else {
        return (
            Outcome::NotMeasured,
            format!("{a_label} or {b_label} has no value"),
        );
    };
    let rel = p.relative_percent();
    let rel = if rel.is_finite() {
        format!("{rel:+.0} %")
    } else {
        "n/a".to_owned()
    };
    let diff = format!(
        "paired diff {} ± {} (2 SE)",
        val(p.mean_diff, digits),
        val(2.0 * p.se, digits)
    );
    let (outcome, word) = match (p.a_lower(), p.significant()) {
        (true, true) => (Outcome::Yes, "clear"),
        (true, false) => (Outcome::Partly, "within noise"),
        (false, true) => (Outcome::No, "clearly reversed"),
        (false, false) => (Outcome::No, "reversed, within noise"),
    };
    let sign = if p.a_lower() { "<" } else { "≥" };
    (
        outcome,
        format!(
            "{a_label} {} {sign} {b_label} {} ({rel}; {diff}; {word})",
            val(p.a, digits),
            val(p.b, digits)
        ),
    )
}

/// Combines partial judgements: yes if all are yes, no if none is yes or partly, else partly;
/// not measured if all are not measured. The reasons are joined.
pub fn combine(expectation: impl Into<String>, parts: Vec<(Outcome, String)>) -> Verdict {
    let measured: Vec<Outcome> = parts
        .iter()
        .map(|(o, _)| *o)
        .filter(|o| *o != Outcome::NotMeasured)
        .collect();
    let outcome = if measured.is_empty() {
        Outcome::NotMeasured
    } else if measured.iter().all(|o| *o == Outcome::Yes) && measured.len() == parts.len() {
        Outcome::Yes
    } else if measured.iter().all(|o| *o == Outcome::No) {
        Outcome::No
    } else {
        Outcome::Partly
    };
    Verdict {
        expectation: expectation.into(),
        outcome,
        reason: parts
            .into_iter()
            .map(|(_, r)| r)
            .collect::<Vec<_>>()
            .join("; "),
    }
}

/// The judgements of a chain `c[0] < c[1] < …` (adjacent pairs).
pub fn chain(c: &[(&str, Option<&MetricSummary>)], digits: usize) -> Vec<(Outcome, String)> {
    c.windows(2)
        .map(|w| less(w[0].0, w[0].1, w[1].0, w[1].1, digits))
        .collect()
}

/// A verdict from a plain condition with its reason.
pub fn check(expectation: impl Into<String>, holds: bool, reason: impl Into<String>) -> Verdict {
    Verdict {
        expectation: expectation.into(),
        outcome: if holds { Outcome::Yes } else { Outcome::No },
        reason: reason.into(),
    }
}

/// A verdict on something this reproduction does not measure.
pub fn not_measured(expectation: impl Into<String>, reason: impl Into<String>) -> Verdict {
    Verdict {
        expectation: expectation.into(),
        outcome: Outcome::NotMeasured,
        reason: reason.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn summary(pooled: f64, per_trial: &[f64]) -> MetricSummary {
        MetricSummary {
            pooled: Some(pooled),
            mean: None,
            std: None,
            per_trial: per_trial.iter().map(|v| Some(*v)).collect(),
        }
    }

    #[test]
    fn chains_are_judged_pair_by_pair() {
        let a = summary(1.0, &[1.0, 1.1, 0.9]);
        let b = summary(2.0, &[2.0, 2.1, 1.9]);
        let c = summary(2.05, &[1.0, 3.0, 2.2]);
        let parts = chain(&[("a", Some(&a)), ("b", Some(&b)), ("c", Some(&c))], 2);
        assert_eq!(parts[0].0, Outcome::Yes);
        assert_eq!(parts[1].0, Outcome::Partly);
        assert_eq!(combine("a < b < c", parts).outcome, Outcome::Partly);
        let (o, why) = less("b", Some(&b), "a", Some(&a), 2);
        assert_eq!(o, Outcome::No);
        assert!(why.contains("clearly reversed"), "{why}");
        assert_eq!(
            combine("x", vec![less("a", None, "b", Some(&b), 2)]).outcome,
            Outcome::NotMeasured
        );
    }
}
