//! The lidar: the angular sweep equals Rapier's ray casts on every beam in every world; exact
//! ranges in an analytic room; the noise model's statistics.

use rand::Rng;
use rapier2d::prelude::*;
use swarmslam_core::{Point2, Pose2, stream_rng};
use swarmslam_sim::config::*;
use swarmslam_sim::{Lidar, LidarSpec, World, build_layout};

fn lidar_cfg(preset: LidarPreset, range_max: Option<f64>) -> LidarConfig {
    LidarConfig {
        preset,
        range_max,
        ..LidarConfig::default()
    }
}

/// Compares sweep and reference on `poses` random free poses (and, without bodies, the sweep
/// with a brute-force f64 cast); returns (beams compared, beams with no hit in both).
fn compare(
    world: &mut World,
    cfg: &LidarConfig,
    poses: usize,
    seed: u64,
    robot: bool,
) -> (usize, usize) {
    let spec = LidarSpec::from_config(cfg, 0.1);
    let limit = spec.cast_limit();
    let layout = spec.layout();
    let mut lidar = Lidar::new(spec, world);
    let mut rng = stream_rng(seed, "poses");
    let mut stats = Stats::default();
    // Coordinate scale of the world: the diagonal of its bounds.
    let scale = (world.layout.bounds.1 - world.layout.bounds.0).norm();
    let (lo, hi) = world.layout.bounds;
    let (mut sweep, mut reference) = (vec![0.0; lidar.beams()], vec![0.0; lidar.beams()]);
    let (mut compared, mut both_inf, mut done) = (0, 0, 0);
    // A robot body at the sensor (excluded) and a second robot nearby (seen through Rapier).
    let (mut me, mut other) = (None, None);
    if robot {
        let ball = |p: Point2| {
            (
                RigidBodyBuilder::dynamic().translation(Vector::new(p.x as f32, p.y as f32)),
                ColliderBuilder::ball(0.15),
            )
        };
        let (b, c) = ball(Point2::new(lo.x - 100.0, lo.y - 100.0));
        me = Some(world.physics.insert(b, c).0);
        let (b, c) = ball(Point2::new(lo.x - 200.0, lo.y - 100.0));
        other = Some(world.physics.insert(b, c).0);
    }
    while done < poses {
        let p = Point2::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
        let movers_clear = world
            .layout
            .movers
            .iter()
            .zip(world.mover_times())
            .all(|(m, t)| m.primitive_at(t).distance(&p) > 0.05);
        if !world.is_free(p, 0.05) || !movers_clear {
            continue;
        }
        let pose = Pose2::new(p.x, p.y, rng.random_range(-3.2..3.2));
        if let (Some(me), Some(other)) = (me, other) {
            let q = p + Point2::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5));
            if !world.is_free(q, 0.2) || (q - p).norm() < 0.35 {
                continue;
            }
            world.physics.bodies[me].set_translation(Vector::new(p.x as f32, p.y as f32), true);
            world.physics.bodies[other].set_translation(Vector::new(q.x as f32, q.y as f32), true);
            world.sync_queries();
        }
        lidar.cast_sweep(world, &pose, me, &mut sweep);
        lidar.cast_reference(world, &pose, me, &mut reference);
        for (j, (&a, &b)) in sweep.iter().zip(&reference).enumerate() {
            compared += 1;
            let phi = pose.theta + layout.angle(j);
            let d = Point2::new(phi.cos(), phi.sin());
            if !robot && world.layout.movers.is_empty() {
                // Exactness of the sweep itself: equal to a brute-force f64 cast over every
                // obstacle (no beam-span pruning) up to rounding.
                let brute = world
                    .layout
                    .obstacles
                    .iter()
                    .filter_map(|o| o.shape.ray_cast(&p, &d))
                    .filter(|&t| t < limit)
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    brute == a || (brute - a).abs() <= 1e-9 * (1.0 + brute),
                    "{}: pose {pose:?} beam {j}: sweep {a} brute force {brute}",
                    world.layout.kind
                );
            }
            if a.is_infinite() && b.is_infinite() {
                both_inf += 1;
                continue;
            }
            if (a - b).abs() <= 1e-4 {
                continue;
            }
            // f32 casts may put a hit just beyond the cast limit that f64 puts just before it.
            let near_limit = |r: f64| r.is_finite() && r > limit - 1e-3;
            if (a.is_infinite() && near_limit(b)) || (b.is_infinite() && near_limit(a)) {
                stats.near_limit += 1;
                continue;
            }
            // Grazing incidence: Rapier's f32 ray–segment solve loses ~ε·L/sin²α (α the angle
            // between ray and surface, L the coordinate scale), which no f64 cast can match.
            let sin_alpha =
                reference_normal(world, &pose, phi, me, limit).map_or(1.0, |n| n.dot(&d).abs());
            let bound = 1e-4 + 4.0 * f64::from(f32::EPSILON) * scale / (sin_alpha * sin_alpha);
            if sin_alpha < 0.3 && a.is_finite() && b.is_finite() && (a - b).abs() <= bound {
                stats.grazing += 1;
                stats.worst_grazing = stats.worst_grazing.max((a - b).abs());
                continue;
            }
            panic!(
                "{}: pose {pose:?} beam {j}: sweep {a} reference {b} (sin α = {sin_alpha})",
                world.layout.kind
            );
        }
        done += 1;
        if robot {
            // Some steps between poses (movers advance; the robots fall asleep or not).
            for _ in 0..3 {
                world.step();
            }
        }
    }
    println!(
        "{} {:?}: {compared} beams, {both_inf} with no hit, {stats:?}",
        world.layout.kind, cfg.preset
    );
    // Grazing beams are rare: at most 1 % of all.
    assert!(stats.grazing * 100 <= compared, "{stats:?} of {compared}");
    (compared, both_inf)
}

