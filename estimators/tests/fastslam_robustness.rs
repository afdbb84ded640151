//! Under extreme noise, outliers and badly mismatched filter noise, the SLAM filters keep
//! normalised weights, symmetric positive (semi-)definite covariances and finite estimates.

mod fastslam_support;
mod proptest_seed;

use fastslam_support::*;
use nalgebra::{Matrix2, Matrix3};
use proptest::prelude::*;
use swarmslam_estimators::EstimatorConfig;

fn psd3(m: &Matrix3<f64>) -> bool {
    let scale = m.norm().max(1.0);
    (m - m.transpose()).norm() <= 1e-9 * scale
        && m.symmetric_eigen()
            .eigenvalues
            .iter()
            .all(|&l| l >= -1e-9 * scale)
}

fn pd2(m: &Matrix2<f64>) -> bool {
    (m - m.transpose()).norm() <= 1e-12 * m.norm().max(1.0) && m.cholesky().is_some()
}

proptest! {
    #![proptest_config(proptest_seed::config(128))]

    #[test]
    fn filters_stay_finite_and_normalised(
        kind in prop::sample::select(vec!["fastslam1", "fastslam2", "ekf_slam"]),
        da in prop::sample::select(vec!["known", "ml", "two_gate"]),
        noise_scale in prop_oneof![Just(1.0), 0.0f64..20.0],
        filter_sigma_r in prop_oneof![Just(1e-6), 0.01f64..3.0],
        outliers in 0.0f64..0.5,
        particles in 2usize..12,
        seed in 0u64..1_000,
    ) {
        let base = BaileyParams::default();
        let p = BaileyParams {
            sigma_v: base.sigma_v * noise_scale,
            sigma_g: base.sigma_g * noise_scale,
            sigma_r: base.sigma_r * noise_scale,
            sigma_b: base.sigma_b * noise_scale,
            outlier_fraction: outliers,
            max_steps: Some(480),
            ..base
        };
        let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), seed);
        let src = if kind == "ekf_slam" {
            let da = if da == "ml" { "two_gate" } else { da };
            format!("kind = \"{kind}\"\nda = \"{da}\"\nr_sigma_r = {filter_sigma_r}")
        } else {
            format!("kind = \"{kind}\"\nda = \"{da}\"\nparticles = {particles}\nr_sigma_r = {filter_sigma_r}\nprune_counters = {}", seed % 2 == 0)
        };
        let cfg: EstimatorConfig = toml::from_str(&src).unwrap();
        let mut est = cfg.build(&p.context(seed, kind)).unwrap();
        let mut parts = Vec::new();
        for f in &run.frames {
            est.step(f);
            let e = est.pose();
            prop_assert!(e.pose.is_finite(), "{src}: pose {:?}", e.pose);
            prop_assert!(e.cov.iter().all(|v| v.is_finite()) && psd3(&e.cov), "{src}: cov {}", e.cov);
            if f.landmarks.is_some() && kind != "ekf_slam" {
                parts.clear();
                est.particles(&mut parts);
                prop_assert_eq!(parts.len(), particles);
                let w: f64 = parts.iter().map(|q| q.1).sum();
                prop_assert!((w - 1.0).abs() < 1e-9 && parts.iter().all(|q| q.1 >= 0.0), "{src}: weights sum {w}");
                let neff = est.diagnostics().neff.unwrap();
                prop_assert!(neff >= 1.0 - 1e-9 && neff <= particles as f64 + 1e-9);
            }
        }
        for l in est.landmarks() {
            prop_assert!(l.mean.iter().all(|v| v.is_finite()), "{src}");
            prop_assert!(pd2(&l.cov), "{src}: landmark cov {}", l.cov);
        }
    }
}
