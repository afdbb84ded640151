//! Judging orderings: is estimator A below B in a metric, clearly (paired difference beyond two
//! standard errors), only within the noise, or not at all — and chains and combinations of such
//! judgements.

use super::report_model::{Outcome, Verdict};
use super::run_statistics::Paired;
use super::table_cells::{nees_value, val};
use swarmslam_core::Real;
use swarmslam_envs::runner::NeesSummary;
use swarmslam_estimators::metrics::MetricSummary;

/// One part of a verdict: its outcome, whether it is clearly reversed (the opposite of the
/// expectation holds beyond the trial-to-trial noise), and its one-line reason.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// How this part judges the expectation.
    pub outcome: Outcome,
    /// The opposite holds clearly: such a part turns a combined verdict into "no".
    pub clearly_reversed: bool,
    /// Why, in one line.
    pub reason: String,
}

impl Part {
    /// A part that is not clearly reversed (a plain threshold check, or one not measured).
    pub fn new(outcome: Outcome, reason: impl Into<String>) -> Self {
        Part {
            outcome,
            clearly_reversed: false,
            reason: reason.into(),
        }
    }

    /// The same judgement with its reason prefixed, e.g. by the metric or pairing it is about.
    pub fn labelled(self, label: &str) -> Self {
        Part {
            reason: format!("{label}: {}", self.reason),
            ..self
        }
    }

    /// A clearly reversed part from a plain check (the opposite of the expectation was measured).
    pub fn reversed(reason: impl Into<String>) -> Self {
        Part {
            outcome: Outcome::No,
            clearly_reversed: true,
            reason: reason.into(),
        }
    }
}

impl From<(Outcome, String)> for Part {
    fn from((outcome, reason): (Outcome, String)) -> Self {
        Part::new(outcome, reason)
    }
}

