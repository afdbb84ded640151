//! Parameters of the dynamic PSO location tracker (`dpso_tracker`, docs/estimators.md#dpso_tracker, D23).

use crate::EstimatorError;
use serde::{Deserialize, Serialize};

/// `kind = "dpso_tracker"` parameters. Defaults are P3's and the D23 decisions of docs/estimators.md#dpso_tracker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DpsoConfig {
    /// Swarm size N. Default: 80.
    pub n_individuals: usize,
    /// Inertia ω. Default: 0.99.
    pub omega: f64,
    /// Random-perturbation weight φ0. Default: 1.0.
    pub phi0: f64,
    /// Attraction to the iteration best φ2 (nominal). Default: 0.6.
    pub phi2: f64,
    /// Fraction of quantum individuals q̂_r (nominal). Default: 0.10.
    pub quantum_frac: f64,
    /// Quantum cloud σ relative to the axis range, q̂_d. Default: 0.15.
    pub quantum_sigma: f64,
    /// Fraction of fast individuals ĥ_r. Default: 0.10.
    pub fast_frac: f64,
    /// Speed-limit factor of fast individuals. Default: 3.
    pub fast_factor: f64,
    /// Self-adaptive `v0 = clamp(2 v̄_sw, v0_min, v0_max)` in normal mode; `false` keeps
    /// `v0 = v0_init` (the fixed-v0 comparison of docs/protocols.md#p3). Default: true.
    pub adaptive_v0: bool,
    /// Initial `v0` (fraction of the axis range per iteration); `None` = `2 v_nom dt_scan /
    /// mean(δ)`. Default: none.
    pub v0_init: Option<f64>,
    /// Nominal robot speed used by the default `v0_init`, m/s. Default: 0.6 (P3).
    pub v_nom: f64,
    /// Nominal time between scans used by the default `v0_init`, s. Default: 1.0 (P3).
    pub dt_scan: f64,
    /// Lower clamp of the adapted v0. Default: 0.002.
    pub v0_min: f64,
    /// Upper clamp of the adapted v0. Default: 0.05.
    pub v0_max: f64,
    /// EMA weight λ of the swarm-centre speed. Default: 0.3.
    pub vsw_ema: f64,
    /// Recovery state machine on/off (P3 Table 3). Default: on.
    pub recovery: bool,
    /// Bad-match threshold; `None` = the database's auto-calibrated `m_bad`. Default: none.
    pub m_bad: Option<f64>,
    /// Consecutive bad steps that start recovery. Default: 3.
    pub n_bad: u32,
    /// `m_good = m_good_factor · m_bad`. Default: 1.5.
    pub m_good_factor: f64,
    /// Consecutive good steps that end recovery. Default: 2.
    pub n_good: u32,
    /// Recovery limit of v0. Default: 0.1.
    pub v0_lim: f64,
    /// Recovery limit of q̂_r. Default: 0.5.
    pub q_r_lim: f64,
    /// Recovery limit of φ2. Default: 0.1.
    pub phi2_lim: f64,
    /// Recovery / restore rate κ per step. Default: 0.25.
    pub kappa: f64,
    /// Distance penalty σ_pen, metres. Default: 1.0.
    pub sigma_pen: f64,
}

impl Default for DpsoConfig {
    fn default() -> Self {
        Self {
            n_individuals: 80,
            omega: 0.99,
            phi0: 1.0,
            phi2: 0.6,
            quantum_frac: 0.10,
            quantum_sigma: 0.15,
            fast_frac: 0.10,
            fast_factor: 3.0,
            adaptive_v0: true,
            v0_init: None,
            v_nom: 0.6,
            dt_scan: 1.0,
            v0_min: 0.002,
            v0_max: 0.05,
            vsw_ema: 0.3,
            recovery: true,
            m_bad: None,
            n_bad: 3,
            m_good_factor: 1.5,
            n_good: 2,
            v0_lim: 0.1,
            q_r_lim: 0.5,
            phi2_lim: 0.1,
            kappa: 0.25,
            sigma_pen: 1.0,
        }
    }
}

impl DpsoConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        fn bad(field: &str, message: String) -> Result<(), EstimatorError> {
            Err(EstimatorError::InvalidParameter {
                field: field.into(),
                message,
            })
        }
        if !(1..=1_000_000).contains(&self.n_individuals) {
            return bad(
                "n_individuals",
                format!("must be in 1..=1000000, got {}", self.n_individuals),
            );
        }
        let nonneg = [
            ("omega", self.omega),
            ("phi0", self.phi0),
            ("phi2", self.phi2),
            ("quantum_sigma", self.quantum_sigma),
            ("fast_factor", self.fast_factor),
            ("v0_min", self.v0_min),
            ("v0_max", self.v0_max),
            ("v0_lim", self.v0_lim),
            ("phi2_lim", self.phi2_lim),
            ("m_good_factor", self.m_good_factor),
            ("v_nom", self.v_nom),
        ];
        for (k, v) in nonneg {
            if !(v.is_finite() && v >= 0.0) {
                return bad(k, format!("must be finite and ≥ 0, got {v}"));
            }
        }
        let unit = [
            ("quantum_frac", self.quantum_frac),
            ("fast_frac", self.fast_frac),
            ("vsw_ema", self.vsw_ema),
            ("q_r_lim", self.q_r_lim),
            ("kappa", self.kappa),
        ];
        for (k, v) in unit {
            if !(0.0..=1.0).contains(&v) {
                return bad(k, format!("must be in [0, 1], got {v}"));
            }
        }
        if self.quantum_frac + self.fast_frac > 1.0 || self.q_r_lim + self.fast_frac > 1.0 {
            return bad(
                "fast_frac",
                "quantum_frac (and q_r_lim) plus fast_frac must not exceed 1".into(),
            );
        }
        if self.v0_min > self.v0_max {
            return bad("v0_min", format!("must be ≤ v0_max = {}", self.v0_max));
        }
        for (k, v) in [("sigma_pen", self.sigma_pen), ("dt_scan", self.dt_scan)] {
            if !(v.is_finite() && v > 0.0) {
                return bad(k, format!("must be finite and > 0, got {v}"));
            }
        }
        if let Some(v) = self.v0_init
            && !(v.is_finite() && v >= 0.0)
        {
            return bad("v0_init", format!("must be finite and ≥ 0, got {v}"));
        }
        if let Some(m) = self.m_bad
            && !(0.0..=1.0).contains(&m)
        {
            return bad("m_bad", format!("must be in [0, 1], got {m}"));
        }
        Ok(())
    }
}
