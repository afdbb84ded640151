//! Value checks of a [`SimConfig`] that need only the configuration itself: positive times and
//! rates, σ ≥ 0, probabilities in [0, 1], finite numbers, sensor periods that are whole multiples of
//! the control step, and size limits that keep a run from allocating absurdly.
//!
//! Checks that need the built world (waypoints inside its bounds, the start in free space) are done
//! by the scenario loader in `swarmslam_envs` after `worlds::build_layout`.
//! Every error names the scenario key path of the offending value, e.g. `sensors.lidar.sigma0`.

use crate::SimError;
use crate::config::{
    ControllerConfig, DistrictConfig, EventConfig, FieldConfig, LandmarkSensorConfig, LidarConfig,
    MethaneConfig, ObstacleConfig, OdometryConfig, RobotConfig, RouteConfig, SensorOffsetConfig,
    SensorsConfig, SimConfig, StartConfig, TankConfig, TimingConfig, TruthMode, WorldConfig,
};

/// Largest number of control steps one trial may take (`max_time / dt_controls`).
pub const MAX_CONTROL_STEPS: f64 = 2_000_000.0;
/// Largest number of physics steps per control step (`dt_controls · physics_hz`).
pub const MAX_SUBSTEPS: f64 = 10_000.0;
/// Largest number of lidar beams.
pub const MAX_BEAMS: usize = 100_000;
/// Largest number of lidar beam samples one trial may cast (`beams · max_time / dt`).
pub const MAX_BEAM_SAMPLES: f64 = 1e9;
/// Largest length of any list in the configuration (landmarks, objects, waypoints, segments).
pub const MAX_LIST: usize = 100_000;
/// Largest number of route loops.
pub const MAX_LOOPS: u32 = 10_000;
/// Largest expected number of false landmark detections per observation step.
pub const MAX_FALSE_RATE: f64 = 1_000.0;
/// Largest sphere diameter, metres (docs/models.md#sphere-in-oil: D ≤ 0.2 m).
pub const MAX_SPHERE_DIAMETER: f64 = 0.2;
/// Largest magnitude of each sensor mount offset coordinate `sensors.offset.position`, metres
/// (a mount on the robot, not a remote sensor).
pub const MAX_SENSOR_OFFSET: f64 = 10.0;
/// Relative tolerance of the "whole multiple" checks (sensor periods, physics substeps).
pub const MULTIPLE_TOLERANCE: f64 = 1e-9;

type Check = Result<(), SimError>;

/// Checks every value of `cfg`; returns the first problem found, in file order (timing, start,
/// world, robot, route, sensors, events).
///
/// # Errors
/// [`SimError::Invalid`] whose `field` is the scenario key path of the offending value.
pub fn validate(cfg: &SimConfig) -> Check {
    timing(&cfg.timing, cfg.truth)?;
    start(&cfg.start)?;
    world(&cfg.world)?;
    robot(&cfg.robot)?;
    route(&cfg.route)?;
    sensors(&cfg.sensors, &cfg.timing)?;
    events(&cfg.events, &cfg.timing)
}

fn timing(t: &TimingConfig, truth: TruthMode) -> Check {
    positive("timing.physics_hz", t.physics_hz)?;
    positive("timing.dt_controls", t.dt_controls)?;
    positive("timing.max_time", t.max_time)?;
    let steps = t.max_time / t.dt_controls;
    if steps > MAX_CONTROL_STEPS {
        return Err(SimError::invalid(
            "timing.max_time",
            format!(
                "{steps:.0} control steps of {} s exceed the limit of {MAX_CONTROL_STEPS:.0}; \
                 shorten max_time or lengthen dt_controls",
                t.dt_controls
            ),
        ));
    }
    if truth == TruthMode::Physics {
        let n = t.dt_controls * t.physics_hz;
        if !is_whole(n) || n.round() < 1.0 {
            return Err(SimError::invalid(
                "timing.physics_hz",
                format!(
                    "dt_controls · physics_hz must be a whole number of physics steps ≥ 1 in \
                     physics mode, got {} · {} = {n}",
                    t.dt_controls, t.physics_hz
                ),
            ));
        }
        if n > MAX_SUBSTEPS {
            return Err(SimError::invalid(
                "timing.physics_hz",
                format!(
                    "{n:.0} physics steps per control step exceed the limit of {MAX_SUBSTEPS:.0}"
                ),
            ));
        }
    }
    Ok(())
}

fn start(s: &StartConfig) -> Check {
    point("start.position", s.position)?;
    finite("start.heading_deg", s.heading_deg)
}

