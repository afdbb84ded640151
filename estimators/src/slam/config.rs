//! Scenario parameters of `fastslam1`, `fastslam2` (docs/estimators.md#fastslam1, docs/estimators.md#fastslam2) and `ekf_slam` (docs/estimators.md#ekf-slam).
//!
//! Every key is optional. TOML example:
//!
//! ```toml
//! [[estimators]]
//! kind = "fastslam2"
//! particles = 100
//! neff_threshold = 75        # or "always"; default 0.75·particles
//! resampler = "systematic"   # or "stratified"
//! da = "ml"                  # "known" (default), "ml", "two_gate"
//! p0 = 0.001
//! r_sigma_b_deg = 1.0
//! ```

use super::noise::NoiseOverrides;
use crate::EstimatorError;
use crate::particle::Resampler;
use serde::{Deserialize, Serialize};
use swarmslam_core::Real;

/// Data association (`da`, docs/estimators.md#data-association).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DataAssociation {
    /// By true id (the only mode that reads `TrueIds`, D7).
    #[default]
    Known,
    /// Maximum likelihood with the new-landmark threshold `p0`.
    Ml,
    /// Bailey's nearest neighbour with two Mahalanobis gates (`gated` is accepted as an alias).
    #[serde(alias = "gated")]
    TwoGate,
}

/// `neff_threshold`: a particle count, or `"always"` (resample at every observation update).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum NeffThreshold {
    /// Resample iff `N_eff < value` (in particles, `0 ≤ value ≤ particles`).
    Particles(Real),
    /// `"always"`.
    Keyword(NeffKeyword),
}

/// The keyword form of [`NeffThreshold`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NeffKeyword {
    /// Resample at every observation update (P2).
    Always,
}

/// Initial particle poses (`init`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitMode {
    /// Every particle at the shared initial pose.
    #[default]
    Exact,
    /// Uniform in the box `x₀ ± init_half_xy` (x and y) and `θ₀ ± init_half_theta_deg` (P2).
    UniformBox,
}

/// Which map is reported (`map_estimate`, docs/estimators.md#what-a-particle-filter-reports).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MapEstimate {
    /// The highest-weight particle's map.
    #[default]
    MaxWeight,
    /// Each landmark averaged over the particles that hold it (known association only).
    WeightedMean,
}

/// FastSLAM 2.0's importance weight (`joint_weight`, D13).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointWeight {
    /// Joint marginal for up to 20 associated observations, per-landmark product above.
    #[default]
    Auto,
    /// Always the joint marginal `N(ν; 0, H_X P_v H_Xᵀ + blockdiag S_f)`.
    Joint,
    /// Always the product of per-landmark marginals (Bailey's alternative `compute_weight`).
    Marginal,
}

