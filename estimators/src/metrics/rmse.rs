//! Pose errors and root-mean-square errors (docs/estimators.md#metrics).
//!
//! The per-trial RMSE is `RMSE^m = sqrt((1/n_eval) Σ_k e_{k,m}²)` and the pooled RMSE is
//! `sqrt(Σ_m Σ_k e_{k,m}² / Σ_m n_m)`. Trials may differ in length (a route can end earlier in
//! one trial than in another), so the pooled value weighs every evaluation step equally rather
//! than every trial; with equal lengths this is exactly the docs/estimators.md#metrics formula.

use swarmslam_core::{Pose2, Real, wrap_angle};

/// Position error `e_k = ‖(x̂, ŷ) − (x, y)‖`, metres.
#[inline]
pub fn position_error(truth: &Pose2, estimate: &Pose2) -> Real {
    truth.distance(estimate)
}

/// Heading error `wrap(θ̂ − θ)`, radians in [−π, π).
#[inline]
pub fn heading_error(truth: &Pose2, estimate: &Pose2) -> Real {
    wrap_angle(estimate.theta - truth.theta)
}

/// A running sum of squared errors and their count: one trial's share of an RMSE.
///
/// Sums of these (over trials) give the pooled RMSE; see [`pooled_rmse`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SquaredErrorSum {
    /// Σ e², in the squared unit of the errors.
    pub sum: Real,
    /// Number of errors summed.
    pub count: usize,
}

impl SquaredErrorSum {
    /// Adds one error (any sign; it is squared).
    #[inline]
    pub fn push(&mut self, error: Real) {
        self.sum += error * error;
        self.count += 1;
    }

    /// Adds a squared error directly (e.g. a squared distance, saving a square root).
    #[inline]
    pub fn push_squared(&mut self, squared: Real) {
        self.sum += squared;
        self.count += 1;
    }

    /// The sum of two accumulators.
    #[inline]
    pub fn merged(self, other: SquaredErrorSum) -> SquaredErrorSum {
        SquaredErrorSum {
            sum: self.sum + other.sum,
            count: self.count + other.count,
        }
    }

    /// `sqrt(Σ e² / n)`; `None` when nothing was summed or the result is not finite
    /// (a diverged estimator's NaN or infinite error).
    pub fn rmse(&self) -> Option<Real> {
        if self.count == 0 {
            return None;
        }
        let r = (self.sum / self.count as Real).sqrt();
        r.is_finite().then_some(r)
    }
}

impl FromIterator<Real> for SquaredErrorSum {
    fn from_iter<I: IntoIterator<Item = Real>>(iter: I) -> Self {
        let mut acc = SquaredErrorSum::default();
        for e in iter {
            acc.push(e);
        }
        acc
    }
}

/// RMSE of a list of errors; `None` if it is empty or not finite.
pub fn rmse(errors: &[Real]) -> Option<Real> {
    errors.iter().copied().collect::<SquaredErrorSum>().rmse()
}

/// The pooled RMSE over trials and steps, `sqrt(Σ_m Σ_k e² / Σ_m n_m)`; `None` if no trial has errors.
pub fn pooled_rmse(trials: &[SquaredErrorSum]) -> Option<Real> {
    trials
        .iter()
        .fold(SquaredErrorSum::default(), |a, b| a.merged(*b))
        .rmse()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    #[test]
    fn errors_of_poses() {
        let truth = Pose2::new(1.0, 2.0, PI - 0.05);
        let est = Pose2::new(4.0, 6.0, -PI + 0.05);
        assert_relative_eq!(position_error(&truth, &est), 5.0, epsilon = 1e-12);
        // Across the ±π cut the wrapped error is +0.1 rad, not −2π + 0.1.
        assert_relative_eq!(heading_error(&truth, &est), 0.1, epsilon = 1e-12);
    }

    #[test]
    fn rmse_of_known_values() {
        assert_relative_eq!(
            rmse(&[3.0, -4.0]).unwrap(),
            (12.5f64).sqrt(),
            epsilon = 1e-12
        );
        assert_eq!(rmse(&[]), None);
        assert_eq!(rmse(&[1.0, f64::NAN]), None);
        assert_eq!(rmse(&[f64::INFINITY]), None);
    }

    #[test]
    fn pooled_rmse_weighs_steps_not_trials() {
        // Trial 1: one error of 1; trial 2: three errors of 3. Pooled = sqrt((1 + 27) / 4).
        let t1: SquaredErrorSum = [1.0].into_iter().collect();
        let t2: SquaredErrorSum = [3.0, 3.0, -3.0].into_iter().collect();
        assert_relative_eq!(
            pooled_rmse(&[t1, t2]).unwrap(),
            7.0f64.sqrt(),
            epsilon = 1e-12
        );
        // Equal lengths: the pooled RMSE is the RMS of the per-trial RMSEs.
        let a: SquaredErrorSum = [1.0, 2.0].into_iter().collect();
        let b: SquaredErrorSum = [3.0, 4.0].into_iter().collect();
        let rms_of_rmse = ((a.rmse().unwrap().powi(2) + b.rmse().unwrap().powi(2)) / 2.0).sqrt();
        assert_relative_eq!(pooled_rmse(&[a, b]).unwrap(), rms_of_rmse, epsilon = 1e-12);
        assert_eq!(pooled_rmse(&[]), None);
        assert_eq!(pooled_rmse(&[SquaredErrorSum::default()]), None);
    }

    #[test]
    fn push_squared_matches_push() {
        let mut a = SquaredErrorSum::default();
        let mut b = SquaredErrorSum::default();
        a.push(-2.5);
        b.push_squared(6.25);
        assert_eq!(a, b);
    }
}
