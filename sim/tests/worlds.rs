//! The world builders: geometry that routes need, key landmarks, overrides, errors, movers.

use swarmslam_core::Point2;
use swarmslam_sim::config::*;
use swarmslam_sim::geometry::{ObstacleKind, Primitive};
use swarmslam_sim::worlds::{LoopRoute, STREET_LOOP, grow_bounds};
use swarmslam_sim::{SimError, World, WorldLayout, build_layout};

/// The key path of the first problem of `cfg`, checked as `Simulation::new` does: validation,
/// then the builder's own checks of values that contradict each other.
fn rejected_field(cfg: &WorldConfig) -> String {
    let e = cfg
        .validate("world")
        .and_then(|()| build_layout(cfg).map(|_| ()))
        .unwrap_err();
    let SimError::Invalid { field, .. } = e;
    field
}

/// Points every `step` metres along a closed or open polyline.
fn along(points: &[Point2], step: f64) -> Vec<Point2> {
    let mut out = Vec::new();
    for w in points.windows(2) {
        let n = ((w[1] - w[0]).norm() / step).ceil() as usize;
        out.extend((0..=n).map(|k| w[0] + (w[1] - w[0]) * (k as f64 / n as f64)));
    }
    out
}

fn count(layout: &WorldLayout, kind: ObstacleKind, label: &str) -> usize {
    layout
        .obstacles
        .iter()
        .filter(|o| o.kind == kind && o.label.contains(label))
        .count()
}

#[test]
fn tank_route_rectangle_is_free_for_the_sphere() {
    let layout = build_layout(&WorldConfig::TransformerTank(TankConfig::default())).unwrap();
    assert_eq!(count(&layout, ObstacleKind::Wall, "tank wall"), 4);
    assert_eq!(count(&layout, ObstacleKind::Winding, "winding"), 3);
    assert_eq!(count(&layout, ObstacleKind::Equipment, "core clamp"), 2);
    assert_eq!(count(&layout, ObstacleKind::Equipment, "tap-changer"), 1);
    assert_eq!(layout.landmarks.len(), 28);
    assert!(layout.oil.is_some_and(|o| o.density == 880.0));
    // The windings sit inside the docs/models.md#transformer-tank route rectangle [0.5, 3.5] × [0.5, 2.0].
    for o in layout
        .obstacles
        .iter()
        .filter(|o| o.kind == ObstacleKind::Winding)
    {
        let (lo, hi) = o.shape.aabb();
        assert!(
            lo.x > 0.5 && lo.y > 0.5 && hi.x < 3.5 && hi.y < 2.0,
            "{lo:?} {hi:?}"
        );
    }
    let world = World::new(layout.clone(), 100.0);
    let rect = [[0.5, 0.5], [3.5, 0.5], [3.5, 2.0], [0.5, 2.0], [0.5, 0.5]]
        .map(|[x, y]| Point2::new(x, y));
    for p in along(&rect, 0.01) {
        // Sphere radius 0.1 m plus 5 cm for the controller's corner cutting.
        assert!(world.is_free(p, 0.15), "{p:?}");
    }
    for l in &layout.landmarks {
        assert!(world.contains(l.position), "{l:?}");
    }
    for p in &layout.inspection_points {
        assert!(world.is_free(*p, 0.1) && world.contains(*p), "{p:?}");
    }
    assert_eq!(layout.inspection_points.len(), 4);
    // 16 features are alike bolts and supports: only three labels for 28 features.
    let mut labels: Vec<&str> = layout.landmarks.iter().map(|l| l.label.as_str()).collect();
    labels.dedup();
    labels.sort_unstable();
    labels.dedup();
    assert_eq!(labels, ["wall bolt", "winding bolt", "winding support"]);
}