/// `kind = "fastslam1"` and `kind = "fastslam2"`.
///
/// Filter `Q` and `R` default to the scenario's control noise and landmark sensor; `q_sigma_*`
/// and `r_sigma_*` override them. Defaults follow Bailey's FastSLAM simulators (docs/estimators.md#fastslam1, docs/protocols.md#p0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FastSlamConfig {
    /// Number of particles N (default 100).
    pub particles: usize,
    /// Resampling threshold; default `0.75·N` (Bailey's `NEFFECTIVE`).
    pub neff_threshold: Option<NeffThreshold>,
    /// Resampling scheme (default systematic).
    pub resampler: Resampler,
    /// Per-particle control perturbation `u_i ~ N(u, Q_e)` at every control step (Bailey's
    /// `SWITCH_PREDICT_NOISE`). Default: true for `fastslam1`, false for `fastslam2`.
    pub predict_noise: Option<bool>,
    /// Filter σ_v override, m/s.
    pub q_sigma_v: Option<Real>,
    /// Filter σ_w override, rad (bicycle steering) or rad/s (unicycle yaw rate).
    pub q_sigma_w: Option<Real>,
    /// Filter σ_r override, m.
    pub r_sigma_r: Option<Real>,
    /// Filter σ_b override, degrees.
    pub r_sigma_b_deg: Option<Real>,
    /// Double Q and R (Bailey's FastSLAM `Q_e = 2Q`, `R_e = 2R`). Default false.
    pub inflate_noise: bool,
    /// Data association (default `known`).
    pub da: DataAssociation,
    /// New-landmark likelihood threshold of `ml`, a density in m⁻¹ rad⁻¹, `0 < p0 < 1`
    /// (default 0.001, P2).
    pub p0: Real,
    /// `two_gate`: associate if `D² < gate_reject` (default 4.0).
    pub gate_reject: Real,
    /// `two_gate`: new landmark if `D² > gate_augment` for every landmark (default 25.0).
    pub gate_augment: Real,
    /// Forbid two observations of one scan from updating the same landmark; pairs are taken in
    /// decreasing likelihood order (default false, D11).
    pub exclusive_da: bool,
    /// Delete landmarks whose existence counter drops below 0 (default false, docs/estimators.md#data-association).
    pub prune_counters: bool,
    /// Unknown association considers only landmarks within `max_range + ml_range_margin` metres of
    /// the particle (default 3.0, D11).
    pub ml_range_margin: Real,
    /// Initial particle poses (default `exact`).
    pub init: InitMode,
    /// Half-width of the `uniform_box` in x and y, metres (default 0.5, D21).
    pub init_half_xy: Real,
    /// Half-width of the `uniform_box` in heading, degrees (default 0).
    pub init_half_theta_deg: Real,
    /// Reported map (default `max_weight`).
    pub map_estimate: MapEstimate,
    /// FastSLAM 2.0 weight form (default `auto`); not accepted by `fastslam1`.
    pub joint_weight: Option<JointWeight>,
}

impl Default for FastSlamConfig {
    fn default() -> Self {
        Self {
            particles: 100,
            neff_threshold: None,
            resampler: Resampler::Systematic,
            predict_noise: None,
            q_sigma_v: None,
            q_sigma_w: None,
            r_sigma_r: None,
            r_sigma_b_deg: None,
            inflate_noise: false,
            da: DataAssociation::Known,
            p0: 0.001,
            gate_reject: 4.0,
            gate_augment: 25.0,
            exclusive_da: false,
            prune_counters: false,
            ml_range_margin: 3.0,
            init: InitMode::Exact,
            init_half_xy: 0.5,
            init_half_theta_deg: 0.0,
            map_estimate: MapEstimate::MaxWeight,
            joint_weight: None,
        }
    }
}

fn invalid(field: &str, message: impl Into<String>) -> EstimatorError {
    EstimatorError::InvalidParameter {
        field: field.to_string(),
        message: message.into(),
    }
}

fn check_finite_nonneg(field: &str, v: Real) -> Result<(), EstimatorError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, format!("must be finite and ≥ 0, got {v}")))
    }
}

fn check_gates(reject: Real, augment: Real) -> Result<(), EstimatorError> {
    check_finite_nonneg("gate_reject", reject)?;
    check_finite_nonneg("gate_augment", augment)?;
    if augment < reject {
        return Err(invalid(
            "gate_augment",
            format!("must be ≥ gate_reject ({reject}), got {augment}"),
        ));
    }
    Ok(())
}

impl FastSlamConfig {
    /// The noise overrides of this entry.
    pub fn noise_overrides(&self) -> NoiseOverrides {
        NoiseOverrides {
            q_sigma_v: self.q_sigma_v,
            q_sigma_w: self.q_sigma_w,
            r_sigma_r: self.r_sigma_r,
            r_sigma_b_deg: self.r_sigma_b_deg,
            inflate_noise: self.inflate_noise,
        }
    }

    /// The resampling threshold in particles (`None` = always resample).
    pub fn neff_threshold_particles(&self) -> Option<Real> {
        match self.neff_threshold {
            None => Some(0.75 * self.particles as Real),
            Some(NeffThreshold::Particles(t)) => Some(t),
            Some(NeffThreshold::Keyword(NeffKeyword::Always)) => None,
        }
    }

