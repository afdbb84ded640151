//! The filter noise `Q_e`, `R_e` of the landmark SLAM filters (docs/models.md#bicycle-model noise convention).

use crate::{ControlNoise, EstimatorContext, EstimatorError};
use nalgebra::Matrix2;
use swarmslam_core::{Control, Real};

/// Per-entry overrides of the filter noise (all optional; defaults come from the context).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NoiseOverrides {
    /// Constant σ_v of the filter Q, m/s. Replaces the scenario's σ_v model (its speed-proportional
    /// term is dropped).
    pub q_sigma_v: Option<Real>,
    /// Constant σ_w of the filter Q in the control's unit (rad for the bicycle's steering angle,
    /// rad/s for the unicycle's yaw rate). Replaces the scenario's σ_w model.
    pub q_sigma_w: Option<Real>,
    /// Range σ_r of the filter R, metres.
    pub r_sigma_r: Option<Real>,
    /// Bearing σ_b of the filter R, degrees.
    pub r_sigma_b_deg: Option<Real>,
    /// Bailey's FastSLAM inflation: `Q_e = 2Q`, `R_e = 2R` (variances doubled).
    pub inflate_noise: bool,
}

impl NoiseOverrides {
    /// Rejects NaN, infinite or negative overrides.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        for (field, v) in [
            ("q_sigma_v", self.q_sigma_v),
            ("q_sigma_w", self.q_sigma_w),
            ("r_sigma_r", self.r_sigma_r),
            ("r_sigma_b_deg", self.r_sigma_b_deg),
        ] {
            if let Some(v) = v {
                check_sigma(field, v)?;
            }
        }
        Ok(())
    }
}

fn check_sigma(field: &str, v: Real) -> Result<(), EstimatorError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(EstimatorError::InvalidParameter {
            field: field.to_string(),
            message: format!("a standard deviation must be finite and ≥ 0, got {v}"),
        })
    }
}

/// The resolved filter noise: `Q_e(u) = s · diag(σ_v(u)², σ_w(u)²)` and `R_e = s · diag(σ_r², σ_b²)`
/// with `s = 2` when `inflate_noise`, else 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilterNoise {
    control: ControlNoise,
    r: Matrix2<Real>,
    scale: Real,
}

impl FilterNoise {
    /// Resolves the noise from the context's control noise and landmark sensor plus `overrides`.
    ///
    /// # Errors
    /// [`EstimatorError::MissingSensor`] without a landmark sensor (named for `estimator`);
    /// [`EstimatorError::InvalidParameter`] for invalid overrides or context noise.
    pub fn resolve(
        ctx: &EstimatorContext,
        overrides: &NoiseOverrides,
        estimator: &str,
    ) -> Result<Self, EstimatorError> {
        overrides.validate()?;
        let sensor = ctx
            .landmark_sensor
            .ok_or_else(|| EstimatorError::MissingSensor {
                estimator: estimator.to_string(),
                sensor: "sensors.landmarks".to_string(),
            })?;
        let control = ctx
            .control_noise
            .with_constant(overrides.q_sigma_v, overrides.q_sigma_w);
        for (field, v) in [
            ("control_noise.sigma_v", control.sigma_v),
            ("control_noise.k_v", control.k_v),
            ("control_noise.sigma_w", control.sigma_w),
            ("control_noise.k_w", control.k_w),
            ("control_noise.k_wv", control.k_wv),
        ] {
            check_sigma(field, v)?;
        }
        let sr = overrides.r_sigma_r.unwrap_or(sensor.sigma_r);
        let sb = overrides
            .r_sigma_b_deg
            .map_or(sensor.sigma_b, Real::to_radians);
        check_sigma("sensors.landmarks.sigma_r", sr)?;
        check_sigma("sensors.landmarks.sigma_b", sb)?;
        let scale = if overrides.inflate_noise { 2.0 } else { 1.0 };
        Ok(Self {
            control,
            r: Matrix2::new(scale * sr * sr, 0.0, 0.0, scale * sb * sb),
            scale,
        })
    }

    /// Standard deviations `(σ_v, σ_w)` of `Q_e` at control `u` (inflation included).
    #[inline]
    pub fn control_sigmas(&self, u: &Control) -> (Real, Real) {
        let n = &self.control;
        let sv = n.sigma_v + n.k_v * u.v.abs();
        let sw = n.sigma_w + n.k_w * u.w.abs() + n.k_wv * u.v.abs();
        let f = self.scale.sqrt();
        (f * sv, f * sw)
    }

    /// `Q_e` at control `u`.
    #[inline]
    pub fn q(&self, u: &Control) -> Matrix2<Real> {
        let (sv, sw) = self.control_sigmas(u);
        Matrix2::new(sv * sv, 0.0, 0.0, sw * sw)
    }

    /// `R_e`.
    #[inline]
    pub fn r(&self) -> &Matrix2<Real> {
        &self.r
    }
}
