//! Every robot driven at full speed into a wall for 10 s stays on its side and truly stops:
//! contacts are real Rapier contacts, not scripted.

use swarmslam_core::{Control, Pose2};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Drive, Simulation};

/// How far the body reaches along +x from its reference pose (front axle or centre), metres.
fn reach_x(drive: &Drive, p: &Pose2) -> f64 {
    let (s, c) = p.theta.sin_cos();
    let boxed = |cx: f64, hx: f64, hy: f64| cx + (hx * c).abs() + (hy * s).abs();
    match drive {
        Drive::Bicycle(b) => boxed(
            p.x - 0.5 * b.wheelbase * c,
            0.5 * b.wheelbase + 0.5,
            0.5 * b.width,
        ),
        Drive::DiffDrive(d) => p.x + d.radius,
        Drive::Sphere(s) => p.x + 0.5 * s.diameter,
        Drive::Quadruped(q) => boxed(p.x, 0.5 * q.body[0], 0.5 * q.body[1]),
    }
}

const ROBOTS: [(&str, &str); 5] = [
    ("bicycle", "kind = \"bicycle\""),
    (
        "pioneer3dx",
        "kind = \"diff_drive\"\npreset = \"pioneer3dx\"",
    ),
    ("roomba", "kind = \"diff_drive\"\npreset = \"roomba\""),
    ("sphere", "kind = \"sphere\""),
    ("quadruped", "kind = \"quadruped\""),
];

fn sim(robot: &str, wall_x: f64, heading_deg: f64) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        [timing]
        max_time = 10.0
        [start]
        heading_deg = {heading_deg}
        [robot]
        {robot}
        [world]
        kind = "landmark_field"
        objects = [{{ shape = "segment", a = [{wall_x}, -60.0], b = [{wall_x}, 60.0] }}]
        [route]
        kind = "external"
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 11).unwrap()
}

/// Drives at full speed (heading `heading_deg`, no steering) into a wall placed about 4 s ahead,
/// for 10 s: the body never reaches past the wall (1 cm tolerance), and over the last 3 s it is
/// pressed against it and no longer moves along the wall's normal.
fn drive_into_wall(name: &str, robot: &str, heading_deg: f64) {
    // Place the wall so that every robot reaches it after about 4 s.
    let probe = sim(robot, 1e3, 0.0);
    let (vmax, _) = probe.command_limits();
    let wall = 4.0 * vmax * heading_deg.to_radians().cos()
        + reach_x(probe.robot().drive(), &Pose2::default());
    let mut s = sim(robot, wall, heading_deg);
    let drive = s.robot().drive().clone();
    let mut reach = vec![];
    let mut touched = 0;
    while !s.step(Some(Control::new(vmax, 0.0))).is_terminal() {
        let p = s.robot().pose(s.world());
        reach.push(reach_x(&drive, &p));
        touched += u32::from(s.collisions_this_step() > 0);
    }
    assert_eq!(reach.len(), 99, "{name}");
    let worst = reach.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        worst <= wall + 0.01,
        "{name}: reaches {worst} past the wall at {wall}"
    );
    // It got there and stays pressed against it, not moving through it.
    let tail = &reach[reach.len() - 30..];
    assert!(tail.iter().all(|&r| r > wall - 0.02), "{name}: {tail:?}");
    let spread = tail.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - tail.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        spread < 2e-3,
        "{name}: still moving along the normal by {spread}"
    );
    assert!(touched >= 30, "{name}: contact reported on {touched} steps");
}

#[test]
fn every_robot_driven_head_on_into_a_wall_stops_at_it() {
    for (name, robot) in ROBOTS {
        drive_into_wall(name, robot, 0.0);
    }
}

#[test]
fn every_robot_driven_obliquely_into_a_wall_stays_on_its_side() {
    for (name, robot) in ROBOTS {
        drive_into_wall(name, robot, 30.0);
    }
}