#[test]
fn tank_options_and_errors() {
    let cfg = TankConfig {
        clamps_and_tap_changer: false,
        landmarks: Some(vec![[1.0, 1.0], [2.0, 2.0]]),
        ..TankConfig::default()
    };
    let layout = build_layout(&WorldConfig::TransformerTank(cfg)).unwrap();
    assert_eq!(layout.obstacles.len(), 7);
    assert_eq!(layout.landmarks.len(), 2);
    assert_eq!(layout.landmarks[1].id, 1);
    let default = build_layout(&WorldConfig::TransformerTank(TankConfig::default())).unwrap();
    assert_eq!(
        default.inspection_points.len(),
        4,
        "three windings and the tap-changer"
    );
    let moved = TankConfig {
        inspection_points: Some(vec![[0.5, 2.0], [3.5, 2.0]]),
        ..TankConfig::default()
    };
    let layout = build_layout(&WorldConfig::TransformerTank(moved)).unwrap();
    assert_eq!(
        layout.inspection_points,
        [Point2::new(0.5, 2.0), Point2::new(3.5, 2.0)]
    );
    for (cfg, field) in [
        (
            TankConfig {
                length: 1.5,
                ..TankConfig::default()
            },
            "world.length",
        ),
        (
            TankConfig {
                width: 0.7,
                ..TankConfig::default()
            },
            "world.width",
        ),
        (
            TankConfig {
                winding_radius: -0.1,
                ..TankConfig::default()
            },
            "world.winding_radius",
        ),
        (
            TankConfig {
                landmarks: Some(vec![[f64::NAN, 0.0]]),
                ..TankConfig::default()
            },
            "world.landmarks[0][0]",
        ),
        (
            TankConfig {
                inspection_points: Some(vec![[1.0, f64::INFINITY]]),
                ..TankConfig::default()
            },
            "world.inspection_points[0][1]",
        ),
        (
            TankConfig {
                oil: OilConfig {
                    density: 0.0,
                    ..OilConfig::default()
                },
                ..TankConfig::default()
            },
            "world.oil.density",
        ),
    ] {
        assert_eq!(rejected_field(&WorldConfig::TransformerTank(cfg)), field);
    }
}

#[test]
fn district_streets_are_drivable_and_key_landmarks_named() {
    let layout = build_layout(&WorldConfig::PipelineDistrict(DistrictConfig::default())).unwrap();
    assert!(count(&layout, ObstacleKind::Object, "regulator box") >= 3);
    assert!(count(&layout, ObstacleKind::Building, "building") >= 4);
    assert!(
        count(&layout, ObstacleKind::Fence, "kerb") >= 1
            && count(&layout, ObstacleKind::Fence, "fence") >= 1
    );
    let key: Vec<&str> = layout
        .key_landmarks
        .iter()
        .map(|&k| layout.landmarks[k as usize].label.as_str())
        .collect();
    assert_eq!(
        key,
        ["regulator box #1", "regulator box #2", "valve well #3"]
    );
    let world = World::new(layout.clone(), 100.0);
    // Every street centre line keeps 1 m from every obstacle: streets at least 2 m wide.
    for c in [2.5, 10.0, 17.5] {
        for p in along(&[Point2::new(2.5, c), Point2::new(17.5, c)], 0.05) {
            assert!(world.is_free(p, 1.0), "{p:?}");
        }
        for p in along(&[Point2::new(c, 2.5), Point2::new(c, 17.5)], 0.05) {
            assert!(world.is_free(p, 1.0), "{p:?}");
        }
    }
    let route: Vec<Point2> = STREET_LOOP
        .iter()
        .map(|&[x, y]| Point2::new(x, y))
        .collect();
    assert_eq!(route.first(), route.last());
    assert!(along(&route, 0.05).iter().all(|p| world.is_free(*p, 1.0)));
    // Street furniture with an obstacle has its landmark at the obstacle's centre.
    for l in &layout.landmarks {
        assert!(world.contains(l.position));
        if l.label.starts_with("valve well") {
            assert!(
                world.is_free(l.position, 0.5),
                "valve wells are flush, in the street: {l:?}"
            );
        } else {
            assert!(
                layout
                    .obstacles
                    .iter()
                    .any(|o| o.shape.distance(&l.position) < 0.0),
                "{l:?}"
            );
        }
    }
    // The leak sits on the downwind face of regulator box #2 (wind towards +x), not inside it,
    // and its plume reaches the loop downwind.
    let plume = layout.plume.as_ref().unwrap();
    let centre = layout.landmarks[1].position;
    assert!((plume.source - Point2::new(centre.x + 0.4, centre.y)).norm() < 1e-12);
    let regulator = layout
        .obstacles
        .iter()
        .find(|o| o.label == "regulator box #2")
        .unwrap();
    assert!(
        regulator.shape.distance(&plume.source).abs() < 1e-12,
        "on the surface"
    );
    // No gas inside the solid box, nor inside any building; gas just outside the box's face.
    assert_eq!(
        plume.concentration(Point2::new(centre.x + 0.3, centre.y)),
        0.0
    );
    assert!(plume.concentration(Point2::new(centre.x + 0.5, centre.y)) > 100.0);
    let buildings: Vec<_> = layout
        .obstacles
        .iter()
        .filter(|o| o.kind == ObstacleKind::Building)
        .collect();
    assert!(!buildings.is_empty());
    for b in buildings {
        let Primitive::Box { center, .. } = b.shape else {
            continue;
        };
        assert_eq!(plume.concentration(center), 0.0, "{}", b.label);
    }
    let best = along(&route, 0.05)
        .iter()
        .map(|p| plume.concentration(*p))
        .fold(0.0, f64::max);
    assert!(best > 5.0, "peak on the loop {best} mg/m³");
}