/// Beams accepted beyond 1e-4 m, and why.
#[derive(Debug, Default)]
struct Stats {
    near_limit: usize,
    grazing: usize,
    worst_grazing: f64,
}

/// The surface normal Rapier reports for one beam.
fn reference_normal(
    world: &World,
    pose: &Pose2,
    phi: f64,
    exclude: Option<RigidBodyHandle>,
    limit: f64,
) -> Option<Point2> {
    let mut filter = QueryFilter::default().exclude_sensors();
    if let Some(h) = exclude {
        filter = filter.exclude_rigid_body(h);
    }
    let ray = Ray::new(
        Vector::new(pose.x as f32, pose.y as f32),
        Vector::new(phi.cos() as f32, phi.sin() as f32),
    );
    let (_, hit) = world
        .physics
        .cast_ray_and_get_normal(&ray, limit as f32, true, filter)?;
    Some(Point2::new(
        f64::from(hit.normal.x),
        f64::from(hit.normal.y),
    ))
}

fn world(cfg: WorldConfig) -> World {
    World::new(build_layout(&cfg).unwrap(), 100.0)
}

#[test]
fn sweep_equals_reference_in_the_tank() {
    let mut w = world(WorldConfig::TransformerTank(TankConfig::default()));
    compare(
        &mut w,
        &lidar_cfg(LidarPreset::Generic360, None),
        150,
        1,
        false,
    );
    compare(
        &mut w,
        &lidar_cfg(LidarPreset::Utm30lx, Some(3.0)),
        40,
        2,
        true,
    );
}

#[test]
fn sweep_equals_reference_in_the_district() {
    let mut full = world(WorldConfig::PipelineDistrict(DistrictConfig::default()));
    compare(
        &mut full,
        &lidar_cfg(LidarPreset::Generic360, None),
        150,
        3,
        false,
    );
    compare(
        &mut full,
        &lidar_cfg(LidarPreset::Pioneer520, None),
        50,
        4,
        true,
    );
    let open = DistrictConfig {
        layout: DistrictLayout::Open,
        ..DistrictConfig::default()
    };
    let mut open = world(WorldConfig::PipelineDistrict(open));
    let (n, inf) = compare(
        &mut open,
        &lidar_cfg(LidarPreset::Generic360, None),
        100,
        5,
        false,
    );
    assert!(
        inf > 0 && inf < n,
        "a 10 m lidar in the open 20 m block sees the fence on some beams only"
    );
}

