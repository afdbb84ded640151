//! The methane sensor: noise statistics on the plume, the detection floor, never negative.

use swarmslam_core::{Point2, stream_rng};
use swarmslam_sim::config::{LeakConfig, MethaneConfig, TimingConfig};
use swarmslam_sim::{MethaneSensor, Plume};

#[test]
fn readings_follow_the_plume_with_noise_and_floor() {
    let plume =
        Plume::from_config(&LeakConfig::default(), Point2::new(0.0, 0.0), Vec::new()).unwrap();
    let cfg = MethaneConfig {
        sigma: 0.5,
        floor: 1.0,
        dt: 0.5,
    };
    let sensor = MethaneSensor::new(&cfg);
    let mut rng = stream_rng(5, "methane");
    let p = Point2::new(8.0, 0.5);
    let truth = plume.concentration(p);
    assert!(truth > 10.0, "{truth}");
    let n = 50_000;
    let v: Vec<f64> = (0..n)
        .map(|_| sensor.sample(Some(&plume), p, &mut rng))
        .collect();
    let mean = v.iter().sum::<f64>() / n as f64;
    let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
    assert!(
        (mean - truth).abs() < 4.0 * 0.5 / (n as f64).sqrt(),
        "{mean} vs {truth}"
    );
    assert!((sd / 0.5 - 1.0).abs() < 0.03, "{sd}");

    // Upwind: C = 0, so readings are noise below the floor (0) except rare 2σ excursions.
    let up = Point2::new(-3.0, 0.0);
    let v: Vec<f64> = (0..n)
        .map(|_| sensor.sample(Some(&plume), up, &mut rng))
        .collect();
    assert!(v.iter().all(|&x| x == 0.0 || x >= 1.0));
    let above = v.iter().filter(|&&x| x > 0.0).count() as f64 / n as f64;
    // P(N(0, 0.5²) ≥ 1) = 1 − Φ(2) = 0.02275.
    assert!((above - 0.02275).abs() < 0.004, "{above}");

    // Noiseless without a plume reads exactly 0; with floor 0 readings are still never negative.
    let quiet = MethaneSensor::new(&MethaneConfig {
        sigma: 0.0,
        ..cfg.clone()
    });
    assert_eq!(quiet.sample(None, p, &mut rng), 0.0);
    let zero_floor = MethaneSensor::new(&MethaneConfig { floor: 0.0, ..cfg });
    assert!((0..n).all(|_| zero_floor.sample(None, p, &mut rng) >= 0.0));
}

#[test]
fn invalid_configs_are_rejected() {
    let ok = MethaneConfig::default();
    let timing = TimingConfig::default();
    assert!(ok.validate("sensors.methane", &timing).is_ok());
    for (cfg, field) in [
        (
            MethaneConfig {
                sigma: -0.1,
                ..ok.clone()
            },
            "sensors.methane.sigma",
        ),
        (
            MethaneConfig {
                floor: f64::INFINITY,
                ..ok.clone()
            },
            "sensors.methane.floor",
        ),
        (
            MethaneConfig {
                dt: 0.0,
                ..ok.clone()
            },
            "sensors.methane.dt",
        ),
    ] {
        let e = cfg.validate("sensors.methane", &timing).unwrap_err();
        assert!(e.to_string().starts_with(field), "{e}");
    }
}
