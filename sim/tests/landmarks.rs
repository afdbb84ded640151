//! The landmark detector: visibility, occlusion, noise statistics, clutter and ordering.

use swarmslam_core::{LandmarkObservations, Point2, Pose2, TrueIds, stream_rng, wrap_angle};
use swarmslam_sim::config::*;
use swarmslam_sim::{LandmarkDetector, Mover, SimError, World, build_layout};

fn field(landmarks: Vec<[f64; 2]>, objects: Vec<ObstacleConfig>) -> World {
    let cfg = FieldConfig {
        landmarks,
        objects,
        ..FieldConfig::default()
    };
    World::new(
        build_layout(&WorldConfig::LandmarkField(cfg)).unwrap(),
        100.0,
    )
}

fn noiseless() -> LandmarkSensorConfig {
    LandmarkSensorConfig {
        sigma_r: 0.0,
        sigma_b_deg: 0.0,
        ..LandmarkSensorConfig::default()
    }
}

fn ids(out: &LandmarkObservations) -> Vec<u32> {
    out.ids.for_known_association().to_vec()
}

#[test]
fn occluded_landmarks_are_hidden_only_with_occlusion_on() {
    // 0: behind a box; 1: the centre of a tree (its own object); 2: a bolt on a wall, seen from
    // the wall's front; 3: behind that wall; 4: behind the tree; 5: in the open.
    let world = field(
        vec![
            [5.0, 0.0],
            [0.0, 5.0],
            [-4.0, 0.0],
            [-6.0, 0.0],
            [0.0, 8.0],
            [3.0, -3.0],
        ],
        vec![
            ObstacleConfig::Box {
                center: [2.5, 0.0],
                size: [0.4, 1.0],
                yaw_deg: 10.0,
                landmark: false,
                label: String::new(),
            },
            ObstacleConfig::Circle {
                center: [0.0, 5.0],
                radius: 0.3,
                landmark: false,
                label: "tree".into(),
            },
            ObstacleConfig::Segment {
                a: [-4.0, -2.0],
                b: [-4.0, 2.0],
            },
        ],
    );
    let pose = Pose2::new(0.0, 0.0, 0.7);
    let mut rng = stream_rng(1, "lm");
    let mut out = LandmarkObservations::default();
    LandmarkDetector::new(&noiseless(), true).observe(&world, &pose, None, &mut rng, &mut out);
    assert_eq!(ids(&out), [1, 2, 5]);
    assert!((out.z[0].range - 5.0).abs() < 1e-12);
    assert!((out.z[0].bearing - wrap_angle(std::f64::consts::FRAC_PI_2 - 0.7)).abs() < 1e-12);
    LandmarkDetector::new(&noiseless(), false).observe(&world, &pose, None, &mut rng, &mut out);
    assert_eq!(ids(&out), [0, 1, 2, 3, 4, 5]);
    let p = pose.position();
    assert!(LandmarkDetector::occluded(
        &world,
        &p,
        &Point2::new(5.0, 0.0),
        None
    ));
    assert!(!LandmarkDetector::occluded(
        &world,
        &p,
        &Point2::new(0.0, 5.0),
        None
    ));
}

#[test]
fn range_and_field_of_view() {
    let world = field(
        vec![
            [9.9, 0.0],
            [10.1, 0.0],
            [0.001, 3.0],
            [-3.0, 0.1],
            [1.0, -1.0],
        ],
        Vec::new(),
    );
    let cfg = LandmarkSensorConfig {
        max_range: 10.0,
        fov_deg: 180.0,
        ..noiseless()
    };
    let mut out = LandmarkObservations::default();
    LandmarkDetector::new(&cfg, true).observe(
        &world,
        &Pose2::new(0.0, 0.0, 0.0),
        None,
        &mut stream_rng(2, "lm"),
        &mut out,
    );
    // 1 is out of range, 3 is behind; 2 is just inside the FOV edge.
    assert_eq!(ids(&out), [0, 2, 4]);
    let det = LandmarkDetector::new(&cfg, true);
    let (r, fov, sr, sb) = det.spec();
    assert_eq!((r, sr, sb), (10.0, 0.0, 0.0));
    assert!((fov - std::f64::consts::PI).abs() < 1e-15);
}

