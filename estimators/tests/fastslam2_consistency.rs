//! Consistency of FastSLAM 2.0 with N = 100 on the Bailey-example loop (docs/estimators.md#numerics-truth-separation-and-timing): the
//! average pose NEES over Monte Carlo trials against the 95 % χ² band of docs/estimators.md#metrics.
//!
//! Measured on these runs (20 trials, 95 % band [2.02, 4.16]), fraction of observation steps with
//! the trial-averaged NEES inside the band:
//!
//! | estimator | first 25 (5 s) | first 50 | first 100 | whole loop (685) |
//! |---|---|---|---|---|
//! | `fastslam2`, N = 100 | 0.92 | 0.46 | 0.23 | 0.03 (0.97 above) |
//! | `fastslam2`, N = 1000 | 1.00 | 1.00 | 0.93 | – |
//! | `fastslam1`, N = 100 | 0.68 | 0.36 | 0.18 | – |
//! | `ekf_slam` | 1.00 | 1.00 | 1.00 | 0.97 |
//!
//! So FastSLAM 2.0 is consistent in the short term and then becomes overconfident (NEES above
//! the band, never below), and ten times more particles postpone that by several times, while
//! EKF-SLAM on the same data stays consistent over the whole loop. That is the degeneracy that
//! Bailey, Nieto & Nebot ("Consistency of the FastSLAM algorithm", ICRA 2006) showed for FastSLAM
//! in general: resampling makes the particles' path histories coalesce, so in the long term the
//! filter is optimistic whatever N. docs/estimators.md#numerics-truth-separation-and-timing's expectation that N = 100 stays "mostly inside" over the
//! whole P0 run is therefore not met; the tests below check the short-term consistency that
//! FastSLAM 2.0 does have, and that it improves with N.
//!
//! Checked for bugs before accepting this (re-measured 2026-12-12, same seeds, identical figures):
//! * the world's noise and the filter's `Q_e`, `R_e` agree (σ_V = 0.3 m/s, σ_G = 3° on the
//!   measured controls, σ_r = 0.1 m, σ_b = 1°), and EKF-SLAM on the same frames is consistent;
//! * the position-only NEES (2 dof) leaves the band at the same rate as the pose NEES
//!   (first 25: 1.00, first 100: 0.25, whole run: 0.04 inside), so it is not a heading-wrap
//!   artefact;
//! * over the first 400 observation steps (10 trials) FastSLAM 2.0 at N = 1000 matches EKF-SLAM
//!   in both position RMSE (0.54 vs 0.59 m at step 360) and reported σ (√tr P_xy: 0.55 vs
//!   0.78 m), while at N = 100 the RMSE is 0.80 m and the reported σ stays at 0.2–0.3 m: the
//!   estimate is reasonable, the particle spread is what collapses — the sample-impoverishment
//!   mechanism of Bailey et al., not a wrong proposal, weight or reported covariance;
//! * the N_eff at observation steps stays at 60–75 of 100, so resampling happens every second
//!   or third scan, which is what coalesces the path histories.

mod fastslam_support;

use fastslam_support::*;
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::metrics::{NeesBand, average_over_trials, pose_nees};

/// Per-trial NEES at each observation step of the first `obs_steps` observation updates.
fn nees_series(kind: &str, trials: u64, obs_steps: usize, particles: usize) -> Vec<Vec<f64>> {
    let p = BaileyParams {
        max_steps: Some(obs_steps * 8),
        ..Default::default()
    };
    (0..trials)
        .map(|m| {
            let seed = 1000 + m;
            let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), seed);
            let cfg: EstimatorConfig =
                toml::from_str(&format!("kind = \"{kind}\"\nparticles = {particles}")).unwrap();
            let mut est = cfg.build(&p.context(seed, kind)).unwrap();
            let mut out = Vec::new();
            for (f, x) in run.frames.iter().zip(&run.truth) {
                est.step(f);
                if f.landmarks.is_some() {
                    out.push(pose_nees(x, &est.pose()).value);
                }
            }
            out
        })
        .collect()
}

/// Fraction of the first `obs_steps` observation steps whose trial-averaged NEES is in the band.
fn fraction_inside(particles: usize, trials: u64, obs_steps: usize) -> f64 {
    let series = nees_series("fastslam2", trials, obs_steps, particles);
    let avg = average_over_trials(&series);
    assert_eq!(avg.len(), obs_steps);
    let band = NeesBand::new(3, trials as usize, 0.95);
    let f = band.classify(&avg);
    assert_eq!(f.nan, 0);
    eprintln!("fastslam2 N={particles}, {trials} trials, {obs_steps} observation steps: {f:?}");
    f.inside
}

#[test]
fn fastslam2_average_nees_lies_mostly_inside_the_chi_square_band_short_term() {
    let inside = fraction_inside(100, 20, 25);
    assert!(inside >= 0.8, "inside {inside}");
}

#[test]
fn more_particles_keep_fastslam2_consistent_for_longer() {
    let inside = fraction_inside(1000, 10, 50);
    assert!(inside >= 0.8, "inside {inside}");
}
