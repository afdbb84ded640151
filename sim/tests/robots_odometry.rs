//! Odometry that reads the actuators, not the command: the bicycle's rear encoder and steering
//! sensor, and the sphere's drive encoder and yaw gyro, against a wall and on a slippery floor.

use swarmslam_core::Control;
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Drive, Simulation};

/// A physics-truth run of `robot` (TOML `[robot]` keys) in `world` (TOML `[world]` keys), started
/// at `start` heading +x, under external commands, with noise-free odometry.
fn sim(robot: &str, world: &str, start: [f64; 2], max_time: f64) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        [timing]
        dt_controls = 0.05
        max_time = {max_time}
        [start]
        position = [{}, {}]
        [robot]
        {robot}
        [world]
        {world}
        [route]
        kind = "external"
        [sensors.odometry]
        sigma_v = 0.0
        sigma_w = 0.0
        "#,
        start[0], start[1]
    ))
    .unwrap();
    Simulation::new(&cfg, 1).unwrap()
}

/// Per control step under command `u(t)`: (true distance moved, odometry distance before noise).
fn drive(s: &mut Simulation, u: impl Fn(f64) -> Control) -> Vec<(f64, f64)> {
    let mut out = vec![];
    let mut prev = s.truth();
    loop {
        let t = s.time();
        if s.step(Some(u(t))).is_terminal() {
            break;
        }
        let p = s.truth();
        let reported = s.robot().reported();
        out.push(((p.position() - prev.position()).norm(), reported.v * 0.05));
        prev = p;
    }
    out
}

fn sums(steps: &[(f64, f64)]) -> (f64, f64) {
    steps
        .iter()
        .fold((0.0, 0.0), |(a, b), &(t, o)| (a + t, b + o))
}

const FIELD: &str = r#"kind = "landmark_field"
        bounds = [[-200.0, -200.0], [200.0, 200.0]]"#;

/// The car pushes a box at 3 m/s: its tyres grip, the wheels stall with it, and the encoder reads
/// almost nothing, where the command (what the odometry used to report) says 3 m/s.
#[test]
fn a_bicycle_pushing_a_wall_reads_its_stalled_wheels_not_the_command() {
    let wall = format!(
        "{FIELD}\n        objects = [{{ shape = \"box\", center = [8.0, 0.0], size = [1.0, 10.0] }}]"
    );
    let mut s = sim("kind = \"bicycle\"", &wall, [0.0, 0.0], 12.0);
    let steps = drive(&mut s, |_| Control::new(3.0, 0.0));
    let blocked: Vec<_> = steps[steps.len() - 60..].to_vec();
    let (moved, odometry) = sums(&blocked);
    assert!(moved < 0.01, "the car still moves: {moved} m in 3 s");
    assert!(
        odometry < 0.05 * 3.0 * 3.0,
        "the encoder reads {odometry} m in 3 s"
    );
    assert!(s.robot().last_command().v == 3.0);
}

