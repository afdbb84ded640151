use super::check::Table;
use super::limits::MAX_SPHERE_DIAMETER;
use crate::SimError;
use serde::{Deserialize, Serialize};

/// Where the ground truth comes from (docs/models.md#truth-modes).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TruthMode {
    /// The robot is a Rapier dynamic body moved by its actuators' forces (default).
    #[default]
    Physics,
    /// The truth form of the docs/models.md#motion-models kinematic model replaces the physics (exact Bailey reproductions).
    Kinematic,
}

/// `[start]`: the robot's start pose.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StartConfig {
    /// Start position `[x, y]`, metres (default `[0, 0]`).
    pub position: [f64; 2],
    /// Start heading, degrees counter-clockwise from +x (default 0).
    pub heading_deg: f64,
}

/// `[robot]`: the robot model, `kind = "..."` plus its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RobotConfig {
    /// Bailey's car-like vehicle.
    Bicycle(BicycleConfig),
    /// Two driven wheels with lateral grip limits.
    DiffDrive(DiffDriveConfig),
    /// A pendulum-driven sphere rolling in transformer oil.
    Sphere(SphereConfig),
    /// A trotting quadruped whose base is driven by its feet.
    Quadruped(QuadrupedConfig),
}

/// `robot.kind = "bicycle"` (docs/models.md#bicycle-model, Table I of docs/protocols.md#p0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BicycleConfig {
    /// Wheelbase WB, metres (default 4).
    pub wheelbase: f64,
    /// Nominal speed V, m/s (default 3).
    pub speed: f64,
    /// Maximum steering angle, degrees (default 30).
    pub max_steer_deg: f64,
    /// Maximum steering rate, degrees/s (default 20).
    pub max_steer_rate_deg: f64,
    /// Vehicle mass, kg (default 1500), physics mode only.
    pub mass: f64,
    /// Body width, metres (default 1.8), physics mode only.
    pub width: f64,
    /// Tyre–ground friction coefficient μ limiting traction and lateral force (default 0.9).
    pub friction: f64,
    /// The motor's largest drive force at the wheels, newtons (default 6000), physics mode only.
    pub max_drive_force: f64,
    /// The brakes' largest force at the wheels, newtons (default 12000), physics mode only.
    pub max_brake_force: f64,
}

impl Default for BicycleConfig {
    fn default() -> Self {
        Self {
            wheelbase: 4.0,
            speed: 3.0,
            max_steer_deg: 30.0,
            max_steer_rate_deg: 20.0,
            mass: 1500.0,
            width: 1.8,
            friction: 0.9,
            max_drive_force: 6000.0,
            max_brake_force: 12000.0,
        }
    }
}

/// Named parameter sets for `diff_drive`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DiffDrivePreset {
    /// Pioneer 3-DX: track 0.33 m, radius 0.25 m body, 9 kg, 1.2 m/s (default).
    #[default]
    Pioneer3dx,
    /// Roomba-like: track 0.235 m, radius 0.17 m body, 3.6 kg, 0.5 m/s.
    Roomba,
}

/// `robot.kind = "diff_drive"`. Unset fields come from `preset`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DiffDriveConfig {
    /// Parameter set the other fields default to (default `pioneer3dx`).
    pub preset: DiffDrivePreset,
    /// Nominal speed, m/s (default: the route's speed, else 0.3).
    pub speed: Option<f64>,
    /// Track width b between the wheels, metres.
    pub track_width: Option<f64>,
    /// Body radius, metres.
    pub radius: Option<f64>,
    /// Mass, kg.
    pub mass: Option<f64>,
    /// Maximum wheel speed, m/s.
    pub max_wheel_speed: Option<f64>,
    /// Friction coefficient μ of the wheels: traction and lateral grip are limited to μ·N.
    pub friction: Option<f64>,
}

/// `robot.kind = "sphere"` (docs/models.md#sphere-in-oil).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SphereConfig {
    /// Diameter D, metres (default 0.2, at most 0.2).
    pub diameter: f64,
    /// Mass m, kg (default 5.0: ballasted, heavier than the oil it displaces, ρV ≈ 3.7 kg for the
    /// default sphere in the default oil; a lighter sphere would float and is refused).
    pub mass: f64,
    /// Nominal speed set-point u_v, m/s (default 0.2).
    pub speed: f64,
    /// Speed-loop time constant τ_v, seconds (default 0.6).
    pub tau_v: f64,
    /// Yaw-loop time constant τ_ω, seconds (default 0.4).
    pub tau_w: f64,
    /// Largest drive force the pendulum can produce, newtons (default 2.0).
    pub max_drive_force: f64,
    /// Shell–floor friction coefficient μ (default 0.3): the drive's traction limit is μ·N, with
    /// N the sphere's weight less its buoyancy.
    pub floor_friction: f64,
    /// Rolling-resistance coefficient C_rr (default 0.005, a hard shell on a steel floor): a force
    /// C_rr·N against the motion.
    pub rolling_resistance: f64,
}

