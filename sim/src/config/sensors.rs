use super::TimingConfig;
use super::check::Table;
use super::limits::{MAX_BEAM_SAMPLES, MAX_BEAMS, MAX_FALSE_RATE, MAX_SENSOR_OFFSET};
use crate::SimError;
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
    /// most [`MAX_SENSOR_OFFSET`] in magnitude).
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

impl SensorsConfig {
    /// Checks every sensor at key path `path` (`sensors`) of a run timed by `timing`: σ ≥ 0,
    /// probabilities in [0, 1], positive ranges, fields of view in (0, 360], sensor periods that
    /// are whole multiples of the control step, and the size limits.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str, timing: &TimingConfig) -> Result<(), SimError> {
        let at = Table(path);
        self.odometry.validate(&at.key("odometry"))?;
        self.offset.validate(&at.key("offset"))?;
        if let Some(l) = &self.lidar {
            l.validate(&at.key("lidar"), timing)?;
        }
        if let Some(l) = &self.landmarks {
            l.validate(&at.key("landmarks"), timing)?;
        }
        if let Some(m) = &self.methane {
            m.validate(&at.key("methane"), timing)?;
        }
        Ok(())
    }
}

impl OdometryConfig {
    /// Checks the noise at key path `path` (`sensors.odometry`): every term ≥ 0.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.non_negative("sigma_v", self.sigma_v)?;
        at.non_negative("k_v", self.k_v)?;
        at.non_negative("sigma_w", self.sigma_w)?;
        at.non_negative("k_w", self.k_w)?;
        at.non_negative("k_wv", self.k_wv)
    }
}

impl SensorOffsetConfig {
    /// Checks the mount at key path `path` (`sensors.offset`): finite, each position coordinate
    /// within ±[`MAX_SENSOR_OFFSET`].
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        for (i, &v) in self.position.iter().enumerate() {
            let name = format!("position[{i}]");
            at.finite(&name, v)?;
            if v.abs() > MAX_SENSOR_OFFSET {
                return Err(at.invalid(
                    &name,
                    format!("must be within ±{MAX_SENSOR_OFFSET} m, got {v}"),
                ));
            }
        }
        at.finite("heading_deg", self.heading_deg)
    }
}