/// From rest at full command, the default tyres grip: the encoder follows the car within 2 %.
/// With μ = 0.1 the motor's force exceeds the grip, the wheels spin, and the encoder reads far
/// more than the car moved. Then, at μ = 0.1, a stop from cruise locks the wheels: the encoder
/// reads far less than the car slides.
#[test]
fn a_bicycle_encoder_follows_the_car_until_its_wheels_spin_or_lock() {
    let accelerate = |friction: f64| {
        let mut s = sim(
            &format!("kind = \"bicycle\"\nfriction = {friction}"),
            FIELD,
            [0.0, 0.0],
            4.0,
        );
        sums(&drive(&mut s, |_| Control::new(3.0, 0.0)))
    };
    let (moved, odometry) = accelerate(0.9);
    assert!(moved > 4.0, "{moved}");
    assert!(
        (odometry / moved - 1.0).abs() < 0.02,
        "{odometry} vs {moved}"
    );
    let (moved, odometry) = accelerate(0.1);
    assert!(odometry > 1.3 * moved, "spinning: {odometry} vs {moved}");

    let mut s = sim(
        "kind = \"bicycle\"\nfriction = 0.1",
        FIELD,
        [0.0, 0.0],
        40.0,
    );
    let steps = drive(&mut s, |t| {
        Control::new(if t < 30.0 { 3.0 } else { 0.0 }, 0.0)
    });
    let (cruise_moved, cruise_odometry) = sums(&steps[500..560]);
    assert!(
        (cruise_odometry / cruise_moved - 1.0).abs() < 0.02,
        "cruise: {cruise_odometry} vs {cruise_moved}"
    );
    let (moved, odometry) = sums(&steps[600..]);
    assert!(moved > 1.0, "the car slides on: {moved}");
    assert!(odometry < 0.7 * moved, "locked: {odometry} vs {moved}");
    let Drive::Bicycle(b) = s.robot().drive() else {
        panic!("not a bicycle")
    };
    assert!(b.wheel_speeds().iter().all(|w| w.abs() < 0.1));
}

/// In a steady turn the rear encoder and the steering sensor give Bailey's front-wheel speed:
/// `V = s_r / cos G` within 1 % of the front axle's true speed.
#[test]
fn a_turning_bicycle_reports_the_front_wheel_speed() {
    let mut s = sim("kind = \"bicycle\"", FIELD, [0.0, 0.0], 30.0);
    let steps = drive(&mut s, |_| Control::new(3.0, 0.3));
    let (moved, odometry) = sums(&steps[300..]);
    assert!(
        (odometry / moved - 1.0).abs() < 0.01,
        "{odometry} vs {moved}"
    );
    assert!((s.robot().reported().w - 0.3).abs() < 1e-12);
}

const TANK: &str = "kind = \"transformer_tank\"";

/// Free in the tank the drive encoder reads the sphere's own speed (0.18 m/s where the set-point
/// is 0.2), within 1 % of its path; against the tank wall it reads nothing.
#[test]
fn a_sphere_reports_its_rolling_not_its_set_point() {
    let mut s = sim("kind = \"sphere\"", TANK, [0.5, 0.5], 26.0);
    let steps = drive(&mut s, |_| Control::new(0.2, 0.0));
    let (moved, odometry) = sums(&steps[..40]);
    assert!(moved > 0.2, "{moved}");
    assert!(
        (odometry / moved - 1.0).abs() < 0.01,
        "{odometry} vs {moved}"
    );
    let (moved, odometry) = sums(&steps[steps.len() - 40..]);
    assert!(moved < 0.005, "pressed against the wall: {moved}");
    assert!(odometry < 0.005, "the encoder reads {odometry} m in 2 s");
}

/// On a floor of μ = 0.02 the pendulum's 2 N exceed the grip (0.26 N): the shell spins up to the
/// set-point's surface speed and the encoder reads more than twice what the sphere rolled.
#[test]
fn a_sphere_on_a_slippery_floor_spins_its_shell() {
    let mut s = sim(
        "kind = \"sphere\"\nfloor_friction = 0.02",
        TANK,
        [0.5, 0.5],
        3.0,
    );
    let steps = drive(&mut s, |_| Control::new(0.2, 0.0));
    let (moved, odometry) = sums(&steps);
    assert!(moved > 0.05, "{moved}");
    assert!(odometry > 2.0 * moved, "{odometry} vs {moved}");
    // The shell spins at the set-point's surface speed while the sphere creeps.
    let Drive::Sphere(sphere) = s.robot().drive() else {
        panic!("not a sphere")
    };
    let creep = steps[steps.len() - 1].0 / 0.05;
    assert!(
        (sphere.shell_speed() - 0.2).abs() < 1e-9,
        "{}",
        sphere.shell_speed()
    );
    assert!(creep < 0.1, "{creep}");
}
