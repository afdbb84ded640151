//! Odometry: what the actuators report, plus noise (docs/models.md#odometry).

use crate::config::OdometryConfig;
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{Control, SimRng};

/// Adds `N(0, diag(σ_v², σ_w²))` to a reported control, with `σ_v = sigma_v + k_v |v|` and
/// `σ_w = sigma_w + k_w |w| + k_wv |v|` evaluated at the reported control (docs/models.md#unicycle-and-differential-drive).
///
/// `w` is the steering angle for the bicycle (Bailey's convention: the estimators get the commanded
/// `(V, G)` plus `N(0, Q)`) and the yaw rate otherwise. One draw of `v` then one of `w` per step.
#[derive(Clone, Debug, PartialEq)]
pub struct Odometry {
    cfg: OdometryConfig,
}

impl Odometry {
    /// The odometry of a validated `sensors.odometry` ([`OdometryConfig::validate`]).
    pub fn new(cfg: &OdometryConfig) -> Self {
        debug_assert_eq!(
            cfg.validate("sensors.odometry"),
            Ok(()),
            "unvalidated odometry"
        );
        Self { cfg: cfg.clone() }
    }

    /// The noise configuration.
    pub fn config(&self) -> &OdometryConfig {
        &self.cfg
    }

    /// `(σ_v, σ_w)` at control `u`.
    pub fn sigmas(&self, u: Control) -> (f64, f64) {
        let c = &self.cfg;
        (
            c.sigma_v + c.k_v * u.v.abs(),
            c.sigma_w + c.k_w * u.w.abs() + c.k_wv * u.v.abs(),
        )
    }

    /// The noisy odometry of the reported control `u`.
    pub fn measure(&self, u: Control, rng: &mut SimRng) -> Control {
        let (sv, sw) = self.sigmas(u);
        let nv: f64 = rng.sample(StandardNormal);
        let nw: f64 = rng.sample(StandardNormal);
        Control::new(u.v + sv * nv, u.w + sw * nw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_core::stream_rng;

    #[test]
    fn noise_has_the_configured_standard_deviations() {
        let cfg = OdometryConfig {
            sigma_v: 0.02,
            k_v: 0.1,
            sigma_w: 0.01,
            k_w: 0.1,
            k_wv: 0.05,
        };
        let odo = Odometry::new(&cfg);
        let u = Control::new(2.0, -0.5);
        let (sv, sw) = odo.sigmas(u);
        assert!((sv - 0.22).abs() < 1e-12 && (sw - 0.16).abs() < 1e-12);
        let mut rng = stream_rng(3, "odometry");
        let n = 20_000;
        let (mut m, mut s) = ([0.0; 2], [0.0; 2]);
        for _ in 0..n {
            let z = odo.measure(u, &mut rng);
            let e = [z.v - u.v, z.w - u.w];
            for k in 0..2 {
                m[k] += e[k] / n as f64;
                s[k] += e[k] * e[k] / n as f64;
            }
        }
        // Means within 4 standard errors, standard deviations within 3 %.
        assert!(m[0].abs() < 4.0 * sv / (n as f64).sqrt());
        assert!(m[1].abs() < 4.0 * sw / (n as f64).sqrt());
        assert!((s[0].sqrt() / sv - 1.0).abs() < 0.03);
        assert!((s[1].sqrt() / sw - 1.0).abs() < 0.03);
        let zero = Odometry::new(&OdometryConfig {
            sigma_v: 0.0,
            sigma_w: 0.0,
            ..cfg.clone()
        });
        assert_eq!(
            zero.measure(Control::new(0.0, 0.0), &mut rng),
            Control::new(0.0, 0.0)
        );
        let bad = OdometryConfig {
            sigma_v: -1.0,
            ..cfg
        };
        assert!(bad.validate("sensors.odometry").is_err());
    }
}