impl LidarConfig {
    /// Checks the lidar at key path `path` (`sensors.lidar`) of a run timed by `timing`: the
    /// fields set (the preset's own values are valid) have 1 to [`MAX_BEAMS`] beams and at most
    /// [`MAX_BEAM_SAMPLES`] per run, positive ranges, σ ≥ 0, probabilities; with the preset's
    /// values filled in, `range_max > range_min` and a period that is a whole multiple of the
    /// control step.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str, timing: &TimingConfig) -> Result<(), SimError> {
        let at = Table(path);
        if let Some(b) = self.beams {
            if b == 0 || b > MAX_BEAMS {
                return Err(at.invalid(
                    "beams",
                    format!("must be between 1 and {MAX_BEAMS}, got {b}"),
                ));
            }
            if let Some(dt) = self.dt.filter(|dt| *dt > 0.0) {
                let samples = b as f64 * timing.max_time / dt;
                if samples > MAX_BEAM_SAMPLES {
                    return Err(at.invalid(
                        "beams",
                        format!(
                            "{b} beams every {dt} s for {} s are {samples:.3e} beam samples, \
                             over the limit of {MAX_BEAM_SAMPLES:.0e}",
                            timing.max_time
                        ),
                    ));
                }
            }
        }
        if let Some(f) = self.fov_deg {
            at.fov("fov_deg", f)?;
        }
        if let Some(r) = self.range_min {
            at.positive("range_min", r)?;
        }
        if let Some(r) = self.range_max {
            at.positive("range_max", r)?;
        }
        let p = self.resolved();
        if p.range_max <= p.range_min {
            return Err(at.invalid(
                "range_max",
                format!("must be > range_min = {}, got {}", p.range_min, p.range_max),
            ));
        }
        for (name, v) in [("sigma0", self.sigma0), ("sigma1", self.sigma1)] {
            if let Some(v) = v {
                at.non_negative(name, v)?;
            }
        }
        for (name, v) in [("p_drop", self.p_drop), ("p_rand", self.p_rand)] {
            if let Some(v) = v {
                at.probability(name, v)?;
            }
        }
        at.period("dt", p.dt, timing)
    }

    /// The parameters, each field that is not set taken from `preset` (σ₁, p_drop and p_rand
    /// default to 0 for every preset).
    pub fn resolved(&self) -> LidarParams {
        let (beams, fov_deg, range_min, range_max, sigma0, dt) = match self.preset {
            LidarPreset::Generic360 => (360, 360.0, 0.1, 10.0, 0.01, 0.1),
            // 40 Hz scans processed at 10 Hz (docs/protocols.md#p4).
            LidarPreset::Utm30lx => (1081, 270.0, 0.03, 30.0, 0.01, 0.1),
            LidarPreset::Pioneer520 => (520, 180.0, 0.05, 10.0, 0.01, 0.1),
        };
        LidarParams {
            beams: self.beams.unwrap_or(beams),
            fov_deg: self.fov_deg.unwrap_or(fov_deg),
            range_min: self.range_min.unwrap_or(range_min),
            range_max: self.range_max.unwrap_or(range_max),
            sigma0: self.sigma0.unwrap_or(sigma0),
            sigma1: self.sigma1.unwrap_or(0.0),
            p_drop: self.p_drop.unwrap_or(0.0),
            p_rand: self.p_rand.unwrap_or(0.0),
            dt: self.dt.unwrap_or(dt),
        }
    }
}

/// A lidar's parameters with the preset's values filled in ([`LidarConfig::resolved`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LidarParams {
    /// Number of beams.
    pub beams: usize,
    /// Field of view, degrees.
    pub fov_deg: f64,
    /// Smallest valid range, metres.
    pub range_min: f64,
    /// Largest valid range (exclusive), metres.
    pub range_max: f64,
    /// Constant range-noise σ_0, metres.
    pub sigma0: f64,
    /// Range-proportional noise σ_1.
    pub sigma1: f64,
    /// Probability a beam returns nothing.
    pub p_drop: f64,
    /// Probability a beam returns a spurious short range.
    pub p_rand: f64,
    /// Time between scans, seconds.
    pub dt: f64,
}

impl LandmarkSensorConfig {
    /// Checks the detector at key path `path` (`sensors.landmarks`) of a run timed by `timing`:
    /// positive range, field of view in (0, 360], σ ≥ 0, a whole-multiple period, a false rate
    /// in `[0, MAX_FALSE_RATE]`.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str, timing: &TimingConfig) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("max_range", self.max_range)?;
        at.fov("fov_deg", self.fov_deg)?;
        at.non_negative("sigma_r", self.sigma_r)?;
        at.non_negative("sigma_b_deg", self.sigma_b_deg)?;
        at.period("dt", self.dt, timing)?;
        at.non_negative("false_rate", self.false_rate)?;
        if self.false_rate > MAX_FALSE_RATE {
            return Err(at.invalid(
                "false_rate",
                format!("must be ≤ {MAX_FALSE_RATE}, got {}", self.false_rate),
            ));
        }
        Ok(())
    }
}

impl MethaneConfig {
    /// Checks the sensor at key path `path` (`sensors.methane`) of a run timed by `timing`:
    /// σ and floor ≥ 0, a whole-multiple period.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str, timing: &TimingConfig) -> Result<(), SimError> {
        let at = Table(path);
        at.non_negative("sigma", self.sigma)?;
        at.non_negative("floor", self.floor)?;
        at.period("dt", self.dt, timing)
    }
}
