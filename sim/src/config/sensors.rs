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
}

/// Odometry noise: `(v_o, w_o) = (v, w) + N(0, diag(σ_v², σ_w²))` with
/// `σ_v = sigma_v + k_v |v|` and `σ_w = sigma_w + k_w |w| + k_wv |v|` (ALGORITHMS.md §1.3.2).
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

/// `[sensors.lidar]` (ALGORITHMS.md §1.5.1). Every field but `preset` is optional and overrides it.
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

/// `[sensors.landmarks]` (ALGORITHMS.md §1.4).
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