impl Default for SphereConfig {
    fn default() -> Self {
        Self {
            diameter: 0.2,
            mass: 5.0,
            speed: 0.2,
            tau_v: 0.6,
            tau_w: 0.4,
            max_drive_force: 2.0,
            floor_friction: 0.3,
            rolling_resistance: 0.005,
        }
    }
}

/// `robot.kind = "quadruped"` (docs/models.md#quadruped).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QuadrupedConfig {
    /// Nominal trot speed, m/s (default 0.5).
    pub speed: f64,
    /// Base mass, kg (default 12).
    pub mass: f64,
    /// Body length × width, metres (default 0.6 × 0.3).
    pub body: [f64; 2],
    /// Foot–ground friction coefficient μ (default 0.5); a stance foot slips when it needs more than μ·N.
    pub friction: f64,
    /// Gait frequency f_g, Hz (default 2).
    pub gait_hz: f64,
    /// Lateral body-sway amplitude A_y of the kinematic truth, metres (default 0.01); with physics
    /// truth the sway comes out of the legs' dynamics.
    pub sway: f64,
    /// Yaw-wobble amplitude A_ψ of the kinematic truth, degrees (default 1.5); with physics truth
    /// the wobble comes out of the legs' dynamics.
    pub yaw_wobble_deg: f64,
    /// Standard deviation of the foot-placement error at touchdown, per axis, as a fraction of the
    /// stride (default 0.03; physics truth).
    pub stride_noise: f64,
    /// The gait effects (default true). `false` reduces the quadruped to the docs/models.md#unicycle-and-differential-drive unicycle
    /// (docs/models.md#quadruped): no legs (physics truth: the base is pushed to the command), no
    /// slip model (kinematic truth), no body sway or yaw wobble; the odometry is the commanded
    /// strides with the noise of `[sensors.odometry]`.
    pub enabled: bool,
}

impl Default for QuadrupedConfig {
    fn default() -> Self {
        Self {
            speed: 0.5,
            mass: 12.0,
            body: [0.6, 0.3],
            friction: 0.5,
            gait_hz: 2.0,
            sway: 0.01,
            yaw_wobble_deg: 1.5,
            stride_noise: 0.03,
            enabled: true,
        }
    }
}

impl Default for RobotConfig {
    fn default() -> Self {
        RobotConfig::Quadruped(QuadrupedConfig::default())
    }
}

impl StartConfig {
    /// Checks the start pose at key path `path` (`start`): finite.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.point("position", self.position)?;
        at.finite("heading_deg", self.heading_deg)
    }
}

impl RobotConfig {
    /// Checks the robot's parameters at key path `path` (`robot`): positive sizes, masses, rates
    /// and friction, non-negative speeds and noise (see each kind's `validate`).
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        match self {
            RobotConfig::Bicycle(b) => b.validate(path),
            RobotConfig::DiffDrive(d) => d.validate(path),
            RobotConfig::Sphere(s) => s.validate(path),
            RobotConfig::Quadruped(q) => q.validate(path),
        }
    }
}

impl BicycleConfig {
    /// Checks a bicycle at key path `path`: positive sizes, mass, friction, force and steering limits,
    /// the steering limit below 90°, a non-negative speed.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("wheelbase", self.wheelbase)?;
        at.non_negative("speed", self.speed)?;
        at.positive("max_steer_deg", self.max_steer_deg)?;
        at.below("max_steer_deg", self.max_steer_deg, 90.0)?;
        at.positive("max_steer_rate_deg", self.max_steer_rate_deg)?;
        at.positive("mass", self.mass)?;
        at.positive("width", self.width)?;
        at.positive("friction", self.friction)?;
        at.positive("max_drive_force", self.max_drive_force)?;
        at.positive("max_brake_force", self.max_brake_force)
    }
}

/// The nominal speed of a `diff_drive` without `speed`, m/s.
pub const DIFF_DRIVE_DEFAULT_SPEED: f64 = 0.3;

