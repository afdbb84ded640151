//! `sensors.offset`: the sensors measure from the robot pose composed with the mount offset
//! (docs/models.md#frames-poses-and-angles, docs/models.md#landmark-detector), while the truth stays the robot pose.

use std::f64::consts::PI;
use swarmslam_core::{Control, Pose2, wrap_angle};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{SimError, Simulation};

/// A differential drive standing still (zero commands) at (1, 2) heading 90° inside the room
/// [−4, 6] × [−3, 9], one landmark at (0.8, 6.5), noiseless lidar and landmark detector, the
/// mount given by `offset` (a `[sensors.offset]` body).
fn standing(truth: &str, offset: &str) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [start]
        position = [1.0, 2.0]
        heading_deg = 90.0
        [robot]
        kind = "diff_drive"
        [world]
        kind = "landmark_field"
        landmarks = [[0.8, 6.5]]
        objects = [{{ shape = "room", min = [-4.0, -3.0], max = [6.0, 9.0] }}]
        [route]
        kind = "external"
        [sensors.landmarks]
        sigma_r = 0.0
        sigma_b_deg = 0.0
        dt = 0.1
        occlusion = false
        [sensors.lidar]
        range_max = 30.0
        sigma0 = 0.0
        sigma1 = 0.0
        p_drop = 0.0
        p_rand = 0.0
        [sensors.offset]
        {offset}
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 3).unwrap()
}

/// Distance along one axis from coordinate `p` moving at rate `d` to the wall at `lo` or `hi`.
fn to_wall(p: f64, d: f64, lo: f64, hi: f64) -> f64 {
    if d > 0.0 {
        (hi - p) / d
    } else if d < 0.0 {
        (lo - p) / d
    } else {
        f64::INFINITY
    }
}

/// Exact range from `p` along world direction `a` to the walls of the room [−4, 6] × [−3, 9].
fn room_range(p: &Pose2, a: f64) -> f64 {
    let (s, c) = a.sin_cos();
    to_wall(p.x, c, -4.0, 6.0).min(to_wall(p.y, s, -3.0, 9.0))
}

/// Mount (0.5 m forward, 0.2 m left, 30° left) on a robot at (1, 2) heading 90°: the sensor sits
/// at (0.8, 2.5) heading 120°, so the landmark at (0.8, 6.5) is 4 m away at bearing −30°; every
/// lidar beam reads the room's walls from (0.8, 2.5) along 120° + φ_j. The truth stays the robot
/// pose. Both with kinematic truth and with the physical robot at rest.
#[test]
fn sensors_measure_from_the_offset_sensor_pose() {
    let offset = "position = [0.5, 0.2]\nheading_deg = 30.0";
    for truth in ["kinematic", "physics"] {
        let mut s = standing(truth, offset);
        let o = s.sensor_offset();
        assert!((o.x - 0.5).abs() < 1e-15 && (o.y - 0.2).abs() < 1e-15);
        assert!((o.theta - PI / 6.0).abs() < 1e-15);
        s.step(Some(Control::new(0.0, 0.0)));
        let truth_pose = s.truth();
        assert!(
            (truth_pose.x - 1.0).abs() < 1e-4 && (truth_pose.y - 2.0).abs() < 1e-4,
            "{truth}: robot moved to {truth_pose:?}"
        );
        assert!(wrap_angle(truth_pose.theta - PI / 2.0).abs() < 1e-4);
        let sensor = s.sensor_pose();
        let expected_sensor = Pose2::new(0.8, 2.5, 2.0 * PI / 3.0);
        assert!(
            (sensor.x - expected_sensor.x).abs() < 1e-4
                && (sensor.y - expected_sensor.y).abs() < 1e-4
                && wrap_angle(sensor.theta - expected_sensor.theta).abs() < 1e-4,
            "{truth}: {sensor:?}"
        );

        let obs = s.frame().landmarks.as_ref().expect("landmarks every step");
        assert_eq!(obs.z.len(), 1, "{truth}");
        let z = obs.z[0];
        assert!((z.range - 4.0).abs() < 1e-4, "{truth}: range {}", z.range);
        assert!(
            (z.bearing + PI / 6.0).abs() < 1e-4,
            "{truth}: bearing {}",
            z.bearing
        );

        let scan = s.frame().lidar.as_ref().expect("a scan at step 0");
        let layout = s.lidar_layout().unwrap();
        for (j, &r) in scan.ranges.iter().enumerate() {
            let want = room_range(&sensor, sensor.theta + layout.angle(j));
            assert!((r - want).abs() < 1e-4, "{truth}: beam {j}: {r} vs {want}");
        }
    }
}

/// The default mount is the robot's reference point: the landmark reads from the robot pose.
#[test]
fn zero_offset_measures_from_the_robot_pose() {
    let mut s = standing("kinematic", "");
    assert_eq!(s.sensor_offset(), Pose2::default());
    s.step(Some(Control::new(0.0, 0.0)));
    assert_eq!(s.sensor_pose(), s.truth());
    let z = s.frame().landmarks.as_ref().unwrap().z[0];
    // From (1, 2) heading 90° to (0.8, 6.5).
    let (dx, dy) = (-0.2_f64, 4.5_f64);
    assert!((z.range - dx.hypot(dy)).abs() < 1e-12);
    assert!((z.bearing - wrap_angle(dy.atan2(dx) - PI / 2.0)).abs() < 1e-12);
}

/// Non-finite or absurd mounts are rejected with the key named, never a panic.
#[test]
fn bad_offsets_name_their_field() {
    for (body, field) in [
        ("position = [11.0, 0.0]", "sensors.offset.position[0]"),
        ("position = [0.0, -1e300]", "sensors.offset.position[1]"),
        ("position = [0.0, nan]", "sensors.offset.position[1]"),
        ("heading_deg = inf", "sensors.offset.heading_deg"),
    ] {
        let cfg: SimConfig = toml::from_str(&format!(
            "[route]\nkind = \"external\"\n[sensors.offset]\n{body}"
        ))
        .unwrap();
        for result in [cfg.validate(), Simulation::new(&cfg, 1).map(|_| ())] {
            match result {
                Err(SimError::Invalid { field: f, .. }) => assert_eq!(f, field, "{body}"),
                other => panic!("{body}: {other:?}"),
            }
        }
    }
    let bad: Result<SimConfig, _> = toml::from_str("[sensors.offset]\nheading = 1.0");
    assert!(bad.unwrap_err().to_string().contains("unknown"));
}
