//! Augmented MCL's short- and long-term averages of the scan likelihood (*Probabilistic
//! Robotics* Table 8.3), which decide how many random poses a resampling injects.

use swarmslam_core::Real;

/// Exponential moving averages `w_slow` and `w_fast` of the weighted mean scan score.
///
/// ROS `amcl` starts both at the first update's score. With `bias_correction`, both start at
/// zero and are divided by `1 − (1 − α)^k` after `k` updates, which makes each the exponentially
/// weighted mean `Σ_j α(1 − α)^(k−j) w_j / (1 − (1 − α)^k)` of the scores seen so far.
///
/// Why the option (docs/estimators.md#amcl has the measurements): with α_slow = 0.001, ROS's `w_slow`
/// stays near the first score for about a thousand updates. On `amcl_building_loop.toml` with
/// `laser_max_beams = 360` (one trial) the start
/// cloud (ROS's σ of 0.5 m) scores 17.6 and the tracked filter 40–47; `w_slow` was still 19.7
/// after 100 updates, so the kidnap's drop to 35–39 left `w_fast` far above it and not one pose
/// was injected for 48 s. Corrected averages react to that drop; the cost is that the ratio
/// `w_fast / w_slow` then dips below 1 with the scan-to-scan spread of the score, and a few
/// poses are injected during plain tracking too.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LikelihoodAverages {
    bias_correction: bool,
    alpha_slow: Real,
    alpha_fast: Real,
    slow: Real,
    fast: Real,
    /// `(1 − α_slow)^k` and `(1 − α_fast)^k` after `k` updates.
    slow_decay: Real,
    fast_decay: Real,
}

impl LikelihoodAverages {
    /// Averages with the rates `recovery_alpha_slow` and `recovery_alpha_fast`, both in (0, 1],
    /// started as ROS does or (`bias_correction`) corrected for a start at zero.
    pub fn new(alpha_slow: Real, alpha_fast: Real, bias_correction: bool) -> Self {
        Self {
            bias_correction,
            alpha_slow,
            alpha_fast,
            slow: 0.0,
            fast: 0.0,
            slow_decay: 1.0,
            fast_decay: 1.0,
        }
    }

    /// Folds in the weighted mean score of one update.
    pub fn update(&mut self, w_avg: Real) {
        if !self.bias_correction && self.slow_decay == 1.0 {
            // ROS: both start at the first score and are never corrected (decay 0 below).
            self.slow = w_avg;
            self.fast = w_avg;
            self.slow_decay = 0.0;
            self.fast_decay = 0.0;
            return;
        }
        self.slow += self.alpha_slow * (w_avg - self.slow);
        self.fast += self.alpha_fast * (w_avg - self.fast);
        self.slow_decay *= 1.0 - self.alpha_slow;
        self.fast_decay *= 1.0 - self.alpha_fast;
    }

    /// `w_slow` (0 before the first update).
    pub fn w_slow(&self) -> Real {
        corrected(self.slow, self.slow_decay)
    }

    /// `w_fast` (0 before the first update).
    pub fn w_fast(&self) -> Real {
        corrected(self.fast, self.fast_decay)
    }

    /// The probability of drawing a random pose at a resampling, `max(0, 1 − w_fast/w_slow)`
    /// (0 before the first update).
    pub fn injection_probability(&self) -> Real {
        let slow = self.w_slow();
        if slow > 0.0 {
            (1.0 - self.w_fast() / slow).max(0.0)
        } else {
            0.0
        }
    }
}

fn corrected(raw: Real, decay: Real) -> Real {
    let seen = 1.0 - decay;
    if seen > 0.0 { raw / seen } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corrected_averages_carry_no_trace_of_the_start_and_ros_averages_do() {
        let mut ros = LikelihoodAverages::new(0.001, 0.1, false);
        ros.update(17.6);
        for _ in 0..100 {
            ros.update(44.0);
        }
        assert!((ros.w_slow() - 20.1).abs() < 0.2, "{}", ros.w_slow());
        for _ in 0..20 {
            ros.update(37.0);
        }
        assert_eq!(
            ros.injection_probability(),
            0.0,
            "the drop stays above ROS's w_slow"
        );
        let mut a = LikelihoodAverages::new(0.001, 0.1, true);
        assert_eq!(a.injection_probability(), 0.0);
        a.update(17.6);
        assert!((a.w_slow() - 17.6).abs() < 1e-9 && (a.w_fast() - 17.6).abs() < 1e-9);
        for _ in 0..100 {
            a.update(44.0);
        }
        // Uncorrected and started at the first score, w_slow would still be about 20.
        assert!(a.w_slow() > 43.0, "{}", a.w_slow());
        assert_eq!(a.injection_probability(), 0.0);
        for _ in 0..20 {
            a.update(37.0);
        }
        let p = a.injection_probability();
        assert!(
            p > 0.1 && p < 0.2,
            "a drop to 37 of 44 injects about 1 − 37/43: {p}"
        );
    }

    #[test]
    fn a_constant_score_is_its_own_average() {
        for corrected in [false, true] {
            let mut a = LikelihoodAverages::new(0.001, 0.1, corrected);
            for _ in 0..5 {
                a.update(3.0);
            }
            assert!((a.w_slow() - 3.0).abs() < 1e-12 && (a.w_fast() - 3.0).abs() < 1e-12);
            assert!(a.injection_probability().abs() < 1e-12);
        }
    }
}
