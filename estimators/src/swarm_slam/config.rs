//! Scenario parameters of `pso_fastslam`, `woa_fastslam`, `scso_fastslam` and `iscso_fastslam`
//! (docs/estimators.md#swarm-refined-fastslam).
//!
//! The entry has sub-tables, so that every key is checked (serde cannot reject unknown keys of a
//! flattened struct): `filter` holds the base filter's keys ([`FastSlamConfig`], same names as
//! `fastslam1`), `swarm` the framework's keys, and one table named after the optimiser its
//! parameters. TOML example:
//!
//! ```toml
//! [[estimators]]
//! kind = "iscso_fastslam"
//! filter = { particles = 20 }
//! swarm = { iterations = 10, fitness_cov = "R" }
//! iscso = { cauchy_scale = 1.0 }
//! lwpo = { copy_map = false }
//! ```
//!
//! **Defaults inside a given table.** A table that is present takes its own struct's defaults
//! for the keys it omits: a `filter` table starts from `FastSlamConfig::default()` (100
//! particles; the P1 scenarios set `particles = 20` explicitly), a `pso` table from
//! `PsoConfig::default()` (`v_max_frac = 0.2`, so write `v_max_frac = 0.5` to keep docs/estimators.md#pso_fastslam's clamp
//! at the box half-width). Without a `pso` table PSO-FastSLAM uses docs/estimators.md#pso_fastslam's values, including
//! `v_max_frac = 0.5`.

use crate::EstimatorError;
use crate::optim::{IscsoConfig, OptimiserConfig, PsoConfig, ScsoConfig, WoaConfig};
use crate::slam::FastSlamConfig;
use serde::{Deserialize, Serialize};
use swarmslam_core::Real;

/// Which swarm-refined FastSLAM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SwarmVariant {
    /// `pso_fastslam` (docs/estimators.md#pso_fastslam, P0).
    Pso,
    /// `woa_fastslam` (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, P1).
    Woa,
    /// `scso_fastslam` (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, P1).
    Scso,
    /// `iscso_fastslam` (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, P1): ISCSO and LWPO instead of resampling.
    Iscso,
}

impl SwarmVariant {
    /// The estimator kind's identifier.
    pub fn kind_name(self) -> &'static str {
        match self {
            Self::Pso => "pso_fastslam",
            Self::Woa => "woa_fastslam",
            Self::Scso => "scso_fastslam",
            Self::Iscso => "iscso_fastslam",
        }
    }

    /// The optimiser table's name.
    pub fn optimiser_name(self) -> &'static str {
        match self {
            Self::Pso => "pso",
            Self::Woa => "woa",
            Self::Scso => "scso",
            Self::Iscso => "iscso",
        }
    }
}

/// The covariance `C` of the fitness (`swarm.fitness_cov`, docs/estimators.md#swarm-refined-fastslam decision 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FitnessCov {
    /// `C = S = H_m Σ H_mᵀ + R_e` (P0 default).
    #[serde(rename = "S", alias = "s")]
    S,
    /// `C = R_e` (P1 default, P1's `exp[−(Z − Z_pre)²/(2R)]`).
    #[serde(rename = "R", alias = "r")]
    R,
}

/// The base filter (`swarm.base`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SwarmBase {
    /// FastSLAM 1.0 (default for all four, docs/estimators.md#pso_fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
    #[default]
    Fastslam1,
    /// FastSLAM 2.0 (ablation).
    Fastslam2,
}

/// Where the swarm step's search box is centred (`swarm.box_centre`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoxCentre {
    /// One box for all particles, centred on the weighted mean of the predicted particles, each
    /// individual starting at its particle's offset from it (the papers' reading, default).
    #[default]
    Shared,
    /// Each individual searches offsets from its own particle's predicted pose, all starting at
    /// zero, in a box of `k_b` times the cloud's standard deviation (clamped as the shared one):
    /// a particle can move by at most that much, so the swarm cannot gather the set on one pose.
    Particle,
}

/// How a particle's new pose is drawn after the swarm step (`swarm.proposal`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Proposal {
    /// The individual's personal best is written back as the particle's pose, and the weight is
    /// the likelihood there (the papers' reading, default).
    #[default]
    Mode,
    /// A draw from the Laplace approximation around the personal best,
    /// `N(x*, (P⁻¹ + Σ_j H_jᵀ C_j⁻¹ H_j)⁻¹)`, as FastSLAM 2.0 draws around its refined pose, with
    /// the importance weight `p(z | x) p(x | x̄, P) / q(x)`. Needs `fitness_prior = true` and the
    /// FastSLAM 1.0 base.
    Laplace,
}

