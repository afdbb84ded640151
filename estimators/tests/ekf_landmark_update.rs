//! The landmark EKF of docs/estimators.md#landmark-ekf against the closed-form (information-form) Kalman update of the
//! linearised problem, and its log-likelihood against the Gaussian density.

use nalgebra::Matrix2;
use swarmslam_core::{Point2, Pose2, RangeBearing, range_bearing};
use swarmslam_estimators::slam::{
    Chol2, Landmark, Linearised, SensorMount, apply_update, update_landmark,
};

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
    let lin = Linearised::new(&pose, &SensorMount::ZERO, &prior, &z, &r);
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
    let ll = update_landmark(&mut lm, &pose, &SensorMount::ZERO, &z, &r);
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
    let lm = Landmark::from_observation(&pose, &SensorMount::ZERO, &z, &r, Some(4));
    assert!((lm.mean - Point2::new(0.0, 10.0)).norm() < 1e-12);
    // Along the beam (y) the range variance, across it (x) r² σ_b².
    assert!((lm.cov - Matrix2::new(100.0 * 1e-4, 0.0, 0.0, 0.01)).norm() < 1e-12);
    assert_eq!(lm.id, Some(4));
}

/// Regression for the flaky robustness proptest (FastSLAM 2.0, `ml`, filter `σ_r = 1e-6 m` against
/// a simulated 1.5 m / 15°): the prior recorded there is extremely thin along one direction
/// (eigenvalues 48.6 and 1e-12, from the 1e-6 m range noise) and is seen from a pose whose line of
/// sight is far off that direction. The Joseph form cancels catastrophically (gains ~1e4): it
/// returned eigenvalues (3.594e-4, −3.3e-11), right in the wide direction but with a rounding error
/// 60 times the true thin eigenvalue. The update must stay positive definite and match the exact
/// posterior, computed offline from the same inputs with 50-digit arithmetic (mpmath):
/// eigenvalues 3.594e-4 and 4.996e-13.
#[test]
fn an_ill_conditioned_update_stays_positive_definite_and_accurate() {
    let prior = Landmark {
        mean: Point2::new(0.0, 0.0),
        cov: Matrix2::new(
            26.986482194464056,
            24.169576102921184,
            24.169576102921184,
            21.64670462735533,
        ),
        id: None,
        counter: 1,
    };
    let r = Matrix2::new(1e-12, 0.0, 0.0, 0.06773699647564324);
    let hm = Matrix2::new(
        -0.6671037352619823,
        0.7449648356798536,
        -0.034357530507408245,
        -0.030766602446346023,
    );
    let s = hm * prior.cov * hm.transpose() + r;
    let lin = Linearised {
        nu: nalgebra::Vector2::new(0.010903688333158357, -0.6971511769644128),
        hx: nalgebra::Matrix2x3::zeros(),
        hm,
        s: 0.5 * (s + s.transpose()),
    };
    let chol = Chol2::new(&lin.s).unwrap();
    let mut lm = prior;
    apply_update(&mut lm, &lin, &chol, &r);
    assert!(lm.mean.iter().all(|v| v.is_finite()));
    assert_eq!(lm.cov, lm.cov.transpose());
    assert!(lm.cov.cholesky().is_some(), "not PD: {}", lm.cov);
    let exact = Matrix2::new(
        1.994_564_430_563_143_8e-4,
        1.786_233_686_710_784_5e-4,
        1.786_233_686_710_784_5e-4,
        1.599_662_940_241_598_6e-4,
    );
    let rel = (lm.cov - exact).norm() / exact.norm();
    assert!(rel < 1e-3, "{} vs {} (relative error {rel})", lm.cov, exact);
    // The thin direction: the exact small eigenvalue is 4.996e-13. The prior's thin direction is
    // itself only representable to ~1 % (entries of 24 carry rounding of ~2e-15 against a 1e-12
    // eigenvalue), hence the loose bound.
    let small = lm.cov.symmetric_eigen().eigenvalues.min();
    assert!(
        (small - 4.996e-13).abs() < 0.05 * 4.996e-13,
        "small eigenvalue {small}"
    );
}

/// A filter `R_e` with a zero entry gives a rank-1 initial covariance; it is floored to a
/// positive definite one with condition number `1e12` (docs/estimators.md#landmark-ekf numerical safeguard).
#[test]
fn a_degenerate_initial_covariance_is_floored_to_positive_definite() {
    let r = Matrix2::new(1e-12, 0.0, 0.0, 0.0);
    let z = RangeBearing {
        range: 10.0,
        bearing: 0.3,
    };
    let lm =
        Landmark::from_observation(&Pose2::new(1.0, 2.0, 0.1), &SensorMount::ZERO, &z, &r, None);
    assert!(lm.cov.cholesky().is_some(), "{}", lm.cov);
    let eig = lm.cov.symmetric_eigen().eigenvalues;
    assert!((eig.max() - 1e-12).abs() < 1e-20);
    assert!(eig.min() >= 0.99e-24 && eig.min() <= 1.01e-24, "{eig}");
    // A fully noiseless filter keeps an exactly zero covariance.
    let zero = Landmark::from_observation(
        &Pose2::default(),
        &SensorMount::ZERO,
        &z,
        &Matrix2::zeros(),
        None,
    );
    assert_eq!(zero.cov, Matrix2::zeros());
}
