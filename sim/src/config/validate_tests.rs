//! Tests of [`super::SimConfig::validate`]: each bad value names its key path.

use super::*;
use crate::SimError;

fn field_of(cfg: &SimConfig) -> String {
    match cfg.validate() {
        Err(SimError::Invalid { field, .. }) => field,
        other => panic!("expected an invalid field, got {other:?}"),
    }
}

fn base() -> SimConfig {
    SimConfig {
        route: RouteConfig::Waypoints {
            points: vec![[1.0, 1.0]],
            file: None,
            at_waypoint: 0.3,
            loops: 1,
            controller: ControllerConfig::default(),
        },
        sensors: SensorsConfig {
            lidar: Some(LidarConfig::default()),
            landmarks: Some(LandmarkSensorConfig::default()),
            methane: Some(MethaneConfig::default()),
            ..Default::default()
        },
        ..Default::default()
    }
}

#[test]
fn defaults_are_valid() {
    assert_eq!(base().validate(), Ok(()));
    assert_eq!(SimConfig::default().validate(), Ok(()));
}

#[test]
fn each_bad_value_names_its_field() {
    let mut c = base();
    c.sensors.lidar.as_mut().unwrap().sigma0 = Some(-0.1);
    assert_eq!(field_of(&c), "sensors.lidar.sigma0");
    assert!(
        c.validate()
            .unwrap_err()
            .to_string()
            .contains("must be ≥ 0, got -0.1")
    );

    let mut c = base();
    c.sensors.lidar.as_mut().unwrap().p_drop = Some(1.5);
    assert_eq!(field_of(&c), "sensors.lidar.p_drop");

    let mut c = base();
    c.sensors.landmarks.as_mut().unwrap().sigma_r = f64::NAN;
    assert_eq!(field_of(&c), "sensors.landmarks.sigma_r");

    let mut c = base();
    c.sensors.lidar.as_mut().unwrap().beams = Some(1_000_000_000);
    assert_eq!(field_of(&c), "sensors.lidar.beams");

    let mut c = base();
    c.timing.max_time = f64::INFINITY;
    assert_eq!(field_of(&c), "timing.max_time");

    let mut c = base();
    c.route = RouteConfig::Waypoints {
        points: vec![[1.0, f64::NAN]],
        file: None,
        at_waypoint: 0.3,
        loops: 1,
        controller: ControllerConfig::default(),
    };
    assert_eq!(field_of(&c), "route.points[0][1]");

    let mut c = base();
    c.robot = RobotConfig::Sphere(SphereConfig {
        diameter: 0.25,
        ..Default::default()
    });
    assert_eq!(field_of(&c), "robot.diameter");

    let mut c = base();
    c.robot = RobotConfig::Bicycle(BicycleConfig {
        wheelbase: 0.0,
        ..Default::default()
    });
    assert_eq!(field_of(&c), "robot.wheelbase");

    let mut c = base();
    c.events = vec![EventConfig::Kidnap {
        t: 1e6,
        to: [0.0, 0.0],
        heading_deg: 0.0,
    }];
    assert_eq!(field_of(&c), "events[0].t");
}

/// Found by the fuzz campaign (envs/tests/fuzz_inputs.rs, seed 5007): a tank side of a huge size passed
/// validation, and laying its wall features 1 m apart overflowed a Vec's capacity.
#[test]
fn regression_a_tank_side_beyond_the_limit_is_refused_not_allocated() {
    for (length, width, field) in [(1e300, 2.5, "world.length"), (4.0, 1e19, "world.width")] {
        let mut c = base();
        c.world = WorldConfig::TransformerTank(TankConfig {
            length,
            width,
            ..TankConfig::default()
        });
        assert_eq!(field_of(&c), field);
    }
}

