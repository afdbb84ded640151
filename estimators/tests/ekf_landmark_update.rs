//! The landmark EKF of §1.8 against the closed-form (information-form) Kalman update of the
//! linearised problem, and its log-likelihood against the Gaussian density.

use nalgebra::Matrix2;
use swarmslam_core::{Point2, Pose2, RangeBearing, range_bearing};
use swarmslam_estimators::slam::{Chol2, Landmark, Linearised, update_landmark};

#[test]
fn landmark_update_matches_the_closed_form() {
    let pose = Pose2::new(1.0, -2.0, 0.4);
    let prior = Landmark {
        mean: Point2::new(9.0, 3.0),
        cov: Matrix2::new(0.5, 0.1, 0.1, 0.3),
        id: None,
        counter: 1,
    };
    let r = Matrix2::new(0.1f64.powi(2), 0.0, 0.0, 1f64.to_radians().powi(2));
    let truth = Point2::new(9.4, 2.7);
    let zt = range_bearing::observe(&pose, &truth);
    let z = RangeBearing {
        range: zt.range + 0.05,
        bearing: zt.bearing - 0.01,
    };
    // Closed form of the linearised problem: Σ⁺ = (Σ⁻¹ + Hᵀ R⁻¹ H)⁻¹, μ⁺ = μ + Σ⁺ Hᵀ R⁻¹ ν.
    let lin = Linearised::new(&pose, &prior, &z, &r);
    let h = lin.hm;
    let rinv = r.try_inverse().unwrap();
    let post_cov = (prior.cov.try_inverse().unwrap() + h.transpose() * rinv * h)
        .try_inverse()
        .unwrap();
    let post_mean = prior.mean + post_cov * h.transpose() * rinv * lin.nu;
    let s = h * prior.cov * h.transpose() + r;
    let expected_ll = -0.5 * (lin.nu.transpose() * s.try_inverse().unwrap() * lin.nu)[0]
        - (2.0 * std::f64::consts::PI * s).determinant().ln() * 0.5;

    let mut lm = prior;
    let ll = update_landmark(&mut lm, &pose, &z, &r);
    assert!(
        (lm.mean - post_mean).norm() < 1e-10,
        "{} vs {}",
        lm.mean,
        post_mean
    );
    assert!((lm.cov - post_cov).norm() < 1e-12);
    assert!((ll - expected_ll).abs() < 1e-10, "{ll} vs {expected_ll}");
    assert_eq!(lm.cov, lm.cov.transpose());
    assert!(lm.cov.cholesky().is_some());
    assert!(Chol2::new(&s).is_some());
}

#[test]
fn a_new_landmark_has_the_inverse_model_covariance() {
    let pose = Pose2::new(0.0, 0.0, 0.0);
    let r = Matrix2::new(0.01, 0.0, 0.0, 1e-4);
    let z = RangeBearing {
        range: 10.0,
        bearing: std::f64::consts::FRAC_PI_2,
    };
    let lm = Landmark::from_observation(&pose, &z, &r, Some(4));
    assert!((lm.mean - Point2::new(0.0, 10.0)).norm() < 1e-12);
    // Along the beam (y) the range variance, across it (x) r² σ_b².
    assert!((lm.cov - Matrix2::new(100.0 * 1e-4, 0.0, 0.0, 0.01)).norm() < 1e-12);
    assert_eq!(lm.id, Some(4));
}