#[test]
fn district_open_layout_and_overrides() {
    let open = DistrictConfig {
        layout: DistrictLayout::Open,
        ..DistrictConfig::default()
    };
    let layout = build_layout(&WorldConfig::PipelineDistrict(open)).unwrap();
    assert_eq!(layout.obstacles.len(), 4);
    assert!(
        layout
            .obstacles
            .iter()
            .all(|o| o.kind == ObstacleKind::Wall)
    );
    assert_eq!(layout.landmarks.len(), 22);
    let cfg = DistrictConfig {
        layout: DistrictLayout::Open,
        landmarks: Some(vec![[8.0, 1.0], [18.0, 9.0], [11.0, 19.0], [1.0, 2.0]]),
        key_landmarks: Some(vec![0, 1, 2]),
        leak: LeakConfig {
            enabled: false,
            ..LeakConfig::default()
        },
    };
    let layout = build_layout(&WorldConfig::PipelineDistrict(cfg.clone())).unwrap();
    assert_eq!(layout.landmarks.len(), 4);
    assert_eq!(layout.key_landmarks, [0, 1, 2]);
    assert!(layout.plume.is_none());
    let no_keys = DistrictConfig {
        key_landmarks: None,
        ..cfg.clone()
    };
    assert!(
        build_layout(&WorldConfig::PipelineDistrict(no_keys))
            .unwrap()
            .key_landmarks
            .is_empty()
    );
    let bad = DistrictConfig {
        key_landmarks: Some(vec![0, 4]),
        ..cfg
    };
    assert_eq!(
        rejected_field(&WorldConfig::PipelineDistrict(bad)),
        "world.key_landmarks[1]"
    );
    let bad_leak = DistrictConfig {
        leak: LeakConfig {
            wind_speed: 0.0,
            ..LeakConfig::default()
        },
        ..DistrictConfig::default()
    };
    assert_eq!(
        rejected_field(&WorldConfig::PipelineDistrict(bad_leak)),
        "world.leak.wind_speed"
    );
}