#[test]
fn sweep_equals_reference_in_a_field_with_objects() {
    let cfg = FieldConfig {
        landmarks: vec![[0.0, 0.0], [12.0, 4.0]],
        objects: vec![
            ObstacleConfig::Circle {
                center: [2.0, 1.5],
                radius: 0.15,
                landmark: true,
                label: "hydrant".into(),
            },
            ObstacleConfig::Circle {
                center: [5.5, 2.5],
                radius: 0.45,
                landmark: true,
                label: "fountain".into(),
            },
            ObstacleConfig::Box {
                center: [6.0, -3.0],
                size: [0.9, 0.3],
                yaw_deg: 0.0,
                landmark: true,
                label: "bookshelf".into(),
            },
            ObstacleConfig::Box {
                center: [9.0, 1.0],
                size: [2.0, 1.0],
                yaw_deg: 33.0,
                landmark: false,
                label: String::new(),
            },
            ObstacleConfig::Box {
                center: [3.0, -1.0],
                size: [0.5, 0.5],
                yaw_deg: -120.0,
                landmark: false,
                label: String::new(),
            },
            ObstacleConfig::Segment {
                a: [-2.0, 4.0],
                b: [7.0, 6.0],
            },
            ObstacleConfig::Segment {
                a: [11.0, -4.0],
                b: [11.0, 3.0],
            },
            ObstacleConfig::Room {
                min: [-3.0, -6.0],
                max: [1.0, -2.0],
            },
        ],
        bounds: Some([[-5.0, -8.0], [15.0, 8.0]]),
        ..FieldConfig::default()
    };
    let mut w = world(WorldConfig::LandmarkField(cfg));
    let (n, inf) = compare(
        &mut w,
        &lidar_cfg(LidarPreset::Generic360, None),
        150,
        6,
        false,
    );
    assert!(
        inf > n / 10,
        "open ground: many beams hit nothing ({inf} of {n})"
    );
    compare(
        &mut w,
        &LidarConfig {
            beams: Some(7),
            ..LidarConfig::default()
        },
        100,
        7,
        true,
    );
    compare(&mut w, &lidar_cfg(LidarPreset::Utm30lx, None), 30, 8, false);
}

#[test]
fn sweep_equals_reference_round_the_building() {
    for condition in [WeatherCondition::Sunny, WeatherCondition::Cloudy] {
        let mut w = world(WorldConfig::BuildingLoop(BuildingLoopConfig {
            layout_seed: 3,
            condition,
        }));
        let cfg = lidar_cfg(LidarPreset::Generic360, Some(30.0));
        compare(&mut w, &cfg, 60, 9, false);
        // With stepping (movers move) and robots.
        compare(&mut w, &cfg, 60, 10, true);
    }
}

#[test]
fn sweep_sees_the_movers() {
    let mut w = world(WorldConfig::BuildingLoop(BuildingLoopConfig {
        layout_seed: 3,
        condition: WeatherCondition::Cloudy,
    }));
    for _ in 0..10 {
        w.step();
    }
    let m = w.layout.movers[0].clone();
    let (c, heading) = m.pose_at(w.mover_times().next().unwrap());
    // Stand 2 m to the side of the pedestrian, looking at it.
    let normal = Point2::new(-heading.sin(), heading.cos());
    let p = c + normal * 2.0;
    let pose = Pose2::new(p.x, p.y, (-normal.y).atan2(-normal.x));
    let spec = LidarSpec::from_config(&LidarConfig::default(), 0.1);
    let mut lidar = Lidar::new(spec, &w);
    let mut out = vec![0.0; lidar.beams()];
    lidar.cast_sweep(&w, &pose, None, &mut out);
    // Beam 180 points straight ahead.
    assert!((out[180] - (2.0 - m.radius)).abs() < 1e-4, "{}", out[180]);
}

