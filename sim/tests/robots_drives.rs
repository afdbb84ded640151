//! Physics truth of the wheeled robots: the bicycle's tyres turn it like Bailey's kinematic model
//! at low slip, and the differential drive's wheels report what they did, slipping when grip runs
//! out.

use swarmslam_core::{Control, MotionModel};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Simulation, StepStatus};

fn sim(truth: &str, robot: &str, max_time: f64, extra: &str) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        dt_controls = 0.05
        max_time = {max_time}
        [robot]
        {robot}
        [world]
        kind = "landmark_field"
        bounds = [[-200.0, -200.0], [200.0, 200.0]]
        [route]
        kind = "external"
        [sensors.odometry]
        sigma_v = 0.0
        sigma_w = 0.0
        {extra}
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 1).unwrap()
}

/// Constant V = 3 m/s, G = 0.2 rad: after the speed loop settles the physical car's yaw rate is
/// Bailey's `V sin G / WB` within 2 %, and its front axle runs on the kinematic circle of radius
/// `WB / sin G` within a few centimetres.
#[test]
fn physical_bicycle_turns_like_the_kinematic_bicycle_at_low_slip() {
    let mut s = sim("physics", "kind = \"bicycle\"", 40.0, "");
    // The steering reaches 0.2 rad within its rate limit (20°/s) in 0.6 s, the speed loop
    // settles in a few seconds; points after 15 s are used.
    let u = Control::new(3.0, 0.2);
    let (mut thetas, mut settled) = (vec![], vec![]);
    let mut k = 0;
    while !s.step(Some(u)).is_terminal() {
        k += 1;
        let p = s.truth();
        thetas.push(p.theta);
        if k >= 300 {
            settled.push(p.position());
        }
    }
    let expected_rate = 3.0 * 0.2f64.sin() / 4.0;
    let n = thetas.len();
    let mut turned = 0.0;
    for w in thetas[400..n].windows(2) {
        turned += swarmslam_core::wrap_angle(w[1] - w[0]);
    }
    let rate = turned / ((n - 401) as f64 * 0.05);
    assert!(
        (rate / expected_rate - 1.0).abs() < 0.02,
        "{rate} vs {expected_rate}"
    );
    // Circle through the settled front-axle points: centre from three of them.
    let pts = &settled[..];
    let (a, b, c) = (pts[0], pts[pts.len() / 3], pts[2 * pts.len() / 3]);
    let d = 2.0 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    let ux = (a.norm_squared() * (b.y - c.y)
        + b.norm_squared() * (c.y - a.y)
        + c.norm_squared() * (a.y - b.y))
        / d;
    let uy = (a.norm_squared() * (c.x - b.x)
        + b.norm_squared() * (a.x - c.x)
        + c.norm_squared() * (b.x - a.x))
        / d;
    let centre = swarmslam_core::Point2::new(ux, uy);
    let r_kin = 4.0 / 0.2f64.sin();
    for p in pts {
        let r = (p - centre).norm();
        assert!((r - r_kin).abs() < 0.1, "{r} vs {r_kin}");
    }
}

/// Bailey's P0 loop driven by `compute_steering` on the physical car: it completes both loops
/// and comes back to the start, like the kinematic truth does.
#[test]
fn physical_bicycle_completes_the_p0_loop_with_compute_steering() {
    let cfg: SimConfig = toml::from_str(
        r#"
        [timing]
        dt_controls = 0.025
        physics_hz = 200.0
        max_time = 400.0
        [robot]
        kind = "bicycle"
        [world]
        kind = "landmark_field"
        [route]
        kind = "waypoints"
        points = [[0.0, 0.0], [30.0, -5.0], [60.0, -10.0], [90.0, -5.0], [115.0, 10.0],
                  [125.0, 35.0], [120.0, 60.0], [100.0, 80.0], [70.0, 90.0], [40.0, 88.0],
                  [10.0, 80.0], [-15.0, 65.0], [-30.0, 40.0], [-30.0, 15.0], [-15.0, 3.0],
                  [0.0, 0.0]]
        loops = 2
        "#,
    )
    .unwrap();
    let mut s = Simulation::new(&cfg, 1).unwrap();
    let status = loop {
        let st = s.step(None);
        if st.is_terminal() {
            break st;
        }
    };
    assert_eq!(status, StepStatus::RouteComplete);
    assert!(s.truth().position().norm() < 1.2);
    assert!((250.0..340.0).contains(&s.time()), "{}", s.time());
}