#[test]
fn landmark_field_sources_objects_and_bounds() {
    // The scenario loader appends the landmarks of `landmarks_file` to `landmarks`.
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios/data/bailey_example_webmap.toml");
    let text = std::fs::read_to_string(&file).unwrap();
    let data: toml::Table = text.parse().unwrap();
    let mut landmarks = vec![[0.0, 0.0]];
    landmarks.extend(
        data["landmarks"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [p[0].as_float().unwrap(), p[1].as_float().unwrap()]),
    );
    let cfg = FieldConfig {
        landmarks,
        landmarks_file: None,
        objects: vec![
            ObstacleConfig::Circle {
                center: [2.0, 1.5],
                radius: 0.15,
                landmark: true,
                label: "hydrant".into(),
            },
            ObstacleConfig::Box {
                center: [6.0, -3.0],
                size: [0.9, 0.3],
                yaw_deg: 0.0,
                landmark: true,
                label: String::new(),
            },
            ObstacleConfig::Segment {
                a: [0.0, 5.0],
                b: [3.0, 5.0],
            },
            ObstacleConfig::Room {
                min: [-1.0, -1.0],
                max: [1.0, 1.0],
            },
        ],
        bounds: None,
    };
    let layout = build_layout(&WorldConfig::LandmarkField(cfg.clone())).unwrap();
    assert_eq!(layout.landmarks.len(), 1 + 35 + 2);
    assert!(
        (layout.landmarks[1].position - Point2::new(2.9922118380062557, -25.700934579439263))
            .norm()
            < 1e-12
    );
    assert_eq!(layout.landmarks[36].label, "hydrant");
    assert_eq!(layout.landmarks[37].label, "box");
    assert_eq!(layout.landmarks[37].position, Point2::new(6.0, -3.0));
    assert_eq!(layout.obstacles.len(), 3 + 4);
    // Default bounds: the box round the content grown by 10 m, so all landmarks are 10 m inside.
    let (lo, hi) = layout.bounds;
    for l in &layout.landmarks {
        assert!(l.position.x - lo.x >= 10.0 - 1e-9 && hi.x - l.position.x >= 10.0 - 1e-9);
        assert!(l.position.y - lo.y >= 10.0 - 1e-9 && hi.y - l.position.y >= 10.0 - 1e-9);
    }
    let mut grown = layout.clone();
    grow_bounds(&mut grown, &[Point2::new(500.0, 0.0)], 10.0);
    assert_eq!(grown.bounds.1.x, 510.0);
    assert_eq!(grown.bounds.0, layout.bounds.0);

    // The simulator reads no file: a data-file key left unread is an error.
    let unread = FieldConfig {
        landmarks_file: Some(file),
        ..FieldConfig::default()
    };
    assert_eq!(
        rejected_field(&WorldConfig::LandmarkField(unread)),
        "world.landmarks_file"
    );

    for (objects, field) in [
        (
            vec![ObstacleConfig::Circle {
                center: [0.0, 0.0],
                radius: 0.0,
                landmark: false,
                label: String::new(),
            }],
            "world.objects[0].radius",
        ),
        (
            vec![
                ObstacleConfig::Segment {
                    a: [0.0, 0.0],
                    b: [1.0, 0.0],
                },
                ObstacleConfig::Box {
                    center: [0.0, 0.0],
                    size: [1.0, -1.0],
                    yaw_deg: 0.0,
                    landmark: false,
                    label: String::new(),
                },
            ],
            "world.objects[1].size[1]",
        ),
        (
            vec![ObstacleConfig::Room {
                min: [0.0, 0.0],
                max: [0.0, 1.0],
            }],
            "world.objects[0].max",
        ),
        (
            vec![ObstacleConfig::Segment {
                a: [1.0, 1.0],
                b: [1.0, 1.0],
            }],
            "world.objects[0].b",
        ),
    ] {
        let cfg = FieldConfig {
            objects,
            ..FieldConfig::default()
        };
        assert_eq!(rejected_field(&WorldConfig::LandmarkField(cfg)), field);
    }
    let empty = build_layout(&WorldConfig::LandmarkField(FieldConfig::default())).unwrap();
    assert_eq!(
        empty.bounds,
        (Point2::new(-10.0, -10.0), Point2::new(10.0, 10.0))
    );
}

#[test]
fn building_loop_route_geometry() {
    let r = LoopRoute::p3();
    assert!((r.length() - (228.0 + 8.0 * std::f64::consts::PI)).abs() < 1e-9);
    let (p0, h0) = r.pose_at(0.0);
    assert!((p0 - Point2::new(4.0, 0.0)).norm() < 1e-12 && h0 == 0.0);
    let (p, h) = r.pose_at(72.0 + std::f64::consts::PI);
    let c = std::f64::consts::FRAC_1_SQRT_2 * 4.0;
    assert!(
        (p - Point2::new(76.0 + c, 4.0 - c)).norm() < 1e-9
            && (h - std::f64::consts::FRAC_PI_4).abs() < 1e-12
    );
    // Continuity: points 0.1 m apart in s are 0.1 m apart in space (to curvature order).
    let n = (r.length() / 0.1) as usize;
    for k in 0..n {
        let d = (r.pose_at(0.1 * (k + 1) as f64).0 - r.pose_at(0.1 * k as f64).0).norm();
        assert!((d - 0.1).abs() < 1e-3, "s = {}", 0.1 * k as f64);
    }
    assert!((r.pose_at(r.length()).0 - p0).norm() < 1e-9);
    let (q, _) = r.offset_point(10.0, 2.5);
    assert!((q - Point2::new(14.0, -2.5)).norm() < 1e-12);
}

fn building_loop(condition: WeatherCondition, layout_seed: u64) -> WorldLayout {
    build_layout(&WorldConfig::BuildingLoop(BuildingLoopConfig {
        layout_seed,
        condition,
    }))
    .unwrap()
}