/// A `diff_drive`'s parameters with the preset's values filled in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffDriveParams {
    /// Nominal speed, m/s.
    pub speed: f64,
    /// Track width b, metres.
    pub track_width: f64,
    /// Body radius, metres.
    pub radius: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Maximum wheel speed, m/s.
    pub max_wheel_speed: f64,
    /// Friction coefficient μ.
    pub friction: f64,
}

impl DiffDriveConfig {
    /// The parameters, each field that is not set taken from `preset`.
    pub fn resolved(&self) -> DiffDriveParams {
        let (track, radius, mass, vmax, mu) = match self.preset {
            DiffDrivePreset::Pioneer3dx => (0.33, 0.25, 9.0, 1.2, 0.8),
            DiffDrivePreset::Roomba => (0.235, 0.17, 3.6, 0.5, 0.6),
        };
        DiffDriveParams {
            speed: self.speed.unwrap_or(DIFF_DRIVE_DEFAULT_SPEED),
            track_width: self.track_width.unwrap_or(track),
            radius: self.radius.unwrap_or(radius),
            mass: self.mass.unwrap_or(mass),
            max_wheel_speed: self.max_wheel_speed.unwrap_or(vmax),
            friction: self.friction.unwrap_or(mu),
        }
    }

    /// Checks a differential drive at key path `path`, with the preset's values filled in:
    /// positive sizes, mass, wheel speed and friction, a speed in `[0, max_wheel_speed]`.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        let p = self.resolved();
        at.non_negative("speed", p.speed)?;
        at.positive("track_width", p.track_width)?;
        at.positive("radius", p.radius)?;
        at.positive("mass", p.mass)?;
        at.positive("max_wheel_speed", p.max_wheel_speed)?;
        at.positive("friction", p.friction)?;
        if p.speed > p.max_wheel_speed {
            return Err(at.invalid(
                "speed",
                format!(
                    "{} m/s exceeds the maximum wheel speed {} m/s",
                    p.speed, p.max_wheel_speed
                ),
            ));
        }
        Ok(())
    }
}

impl SphereConfig {
    /// Checks a sphere at key path `path`: positive sizes, mass, time constants and drive force,
    /// a diameter at most [`MAX_SPHERE_DIAMETER`], a non-negative speed.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("diameter", self.diameter)?;
        if self.diameter > MAX_SPHERE_DIAMETER {
            return Err(at.invalid(
                "diameter",
                format!("must be ≤ {MAX_SPHERE_DIAMETER} m, got {}", self.diameter),
            ));
        }
        at.positive("mass", self.mass)?;
        at.non_negative("speed", self.speed)?;
        at.positive("tau_v", self.tau_v)?;
        at.positive("tau_w", self.tau_w)?;
        at.positive("max_drive_force", self.max_drive_force)?;
        at.positive("floor_friction", self.floor_friction)?;
        at.non_negative("rolling_resistance", self.rolling_resistance)
    }

    /// The mass of the oil of density `density` (kg/m³) the sphere displaces, `ρ·πD³/6`, kg.
    pub fn displaced_mass(&self, density: f64) -> f64 {
        density * std::f64::consts::PI * self.diameter.powi(3) / 6.0
    }

    /// Checks that the sphere at key path `path` sinks in oil of density `density` at key path
    /// `oil_path`: its mass must exceed the oil it displaces, or it would float off the floor.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming `mass`.
    pub fn validate_in_oil(
        &self,
        path: &str,
        density: f64,
        oil_path: &str,
    ) -> Result<(), SimError> {
        let displaced = self.displaced_mass(density);
        if self.mass > displaced {
            return Ok(());
        }
        Err(Table(path).invalid(
            "mass",
            format!(
                "the sphere ({} kg) is not heavier than the oil it displaces ({displaced:.3} kg at \
                 {oil_path}.density = {density} kg/m³), so it would float off the floor; ballast \
                 it above {displaced:.3} kg",
                self.mass
            ),
        ))
    }
}

impl QuadrupedConfig {
    /// Checks a quadruped at key path `path`: positive mass, body, friction and gait rate,
    /// non-negative speed and gait effects.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.non_negative("speed", self.speed)?;
        at.positive("mass", self.mass)?;
        at.positive("body[0]", self.body[0])?;
        at.positive("body[1]", self.body[1])?;
        at.positive("friction", self.friction)?;
        at.positive("gait_hz", self.gait_hz)?;
        at.non_negative("sway", self.sway)?;
        at.non_negative("yaw_wobble_deg", self.yaw_wobble_deg)?;
        at.non_negative("stride_noise", self.stride_noise)
    }
}