#[test]
fn the_sphere_stops_at_the_transformer_tank_wall() {
    let cfg: SimConfig = toml::from_str(
        r#"
        [timing]
        dt_controls = 0.05
        max_time = 10.0
        [start]
        position = [0.5, 0.8]
        heading_deg = -90.0
        [robot]
        kind = "sphere"
        [world]
        kind = "transformer_tank"
        [route]
        kind = "external"
        "#,
    )
    .unwrap();
    let mut s = Simulation::new(&cfg, 2).unwrap();
    let mut ys = vec![];
    while !s.step(Some(Control::new(0.2, 0.0))).is_terminal() {
        ys.push(s.truth().y);
    }
    let lowest = ys.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(lowest >= 0.1 - 0.005, "{lowest}");
    assert!(
        ys[ys.len() - 20..].iter().all(|&y| y < 0.1 + 0.01),
        "{:?}",
        &ys[ys.len() - 20..]
    );
}

/// A robot driven at `speed` m/s (`None`: its top speed) with `physics_hz` physics steps per
/// second into `wall` (a TOML object) for `max_time` s: the largest x its body reaches and the x
/// it ends at.
fn fast_run(
    robot: &str,
    speed: Option<f64>,
    physics_hz: f64,
    wall: &str,
    max_time: f64,
) -> (f64, f64) {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        [timing]
        physics_hz = {physics_hz}
        dt_controls = 0.1
        max_time = {max_time}
        [robot]
        {robot}
        [world]
        kind = "landmark_field"
        objects = [{wall}]
        [route]
        kind = "external"
        "#
    ))
    .unwrap();
    let mut s = Simulation::new(&cfg, 5).unwrap();
    let speed = speed.unwrap_or(s.command_limits().0);
    let drive = s.robot().drive().clone();
    let mut worst = f64::NEG_INFINITY;
    let mut last = f64::NEG_INFINITY;
    while !s.step(Some(Control::new(speed, 0.0))).is_terminal() {
        last = reach_x(&drive, &s.robot().pose(s.world()));
        worst = worst.max(last);
    }
    (worst, last)
}

/// Rapier's contacts hold far beyond the shipped rates without continuous collision detection:
/// a Pioneer at 5, 20 and 40 m/s with only 10 physics steps per second (4 m per step at 40 m/s,
/// 16 times its radius) stops at a zero-thickness wall 150 m ahead, as at the shipped 100 Hz.
#[test]
fn a_pioneer_at_40_m_s_and_10_hz_physics_stops_at_a_zero_thickness_wall() {
    let wall = r#"{ shape = "segment", a = [150.0, -60.0], b = [150.0, 60.0] }"#;
    for speed in [5.0, 20.0, 40.0] {
        let robot = format!(
            "kind = \"diff_drive\"\npreset = \"pioneer3dx\"\nspeed = {speed}\nmax_wheel_speed = {speed}"
        );
        let (worst, last) = fast_run(&robot, Some(speed), 10.0, wall, 150.0 / speed + 20.0);
        assert!(worst <= 150.0 + 0.01, "{speed} m/s: reaches {worst}");
        assert!(
            last > 150.0 - 0.02,
            "{speed} m/s: ends at {last}, never got there"
        );
    }
}

/// The 1 500 kg bicycle at its top speed (3 m/s) into a box 2 cm thick. At the shipped 100 Hz it
/// stops at the box's face. At 10 Hz it travels 0.3 m per physics step, 15 times the box's
/// thickness: it overlaps the box for at most one step's travel on impact (0.19 m measured),
/// then the contact pushes it back and it rests at the face, on the near side; it never passes
/// through. (Rapier's CCD, tried on the robot bodies, measured the same overlap: it acts only on
/// motion larger than the body, so it is not enabled.)
#[test]
fn the_bicycle_at_top_speed_stops_at_a_thin_box() {
    let wall = r#"{ shape = "box", center = [20.01, 0.0], size = [0.02, 30.0] }"#;
    for (hz, overlap) in [(100.0, 0.01), (10.0, 3.0 / 10.0)] {
        let (worst, last) = fast_run("kind = \"bicycle\"", None, hz, wall, 20.0);
        assert!(
            worst <= 20.0 + overlap,
            "{hz} Hz: reaches {worst}, the box's face is at 20 m"
        );
        assert!(
            (20.0 - 0.02..=20.0 + 0.01).contains(&last),
            "{hz} Hz: ends at {last}, not resting at the box's face"
        );
    }
}
