//! The methane sensor: noise statistics on the plume, the detection floor, never negative; the
//! meandering plume: seeded, varying in time about the steady plume as its mean.

use swarmslam_core::{Point2, stream_rng};
use swarmslam_sim::config::{LeakConfig, MeanderConfig, MethaneConfig, PlumeModel, TimingConfig};
use swarmslam_sim::{MeanderingPlume, MethaneSensor, Plume, Primitive};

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

/// The default leak (towards +x from the origin) with the default meander (σ_φ = 10°, τ = 10 s),
/// steady and meandering, over the district's bounds with a 0.1 s step.
fn plumes(seed: u64) -> (Plume, MeanderingPlume) {
    let cfg = LeakConfig {
        plume: PlumeModel::Meandering(MeanderConfig::default()),
        ..LeakConfig::default()
    };
    let steady =
        Plume::from_config(&LeakConfig::default(), Point2::new(0.0, 0.0), Vec::new()).unwrap();
    let meander = Plume::from_config(&cfg, Point2::new(0.0, 0.0), Vec::new()).unwrap();
    let bounds = (Point2::new(-2.0, -10.0), Point2::new(20.0, 10.0));
    let m = MeanderingPlume::new(&meander, bounds, 0.1, stream_rng(seed, "world/plume")).unwrap();
    (steady, m)
}

/// The steady plume's σ_y at downwind distance `d`, defaults.
fn sigma_y(d: f64) -> f64 {
    0.22 * d.powf(0.9)
}

#[test]
fn a_meandering_plume_varies_at_a_fixed_point_and_the_steady_one_does_not() {
    let (steady, mut m) = plumes(3);
    assert!(
        MeanderingPlume::new(
            &steady,
            (Point2::zeros(), Point2::zeros()),
            0.1,
            stream_rng(3, "x")
        )
        .is_none()
    );
    // At 10 m downwind: on the mean centreline and at its edge, 2 σ_y across.
    let (axis, edge) = (
        Point2::new(10.0, 0.0),
        Point2::new(10.0, 2.0 * sigma_y(10.0)),
    );
    let (c_axis, c_edge) = (steady.concentration(axis), steady.concentration(edge));
    let n = 20_000; // 2 000 s = 200 τ
    let (mut on_axis, mut at_edge) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        m.advance();
        on_axis.push(m.concentration(axis));
        at_edge.push(m.concentration(edge));
        // The steady plume has no state: the same point reads the same value at every step.
        assert_eq!(steady.concentration(edge), c_edge);
    }
    let stats = |v: &[f64]| {
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
        (mean, var.sqrt())
    };
    let (mean_axis, sd_axis) = stats(&on_axis);
    let (mean_edge, sd_edge) = stats(&at_edge);
    assert!(
        sd_axis > 0.1 * mean_axis,
        "axis: mean {mean_axis}, sd {sd_axis}"
    );
    assert!(
        sd_edge > 0.5 * mean_edge,
        "edge: mean {mean_edge}, sd {sd_edge}"
    );
    // Intermittent at the edge: often next to nothing (below the sensor's 1 mg/m³ floor), often
    // well above the steady value there.
    let quiet = at_edge.iter().filter(|&&c| c < 1.0).count() as f64 / n as f64;
    let strong = at_edge.iter().filter(|&&c| c > c_edge).count() as f64 / n as f64;
    eprintln!(
        "10 m downwind: steady axis {c_axis:.2}, edge {c_edge:.2} mg/m³; meandering axis mean \
         {mean_axis:.2} sd {sd_axis:.2}, edge mean {mean_edge:.2} sd {sd_edge:.2}; edge below \
         1 mg/m³ {:.1} % of steps, above the steady value {:.1} %",
        100.0 * quiet,
        100.0 * strong
    );
    assert!(quiet > 0.05 && quiet < 0.95, "quiet fraction {quiet}");
    assert!(strong > 0.05, "strong fraction {strong}");
    // The readings switch between the two: many separate quiet spells, not one long one.
    let spells = at_edge
        .windows(2)
        .filter(|w| w[0] >= 1.0 && w[1] < 1.0)
        .count();
    assert!(spells >= 20, "{spells} quiet spells");
}

#[test]
fn the_time_mean_along_the_centreline_is_close_to_the_steady_plume() {
    let (steady, mut m) = plumes(11);
    let points: Vec<Point2> = [2.0, 5.0, 10.0, 15.0]
        .iter()
        .map(|&d| Point2::new(d, 0.0))
        .collect();
    let mut sums = vec![0.0; points.len()];
    let n = 100_000; // 10 000 s = 1 000 τ
    for _ in 0..n {
        m.advance();
        for (s, p) in sums.iter_mut().zip(&points) {
            *s += m.concentration(*p);
        }
    }
    for (s, p) in sums.iter().zip(&points) {
        let ratio = s / n as f64 / steady.concentration(*p);
        eprintln!("d = {:>4} m: time mean / steady = {ratio:.3}", p.x);
        // Statistical error over ~500 independent meander periods is a few %; the small-angle
        // and per-step approximations of the model a few % more.
        assert!((ratio - 1.0).abs() < 0.1, "d = {}: ratio {ratio}", p.x);
    }
}