#[test]
fn building_loop_layout_follows_section_3_4() {
    let sunny = building_loop(WeatherCondition::Sunny, 3);
    let trees = |l: &WorldLayout| -> Vec<Primitive> {
        l.obstacles
            .iter()
            .filter(|o| o.label == "tree")
            .map(|o| o.shape.clone())
            .collect()
    };
    let n_trees = trees(&sunny).len();
    // One tree per 8 ± 3 m of a 253 m loop.
    assert!((23..=51).contains(&n_trees), "{n_trees}");
    assert_eq!(
        sunny
            .obstacles
            .iter()
            .filter(|o| o.label == "lamp post")
            .count(),
        13
    );
    assert_eq!(
        sunny
            .obstacles
            .iter()
            .filter(|o| o.label == "parked car")
            .count(),
        8
    );
    assert_eq!(
        sunny
            .obstacles
            .iter()
            .filter(|o| o.kind == ObstacleKind::Wall)
            .count(),
        8
    );
    assert!(sunny.movers.is_empty());
    assert_eq!(sunny.landmarks.len(), n_trees + 13);
    for t in trees(&sunny) {
        let Primitive::Circle { radius, .. } = t else {
            panic!("a tree is a circle")
        };
        assert!((0.2..0.4).contains(&radius));
    }
    // Reproducible from the layout seed, different for another seed.
    assert_eq!(
        trees(&building_loop(WeatherCondition::Sunny, 3)),
        trees(&sunny)
    );
    assert_ne!(
        trees(&building_loop(WeatherCondition::Sunny, 4)),
        trees(&sunny)
    );

    let cloudy = building_loop(WeatherCondition::Cloudy, 3);
    let kept = trees(&cloudy);
    assert_eq!(
        kept.len(),
        n_trees - (0.1 * n_trees as f64).round() as usize
    );
    assert!(
        kept.iter().all(|t| trees(&sunny).contains(t)),
        "cloudy trees are a subset of sunny ones"
    );
    let cars = |l: &WorldLayout| -> Vec<Primitive> {
        l.obstacles
            .iter()
            .filter(|o| o.label == "parked car")
            .map(|o| o.shape.clone())
            .collect()
    };
    let route = LoopRoute::p3();
    let moved: Vec<(Point2, Point2)> = cars(&sunny)
        .iter()
        .zip(cars(&cloudy))
        .map(|(a, b)| (a.center(), b.center()))
        .filter(|(a, b)| (a - b).norm() > 1e-9)
        .collect();
    assert_eq!(moved.len(), 2);
    for (a, b) in moved {
        // Find the car's arc position (centres are 4 m outside the route), then check the
        // shifted car sits 3 m further or back along the route.
        let s = (0..(route.length() * 1000.0) as usize)
            .map(|k| k as f64 * 1e-3)
            .min_by(|&x, &y| {
                let dx = (route.offset_point(x, 4.0).0 - a).norm();
                let dy = (route.offset_point(y, 4.0).0 - a).norm();
                dx.total_cmp(&dy)
            })
            .unwrap();
        assert!((route.offset_point(s, 4.0).0 - a).norm() < 1e-2);
        let shifted = [3.0, -3.0].map(|ds| (route.offset_point(s + ds, 4.0).0 - b).norm());
        assert!(
            shifted[0].min(shifted[1]) < 2e-2,
            "{a:?} -> {b:?}: {shifted:?}"
        );
    }
    assert_eq!(cloudy.movers.len(), 6);
    assert_eq!(
        cloudy
            .movers
            .iter()
            .filter(|m| m.half_width.is_some() && m.speed == 5.0)
            .count(),
        2
    );

    // The route keeps 2 m from every static obstacle in both conditions.
    let r = route;
    for layout in [sunny, cloudy] {
        let world = World::new(layout, 100.0);
        for k in 0..(r.length() / 0.25) as usize {
            let p = r.pose_at(0.25 * k as f64).0;
            assert!(world.is_free(p, 2.0), "{p:?}");
        }
    }
}