fn world(w: &WorldConfig) -> Check {
    match w {
        WorldConfig::TransformerTank(t) => tank(t),
        WorldConfig::PipelineDistrict(d) => district(d),
        WorldConfig::LandmarkField(f) => field(f),
        WorldConfig::BuildingLoop(_) => Ok(()),
    }
}

fn tank(t: &TankConfig) -> Check {
    positive("world.length", t.length)?;
    positive("world.width", t.width)?;
    positive("world.winding_radius", t.winding_radius)?;
    if let Some(l) = &t.landmarks {
        points("world.landmarks", l)?;
    }
    let o = &t.oil;
    positive("world.oil.density", o.density)?;
    non_negative("world.oil.viscosity", o.viscosity)?;
    non_negative("world.oil.drag_coefficient", o.drag_coefficient)?;
    non_negative("world.oil.current_sigma", o.current_sigma)?;
    positive("world.oil.current_tau", o.current_tau)
}

fn district(d: &DistrictConfig) -> Check {
    if let Some(l) = &d.landmarks {
        points("world.landmarks", l)?;
        if let Some(keys) = &d.key_landmarks {
            for (i, &k) in keys.iter().enumerate() {
                if k >= l.len() {
                    return Err(SimError::invalid(
                        format!("world.key_landmarks[{i}]"),
                        format!(
                            "index {k} is past the end of world.landmarks ({} entries)",
                            l.len()
                        ),
                    ));
                }
            }
        }
    }
    if let Some(keys) = &d.key_landmarks {
        list_len("world.key_landmarks", keys.len())?;
    }
    let l = &d.leak;
    if let Some(s) = l.source {
        point("world.leak.source", s)?;
    }
    non_negative("world.leak.emission_rate", l.emission_rate)?;
    positive("world.leak.wind_speed", l.wind_speed)?;
    finite("world.leak.wind_direction_deg", l.wind_direction_deg)?;
    positive("world.leak.diffusion_a", l.diffusion_a)?;
    positive("world.leak.diffusion_b", l.diffusion_b)?;
    non_negative("world.leak.background", l.background)
}

fn field(f: &FieldConfig) -> Check {
    points("world.landmarks", &f.landmarks)?;
    list_len("world.objects", f.objects.len())?;
    for (i, o) in f.objects.iter().enumerate() {
        let p = |key: &str| format!("world.objects[{i}].{key}");
        match o {
            ObstacleConfig::Circle { center, radius, .. } => {
                point(&p("center"), *center)?;
                positive(&p("radius"), *radius)?;
            }
            ObstacleConfig::Box {
                center,
                size,
                yaw_deg,
                ..
            } => {
                point(&p("center"), *center)?;
                positive(&format!("world.objects[{i}].size[0]"), size[0])?;
                positive(&format!("world.objects[{i}].size[1]"), size[1])?;
                finite(&p("yaw_deg"), *yaw_deg)?;
            }
            ObstacleConfig::Segment { a, b } => {
                point(&p("a"), *a)?;
                point(&p("b"), *b)?;
                if a == b {
                    return Err(SimError::invalid(
                        p("b"),
                        "a wall segment needs two distinct ends",
                    ));
                }
            }
            ObstacleConfig::Room { min, max } => rectangle(&p("min"), &p("max"), *min, *max)?,
        }
    }
    if let Some([min, max]) = f.bounds {
        rectangle("world.bounds[0]", "world.bounds[1]", min, max)?;
    }
    Ok(())
}

