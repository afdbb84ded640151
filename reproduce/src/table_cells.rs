//! Formatting of table cells: numbers with a fixed number of decimals, `mean ± sd`, and `n/a` for
//! anything missing or not finite (a report never prints NaN).

use swarmslam_core::Real;
use swarmslam_envs::runner::NeesSummary;
use swarmslam_estimators::metrics::MetricSummary;

/// What a missing or non-finite value prints as.
pub const MISSING: &str = "n/a";

/// `v` with `digits` decimals, or [`MISSING`].
pub fn num(v: Option<Real>, digits: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}"),
        _ => MISSING.to_owned(),
    }
}

/// `v` with `digits` decimals, or [`MISSING`].
pub fn val(v: Real, digits: usize) -> String {
    num(Some(v), digits)
}

/// A value in scientific notation with 3 significant digits (optimiser results), or [`MISSING`].
pub fn sci(v: Real) -> String {
    if v.is_finite() {
        format!("{v:.3e}")
    } else {
        MISSING.to_owned()
    }
}

/// A NEES value: two decimals below 10⁴, scientific notation above (collapsed filters reach
/// 10²⁸), or [`MISSING`].
pub fn nees_value(v: Real) -> String {
    if !v.is_finite() {
        MISSING.to_owned()
    } else if v.abs() < 1e4 {
        format!("{v:.2}")
    } else {
        format!("{v:.1e}")
    }
}

/// The three NEES cells of a table row: the median of the trial-averaged series, the median over
/// the trials of the per-trial medians, and [`nees_cell`]'s band fractions; `n/a` without a
/// summary.
pub fn nees_cells(st: Option<&NeesSummary>) -> [String; 3] {
    let na = || "n/a".to_owned();
    [
        st.and_then(|n| n.median).map_or_else(na, nees_value),
        st.and_then(NeesSummary::trial_median)
            .map_or_else(na, nees_value),
        st.map_or_else(na, nees_cell),
    ]
}

/// `mean ± sd` with `digits` decimals (`mean` alone for one trial), or [`MISSING`].
pub fn mean_sd(mean: Option<Real>, sd: Option<Real>, digits: usize) -> String {
    match (mean, sd) {
        (Some(m), Some(s)) if m.is_finite() && s.is_finite() => {
            format!("{m:.digits$} ± {s:.digits$}")
        }
        (Some(m), _) if m.is_finite() => format!("{m:.digits$}"),
        _ => MISSING.to_owned(),
    }
}

/// The pooled value of a summary.
pub fn pooled(s: Option<&MetricSummary>, digits: usize) -> String {
    num(s.and_then(|s| s.pooled), digits)
}

/// `mean ± sd` over trials of a summary.
pub fn over_trials(s: Option<&MetricSummary>, digits: usize) -> String {
    s.map_or_else(|| MISSING.to_owned(), |s| mean_sd(s.mean, s.std, digits))
}

/// A fraction as a percentage with no decimals.
pub fn percent(fraction: Real) -> String {
    if fraction.is_finite() {
        format!("{:.0} %", 100.0 * fraction)
    } else {
        MISSING.to_owned()
    }
}

/// `inside / above (band lo–hi); trials in band; regularised` of a NEES summary: the
/// fractions of steps whose trial-averaged NEES is inside and above its band, the fraction of
/// trials whose own median NEES is inside the one-trial band, and how many covariances needed
/// regularisation.
pub fn nees_cell(n: &NeesSummary) -> String {
    let trials = n.per_trial_median.iter().flatten().count();
    format!(
        "{} / {} (band {:.2}–{:.2}); trial medians in band: {} of {trials}; regularised: {}",
        percent(n.inside),
        percent(n.above),
        n.lower,
        n.upper,
        n.trials_inside
            .map_or(0, |f| (f * trials as Real).round() as usize),
        n.regularised
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_and_non_finite_values_print_na() {
        assert_eq!(num(Some(1.23456), 2), "1.23");
        assert_eq!(num(Some(Real::NAN), 2), MISSING);
        assert_eq!(num(None, 2), MISSING);
        assert_eq!(mean_sd(Some(1.0), Some(0.5), 1), "1.0 ± 0.5");
        assert_eq!(mean_sd(Some(1.0), None, 1), "1.0");
        assert_eq!(sci(Real::INFINITY), MISSING);
        assert_eq!(percent(0.25), "25 %");
    }
}