#[test]
fn periods_must_be_whole_multiples_of_the_control_step() {
    let mut c = base();
    c.timing.dt_controls = 0.025;
    c.timing.physics_hz = 400.0;
    // 0.2 / 0.025 = 8 (inexact in binary, accepted within the tolerance).
    c.sensors.landmarks.as_mut().unwrap().dt = 0.2;
    c.sensors.methane.as_mut().unwrap().dt = 0.5;
    assert_eq!(c.validate(), Ok(()));
    c.sensors.landmarks.as_mut().unwrap().dt = 0.21;
    assert_eq!(field_of(&c), "sensors.landmarks.dt");
    c.sensors.landmarks.as_mut().unwrap().dt = 0.01;
    assert_eq!(field_of(&c), "sensors.landmarks.dt");
}

#[test]
fn physics_substeps_must_be_whole_only_with_physics_truth() {
    let mut c = base();
    c.timing.dt_controls = 0.025;
    c.timing.physics_hz = 100.0; // 2.5 substeps
    assert_eq!(field_of(&c), "timing.physics_hz");
    c.truth = TruthMode::Kinematic;
    assert_eq!(c.validate(), Ok(()));
}

#[test]
fn absurd_run_lengths_are_rejected() {
    let mut c = base();
    c.timing.max_time = 1e9;
    assert_eq!(field_of(&c), "timing.max_time");
}

#[test]
fn invalid_lidar_values_name_their_field() {
    let cases: [(LidarConfig, &str); 6] = [
        (
            LidarConfig {
                beams: Some(0),
                ..Default::default()
            },
            "sensors.lidar.beams",
        ),
        (
            LidarConfig {
                range_max: Some(0.05),
                ..Default::default()
            },
            "sensors.lidar.range_max",
        ),
        (
            LidarConfig {
                sigma0: Some(-1.0),
                ..Default::default()
            },
            "sensors.lidar.sigma0",
        ),
        (
            LidarConfig {
                p_drop: Some(1.5),
                ..Default::default()
            },
            "sensors.lidar.p_drop",
        ),
        (
            LidarConfig {
                dt: Some(0.15),
                ..Default::default()
            },
            "sensors.lidar.dt",
        ),
        (
            LidarConfig {
                fov_deg: Some(400.0),
                ..Default::default()
            },
            "sensors.lidar.fov_deg",
        ),
    ];
    let timing = TimingConfig::default();
    for (cfg, field) in cases {
        match cfg.validate("sensors.lidar", &timing) {
            Err(SimError::Invalid { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
    let slow = LidarConfig {
        dt: Some(0.3),
        ..Default::default()
    };
    assert_eq!(slow.validate("sensors.lidar", &timing), Ok(()));
    // The preset's values count: its scan period 0.1 s is no multiple of 0.3 s.
    let coarse = TimingConfig {
        dt_controls: 0.3,
        physics_hz: 10.0,
        ..TimingConfig::default()
    };
    let e = LidarConfig::default().validate("sensors.lidar", &coarse);
    assert!(matches!(e, Err(SimError::Invalid { field, .. }) if field == "sensors.lidar.dt"));
}

#[test]
fn a_bicycle_steers_less_than_90_degrees() {
    let mut c = base();
    c.robot = RobotConfig::Bicycle(BicycleConfig {
        max_steer_deg: 90.0,
        ..Default::default()
    });
    assert_eq!(field_of(&c), "robot.max_steer_deg");
    assert!(
        c.validate()
            .unwrap_err()
            .to_string()
            .ends_with("must be < 90, got 90")
    );
}

#[test]
fn data_files_must_be_read_by_the_loader() {
    let mut c = base();
    c.world = WorldConfig::LandmarkField(FieldConfig {
        landmarks_file: Some("lm.toml".into()),
        ..Default::default()
    });
    assert_eq!(field_of(&c), "world.landmarks_file");
    let mut c = base();
    if let RouteConfig::Waypoints { file, .. } = &mut c.route {
        *file = Some("wp.toml".into());
    }
    assert_eq!(field_of(&c), "route.file");
}

#[test]
fn a_diff_drive_cannot_be_faster_than_its_wheels() {
    let mut c = base();
    c.robot = RobotConfig::DiffDrive(DiffDriveConfig {
        preset: DiffDrivePreset::Roomba,
        speed: Some(0.6),
        ..Default::default()
    });
    assert_eq!(field_of(&c), "robot.speed");
}