fn robot(r: &RobotConfig) -> Check {
    match r {
        RobotConfig::Bicycle(b) => {
            positive("robot.wheelbase", b.wheelbase)?;
            non_negative("robot.speed", b.speed)?;
            positive("robot.max_steer_deg", b.max_steer_deg)?;
            below("robot.max_steer_deg", b.max_steer_deg, 90.0)?;
            positive("robot.max_steer_rate_deg", b.max_steer_rate_deg)?;
            positive("robot.mass", b.mass)?;
            positive("robot.width", b.width)?;
            positive("robot.friction", b.friction)
        }
        RobotConfig::DiffDrive(d) => {
            let optional = [
                ("robot.track_width", d.track_width),
                ("robot.radius", d.radius),
                ("robot.mass", d.mass),
                ("robot.max_wheel_speed", d.max_wheel_speed),
                ("robot.friction", d.friction),
            ];
            if let Some(v) = d.speed {
                non_negative("robot.speed", v)?;
            }
            for (key, value) in optional {
                if let Some(v) = value {
                    positive(key, v)?;
                }
            }
            Ok(())
        }
        RobotConfig::Sphere(s) => {
            positive("robot.diameter", s.diameter)?;
            if s.diameter > MAX_SPHERE_DIAMETER {
                return Err(SimError::invalid(
                    "robot.diameter",
                    format!("must be ≤ {MAX_SPHERE_DIAMETER} m, got {}", s.diameter),
                ));
            }
            positive("robot.mass", s.mass)?;
            non_negative("robot.speed", s.speed)?;
            positive("robot.tau_v", s.tau_v)?;
            positive("robot.tau_w", s.tau_w)?;
            positive("robot.max_drive_force", s.max_drive_force)
        }
        RobotConfig::Quadruped(q) => {
            non_negative("robot.speed", q.speed)?;
            positive("robot.mass", q.mass)?;
            positive("robot.body[0]", q.body[0])?;
            positive("robot.body[1]", q.body[1])?;
            positive("robot.friction", q.friction)?;
            positive("robot.gait_hz", q.gait_hz)?;
            non_negative("robot.sway", q.sway)?;
            non_negative("robot.yaw_wobble_deg", q.yaw_wobble_deg)?;
            non_negative("robot.stride_noise", q.stride_noise)
        }
    }
}

fn route(r: &RouteConfig) -> Check {
    match r {
        RouteConfig::Waypoints {
            points: p,
            file,
            at_waypoint,
            loops: l,
            controller: c,
        } => {
            points("route.points", p)?;
            if p.is_empty() && file.is_none() {
                return Err(SimError::invalid(
                    "route.points",
                    "a waypoint route needs at least one waypoint in `points` or `file`",
                ));
            }
            positive("route.at_waypoint", *at_waypoint)?;
            loops("route.loops", *l)?;
            controller(c)
        }
        RouteConfig::Circle {
            center,
            radius,
            loops: l,
            ..
        } => {
            point("route.center", *center)?;
            positive("route.radius", *radius)?;
            loops("route.loops", *l)
        }
        RouteConfig::Loop {
            min,
            max,
            loops: l,
            at_waypoint,
            controller: c,
        } => {
            rectangle("route.min", "route.max", *min, *max)?;
            loops("route.loops", *l)?;
            positive("route.at_waypoint", *at_waypoint)?;
            controller(c)
        }
        RouteConfig::Lawnmower {
            min,
            max,
            spacing,
            at_waypoint,
            controller: c,
        } => {
            rectangle("route.min", "route.max", *min, *max)?;
            positive("route.spacing", *spacing)?;
            let rows = (max[1] - min[1]) / spacing;
            if rows > MAX_LIST as f64 {
                return Err(SimError::invalid(
                    "route.spacing",
                    format!("{rows:.0} rows exceed the limit of {MAX_LIST}"),
                ));
            }
            positive("route.at_waypoint", *at_waypoint)?;
            controller(c)
        }
        RouteConfig::Script { segments } => {
            if segments.is_empty() {
                return Err(SimError::invalid(
                    "route.segments",
                    "a script needs at least one segment",
                ));
            }
            list_len("route.segments", segments.len())?;
            for (i, s) in segments.iter().enumerate() {
                positive(&format!("route.segments[{i}].duration"), s.duration)?;
                finite(&format!("route.segments[{i}].v"), s.v)?;
                finite(&format!("route.segments[{i}].w"), s.w)?;
            }
            Ok(())
        }
        RouteConfig::External => Ok(()),
    }
}

fn controller(c: &ControllerConfig) -> Check {
    positive("route.controller.k_w", c.k_w)?;
    positive("route.controller.w_max", c.w_max)
}

fn sensors(s: &SensorsConfig, t: &TimingConfig) -> Check {
    odometry(&s.odometry)?;
    sensor_offset(&s.offset)?;
    if let Some(l) = &s.lidar {
        lidar(l, t)?;
    }
    if let Some(l) = &s.landmarks {
        landmarks(l, t)?;
    }
    if let Some(m) = &s.methane {
        methane(m, t)?;
    }
    Ok(())
}

fn odometry(o: &OdometryConfig) -> Check {
    non_negative("sensors.odometry.sigma_v", o.sigma_v)?;
    non_negative("sensors.odometry.k_v", o.k_v)?;
    non_negative("sensors.odometry.sigma_w", o.sigma_w)?;
    non_negative("sensors.odometry.k_w", o.k_w)?;
    non_negative("sensors.odometry.k_wv", o.k_wv)
}