#[test]
fn the_meander_is_seeded_zero_in_solids_and_steady_without_fluctuation() {
    let (_, a) = plumes(4);
    let (_, b) = plumes(4);
    let (_, c) = plumes(5);
    let series = [a, b, c].map(|mut m| {
        (0..500)
            .map(|_| {
                m.advance();
                m.concentration(Point2::new(8.0, 1.5))
            })
            .collect::<Vec<f64>>()
    });
    assert_eq!(series[0], series[1], "same seed");
    assert_ne!(series[0], series[2], "different seed");

    // σ_φ = 0 is the steady plume, bit for bit, and the solids stay free of gas.
    let solid = Primitive::Circle {
        center: Point2::new(6.0, 0.5),
        radius: 0.5,
    };
    let cfg = LeakConfig {
        plume: PlumeModel::Meandering(MeanderConfig {
            direction_sigma_deg: 0.0,
            ..MeanderConfig::default()
        }),
        ..LeakConfig::default()
    };
    let steady =
        Plume::from_config(&LeakConfig::default(), Point2::zeros(), vec![solid.clone()]).unwrap();
    let calm = Plume::from_config(&cfg, Point2::zeros(), vec![solid]).unwrap();
    let bounds = (Point2::new(-5.0, -5.0), Point2::new(20.0, 5.0));
    let mut calm = MeanderingPlume::new(&calm, bounds, 0.1, stream_rng(1, "world/plume")).unwrap();
    let mut windy = plumes(1).1;
    for _ in 0..50 {
        calm.advance();
        windy.advance();
        for p in [(3.0, 0.2), (6.0, 0.5), (12.0, -1.0), (-1.0, 0.0)] {
            let p = Point2::new(p.0, p.1);
            assert_eq!(calm.concentration(p), steady.concentration(p));
        }
        assert_eq!(calm.concentration(Point2::new(6.0, 0.5)), 0.0);
        assert_eq!(windy.concentration(Point2::new(-1.0, 0.0)), 0.0, "upwind");
    }
}

/// The quadruped standing still (external route, no command) 7 m downwind of the full district's
/// leak and 1 m off its axis, a noiseless methane sensor every step, the plume `model`.
fn standing_in_the_plume(model: &str, seed: u64) -> Vec<(f64, [u64; 4])> {
    let cfg: swarmslam_sim::config::SimConfig = toml::from_str(&format!(
        r#"
        [timing]
        max_time = 60.0
        [start]
        position = [13.65, 9.0]
        [robot]
        kind = "quadruped"
        [world]
        kind = "pipeline_district"
        [world.leak.plume]
        model = "{model}"
        [route]
        kind = "external"
        [sensors.methane]
        sigma = 0.0
        floor = 0.0
        dt = 0.1
        "#
    ))
    .unwrap();
    let mut sim = swarmslam_sim::Simulation::new(&cfg, seed).unwrap();
    let mut out = Vec::new();
    while !sim.step(None).is_terminal() {
        let (t, f) = (sim.truth(), sim.frame());
        let c = f.methane.unwrap();
        assert_eq!(c, sim.methane_concentration(sim.sensor_pose().position()));
        let bits = [t.x, t.y, f.control.v, f.control.w].map(f64::to_bits);
        out.push((c, bits));
    }
    out
}

#[test]
fn the_simulation_advances_a_seeded_plume_and_leaves_the_other_streams_alone() {
    let steady = standing_in_the_plume("steady", 8);
    let a = standing_in_the_plume("meandering", 8);
    assert_eq!(a.len(), 599);
    assert_eq!(a, standing_in_the_plume("meandering", 8), "same seed");
    let b = standing_in_the_plume("meandering", 9);
    let differ = a.iter().zip(&b).filter(|(x, y)| x.0 != y.0).count();
    assert!(
        differ > 500,
        "another seed, another meander: {differ} of {}",
        a.len()
    );
    // The plume's own stream: the robot's motion and odometry are those of the steady run.
    assert!(a.iter().zip(&steady).all(|(x, y)| x.1 == y.1));
    // The robot barely moves (gait sway), so the steady readings barely change; the meandering
    // ones swing through a range of the order of the steady value.
    let range = |v: &[(f64, [u64; 4])]| {
        let (lo, hi) = v.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
            (lo.min(x.0), hi.max(x.0))
        });
        (lo, hi)
    };
    let (slo, shi) = range(&steady);
    let (mlo, mhi) = range(&a);
    eprintln!(
        "standing 7 m downwind: steady {slo:.2}…{shi:.2}, meandering {mlo:.2}…{mhi:.2} mg/m³"
    );
    assert!(shi - slo < 0.2 * shi, "steady {slo}…{shi}");
    assert!(mhi - mlo > shi, "meandering {mlo}…{mhi} vs steady {shi}");
}