#[test]
fn room_ranges_are_exact() {
    let cfg = FieldConfig {
        objects: vec![ObstacleConfig::Room {
            min: [0.0, 0.0],
            max: [10.0, 8.0],
        }],
        ..FieldConfig::default()
    };
    let w = world(WorldConfig::LandmarkField(cfg));
    let spec = LidarSpec::from_config(&lidar_cfg(LidarPreset::Generic360, Some(30.0)), 0.1);
    let layout = spec.layout();
    let mut lidar = Lidar::new(spec, &w);
    let (mut sweep, mut reference) = (vec![0.0; 360], vec![0.0; 360]);
    for pose in [
        Pose2::new(3.0, 2.0, 0.3),
        Pose2::new(9.5, 7.9, -2.0),
        Pose2::new(5.0, 4.0, 0.0),
    ] {
        lidar.cast_sweep(&w, &pose, None, &mut sweep);
        lidar.cast_reference(&w, &pose, None, &mut reference);
        for j in 0..360 {
            let (s, c) = (pose.theta + layout.angle(j)).sin_cos();
            let tx = if c > 0.0 {
                (10.0 - pose.x) / c
            } else if c < 0.0 {
                -pose.x / c
            } else {
                f64::INFINITY
            };
            let ty = if s > 0.0 {
                (8.0 - pose.y) / s
            } else if s < 0.0 {
                -pose.y / s
            } else {
                f64::INFINITY
            };
            let want = tx.min(ty);
            assert!(
                (sweep[j] - want).abs() <= 1e-4,
                "sweep beam {j}: {} vs {want}",
                sweep[j]
            );
            // Rapier (f32) matches too, except at grazing incidence on a wall (see `compare`).
            let sin_alpha = if tx < ty { c.abs() } else { s.abs() };
            let bound = 1e-4 + 4.0 * f64::from(f32::EPSILON) * 13.0 / (sin_alpha * sin_alpha);
            let tol = if sin_alpha < 0.3 { bound } else { 1e-4 };
            assert!(
                (reference[j] - want).abs() <= tol,
                "reference beam {j}: {} vs {want}",
                reference[j]
            );
        }
    }
}

#[test]
fn noise_model_statistics() {
    let cfg = WorldConfig::LandmarkField(FieldConfig::default());
    let w = world(cfg);
    let n = 100_000;
    let make = |c: LidarConfig| Lidar::new(LidarSpec::from_config(&c, 0.1), &w);
    let mut rng = stream_rng(11, "noise");
    let mut out = Vec::new();

    // Gaussian: σ = σ0 + σ1·r = 0.05 + 0.01·5 = 0.1 m.
    let gauss = make(LidarConfig {
        sigma0: Some(0.05),
        sigma1: Some(0.01),
        beams: Some(n),
        ..LidarConfig::default()
    });
    gauss.measure(&vec![5.0; n], &mut rng, &mut out);
    let mean = out.iter().sum::<f64>() / n as f64;
    let sd = (out.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
    assert!((mean - 5.0).abs() < 4.0 * 0.1 / (n as f64).sqrt(), "{mean}");
    assert!((sd - 0.1).abs() < 0.002, "{sd}");

    // Dropouts.
    let drop = make(LidarConfig {
        p_drop: Some(0.2),
        beams: Some(n),
        ..LidarConfig::default()
    });
    drop.measure(&vec![5.0; n], &mut rng, &mut out);
    let frac = out.iter().filter(|r| r.is_infinite()).count() as f64 / n as f64;
    assert!((frac - 0.2).abs() < 0.006, "{frac}");

    // Spurious short returns: uniform on [r_min, r*).
    let rand = make(LidarConfig {
        p_rand: Some(0.3),
        sigma0: Some(0.0),
        beams: Some(n),
        ..LidarConfig::default()
    });
    rand.measure(&vec![5.0; n], &mut rng, &mut out);
    let short: Vec<f64> = out.iter().copied().filter(|&r| r != 5.0).collect();
    let frac = short.len() as f64 / n as f64;
    assert!((frac - 0.3).abs() < 0.006, "{frac}");
    assert!(short.iter().all(|&r| (0.1..5.0).contains(&r)));
    let mean = short.iter().sum::<f64>() / short.len() as f64;
    assert!((mean - 2.55).abs() < 0.03, "{mean}");
    // No hit stays invalid unless replaced by a spurious return in [r_min, r_max).
    rand.measure(&vec![f64::INFINITY; n], &mut rng, &mut out);
    let valid: Vec<f64> = out.iter().copied().filter(|r| r.is_finite()).collect();
    assert!(valid.iter().all(|&r| (0.1..10.0).contains(&r)));
    assert!((valid.len() as f64 / n as f64 - 0.3).abs() < 0.006);

    // Validity: [r_min, r_max) with σ = 0.
    let exact = make(LidarConfig {
        sigma0: Some(0.0),
        beams: Some(5),
        ..LidarConfig::default()
    });
    exact.measure(&[0.05, 0.1, 9.999, 10.0, f64::INFINITY], &mut rng, &mut out);
    assert_eq!(
        out,
        [f64::INFINITY, 0.1, 9.999, f64::INFINITY, f64::INFINITY]
    );
}
