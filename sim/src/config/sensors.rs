use serde::{Deserialize, Serialize};

/// `[sensors]`: which sensors the robot carries. Odometry is always present.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorsConfig {
    /// `[sensors.odometry]`: what the actuators report, with noise.
    pub odometry: OdometryConfig,
    /// `[sensors.lidar]`: a 2-D ray-casting scanner (absent = none).
    pub lidar: Option<LidarConfig>,
    /// `[sensors.landmarks]`: a range–bearing point-feature detector (absent = none).
    pub landmarks: Option<LandmarkSensorConfig>,
    /// `[sensors.methane]`: a methane concentration sensor (absent = none).
    pub methane: Option<MethaneConfig>,
    /// `[sensors.offset]`: where the exteroceptive sensors sit on the robot (default: at its
    /// reference point, pointing along its heading).
    pub offset: SensorOffsetConfig,
}

/// `[sensors.offset]`: the sensor mount offset `(l_x, l_y, l_θ)` of docs/models.md#frames-poses-and-angles, in the
/// robot frame of its reference point (the front axle for the bicycle, the body centre otherwise).
///
/// The lidar, the landmark detector and the methane sensor all measure from the *sensor pose*
/// `x ⊕ (l_x, l_y, l_θ)` (SE(2) composition), where `x` is the ground-truth robot pose; the
/// truth itself stays the robot pose, which is what the estimators' motion models propagate.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorOffsetConfig {
    /// `[l_x, l_y]`: forward and left offset of the sensor, metres (default `[0, 0]`; each at
    /// most [`crate::validate::MAX_SENSOR_OFFSET`] in magnitude).
    pub position: [f64; 2],
    /// `l_θ`: the sensor's heading relative to the robot's, degrees counter-clockwise (default 0).
    pub heading_deg: f64,
}

impl SensorOffsetConfig {
    /// The offset as a pose `(l_x, l_y, l_θ)` (radians, wrapped) in the robot frame.
    pub fn pose(&self) -> swarmslam_core::Pose2 {
        swarmslam_core::Pose2::new(
            self.position[0],
            self.position[1],
            self.heading_deg.to_radians(),
        )
    }

    /// True when the sensors sit at the robot's reference point, pointing along its heading.
    pub fn is_zero(&self) -> bool {
        self.position == [0.0, 0.0] && self.heading_deg == 0.0
    }
}

/// Odometry noise: `(v_o, w_o) = (v, w) + N(0, diag(σ_v², σ_w²))` with
/// `σ_v = sigma_v + k_v |v|` and `σ_w = sigma_w + k_w |w| + k_wv |v|` (docs/models.md#unicycle-and-differential-drive).
/// `w` is the steering angle (rad) for the bicycle and the yaw rate (rad/s) otherwise.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OdometryConfig {
    /// Constant part of σ_v, m/s (default 0.05).
    pub sigma_v: f64,
    /// Speed-proportional part of σ_v, dimensionless (default 0).
    pub k_v: f64,
    /// Constant part of σ_w, rad or rad/s (default 0.05).
    pub sigma_w: f64,
    /// Part of σ_w proportional to |w| (default 0).
    pub k_w: f64,
    /// Part of σ_w proportional to |v|, rad/m (default 0).
    pub k_wv: f64,
}

impl Default for OdometryConfig {
    fn default() -> Self {
        Self {
            sigma_v: 0.05,
            k_v: 0.0,
            sigma_w: 0.05,
            k_w: 0.0,
            k_wv: 0.0,
        }
    }
}

/// Scanner presets; explicitly set fields override them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LidarPreset {
    /// 360 beams over 360° (1°), [0.1, 10) m, σ = 0.01 m, 10 Hz (default).
    #[default]
    Generic360,
    /// Hokuyo UTM-30LX: 1081 beams over 270° (0.25°), [0.03, 30) m, σ = 0.01 m, 40 Hz scans processed at 10 Hz.
    Utm30lx,
    /// Pioneer 3-DX front laser of P2: 520 beams over 180°, [0.05, 10) m, σ = 0.01 m.
    Pioneer520,
}

/// `[sensors.lidar]` (docs/models.md#lidar). Every field but `preset` is optional and overrides it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LidarConfig {
    /// Preset the other fields default to.
    pub preset: LidarPreset,
    /// Number of beams.
    pub beams: Option<usize>,
    /// Field of view, degrees; 360 means a full circle with `beams · Δφ = 360°`.
    pub fov_deg: Option<f64>,
    /// Smallest valid range, metres.
    pub range_min: Option<f64>,
    /// Largest valid range (exclusive), metres.
    pub range_max: Option<f64>,
    /// Constant range-noise σ_0, metres.
    pub sigma0: Option<f64>,
    /// Range-proportional noise σ_1 (σ = σ_0 + σ_1 r), dimensionless.
    pub sigma1: Option<f64>,
    /// Probability a beam returns nothing.
    pub p_drop: Option<f64>,
    /// Probability a beam returns a spurious short range U(r_min, r*).
    pub p_rand: Option<f64>,
    /// Time between scans, seconds (a multiple of `timing.dt_controls`).
    pub dt: Option<f64>,
}

/// `[sensors.landmarks]` (docs/models.md#landmark-detector).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LandmarkSensorConfig {
    /// Maximum range, metres (default 30).
    pub max_range: f64,
    /// Field of view, degrees (default 360).
    pub fov_deg: f64,
    /// Range noise σ_r, metres (default 0.1).
    pub sigma_r: f64,
    /// Bearing noise σ_b, degrees (default 1).
    pub sigma_b_deg: f64,
    /// Time between observations, seconds (default 0.2; a multiple of `timing.dt_controls`).
    pub dt: f64,
    /// Hide landmarks whose line of sight an obstacle blocks. Default: on with physics truth,
    /// off with kinematic truth (Bailey's rule).
    pub occlusion: Option<bool>,
    /// Expected number of false detections per observation step (Poisson), uniform in range and FOV (default 0).
    pub false_rate: f64,
}

impl Default for LandmarkSensorConfig {
    fn default() -> Self {
        Self {
            max_range: 30.0,
            fov_deg: 360.0,
            sigma_r: 0.1,
            sigma_b_deg: 1.0,
            dt: 0.2,
            occlusion: None,
            false_rate: 0.0,
        }
    }
}

/// `[sensors.methane]`: concentration at the robot from the leak's plume.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MethaneConfig {
    /// Additive noise σ, mg/m³ (default 0.5).
    pub sigma: f64,
    /// Detection floor, mg/m³: readings below it are reported as 0 (default 1.0).
    pub floor: f64,
    /// Time between samples, seconds (default 0.5; a multiple of `timing.dt_controls`).
    pub dt: f64,
}

impl Default for MethaneConfig {
    fn default() -> Self {
        Self {
            sigma: 0.5,
            floor: 1.0,
            dt: 0.5,
        }
    }
}
