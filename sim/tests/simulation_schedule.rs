//! The simulation loop's timing: integer sensor schedules (D2), physics substeps, terminal
//! statuses, and configuration errors.

use swarmslam_core::Control;
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{SimError, Simulation, StepStatus};

fn config(truth: &str, timing: &str, sensors: &str) -> SimConfig {
    toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        {timing}
        [robot]
        kind = "diff_drive"
        [world]
        kind = "landmark_field"
        landmarks = [[3.0, 1.0], [5.0, -2.0]]
        bounds = [[-20.0, -20.0], [20.0, 20.0]]
        [route]
        kind = "external"
        {sensors}
        "#
    ))
    .unwrap()
}

#[test]
fn sensors_fire_on_integer_step_counters() {
    let cfg = config(
        "physics",
        "dt_controls = 0.025\nphysics_hz = 200.0\nmax_time = 5.0",
        "[sensors.landmarks]\ndt = 0.2\n[sensors.lidar]\ndt = 0.05\n[sensors.methane]\ndt = 0.1",
    );
    let mut s = Simulation::new(&cfg, 3).unwrap();
    let (mut lm, mut li, mut me) = (vec![], vec![], vec![]);
    while !s.step(Some(Control::new(0.2, 0.1))).is_terminal() {
        let f = s.frame();
        assert_eq!(f.step + 1, s.step_index());
        assert!((f.t - s.step_index() as f64 * 0.025).abs() < 1e-12 && f.dt == 0.025);
        if f.landmarks.is_some() {
            lm.push(f.step);
        }
        if let Some(scan) = &f.lidar {
            assert_eq!(scan.ranges.len(), 360);
            li.push(f.step);
        }
        if f.methane.is_some() {
            me.push(f.step);
        }
    }
    // Bailey's schedule: every 8th control step, the first at t = 0.2 s.
    assert_eq!(lm[..3], [7, 15, 23]);
    assert!(lm.windows(2).all(|w| w[1] - w[0] == 8));
    assert!(li.windows(2).all(|w| w[1] - w[0] == 2) && li[0] == 1);
    assert!(me.windows(2).all(|w| w[1] - w[0] == 4) && me[0] == 3);
    // 0.025 s at 200 Hz: 5 physics steps per control step.
    assert_eq!(s.world().steps, 5 * s.step_index());
}

#[test]
fn the_episode_ends_at_max_time_and_stepping_after_the_end_does_nothing() {
    let cfg = config("physics", "max_time = 1.0", "");
    let mut s = Simulation::new(&cfg, 3).unwrap();
    for k in 0..9 {
        assert_eq!(s.step(None), StepStatus::Running, "step {k}");
    }
    assert_eq!(s.step(None), StepStatus::TimeLimit);
    assert!(s.is_done());
    let (t, p, n) = (s.time(), s.truth(), s.world().steps);
    for _ in 0..3 {
        assert_eq!(s.step(Some(Control::new(1.0, 0.0))), StepStatus::TimeLimit);
    }
    assert_eq!((s.time(), s.truth(), s.world().steps), (t, p, n));
}

#[test]
fn a_script_route_completes_and_stays_complete() {
    let mut cfg = config("kinematic", "max_time = 100.0", "");
    cfg.route = toml::from_str(
        "kind = \"script\"\nsegments = [{ duration = 0.5, v = 0.2 }, { duration = 0.3, v = 0.0, w = 0.5 }]",
    )
    .unwrap();
    let mut s = Simulation::new(&cfg, 3).unwrap();
    let statuses: Vec<StepStatus> = (0..10).map(|_| s.step(None)).collect();
    assert_eq!(statuses[..7], [StepStatus::Running; 7]);
    assert_eq!(statuses[7..], [StepStatus::RouteComplete; 3]);
    // 0.5 s at 0.2 m/s, then a 0.15 rad turn on the spot.
    let p = s.truth();
    assert!(
        (p.x - 0.1).abs() < 1e-12 && (p.theta - 0.15).abs() < 1e-12,
        "{p:?}"
    );
}

#[test]
fn substeps_must_be_whole_in_physics_mode_only() {
    let bad = config("physics", "dt_controls = 0.1\nphysics_hz = 95.0", "");
    let e = Simulation::new(&bad, 1).err().unwrap();
    assert!(
        matches!(&e, SimError::Invalid { field, .. } if field == "timing.physics_hz"),
        "{e}"
    );
    let ok = config("kinematic", "dt_controls = 0.1\nphysics_hz = 95.0", "");
    assert!(Simulation::new(&ok, 1).is_ok());
}

#[test]
fn invalid_values_are_errors_naming_their_key() {
    let cases = [
        (
            "timing.dt_controls",
            config("physics", "dt_controls = -0.1", ""),
        ),
        (
            "sensors.landmarks.dt",
            config("physics", "", "[sensors.landmarks]\ndt = 0.15"),
        ),
        (
            "sensors.odometry.sigma_v",
            config("physics", "", "[sensors.odometry]\nsigma_v = -1.0"),
        ),
    ];
    for (key, cfg) in cases {
        let e = Simulation::new(&cfg, 1).err().unwrap();
        assert!(e.to_string().starts_with(key), "{key}: {e}");
    }
    let mut sphere = config("physics", "", "");
    sphere.robot = toml::from_str("kind = \"sphere\"\ndiameter = 0.3").unwrap();
    let e = Simulation::new(&sphere, 1).err().unwrap();
    assert!(e.to_string().starts_with("robot.diameter"), "{e}");
    let mut circle = config("physics", "", "");
    circle.robot = toml::from_str("kind = \"bicycle\"").unwrap();
    circle.route = toml::from_str("kind = \"circle\"\ncenter = [0.0, 0.0]\nradius = 3.0").unwrap();
    let e = Simulation::new(&circle, 1).err().unwrap();
    assert!(e.to_string().starts_with("route.radius"), "{e}");
}

#[test]
fn external_commands_are_limited_and_non_finite_parts_read_as_zero() {
    let cfg = config("kinematic", "", "");
    let mut s = Simulation::new(&cfg, 1).unwrap();
    let (vmax, wmax) = s.command_limits();
    assert_eq!((vmax, wmax), (1.2, 2.0 * 1.2 / 0.33));
    s.step(Some(Control::new(f64::NAN, f64::INFINITY)));
    assert_eq!(s.robot().last_command(), Control::new(0.0, 0.0));
    s.step(Some(Control::new(10.0, 0.0)));
    assert_eq!(s.robot().last_command(), Control::new(1.2, 0.0));
    // A turn that would need a wheel above 1.2 m/s is scaled down, keeping its radius.
    s.step(Some(Control::new(1.2, 2.0)));
    let u = s.robot().last_command();
    assert!((u.w / u.v - 2.0 / 1.2).abs() < 1e-12 && (u.v + 0.5 * u.w * 0.33 - 1.2).abs() < 1e-12);
}
