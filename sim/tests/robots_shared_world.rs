//! Several robots in one world: every physics step applies all robots' actuator forces and then
//! steps the physics once (`World::step_with`, `step_robots`), so each robot moves as commanded in
//! the world's time, sees the others in its lidar and bumps into them.

use swarmslam_core::{Control, Point2, Pose2, stream_rng, wrap_angle};
use swarmslam_sim::config::{FieldConfig, LidarConfig, RobotConfig, TruthMode, WorldConfig};
use swarmslam_sim::{Actuator, Drive, Lidar, LidarSpec, Robot, World, build_layout, step_robots};

/// Control step, seconds, and physics steps per control step (100 Hz).
const DT: f64 = 0.1;
const SUBSTEPS: u32 = 10;

/// An open landmark field `[-20, 40] × [-20, 20]` stepped at 100 Hz.
fn open_field() -> World {
    let cfg = WorldConfig::LandmarkField(FieldConfig {
        bounds: Some([[-20.0, -20.0], [40.0, 20.0]]),
        ..FieldConfig::default()
    });
    World::new(build_layout(&cfg).unwrap(), f64::from(SUBSTEPS) / DT)
}

/// A physical robot of kind `kind` (default parameters) at `start`, its noise from stream `name`
/// of seed 3.
fn robot(world: &mut World, kind: &str, start: Pose2, name: &str) -> Robot {
    let cfg: RobotConfig = toml::from_str(&format!("kind = \"{kind}\"")).unwrap();
    cfg.validate("robot").unwrap();
    let drive = Drive::from_config(&cfg, None);
    Robot::new(
        drive,
        TruthMode::Physics,
        world,
        &start,
        DT,
        stream_rng(3, name),
    )
}

/// The shortest true lidar range from `me` over the beams within 3° of bearing `bearing`.
fn nearest_around(lidar: &mut Lidar, world: &World, me: &Robot, bearing: f64) -> f64 {
    let mut ranges = vec![0.0; lidar.beams()];
    lidar.cast_sweep(world, &me.sensor_pose(world), me.body_handle(), &mut ranges);
    let layout = lidar.layout();
    (0..layout.beams)
        .filter(|&j| wrap_angle(layout.angle(j) - bearing).abs() < 3f64.to_radians())
        .map(|j| ranges[j])
        .fold(f64::INFINITY, f64::min)
}

/// Range (to the other's near side) and bearing at which `me` should see disc robot `other`.
fn expected_sighting(world: &World, me: &Robot, other: &Robot) -> (f64, f64) {
    let (p, q) = (me.sensor_pose(world), other.pose(world));
    let d = q.position() - p.position();
    let bearing = wrap_angle(d.y.atan2(d.x) - p.theta);
    (d.norm() - other.drive().bounding_radius(), bearing)
}

/// Two differential-drive robots side by side, 5 m apart, driving the same way at different
/// speeds for 10 s: the world takes exactly one physics step per physics step (not one per
/// robot), each robot covers what its command asks in that time, and each one's lidar shows the
/// other's body where it is. Under the old model, where each robot's step stepped the whole world,
/// the world took 2 × 1000 steps and each robot travelled in 20 s of physics.
#[test]
fn two_robots_step_once_per_physics_step_and_see_each_other() {
    let mut world = open_field();
    let mut a = robot(&mut world, "diff_drive", Pose2::new(0.0, 0.0, 0.0), "a");
    let mut b = robot(&mut world, "diff_drive", Pose2::new(0.0, 5.0, 0.0), "b");
    world.sync_queries();
    let (ua, ub) = (Control::new(0.5, 0.0), Control::new(0.3, 0.0));
    let (ua, ub) = (a.limit_command(ua), b.limit_command(ub));
    let mut lidar = Lidar::new(LidarSpec::from_config(&LidarConfig::default(), DT), &world);
    let steps = 100;
    for k in 1..=steps {
        step_robots(&mut world, &mut [&mut a, &mut b], &[ua, ub], SUBSTEPS);
        assert_eq!(
            world.steps,
            k * u64::from(SUBSTEPS),
            "one physics step for both robots"
        );
        for (me, other) in [(&a, &b), (&b, &a)] {
            let (range, bearing) = expected_sighting(&world, me, other);
            if range < lidar.spec().range_max - 0.5 {
                let seen = nearest_around(&mut lidar, &world, me, bearing);
                assert!(
                    (seen - range).abs() < 0.02,
                    "step {k}: sees the other at {seen} m, expected {range} m"
                );
            }
        }
    }
    assert!((world.time() - a.time()).abs() < 1e-9 && (world.time() - b.time()).abs() < 1e-9);
    let t = world.time();
    for (r, u, y) in [(&a, ua, 0.0), (&b, ub, 5.0)] {
        let p = r.pose(&world);
        // The wheels reach their set-points within a fraction of a second.
        assert!(
            (p.x - u.v * t).abs() < 0.1 * u.v * t,
            "{p:?} after {t} s at {u:?}"
        );
        assert!((p.y - y).abs() < 0.05 && p.theta.abs() < 0.02, "{p:?}");
        assert_eq!(r.collisions(), 0);
    }
    // Still in sight of each other at the end: a sees b behind it on the left, b sees a ahead
    // on the right.
    let (_, ab) = expected_sighting(&world, &a, &b);
    let (_, ba) = expected_sighting(&world, &b, &a);
    assert!(ab > std::f64::consts::FRAC_PI_2 && ba < 0.0 && ba > -std::f64::consts::FRAC_PI_2);
}