#[test]
fn movers_follow_their_tracks_in_the_physics() {
    let layout = building_loop(WeatherCondition::Cloudy, 3);
    let movers = layout.movers.clone();
    let mut world = World::new(layout, 100.0);
    for _ in 0..150 {
        world.step();
    }
    assert!((world.time() - 1.5).abs() < 1e-12);
    for (m, &h) in movers.iter().zip(&world.mover_bodies) {
        let t = world.physics.bodies[h].translation();
        let (want, _) = m.pose_at(1.5);
        assert!(
            (f64::from(t.x) - want.x).abs() < 1e-3 && (f64::from(t.y) - want.y).abs() < 1e-3,
            "{t:?} vs {want:?}"
        );
    }
}

#[test]
fn is_free_and_contains() {
    let cfg = FieldConfig {
        objects: vec![
            ObstacleConfig::Circle {
                center: [0.0, 0.0],
                radius: 1.0,
                landmark: false,
                label: String::new(),
            },
            ObstacleConfig::Segment {
                a: [5.0, -1.0],
                b: [5.0, 1.0],
            },
        ],
        bounds: Some([[-3.0, -3.0], [8.0, 3.0]]),
        ..FieldConfig::default()
    };
    let world = World::new(
        build_layout(&WorldConfig::LandmarkField(cfg)).unwrap(),
        100.0,
    );
    assert!(!world.is_free(Point2::new(0.5, 0.0), 0.0));
    assert!(world.is_free(Point2::new(1.5, 0.0), 0.49));
    assert!(!world.is_free(Point2::new(1.5, 0.0), 0.51));
    assert!(!world.is_free(Point2::new(5.0, 0.0), 0.0));
    assert!(world.is_free(Point2::new(5.2, 0.0), 0.1));
    assert!(world.contains(Point2::new(8.0, 3.0)) && !world.contains(Point2::new(8.1, 0.0)));
}

#[test]
fn a_mover_waits_for_a_robot_in_its_way_instead_of_pushing_it_into_a_wall() {
    let mover_t = |w: &World| w.mover_times().next().unwrap();
    use rapier2d::prelude::{ColliderBuilder, RigidBodyBuilder, Vector};
    use swarmslam_sim::Mover;
    // A box wall across the track at x = 6.5, a robot (a dynamic disc) standing just before it
    // on the track, and a pedestrian walking along the track towards both.
    let cfg = FieldConfig {
        objects: vec![ObstacleConfig::Box {
            center: [6.5, 0.0],
            size: [1.0, 4.0],
            yaw_deg: 0.0,
            landmark: false,
            label: String::new(),
        }],
        bounds: Some([[-2.0, -5.0], [20.0, 5.0]]),
        ..FieldConfig::default()
    };
    let mut layout = build_layout(&WorldConfig::LandmarkField(cfg)).unwrap();
    layout.movers = vec![Mover {
        radius: 0.3,
        half_width: None,
        from: Point2::new(0.0, 0.0),
        to: Point2::new(15.0, 0.0),
        speed: 1.2,
        offset: 0.0,
    }];
    let mut world = World::new(layout.clone(), 100.0);
    let robot = world
        .physics
        .insert(
            RigidBodyBuilder::dynamic().translation(Vector::new(5.6, 0.0)),
            ColliderBuilder::ball(0.4),
        )
        .0;
    let robot_shape = |w: &World| Primitive::Circle {
        center: {
            let t = w.physics.bodies[robot].translation();
            Point2::new(f64::from(t.x), f64::from(t.y))
        },
        radius: 0.4,
    };
    for _ in 0..1000 {
        world.step();
        assert!(world.overlap(&robot_shape(&world)).static_depth < 1e-3);
    }
    // 10 s: the pedestrian walked up to the robot (4.9 m at 1.2 m/s) and has waited since.
    let waited = world.time() - mover_t(&world);
    assert!(waited > 5.0, "the mover's clock is {} s", mover_t(&world));
    let (at, _) = layout.movers[0].pose_at(mover_t(&world));
    let gap = (robot_shape(&world).aabb().0.x) - (at.x + 0.3);
    assert!(
        (0.0..0.05).contains(&gap),
        "it stops just short of the robot: gap {gap} m"
    );
    assert!(world.overlap(&robot_shape(&world)).mover_depth < 1e-3);
    // The robot leaves the track; the pedestrian walks on, on its own clock.
    world.physics.bodies[robot].set_translation(Vector::new(5.6, 3.0), true);
    let before = mover_t(&world);
    for _ in 0..100 {
        world.step();
    }
    assert!((mover_t(&world) - before - 1.0).abs() < 1e-9);
}