#[test]
fn noise_statistics_and_bearing_wrap() {
    // One landmark ahead, one straight behind (bearing ±π, where wrapping matters).
    let world = field(vec![[5.0, 0.0], [-4.0, 0.0]], Vec::new());
    let cfg = LandmarkSensorConfig {
        sigma_r: 0.2,
        sigma_b_deg: 2.0,
        ..LandmarkSensorConfig::default()
    };
    let det = LandmarkDetector::new(&cfg, false);
    let pose = Pose2::new(0.0, 0.0, 0.0);
    let mut rng = stream_rng(3, "lm");
    let mut out = LandmarkObservations::default();
    let n = 40_000;
    let (mut r, mut b, mut back) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..n {
        det.observe(&world, &pose, None, &mut rng, &mut out);
        assert_eq!(ids(&out), [0, 1]);
        r.push(out.z[0].range);
        b.push(out.z[0].bearing);
        let bb = out.z[1].bearing;
        assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&bb));
        back.push(wrap_angle(bb - std::f64::consts::PI));
    }
    let stats = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (
            m,
            (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt(),
        )
    };
    let (mr, sr) = stats(&r);
    let (mb, sb) = stats(&b);
    let (mback, sback) = stats(&back);
    let sb_true = 2f64.to_radians();
    assert!((mr - 5.0).abs() < 4.0 * 0.2 / (n as f64).sqrt(), "{mr}");
    assert!((sr / 0.2 - 1.0).abs() < 0.02, "{sr}");
    assert!(mb.abs() < 4.0 * sb_true / (n as f64).sqrt(), "{mb}");
    assert!((sb / sb_true - 1.0).abs() < 0.02, "{sb}");
    assert!(
        mback.abs() < 4.0 * sb_true / (n as f64).sqrt() && (sback / sb_true - 1.0).abs() < 0.02
    );
}

#[test]
fn clutter_is_poisson_uniform_and_last() {
    let pts: Vec<[f64; 2]> = (0..30)
        .map(|k| [f64::from(k) - 15.0, (f64::from(k) * 1.7).sin() * 8.0])
        .collect();
    let world = field(pts, Vec::new());
    let cfg = LandmarkSensorConfig {
        false_rate: 2.5,
        fov_deg: 120.0,
        max_range: 12.0,
        ..LandmarkSensorConfig::default()
    };
    let det = LandmarkDetector::new(&cfg, true);
    let mut rng = stream_rng(4, "lm");
    let mut out = LandmarkObservations::default();
    let (mut n_clutter, steps) = (0usize, 4000);
    for k in 0..steps {
        let pose = Pose2::new(0.0, 0.0, 0.01 * f64::from(k));
        det.observe(&world, &pose, None, &mut rng, &mut out);
        let ids = ids(&out);
        let first_clutter = ids
            .iter()
            .position(|&i| i == TrueIds::CLUTTER)
            .unwrap_or(ids.len());
        assert!(
            ids[..first_clutter].windows(2).all(|w| w[0] < w[1]),
            "{ids:?}"
        );
        assert!(
            ids[first_clutter..].iter().all(|&i| i == TrueIds::CLUTTER),
            "clutter comes last: {ids:?}"
        );
        for z in &out.z[first_clutter..] {
            assert!(
                (0.0..12.0).contains(&z.range) && z.bearing.abs() <= 60f64.to_radians() + 1e-12
            );
        }
        n_clutter += ids.len() - first_clutter;
    }
    let mean = n_clutter as f64 / f64::from(steps);
    assert!(
        (mean - 2.5).abs() < 4.0 * (2.5f64 / f64::from(steps)).sqrt(),
        "{mean}"
    );
}

#[test]
fn invalid_configs_name_their_field() {
    let f = |e: SimError| {
        let SimError::Invalid { field, .. } = e;
        field
    };
    let ok = LandmarkSensorConfig::default();
    assert!(
        ok.validate("sensors.landmarks", &TimingConfig::default())
            .is_ok()
    );
    for (cfg, field) in [
        (
            LandmarkSensorConfig {
                max_range: 0.0,
                ..ok.clone()
            },
            "sensors.landmarks.max_range",
        ),
        (
            LandmarkSensorConfig {
                fov_deg: 361.0,
                ..ok.clone()
            },
            "sensors.landmarks.fov_deg",
        ),
        (
            LandmarkSensorConfig {
                sigma_b_deg: -1.0,
                ..ok.clone()
            },
            "sensors.landmarks.sigma_b_deg",
        ),
        (
            LandmarkSensorConfig {
                false_rate: f64::NAN,
                ..ok.clone()
            },
            "sensors.landmarks.false_rate",
        ),
        (
            LandmarkSensorConfig {
                dt: 0.25,
                ..ok.clone()
            },
            "sensors.landmarks.dt",
        ),
    ] {
        let timing = TimingConfig::default();
        assert_eq!(
            f(cfg.validate("sensors.landmarks", &timing).unwrap_err()),
            field
        );
    }
}