/// A second robot far away changes nothing of the first robot's motion, bit for bit: its forces
/// take part in the same physics steps and its noise comes from its own stream. Under the old
/// model the second robot's step stepped the world again and moved the first one a second time.
#[test]
fn a_far_robot_leaves_the_first_one_bit_for_bit_as_alone() {
    let run = |with_second: bool| {
        let mut world = open_field();
        let mut a = robot(&mut world, "quadruped", Pose2::new(0.0, 0.0, 0.3), "a");
        let u = a.limit_command(Control::new(0.6, 0.2));
        let mut b =
            with_second.then(|| robot(&mut world, "quadruped", Pose2::new(30.0, -15.0, 2.0), "b"));
        let mut poses = Vec::new();
        for _ in 0..60 {
            match &mut b {
                Some(b) => step_robots(&mut world, &mut [&mut a, b], &[u, u], SUBSTEPS),
                None => step_robots(&mut world, &mut [&mut a], &[u], SUBSTEPS),
            }
            poses.push(a.sensor_pose(&world));
        }
        let b_travelled = b.map(|b| (b.pose(&world).position() - Point2::new(30.0, -15.0)).norm());
        (poses, world.steps, b_travelled)
    };
    let (alone, steps_alone, _) = run(false);
    let (together, steps_together, b_travelled) = run(true);
    assert_eq!(alone, together);
    assert_eq!(steps_alone, steps_together);
    assert!(b_travelled.is_some_and(|d| d > 1.0), "{b_travelled:?}");
}

/// Head-on: two robots driving at each other meet, each reports the contact, and neither passes
/// through the other (their bodies are both dynamic in the same physics steps).
#[test]
fn robots_in_one_world_collide_with_each_other() {
    let mut world = open_field();
    let mut a = robot(&mut world, "diff_drive", Pose2::new(0.0, 0.0, 0.0), "a");
    let mut b = robot(
        &mut world,
        "diff_drive",
        Pose2::new(4.0, 0.0, std::f64::consts::PI),
        "b",
    );
    let u = a.limit_command(Control::new(0.5, 0.0));
    let gap = a.drive().bounding_radius() + b.drive().bounding_radius();
    let (mut touched_a, mut touched_b) = (false, false);
    for _ in 0..80 {
        step_robots(&mut world, &mut [&mut a, &mut b], &[u, u], SUBSTEPS);
        touched_a |= a.collisions() > 0;
        touched_b |= b.collisions() > 0;
        let d = (a.pose(&world).position() - b.pose(&world).position()).norm();
        assert!(d > gap - 0.02, "centres {d} m apart, bodies {gap} m");
    }
    assert!(touched_a && touched_b);
    assert!(
        a.pose(&world).x > 1.0 && b.pose(&world).x < 3.0,
        "both drove towards the other"
    );
}

/// Records the world's step counter at each call.
#[derive(Default)]
struct Probe {
    before: Vec<u64>,
    after: Vec<u64>,
}

impl Actuator for Probe {
    fn apply_forces(&mut self, world: &mut World) {
        self.before.push(world.steps);
    }

    fn after_step(&mut self, world: &World) {
        self.after.push(world.steps);
    }
}

/// `World::step_with` calls every actuator once per physics step, robots and others alike, in one
/// slice of trait objects: forces before the single Rapier step, the read-back after it.
#[test]
fn every_actuator_is_called_once_around_each_single_physics_step() {
    let mut world = open_field();
    let mut a = robot(&mut world, "diff_drive", Pose2::new(0.0, 0.0, 0.0), "a");
    let (mut p, mut q) = (Probe::default(), Probe::default());
    a.begin_step(a.limit_command(Control::new(0.5, 0.0)));
    for _ in 0..SUBSTEPS {
        world.step_with(&mut [&mut p as &mut dyn Actuator, &mut a, &mut q]);
    }
    a.end_step();
    let n = u64::from(SUBSTEPS);
    assert_eq!(world.steps, n);
    for probe in [&p, &q] {
        assert_eq!(probe.before, (0..n).collect::<Vec<_>>());
        assert_eq!(probe.after, (1..=n).collect::<Vec<_>>());
    }
    assert!(a.pose(&world).x > 0.0, "the robot's forces took part");
    world.step();
    assert_eq!(
        world.steps,
        n + 1,
        "World::step is one step with no actuator"
    );
}