/// The judgement of `a < b` on one metric, with its one-line reason.
pub fn less(
    a_label: &str,
    a: Option<&MetricSummary>,
    b_label: &str,
    b: Option<&MetricSummary>,
    digits: usize,
) -> Part {
    let Some(p) = a.zip(b).and_then(|(a, b)| Paired::of(a, b)) else {
        return Part::new(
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
    Part {
        outcome,
        clearly_reversed: !p.a_lower() && p.significant(),
        reason: format!(
            "{a_label} {} {sign} {b_label} {} ({rel}; {diff}; {word})",
            val(p.a, digits),
            val(p.b, digits)
        ),
    }
}

/// Combines partial judgements into one verdict.
///
/// - *not measured* if no part is measured;
/// - *yes* if every part is measured and yes;
/// - *no* if any part is clearly reversed (the opposite holds beyond the noise), or if fewer than
///   half of the measured parts point the stated way (yes or partly);
/// - *partly* otherwise.
///
/// The reasons are joined.
pub fn combine<P: Into<Part>>(
    expectation: impl Into<String>,
    parts: impl IntoIterator<Item = P>,
) -> Verdict {
    let parts: Vec<Part> = parts.into_iter().map(Into::into).collect();
    let measured: Vec<&Part> = parts
        .iter()
        .filter(|p| p.outcome != Outcome::NotMeasured)
        .collect();
    let pointing = measured
        .iter()
        .filter(|p| matches!(p.outcome, Outcome::Yes | Outcome::Partly))
        .count();
    let outcome = if measured.is_empty() {
        Outcome::NotMeasured
    } else if measured.len() == parts.len() && measured.iter().all(|p| p.outcome == Outcome::Yes) {
        Outcome::Yes
    } else if measured.iter().any(|p| p.clearly_reversed) || 2 * pointing < measured.len() {
        Outcome::No
    } else {
        Outcome::Partly
    };
    Verdict {
        expectation: expectation.into(),
        outcome,
        reason: parts
            .into_iter()
            .map(|p| p.reason)
            .collect::<Vec<_>>()
            .join("; "),
    }
}

/// The judgements of a chain `c[0] < c[1] < …` (adjacent pairs).
pub fn chain(c: &[(&str, Option<&MetricSummary>)], digits: usize) -> Vec<Part> {
    c.windows(2)
        .map(|w| less(w[0].0, w[0].1, w[1].0, w[1].1, digits))
        .collect()
}

/// The judgement "`a`'s NEES is higher than `b`'s", made per trial on the same data: `a`'s
/// per-trial median NEES exceeds `b`'s in more than half of the trials both have. The reason gives
/// that count, each one's median over trials and its share of trials whose median lies above the
/// one-trial χ² band. Saturated band fractions of the trial-averaged series cannot tell two
/// collapsed filters apart; per-trial medians can.
pub fn nees_higher(a_label: &str, a: &NeesSummary, b_label: &str, b: &NeesSummary) -> Part {
    let pairs: Vec<(Real, Real)> = a
        .per_trial_median
        .iter()
        .zip(&b.per_trial_median)
        .filter_map(|(x, y)| x.zip(*y))
        .collect();
    if pairs.is_empty() {
        return Part::new(
            Outcome::NotMeasured,
            format!("{a_label} or {b_label} has no finite per-trial NEES"),
        );
    }
    let higher = pairs.iter().filter(|(x, y)| x > y).count();
    let holds = 2 * higher > pairs.len();
    let describe = |label: &str, n: &NeesSummary| {
        format!(
            "{label} median of trial medians {}, trials above band {}",
            n.trial_median()
                .map_or_else(|| "n/a".to_owned(), nees_value),
            n.trials_above()
                .map_or_else(|| "n/a".to_owned(), |f| format!("{:.0} %", 100.0 * f))
        )
    };
    let reason = format!(
        "{a_label}'s per-trial median NEES is above {b_label}'s in {higher} of {} trials ({}; {})",
        pairs.len(),
        describe(a_label, a),
        describe(b_label, b)
    );
    if holds {
        Part::new(Outcome::Yes, reason)
    } else if 2 * higher < pairs.len() {
        // Most trials show the opposite on the same data.
        Part::reversed(reason)
    } else {
        Part::new(Outcome::No, reason)
    }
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
        assert_eq!(parts[0].outcome, Outcome::Yes);
        assert_eq!(parts[1].outcome, Outcome::Partly);
        assert_eq!(combine("a < b < c", parts).outcome, Outcome::Partly);
        let p = less("b", Some(&b), "a", Some(&a), 2);
        assert_eq!(p.outcome, Outcome::No);
        assert!(p.clearly_reversed);
        assert!(p.reason.contains("clearly reversed"), "{}", p.reason);
        assert_eq!(
            combine("x", vec![less("a", None, "b", Some(&b), 2)]).outcome,
            Outcome::NotMeasured
        );
    }

    #[test]
    fn partly_needs_half_the_parts_and_nothing_clearly_reversed() {
        let a = summary(1.0, &[1.0, 1.1, 0.9]);
        let b = summary(2.0, &[2.0, 2.1, 1.9]);
        let yes = || less("a", Some(&a), "b", Some(&b), 2);
        let reversed = || less("b", Some(&b), "a", Some(&a), 2);
        let plain_no = || Part::new(Outcome::No, "threshold missed");
        // One clearly reversed part decides, however many parts hold.
        assert_eq!(
            combine("x", vec![yes(), yes(), reversed()]).outcome,
            Outcome::No
        );
        // A plain miss among holding parts leaves "partly" while at least half hold.
        assert_eq!(
            combine("x", vec![yes(), yes(), plain_no()]).outcome,
            Outcome::Partly
        );
        assert_eq!(
            combine("x", vec![yes(), plain_no()]).outcome,
            Outcome::Partly
        );
        assert_eq!(
            combine("x", vec![yes(), plain_no(), plain_no()]).outcome,
            Outcome::No
        );
        // Parts not measured neither hold nor count against.
        let unmeasured = Part::new(Outcome::NotMeasured, "not run");
        assert_eq!(
            combine("x", vec![yes(), unmeasured.clone()]).outcome,
            Outcome::Partly
        );
        assert_eq!(combine("x", vec![yes(), yes()]).outcome, Outcome::Yes);
        assert!(Part::reversed("opposite").clearly_reversed);
    }

    fn nees(per_trial_median: &[Option<Real>]) -> NeesSummary {
        NeesSummary {
            dof: 3,
            lower: 2.0,
            upper: 4.0,
            mean: None,
            median: None,
            inside: 0.0,
            above: 1.0,
            below: 0.0,
            nan_steps: 0,
            regularised: 0,
            per_trial: per_trial_median.to_vec(),
            per_trial_median: per_trial_median.to_vec(),
            trial_lower: 0.216,
            trial_upper: 9.35,
            trials_inside: None,
        }
    }

    #[test]
    fn nees_is_compared_trial_by_trial() {
        let collapsed = nees(&[Some(1e20), Some(5e3), Some(40.0), None]);
        let base = nees(&[Some(3e3), Some(4e3), Some(50.0), Some(2.0)]);
        // Higher in 2 of the 3 trials both have: holds, whatever the saturated band fractions.
        let p = nees_higher("swarm", &collapsed, "base", &base);
        assert_eq!(p.outcome, Outcome::Yes, "{}", p.reason);
        assert!(p.reason.contains("2 of 3 trials"), "{}", p.reason);
        let q = nees_higher("base", &base, "swarm", &collapsed);
        assert!(q.clearly_reversed, "{}", q.reason);
        assert_eq!(collapsed.trials_above(), Some(1.0));
        assert_eq!(base.trial_median(), Some(1525.0));
        let none = nees_higher("swarm", &nees(&[None]), "base", &base);
        assert_eq!(none.outcome, Outcome::NotMeasured);
    }
}