/// The occlusion test with its bounding-box prefilter gives exactly the exhaustive answer (every
/// obstacle tested exactly) for the sight lines from random points to every landmark of every
/// world kind, including lines from inside obstacles and to landmarks on their own objects.
#[test]
fn prefiltered_occlusion_equals_the_exhaustive_test_in_every_world() {
    use rand::Rng;
    let worlds = [
        WorldConfig::PipelineDistrict(DistrictConfig::default()),
        WorldConfig::TransformerTank(TankConfig::default()),
        WorldConfig::BuildingLoop(BuildingLoopConfig::default()),
        WorldConfig::LandmarkField(FieldConfig {
            landmarks: vec![[1.0, 1.0], [4.0, -2.0], [-3.0, 3.0]],
            objects: vec![
                ObstacleConfig::Box {
                    center: [2.0, 0.0],
                    size: [1.0, 2.0],
                    yaw_deg: 30.0,
                    landmark: true,
                    label: String::new(),
                },
                ObstacleConfig::Circle {
                    center: [-1.0, 2.0],
                    radius: 0.5,
                    landmark: true,
                    label: String::new(),
                },
                ObstacleConfig::Segment {
                    a: [0.0, -3.0],
                    b: [0.0, 3.0],
                },
            ],
            ..FieldConfig::default()
        }),
    ];
    let mut rng = stream_rng(5, "occlusion-prefilter");
    for cfg in worlds {
        let w = World::new(build_layout(&cfg).unwrap(), 100.0);
        let (lo, hi) = w.layout.bounds;
        let (mut blocked, mut total) = (0_usize, 0_usize);
        for _ in 0..200 {
            let from = Point2::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
            for lm in &w.layout.landmarks {
                let m = lm.position;
                let exhaustive = w.layout.obstacles.iter().any(|o| {
                    o.shape.intersects_segment(&from, &m)
                        && o.shape.distance(&m) > swarmslam_sim::sensor::OWN_OBJECT_TOLERANCE
                });
                assert_eq!(LandmarkDetector::occluded(&w, &from, &m, None), exhaustive);
                blocked += usize::from(exhaustive);
                total += 1;
            }
        }
        assert!(
            blocked > 0 && blocked < total,
            "{cfg:?}: {blocked} of {total}"
        );
    }
}

/// A pedestrian (a mover: a kinematic Rapier body) standing on the sight line hides the landmark
/// behind it; the same landmark is seen once it has walked off the line, and the observer's own
/// body never hides anything.
#[test]
fn a_pedestrian_between_robot_and_landmark_hides_it() {
    let cfg = FieldConfig {
        landmarks: vec![[6.0, 0.0], [0.0, 6.0]],
        ..FieldConfig::default()
    };
    let mut layout = build_layout(&WorldConfig::LandmarkField(cfg)).unwrap();
    // 0.3 m radius, walking along y through (3, 0) at 1 m/s, on the line at t = 0.
    layout.movers.push(Mover {
        radius: 0.3,
        half_width: None,
        from: Point2::new(3.0, 0.0),
        to: Point2::new(3.0, 20.0),
        speed: 1.0,
        offset: 0.0,
    });
    let mut world = World::new(layout, 100.0);
    let det = LandmarkDetector::new(&noiseless(), true);
    let pose = Pose2::new(0.0, 0.0, 0.0);
    let mut rng = stream_rng(3, "lm");
    let mut out = LandmarkObservations::default();
    det.observe(&world, &pose, None, &mut rng, &mut out);
    assert_eq!(ids(&out), [1], "the pedestrian at (3, 0) hides landmark 0");
    assert!(LandmarkDetector::occluded(
        &world,
        &pose.position(),
        &Point2::new(6.0, 0.0),
        None
    ));
    // Its own body: excluding the pedestrian's body (as the robot's own is) shows landmark 0.
    let walker = world.mover_bodies[0];
    det.observe(&world, &pose, Some(walker), &mut rng, &mut out);
    assert_eq!(ids(&out), [0, 1]);
    // Without occlusion the pedestrian hides nothing.
    LandmarkDetector::new(&noiseless(), false).observe(&world, &pose, None, &mut rng, &mut out);
    assert_eq!(ids(&out), [0, 1]);
    // One second later it is at (3, 1), off the line: landmark 0 is seen again.
    for _ in 0..100 {
        world.step();
    }
    det.observe(&world, &pose, None, &mut rng, &mut out);
    assert_eq!(ids(&out), [0, 1]);
}