/// The `swarm` table: the framework of docs/estimators.md#swarm-refined-fastslam.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SwarmParams {
    /// Base filter (default `fastslam1`).
    pub base: SwarmBase,
    /// Iterations T per observation step, ≥ 1 (default 10, D18).
    pub iterations: usize,
    /// Fitness covariance; default `S` for `pso_fastslam`, `R` for the P1 variants.
    pub fitness_cov: Option<FitnessCov>,
    /// Box factor `k_b` on the weighted standard deviation (default 3).
    pub k_b: Real,
    /// Lower clamp of the box half-widths `(x m, y m, θ rad)` (default `(0.05, 0.05, 0.01)`).
    pub b_min: [Real; 3],
    /// Upper clamp of the box half-widths `(x m, y m, θ rad)` (default `(2, 2, 0.35)`).
    pub b_max: [Real; 3],
    /// Write each individual's personal best back to its particle (default true, docs/estimators.md#swarm-refined-fastslam decision
    /// 6); false writes the final swarm position (ablation).
    pub pbest_write_back: bool,
    /// Stop the swarm early when the best log-likelihood improves by less than
    /// `early_stop_tol` for `early_stop_patience` consecutive iterations. Default: on for
    /// `pso_fastslam` (docs/estimators.md#pso_fastslam), off for the P1 variants.
    pub early_stop: Option<bool>,
    /// Early-stop tolerance in log-likelihood (default 1e-3).
    pub early_stop_tol: Real,
    /// Early-stop patience in iterations (default 3).
    pub early_stop_patience: usize,
    /// Where the search box is centred (default `shared`, the papers' reading).
    pub box_centre: BoxCentre,
    /// Add the motion prior's log-density `ln N(x; x̄_i, P_i)` to each individual's fitness, so
    /// that it seeks the mode of the optimal proposal `p(z | x) p(x | x_{k−1}, u)` rather than of
    /// the scan alone (default false, the papers' reading). `x̄_i` is the noise-free prediction
    /// since the particle's last observation step and `P_i` the motion covariance propagated
    /// since then.
    pub fitness_prior: bool,
    /// How the new pose is drawn (default `mode`, the papers' reading).
    pub proposal: Proposal,
}

impl Default for SwarmParams {
    fn default() -> Self {
        Self {
            base: SwarmBase::Fastslam1,
            iterations: 10,
            fitness_cov: None,
            k_b: 3.0,
            b_min: [0.05, 0.05, 0.01],
            b_max: [2.0, 2.0, 0.35],
            pbest_write_back: true,
            early_stop: None,
            early_stop_tol: 1e-3,
            early_stop_patience: 3,
            box_centre: BoxCentre::Shared,
            fitness_prior: false,
            proposal: Proposal::Mode,
        }
    }
}

/// The `lwpo` table (`iscso_fastslam` only, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LwpoConfig {
    /// The low-weight particles also take the map of their high-weight partner (default false).
    pub copy_map: bool,
}

/// `kind = "pso_fastslam" | "woa_fastslam" | "scso_fastslam" | "iscso_fastslam"`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SwarmFastSlamConfig {
    /// The base filter's keys (as `fastslam1`; `joint_weight` only with `swarm.base =
    /// "fastslam2"`).
    pub filter: FastSlamConfig,
    /// The framework's keys.
    pub swarm: SwarmParams,
    /// PSO parameters (`pso_fastslam` only); default docs/estimators.md#pso_fastslam's (`v_max_frac = 0.5`).
    pub pso: Option<PsoConfig>,
    /// WOA parameters (`woa_fastslam` only).
    pub woa: Option<WoaConfig>,
    /// SCSO parameters (`scso_fastslam` only).
    pub scso: Option<ScsoConfig>,
    /// ISCSO parameters (`iscso_fastslam` only).
    pub iscso: Option<IscsoConfig>,
    /// LWPO parameters (`iscso_fastslam` only).
    pub lwpo: Option<LwpoConfig>,
}

fn invalid(field: &str, message: impl Into<String>) -> EstimatorError {
    EstimatorError::InvalidParameter {
        field: field.to_string(),
        message: message.into(),
    }
}

