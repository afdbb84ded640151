//! The physical side of a scenario: serde types for timing, world, robot, route, sensors and events.
//!
//! Every struct is strict (`deny_unknown_fields`) and every field has a documented default, so a
//! scenario file only names what differs. The scenario file format is documented key by key in
//! `scenarios/README.md`; keep the two in step.
//!
//! Each type checks its own values (positive times, σ ≥ 0, …) with a `validate(&self, path)`
//! method beside it, naming the scenario key path of the offending value;
//! [`SimConfig::validate`] runs them all. The constructors (`Simulation::new` and the builders it
//! calls) trust validated input.

mod check;
mod events;
mod limits;
mod plume;
mod robot;
mod route;
mod sensors;
mod timing;
mod world;

pub use events::EventConfig;
pub use limits::{
    MAX_BEAM_SAMPLES, MAX_BEAMS, MAX_CONTROL_STEPS, MAX_FALSE_RATE, MAX_LIST, MAX_LOOPS,
    MAX_SENSOR_OFFSET, MAX_SPHERE_DIAMETER, MAX_SUBSTEPS, MULTIPLE_TOLERANCE,
};
pub use plume::{MAX_DIRECTION_SIGMA_DEG, MeanderConfig, PlumeModel};
pub use robot::{
    BicycleConfig, DIFF_DRIVE_DEFAULT_SPEED, DiffDriveConfig, DiffDriveParams, DiffDrivePreset,
    QuadrupedConfig, RobotConfig, SphereConfig, StartConfig, TruthMode,
};
pub use route::{ControllerConfig, RouteConfig, ScriptSegment};
pub use sensors::{
    LandmarkSensorConfig, LidarConfig, LidarParams, LidarPreset, MethaneConfig, OdometryConfig,
    SensorOffsetConfig, SensorsConfig,
};
pub use timing::TimingConfig;
pub use world::{
    BuildingLoopConfig, DistrictConfig, DistrictLayout, FieldConfig, LeakConfig, ObstacleConfig,
    OilConfig, TankConfig, WeatherCondition, WorldConfig,
};

use crate::SimError;
use check::Table;
use serde::{Deserialize, Serialize};

/// Everything the simulator needs to build and run one trial.
///
/// The scenario (in `swarmslam_envs`) holds these sections next to its estimators; relative file
/// paths inside them have already been resolved against the scenario file's folder.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    /// Physics rate, control step and time limit.
    pub timing: TimingConfig,
    /// Truth source: `"physics"` (default) or `"kinematic"` (docs/models.md#truth-modes).
    pub truth: TruthMode,
    /// The robot's start pose.
    pub start: StartConfig,
    /// The world to build.
    pub world: WorldConfig,
    /// The robot and its start pose.
    pub robot: RobotConfig,
    /// The route the robot's controller follows.
    pub route: RouteConfig,
    /// Sensors and their noise.
    pub sensors: SensorsConfig,
    /// Scripted events such as a kidnap.
    pub events: Vec<EventConfig>,
}

impl SimConfig {
    /// Checks every value; returns the first problem found, in file order (timing, start, world,
    /// robot, route, sensors, events). Checks that need the built world (waypoints inside its
    /// bounds, the start in free space) are the scenario loader's, in `swarmslam_envs`.
    ///
    /// # Errors
    /// [`SimError::Invalid`] whose `field` is the scenario key path of the offending value, e.g.
    /// `sensors.lidar.sigma0`.
    pub fn validate(&self) -> Result<(), SimError> {
        self.timing.validate("timing", self.truth)?;
        self.start.validate("start")?;
        self.world.validate("world")?;
        self.robot.validate("robot")?;
        if let (RobotConfig::Sphere(sphere), WorldConfig::TransformerTank(tank)) =
            (&self.robot, &self.world)
        {
            sphere.validate_in_oil("robot", tank.oil.density, "world.oil")?;
        }
        self.route.validate("route")?;
        self.sensors.validate("sensors", &self.timing)?;
        Table("").list_len("events", self.events.len())?;
        for (i, e) in self.events.iter().enumerate() {
            e.validate(&format!("events[{i}]"), &self.timing)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod validate_tests;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tagged_sections_parse_and_reject_unknown_keys() {
        let ok: SimConfig = toml::from_str(
            r#"
            truth = "kinematic"
            [robot]
            kind = "bicycle"
            wheelbase = 4.0
            [world]
            kind = "landmark_field"
            landmarks = [[1.0, 2.0]]
            [route]
            kind = "waypoints"
            points = [[0.0, 0.0], [10.0, 0.0]]
            "#,
        )
        .unwrap();
        assert!(matches!(
            ok.robot,
            RobotConfig::Bicycle(BicycleConfig { wheelbase: 4.0, .. })
        ));
        assert_eq!(ok.truth, TruthMode::Kinematic);
        for bad in [
            "[robot]\nkind = \"bicycle\"\nwheelbse = 4.0",
            "[world]\nkind = \"transformer_tank\"\noil = { densty = 1.0 }",
            "[route]\nkind = \"circle\"\ncenter = [0.0, 0.0]\nradius = 1.0\nloopz = 2",
            "[sensors.lidar]\nbeamz = 3",
            "colour = 1",
        ] {
            let e = toml::from_str::<SimConfig>(bad).unwrap_err();
            assert!(e.to_string().contains("unknown"), "{bad}: {e}");
        }
    }
}