    /// Checks every parameter; `fastslam2` says whether FastSLAM 2.0-only keys are allowed.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key.
    pub fn validate(&self, fastslam2: bool) -> Result<(), EstimatorError> {
        if self.particles == 0 {
            return Err(invalid("particles", "must be at least 1"));
        }
        if let Some(NeffThreshold::Particles(t)) = self.neff_threshold
            && !(t.is_finite() && (0.0..=self.particles as Real).contains(&t))
        {
            return Err(invalid(
                "neff_threshold",
                format!(
                    "must lie in [0, particles = {}] or be \"always\", got {t}",
                    self.particles
                ),
            ));
        }
        self.noise_overrides().validate()?;
        if !(self.p0 > 0.0 && self.p0 < 1.0) {
            return Err(invalid(
                "p0",
                format!("must lie in (0, 1), got {}", self.p0),
            ));
        }
        check_gates(self.gate_reject, self.gate_augment)?;
        check_finite_nonneg("ml_range_margin", self.ml_range_margin)?;
        check_finite_nonneg("init_half_xy", self.init_half_xy)?;
        check_finite_nonneg("init_half_theta_deg", self.init_half_theta_deg)?;
        if self.map_estimate == MapEstimate::WeightedMean && self.da != DataAssociation::Known {
            return Err(invalid(
                "map_estimate",
                "weighted_mean needs da = \"known\" (landmarks are matched across particles by id)",
            ));
        }
        if !fastslam2 && self.joint_weight.is_some() {
            return Err(invalid("joint_weight", "only fastslam2 has a joint weight"));
        }
        Ok(())
    }
}

/// `kind = "ekf_slam"` (docs/estimators.md#ekf-slam).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EkfSlamConfig {
    /// Data association: `known` (default) or `two_gate` (alias `gated`).
    pub da: DataAssociation,
    /// Associate the nearest landmark if `D² < gate_reject` (default 4.0).
    pub gate_reject: Real,
    /// Start a new landmark if `D² > gate_augment` for every landmark (default 25.0).
    pub gate_augment: Real,
    /// Filter σ_v override, m/s.
    pub q_sigma_v: Option<Real>,
    /// Filter σ_w override, rad or rad/s.
    pub q_sigma_w: Option<Real>,
    /// Filter σ_r override, m.
    pub r_sigma_r: Option<Real>,
    /// Filter σ_b override, degrees.
    pub r_sigma_b_deg: Option<Real>,
    /// Double Q and R. Default false.
    pub inflate_noise: bool,
    /// Gated association considers only landmarks within `max_range + range_margin` metres
    /// (default 3.0).
    pub range_margin: Real,
}

impl Default for EkfSlamConfig {
    fn default() -> Self {
        Self {
            da: DataAssociation::Known,
            gate_reject: 4.0,
            gate_augment: 25.0,
            q_sigma_v: None,
            q_sigma_w: None,
            r_sigma_r: None,
            r_sigma_b_deg: None,
            inflate_noise: false,
            range_margin: 3.0,
        }
    }
}

impl EkfSlamConfig {
    /// The noise overrides of this entry.
    pub fn noise_overrides(&self) -> NoiseOverrides {
        NoiseOverrides {
            q_sigma_v: self.q_sigma_v,
            q_sigma_w: self.q_sigma_w,
            r_sigma_r: self.r_sigma_r,
            r_sigma_b_deg: self.r_sigma_b_deg,
            inflate_noise: self.inflate_noise,
        }
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        if self.da == DataAssociation::Ml {
            return Err(invalid(
                "da",
                "ekf_slam supports \"known\" and \"two_gate\" (\"gated\")",
            ));
        }
        check_gates(self.gate_reject, self.gate_augment)?;
        check_finite_nonneg("range_margin", self.range_margin)?;
        self.noise_overrides().validate()
    }
}