impl SwarmFastSlamConfig {
    /// The fitness covariance of `variant` (explicit or the paper's default).
    pub fn fitness_cov(&self, variant: SwarmVariant) -> FitnessCov {
        self.swarm.fitness_cov.unwrap_or(match variant {
            SwarmVariant::Pso => FitnessCov::S,
            _ => FitnessCov::R,
        })
    }

    /// Whether early stopping is on for `variant`.
    pub fn early_stop(&self, variant: SwarmVariant) -> bool {
        self.swarm
            .early_stop
            .unwrap_or(variant == SwarmVariant::Pso)
    }

    /// The optimiser of `variant` with its parameters (defaults as documented above).
    pub fn optimiser(&self, variant: SwarmVariant) -> OptimiserConfig {
        match variant {
            SwarmVariant::Pso => OptimiserConfig::Pso(self.pso.clone().unwrap_or(PsoConfig {
                v_max_frac: 0.5,
                ..PsoConfig::default()
            })),
            SwarmVariant::Woa => OptimiserConfig::Woa(self.woa.clone().unwrap_or_default()),
            SwarmVariant::Scso => OptimiserConfig::Scso(self.scso.clone().unwrap_or_default()),
            SwarmVariant::Iscso => OptimiserConfig::Iscso(self.iscso.clone().unwrap_or_default()),
        }
    }

    /// Checks every parameter for `variant`.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key (`swarm.k_b`, `pso.w`, `woa`, …).
    pub fn validate(&self, variant: SwarmVariant) -> Result<(), EstimatorError> {
        self.filter
            .validate(self.swarm.base == SwarmBase::Fastslam2)?;
        let s = &self.swarm;
        if s.iterations == 0 {
            return Err(invalid("swarm.iterations", "must be at least 1"));
        }
        if !(s.k_b.is_finite() && s.k_b >= 0.0) {
            return Err(invalid(
                "swarm.k_b",
                format!("must be finite and ≥ 0, got {}", s.k_b),
            ));
        }
        for d in 0..3 {
            let (lo, hi) = (s.b_min[d], s.b_max[d]);
            if !(lo.is_finite() && lo > 0.0) {
                return Err(invalid(
                    "swarm.b_min",
                    format!("must be finite and > 0, got {lo}"),
                ));
            }
            if !(hi.is_finite() && hi >= lo) {
                return Err(invalid(
                    "swarm.b_max",
                    format!("must be finite and ≥ b_min ({lo}), got {hi}"),
                ));
            }
        }
        if !(s.early_stop_tol.is_finite() && s.early_stop_tol >= 0.0) {
            return Err(invalid(
                "swarm.early_stop_tol",
                format!("must be finite and ≥ 0, got {}", s.early_stop_tol),
            ));
        }
        if s.early_stop_patience == 0 {
            return Err(invalid("swarm.early_stop_patience", "must be at least 1"));
        }
        if s.proposal == Proposal::Laplace {
            if !s.fitness_prior {
                return Err(invalid(
                    "swarm.proposal",
                    "\"laplace\" draws around the mode of the optimal proposal: it needs \
                     swarm.fitness_prior = true",
                ));
            }
            if s.base != SwarmBase::Fastslam1 {
                return Err(invalid(
                    "swarm.proposal",
                    "\"laplace\" needs swarm.base = \"fastslam1\" (FastSLAM 2.0 draws its own \
                     proposal)",
                ));
            }
        }
        let tables = [
            ("pso", self.pso.is_some(), SwarmVariant::Pso),
            ("woa", self.woa.is_some(), SwarmVariant::Woa),
            ("scso", self.scso.is_some(), SwarmVariant::Scso),
            ("iscso", self.iscso.is_some(), SwarmVariant::Iscso),
            ("lwpo", self.lwpo.is_some(), SwarmVariant::Iscso),
        ];
        for (name, present, owner) in tables {
            if present && owner != variant {
                return Err(invalid(
                    name,
                    format!(
                        "only {} reads this table (this entry is {})",
                        owner.kind_name(),
                        variant.kind_name()
                    ),
                ));
            }
        }
        self.optimiser(variant).validate().map_err(|e| match e {
            crate::optim::OptimError::InvalidParameter { field, message } => {
                invalid(&field, message)
            }
            other => invalid(variant.optimiser_name(), other.to_string()),
        })
    }
}