/// Checks `[sensors.offset]`: finite, each position coordinate within [`MAX_SENSOR_OFFSET`].
pub(crate) fn sensor_offset(o: &SensorOffsetConfig) -> Check {
    for (i, &v) in o.position.iter().enumerate() {
        let key = format!("sensors.offset.position[{i}]");
        finite(&key, v)?;
        if v.abs() > MAX_SENSOR_OFFSET {
            return Err(SimError::invalid(
                key,
                format!("must be within ±{MAX_SENSOR_OFFSET} m, got {v}"),
            ));
        }
    }
    finite("sensors.offset.heading_deg", o.heading_deg)
}

fn lidar(l: &LidarConfig, t: &TimingConfig) -> Check {
    if let Some(b) = l.beams {
        if b == 0 || b > MAX_BEAMS {
            return Err(SimError::invalid(
                "sensors.lidar.beams",
                format!("must be between 1 and {MAX_BEAMS}, got {b}"),
            ));
        }
        if let Some(dt) = l.dt.filter(|dt| *dt > 0.0) {
            let samples = b as f64 * t.max_time / dt;
            if samples > MAX_BEAM_SAMPLES {
                return Err(SimError::invalid(
                    "sensors.lidar.beams",
                    format!(
                        "{b} beams every {dt} s for {} s are {samples:.3e} beam samples, over the \
                         limit of {MAX_BEAM_SAMPLES:.0e}",
                        t.max_time
                    ),
                ));
            }
        }
    }
    if let Some(f) = l.fov_deg {
        fov("sensors.lidar.fov_deg", f)?;
    }
    if let Some(r) = l.range_min {
        positive("sensors.lidar.range_min", r)?;
    }
    if let Some(r) = l.range_max {
        positive("sensors.lidar.range_max", r)?;
        if let Some(min) = l.range_min.filter(|min| r <= *min) {
            return Err(SimError::invalid(
                "sensors.lidar.range_max",
                format!("must be > range_min = {min}, got {r}"),
            ));
        }
    }
    for (key, v) in [
        ("sensors.lidar.sigma0", l.sigma0),
        ("sensors.lidar.sigma1", l.sigma1),
    ] {
        if let Some(v) = v {
            non_negative(key, v)?;
        }
    }
    for (key, v) in [
        ("sensors.lidar.p_drop", l.p_drop),
        ("sensors.lidar.p_rand", l.p_rand),
    ] {
        if let Some(v) = v {
            probability(key, v)?;
        }
    }
    if let Some(dt) = l.dt {
        period("sensors.lidar.dt", dt, t)?;
    }
    Ok(())
}

fn landmarks(l: &LandmarkSensorConfig, t: &TimingConfig) -> Check {
    positive("sensors.landmarks.max_range", l.max_range)?;
    fov("sensors.landmarks.fov_deg", l.fov_deg)?;
    non_negative("sensors.landmarks.sigma_r", l.sigma_r)?;
    non_negative("sensors.landmarks.sigma_b_deg", l.sigma_b_deg)?;
    period("sensors.landmarks.dt", l.dt, t)?;
    non_negative("sensors.landmarks.false_rate", l.false_rate)?;
    if l.false_rate > MAX_FALSE_RATE {
        return Err(SimError::invalid(
            "sensors.landmarks.false_rate",
            format!("must be ≤ {MAX_FALSE_RATE}, got {}", l.false_rate),
        ));
    }
    Ok(())
}

fn methane(m: &MethaneConfig, t: &TimingConfig) -> Check {
    non_negative("sensors.methane.sigma", m.sigma)?;
    non_negative("sensors.methane.floor", m.floor)?;
    period("sensors.methane.dt", m.dt, t)
}

fn events(e: &[EventConfig], t: &TimingConfig) -> Check {
    list_len("events", e.len())?;
    for (i, ev) in e.iter().enumerate() {
        match ev {
            EventConfig::Kidnap {
                t: at,
                to,
                heading_deg,
            } => {
                non_negative(&format!("events[{i}].t"), *at)?;
                if *at > t.max_time {
                    return Err(SimError::invalid(
                        format!("events[{i}].t"),
                        format!(
                            "{at} s is after timing.max_time = {} s: it would never happen",
                            t.max_time
                        ),
                    ));
                }
                point(&format!("events[{i}].to"), *to)?;
                finite(&format!("events[{i}].heading_deg"), *heading_deg)?;
            }
        }
    }
    Ok(())
}

