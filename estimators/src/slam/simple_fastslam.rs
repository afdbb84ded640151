//! `simple_fastslam` (docs/estimators.md#simple_fastslam, P2; Montemerlo 2003): a preset of FastSLAM 1.0 with
//! maximum-likelihood association, resampling at every update and a `uniform_box` start, fed by
//! the point landmarks extracted from each lidar scan (docs/models.md#point-landmark-extraction).
//!
//! Sensor mount: the extracted `(r, b)` are in the lidar frame, so the FastSLAM core models them
//! as `h(x ⊕ l, m)` with `l = EstimatorContext::sensor_offset` ([`super::SensorMount`]),
//! exactly like a mounted landmark detector; a zero offset is the plain model.

use super::config::{DataAssociation, FastSlamConfig, InitMode, NeffKeyword, NeffThreshold};
use super::fastslam_core::FastSlamCore;
use super::fastslam_update::Variant;
use crate::features::{ScanLandmarkConfig, ScanLandmarkExtractor};
use crate::particle::Resampler;
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError, LandmarkSensorSpec};
use serde::{Deserialize, Serialize};
use swarmslam_core::{
    LandmarkEstimate, LandmarkObservations, Pose2, PoseEstimate, Real, SensorFrame,
};

/// `kind = "simple_fastslam"`. Every key is optional; the fixed parts of the preset (`da = ml`
/// without exclusivity or pruning, `neff_threshold = "always"`, FastSLAM 1.0 proposal) are not
/// keys. TOML example:
///
/// ```toml
/// [[estimators]]
/// kind = "simple_fastslam"
/// particles = 20
/// scan = { d_break = 0.2, n_min = 3, w_max = 1.0 }
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimpleFastSlamConfig {
    /// Number of particles (default 20, P2).
    pub particles: usize,
    /// Resampling scheme (default systematic, D21).
    pub resampler: Resampler,
    /// New-landmark likelihood threshold `p0`, m⁻¹ rad⁻¹ (default 0.001, P2).
    pub p0: Real,
    /// Initial particles (default `uniform_box`, D21; `exact` as a variant).
    pub init: InitMode,
    /// Half-width of the `uniform_box` in x and y, metres (default 0.5).
    pub init_half_xy: Real,
    /// Half-width of the `uniform_box` in heading, degrees (default 0).
    pub init_half_theta_deg: Real,
    /// Extraction noise σ_r of `R_e`, metres (default 0.05).
    pub r_sigma_r: Real,
    /// Extraction noise σ_b of `R_e`, degrees (default 1).
    pub r_sigma_b_deg: Real,
    /// Filter σ_v override, m/s (default: the scenario's control noise).
    pub q_sigma_v: Option<Real>,
    /// Filter σ_w override, rad/s (default: the scenario's control noise).
    pub q_sigma_w: Option<Real>,
    /// Association considers landmarks within `range_max + ml_range_margin` metres (default 3).
    pub ml_range_margin: Real,
    /// The extractor (docs/models.md#point-landmark-extraction).
    pub scan: ScanLandmarkConfig,
}

impl Default for SimpleFastSlamConfig {
    fn default() -> Self {
        Self {
            particles: 20,
            resampler: Resampler::Systematic,
            p0: 0.001,
            init: InitMode::UniformBox,
            init_half_xy: 0.5,
            init_half_theta_deg: 0.0,
            r_sigma_r: 0.05,
            r_sigma_b_deg: 1.0,
            q_sigma_v: None,
            q_sigma_w: None,
            ml_range_margin: 3.0,
            scan: ScanLandmarkConfig::default(),
        }
    }
}

impl SimpleFastSlamConfig {
    /// The FastSLAM 1.0 configuration of the preset.
    pub fn filter(&self) -> FastSlamConfig {
        FastSlamConfig {
            particles: self.particles,
            neff_threshold: Some(NeffThreshold::Keyword(NeffKeyword::Always)),
            resampler: self.resampler,
            predict_noise: Some(true),
            q_sigma_v: self.q_sigma_v,
            q_sigma_w: self.q_sigma_w,
            r_sigma_r: Some(self.r_sigma_r),
            r_sigma_b_deg: Some(self.r_sigma_b_deg),
            da: DataAssociation::Ml,
            p0: self.p0,
            exclusive_da: false,
            prune_counters: false,
            ml_range_margin: self.ml_range_margin,
            init: self.init,
            init_half_xy: self.init_half_xy,
            init_half_theta_deg: self.init_half_theta_deg,
            ..FastSlamConfig::default()
        }
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key (`scan.d_break`, `p0`, …).
    pub fn validate(&self) -> Result<(), EstimatorError> {
        self.filter().validate(false)?;
        self.scan.validate("scan.")
    }
}

/// The `simple_fastslam` estimator. Landmark observations in the frames are ignored; the
/// observations are extracted from the lidar scans (no ids, so no known association is possible).
pub struct SimpleFastSlam {
    core: FastSlamCore,
    extractor: ScanLandmarkExtractor,
    obs: LandmarkObservations,
}

impl SimpleFastSlam {
    /// Builds the filter; the association search radius and field of view come from the lidar
    /// layout (`range_max`, `beams · angle_increment`).
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for an invalid `cfg`;
    /// [`EstimatorError::MissingSensor`] if the scenario has no lidar.
    pub fn new(cfg: &SimpleFastSlamConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        cfg.validate()?;
        let layout = ctx
            .lidar_layout
            .as_ref()
            .ok_or_else(|| EstimatorError::MissingSensor {
                estimator: ctx.id.clone(),
                sensor: "sensors.lidar".to_string(),
            })?;
        let mut lctx = ctx.clone();
        lctx.landmark_sensor = Some(LandmarkSensorSpec {
            max_range: layout.range_max,
            fov: (layout.angle_increment.abs() * layout.beams as Real).min(std::f64::consts::TAU),
            sigma_r: cfg.r_sigma_r,
            sigma_b: cfg.r_sigma_b_deg.to_radians(),
        });
        Ok(Self {
            core: FastSlamCore::new(&cfg.filter(), &lctx, Variant::V1)?,
            extractor: ScanLandmarkExtractor::new(cfg.scan),
            obs: LandmarkObservations::default(),
        })
    }
}

impl Estimator for SimpleFastSlam {
    fn step(&mut self, frame: &SensorFrame) {
        let obs = match &frame.lidar {
            Some(scan) => {
                self.obs.ids.buffer_mut().clear();
                self.extractor.extract(scan, &mut self.obs.z);
                Some(&self.obs)
            }
            None => None,
        };
        self.core.step_with(&frame.control, frame.dt, obs);
    }

    fn pose(&self) -> PoseEstimate {
        self.core.pose()
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        self.core.landmarks()
    }

    fn diagnostics(&self) -> Diagnostics {
        self.core.diagnostics()
    }

    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        self.core.particles(out);
    }
}
