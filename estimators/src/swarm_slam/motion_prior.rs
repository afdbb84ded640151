//! The principled options of the swarm step (docs/estimators.md#particle-set-health): the motion
//! prior's log-density added to the fitness (`swarm.fitness_prior`), and a Laplace proposal around
//! the mode the swarm found, with the importance weight that goes with it
//! (`swarm.proposal = "laplace"`).
//!
//! The prior of particle `i` is `N(x̄_i, P_i)`: `x̄_i` is the noise-free prediction from its pose
//! after the last observation step and `P_i` the motion covariance propagated since then (the
//! FastSLAM core tracks both when the hook asks, `UpdateHook::wants_motion_prior`).

use crate::slam::LN_2PI;
use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{Pose2, Real, SimRng, wrap_angle};

/// Added to the diagonal of a propagated motion covariance before it is inverted
/// (`m², m², rad²`): one control step's covariance has rank 2 (a wheeled robot does not slide
/// sideways), so the prior would otherwise be degenerate.
pub const PRIOR_FLOOR: [Real; 3] = [1e-6, 1e-6, 1e-8];

/// A Gaussian over poses in information form: its mean, `Σ⁻¹` and `−½ ln det(2πΣ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseGaussian {
    /// The mean.
    pub mean: Pose2,
    /// `Σ⁻¹`.
    pub information: Matrix3<Real>,
    /// `−½ ln det(2π Σ)`.
    pub log_norm: Real,
}

impl PoseGaussian {
    /// `N(mean, cov + diag(PRIOR_FLOOR))`; `None` if that is not positive definite or not finite.
    pub fn regularised(mean: Pose2, cov: &Matrix3<Real>) -> Option<Self> {
        let c = cov + Matrix3::from_diagonal(&Vector3::from(PRIOR_FLOOR));
        let chol = c.cholesky()?;
        let ln_det: Real = 2.0 * chol.l().diagonal().iter().map(|v| v.ln()).sum::<Real>();
        let information = chol.inverse();
        let log_norm = -0.5 * (3.0 * LN_2PI + ln_det);
        (log_norm.is_finite() && information.iter().all(|v| v.is_finite())).then_some(Self {
            mean,
            information,
            log_norm,
        })
    }

    /// `ln N(x; mean, Σ)`.
    pub fn log_density(&self, x: &Pose2) -> Real {
        let d = Vector3::from(x.diff(&self.mean));
        self.log_norm - 0.5 * d.dot(&(self.information * d))
    }
}

/// A draw from the Laplace proposal `q = N(mode, (P⁻¹ + I_obs)⁻¹)` and the log-weight
/// correction `ln p(x | prior) − ln q(x)` that makes `p(z | x)` (added by the core) a proper
/// importance weight for it. `None` if the information is not positive definite; the caller
/// then keeps the mode.
pub fn laplace_draw(
    prior: &PoseGaussian,
    mode: &Pose2,
    observation_info: &Matrix3<Real>,
    rng: &mut SimRng,
) -> Option<(Pose2, Real)> {
    let info = prior.information + observation_info;
    let info = 0.5 * (info + info.transpose());
    let chol = info.cholesky()?;
    let e = Vector3::new(
        rng.sample::<Real, _>(StandardNormal),
        rng.sample::<Real, _>(StandardNormal),
        rng.sample::<Real, _>(StandardNormal),
    );
    // Λ = L Lᵀ, so d = L⁻ᵀ e has covariance Λ⁻¹.
    let d = chol.l().transpose().solve_upper_triangular(&e)?;
    let x = Pose2::new(mode.x + d[0], mode.y + d[1], wrap_angle(mode.theta + d[2]));
    let ln_det_info: Real = 2.0 * chol.l().diagonal().iter().map(|v| v.ln()).sum::<Real>();
    let log_q = -0.5 * e.dot(&e) - 1.5 * LN_2PI + 0.5 * ln_det_info;
    let correction = prior.log_density(&x) - log_q;
    (correction.is_finite() && d.iter().all(|v| v.is_finite())).then_some((x, correction))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn the_prior_density_is_a_normalised_gaussian() {
        let cov = Matrix3::from_diagonal(&Vector3::new(0.04, 0.09, 0.01));
        let g = PoseGaussian::regularised(Pose2::new(1.0, 2.0, 0.5), &cov).unwrap();
        let c = cov + Matrix3::from_diagonal(&Vector3::from(PRIOR_FLOOR));
        let expected = -0.5 * (3.0 * LN_2PI + c.determinant().ln());
        assert!((g.log_density(&g.mean) - expected).abs() < 1e-12);
        // One standard deviation along x costs ½.
        let x = Pose2::new(1.0 + c[(0, 0)].sqrt(), 2.0, 0.5);
        assert!((g.log_density(&g.mean) - g.log_density(&x) - 0.5).abs() < 1e-9);
        // A rank-2 one-step covariance is usable thanks to the floor.
        let rank2 = Matrix3::new(0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.001);
        assert!(PoseGaussian::regularised(Pose2::new(0.0, 0.0, 0.0), &rank2).is_some());
        assert!(PoseGaussian::regularised(Pose2::new(0.0, 0.0, 0.0), &(-cov)).is_none());
    }

    #[test]
    fn laplace_draws_have_the_posterior_spread_and_weights_that_correct_for_it() {
        // Prior N(0, I), observation information 3 I: posterior variance ¼ per axis.
        let prior =
            PoseGaussian::regularised(Pose2::new(0.0, 0.0, 0.0), &Matrix3::identity()).unwrap();
        let obs = 3.0 * Matrix3::identity();
        let mode = Pose2::new(0.2, -0.1, 0.05);
        let mut rng = SimRng::seed_from_u64(7);
        let n = 20_000;
        let (mut sx, mut sxx) = (0.0, 0.0);
        for _ in 0..n {
            let (x, c) = laplace_draw(&prior, &mode, &obs, &mut rng).unwrap();
            assert!(c.is_finite());
            sx += x.x - mode.x;
            sxx += (x.x - mode.x).powi(2);
        }
        let mean = sx / Real::from(n);
        let var = sxx / Real::from(n) - mean * mean;
        assert!(mean.abs() < 0.01, "mean offset {mean}");
        assert!((var - 0.25).abs() < 0.01, "variance {var}");
        // With a Gaussian likelihood p(z | x) = N(x; a, I/3) the Laplace proposal around the
        // posterior mode is the exact posterior, so every draw's full log-weight
        // ln p(z | x) + correction is the log-evidence Σ_d ln N(a_d; 0, 1 + 1/3).
        let a = Vector3::new(0.8, -0.4, 0.2);
        let posterior_mode = Pose2::new(0.75 * a[0], 0.75 * a[1], 0.75 * a[2]);
        let evidence: Real = (0..3)
            .map(|d| -0.5 * (LN_2PI + (4.0_f64 / 3.0).ln()) - 0.5 * a[d] * a[d] / (4.0 / 3.0))
            .sum();
        for _ in 0..100 {
            let (x, c) = laplace_draw(&prior, &posterior_mode, &obs, &mut rng).unwrap();
            let r = Vector3::new(x.x, x.y, x.theta) - a;
            let ln_lik = -0.5 * (3.0 * LN_2PI + (1.0_f64 / 27.0).ln()) - 1.5 * r.dot(&r);
            assert!(
                (ln_lik + c - evidence).abs() < 1e-4,
                "log-weight {} vs log-evidence {evidence}",
                ln_lik + c
            );
        }
    }
}