/// A sensor period: positive and a whole multiple (≥ 1) of `timing.dt_controls`.
fn period(key: &str, dt: f64, t: &TimingConfig) -> Check {
    positive(key, dt)?;
    let n = dt / t.dt_controls;
    if !is_whole(n) || n.round() < 1.0 {
        return Err(SimError::invalid(
            key,
            format!(
                "must be a whole multiple of timing.dt_controls = {} s, got {dt} s ({n} steps)",
                t.dt_controls
            ),
        ));
    }
    Ok(())
}

/// Whether `n` is within [`MULTIPLE_TOLERANCE`] (relative) of a whole number.
fn is_whole(n: f64) -> bool {
    n.is_finite() && (n - n.round()).abs() <= MULTIPLE_TOLERANCE * n.abs().max(1.0)
}

fn finite(key: &str, x: f64) -> Check {
    if x.is_finite() {
        Ok(())
    } else {
        Err(SimError::invalid(
            key,
            format!("must be a finite number, got {x}"),
        ))
    }
}

fn positive(key: &str, x: f64) -> Check {
    finite(key, x)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(SimError::invalid(key, format!("must be > 0, got {x}")))
    }
}

fn non_negative(key: &str, x: f64) -> Check {
    finite(key, x)?;
    if x >= 0.0 {
        Ok(())
    } else {
        Err(SimError::invalid(key, format!("must be ≥ 0, got {x}")))
    }
}

fn below(key: &str, x: f64, max: f64) -> Check {
    if x < max {
        Ok(())
    } else {
        Err(SimError::invalid(key, format!("must be < {max}, got {x}")))
    }
}

fn probability(key: &str, x: f64) -> Check {
    finite(key, x)?;
    if (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(SimError::invalid(
            key,
            format!("must be a probability in [0, 1], got {x}"),
        ))
    }
}

fn fov(key: &str, deg: f64) -> Check {
    positive(key, deg)?;
    if deg <= 360.0 {
        Ok(())
    } else {
        Err(SimError::invalid(
            key,
            format!("must be in (0, 360] degrees, got {deg}"),
        ))
    }
}

fn point(key: &str, p: [f64; 2]) -> Check {
    for (i, x) in p.iter().enumerate() {
        finite(&format!("{key}[{i}]"), *x)?;
    }
    Ok(())
}

fn points(key: &str, p: &[[f64; 2]]) -> Check {
    list_len(key, p.len())?;
    for (i, q) in p.iter().enumerate() {
        point(&format!("{key}[{i}]"), *q)?;
    }
    Ok(())
}

fn list_len(key: &str, n: usize) -> Check {
    if n <= MAX_LIST {
        Ok(())
    } else {
        Err(SimError::invalid(
            key,
            format!("{n} entries exceed the limit of {MAX_LIST}"),
        ))
    }
}

fn loops(key: &str, n: u32) -> Check {
    if (1..=MAX_LOOPS).contains(&n) {
        Ok(())
    } else {
        Err(SimError::invalid(
            key,
            format!("must be between 1 and {MAX_LOOPS}, got {n}"),
        ))
    }
}

fn rectangle(min_key: &str, max_key: &str, min: [f64; 2], max: [f64; 2]) -> Check {
    point(min_key, min)?;
    point(max_key, max)?;
    if min[0] < max[0] && min[1] < max[1] {
        Ok(())
    } else {
        Err(SimError::invalid(
            max_key,
            format!("must be above and right of {min_key} = {min:?}, got {max:?}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{BicycleConfig, SphereConfig};

    fn field_of(cfg: &SimConfig) -> String {
        match validate(cfg) {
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
        assert_eq!(validate(&base()), Ok(()));
        assert_eq!(validate(&SimConfig::default()), Ok(()));
    }

    #[test]
    fn each_bad_value_names_its_field() {
        let mut c = base();
        c.sensors.lidar.as_mut().unwrap().sigma0 = Some(-0.1);
        assert_eq!(field_of(&c), "sensors.lidar.sigma0");
        assert!(
            validate(&c)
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

    #[test]
    fn periods_must_be_whole_multiples_of_the_control_step() {
        let mut c = base();
        c.timing.dt_controls = 0.025;
        c.timing.physics_hz = 400.0;
        // 0.2 / 0.025 = 8 (inexact in binary, accepted within the tolerance).
        c.sensors.landmarks.as_mut().unwrap().dt = 0.2;
        c.sensors.methane.as_mut().unwrap().dt = 0.5;
        assert_eq!(validate(&c), Ok(()));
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
        assert_eq!(validate(&c), Ok(()));
    }

    #[test]
    fn absurd_run_lengths_are_rejected() {
        let mut c = base();
        c.timing.max_time = 1e9;
        assert_eq!(field_of(&c), "timing.max_time");
    }
}