/// Against a wall the wheels keep turning: the encoders (noise-free here) read the wheel speed
/// while the body stands still. In free driving they read the body's motion.
#[test]
fn diff_drive_encoders_report_the_wheels_not_the_body() {
    let wall = "[world]\nkind = \"landmark_field\"\nobjects = [{ shape = \"segment\", a = [2.0, -5.0], b = [2.0, 5.0] }]";
    let cfg: SimConfig = toml::from_str(&format!(
        "[timing]\nmax_time = 6.0\n[robot]\nkind = \"diff_drive\"\n{wall}\n[route]\nkind = \"external\"\n\
         [sensors.odometry]\nsigma_v = 0.0\nsigma_w = 0.0"
    ))
    .unwrap();
    let mut s = Simulation::new(&cfg, 1).unwrap();
    let mut dead_reckoned = s.initial_pose();
    let (mut blocked_steps, mut free_err) = (0, 0.0f64);
    let mut prev = s.truth();
    while !s.step(Some(Control::new(1.0, 0.0))).is_terminal() {
        let f = s.frame();
        dead_reckoned = MotionModel::Unicycle.predict(&dead_reckoned, &f.control, f.dt);
        let p = s.truth();
        let moved = (p.position() - prev.position()).norm();
        if s.collisions_this_step() > 0 && moved < 1e-4 {
            blocked_steps += 1;
            assert!((f.control.v - 1.0).abs() < 1e-9, "{:?}", f.control);
        } else if p.x < 1.5 {
            free_err = free_err.max((dead_reckoned.position() - p.position()).norm());
        }
        prev = p;
    }
    assert!(blocked_steps > 20, "{blocked_steps}");
    assert!(free_err < 0.06, "{free_err}");
    assert!(
        dead_reckoned.x > 4.0,
        "odometry believes it drove on: {dead_reckoned:?}"
    );
}

/// Too fast a turn for the grip: with μ = 0.1 (μg ≈ 1 m/s²) the command (0.8 m/s, 2 rad/s), which
/// needs v·ω = 1.6 m/s² of lateral acceleration, saturates the wheels' friction circles: they slip,
/// the body leaves the commanded circle and covers far less ground than the encoders report. With
/// the default grip (μ = 0.8) it follows the commanded circle and the encoders agree with it.
#[test]
fn diff_drive_slips_in_a_turn_beyond_its_grip() {
    // (mean turn radius, true path length, encoder path length) over the last 10 s.
    let turn = |friction: f64| {
        let robot = format!("kind = \"diff_drive\"\nfriction = {friction}");
        let mut s = sim("physics", &robot, 20.0, "");
        let (mut pts, mut headings, mut odo) = (vec![], vec![], 0.0);
        let mut k = 0;
        while !s.step(Some(Control::new(0.8, 2.0))).is_terminal() {
            k += 1;
            if k > 200 {
                pts.push(s.truth().position());
                headings.push(s.truth().theta);
                odo += s.frame().control.v * s.frame().dt;
            }
        }
        let len: f64 = pts.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let turned: f64 = headings
            .windows(2)
            .map(|w| swarmslam_core::wrap_angle(w[1] - w[0]))
            .sum();
        (len / turned, len, odo)
    };
    let (r, len, odo) = turn(0.8);
    assert!((r / 0.4 - 1.0).abs() < 0.05, "radius {r}");
    assert!((odo / len - 1.0).abs() < 0.05, "{odo} vs {len}");
    let (r, len, odo) = turn(0.1);
    assert!((r / 0.4 - 1.0).abs() > 0.3, "radius {r}");
    assert!(odo > 1.3 * len, "encoders {odo} m, body {len} m");
}
