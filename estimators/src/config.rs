//! The `[[estimators]]` entries of a scenario: `kind = "..."` plus the kind's parameters.

use crate::grid_slam::{GridScanMatchConfig, GridScanMatchSlam};
use crate::localisation::{Amcl, AmclConfig, DpsoConfig, DpsoTracker, Mcl, MclConfig};
use crate::slam::{
    EkfSlam, EkfSlamConfig, FastSlam1, FastSlam2, FastSlamConfig, SimpleFastSlam,
    SimpleFastSlamConfig,
};
use crate::smoother::{Smoother, SmootherConfig};
use crate::swarm_slam::{SwarmFastSlam, SwarmFastSlamConfig, SwarmVariant};
use crate::{DeadReckoning, Estimator, EstimatorContext, EstimatorError};
use serde::{Deserialize, Serialize};

/// One `[[estimators]]` entry: an optional `id` (default: the kind's name) and the estimator.
///
/// Unknown keys are still rejected: `flatten` hands every key but `id` to [`EstimatorKind`], whose
/// variants deny unknown fields (serde does not support `deny_unknown_fields` next to `flatten`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EstimatorConfig {
    /// Name used in tables, output files and the estimator's RNG stream (default: the kind, e.g.
    /// `fastslam1`). Must be unique within a scenario.
    #[serde(default)]
    pub id: Option<String>,
    /// The estimator and its parameters.
    #[serde(flatten)]
    pub kind: EstimatorKind,
}

/// The estimator kinds, selected by `kind = "..."`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EstimatorKind {
    /// Odometry integration, no observations (docs/estimators.md#baselines).
    DeadReckoning(DeadReckoningConfig),
    /// FastSLAM 1.0 (docs/estimators.md#fastslam1): Rao-Blackwellised particle filter, motion-model proposal.
    Fastslam1(FastSlamConfig),
    /// FastSLAM 2.0 (docs/estimators.md#fastslam2): improved proposal from the current observations.
    Fastslam2(FastSlamConfig),
    /// EKF-SLAM baseline (docs/estimators.md#ekf-slam), known or gated association.
    EkfSlam(EkfSlamConfig),
    /// Monte Carlo localisation against the reference-scan database (docs/estimators.md#mcl, P3 baseline).
    Mcl(MclConfig),
    /// Adaptive Monte Carlo localisation on the occupancy map of the world's static geometry,
    /// after ROS `amcl` (docs/estimators.md#amcl).
    Amcl(AmclConfig),
    /// Dynamic PSO location tracker against the reference-scan database (docs/estimators.md#dpso_tracker, P3).
    DpsoTracker(DpsoConfig),
    /// Grid-based scan-matching SLAM without odometry, PSO or FA matcher (docs/estimators.md#grid_scanmatch_slam, P4).
    GridScanmatchSlam(GridScanMatchConfig),
    /// PSO-FastSLAM (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#pso_fastslam, P0).
    PsoFastslam(SwarmFastSlamConfig),
    /// WOA-FastSLAM (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, P1).
    WoaFastslam(SwarmFastSlamConfig),
    /// SCSO-FastSLAM (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, P1).
    ScsoFastslam(SwarmFastSlamConfig),
    /// ISCSO-FastSLAM (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam, P1): ISCSO swarm step and LWPO instead of resampling.
    IscsoFastslam(SwarmFastSlamConfig),
    /// Simple feature-based FastSLAM (docs/estimators.md#simple_fastslam, P2): FastSLAM 1.0 preset on lidar-extracted landmarks.
    SimpleFastslam(SimpleFastSlamConfig),
    /// The batch-optimal reference (docs/estimators.md#smoother): full-SLAM least squares after the
    /// run, known association; offline.
    Smoother(SmootherConfig),
}

/// `kind = "dead_reckoning"`: no parameters.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeadReckoningConfig {}

impl EstimatorKind {
    /// The kind's identifier as written in scenario files.
    pub fn name(&self) -> &'static str {
        match self {
            EstimatorKind::DeadReckoning(_) => "dead_reckoning",
            EstimatorKind::Fastslam1(_) => "fastslam1",
            EstimatorKind::Fastslam2(_) => "fastslam2",
            EstimatorKind::EkfSlam(_) => "ekf_slam",
            EstimatorKind::Mcl(_) => "mcl",
            EstimatorKind::Amcl(_) => "amcl",
            EstimatorKind::DpsoTracker(_) => "dpso_tracker",
            EstimatorKind::GridScanmatchSlam(_) => "grid_scanmatch_slam",
            EstimatorKind::PsoFastslam(_) => "pso_fastslam",
            EstimatorKind::WoaFastslam(_) => "woa_fastslam",
            EstimatorKind::ScsoFastslam(_) => "scso_fastslam",
            EstimatorKind::IscsoFastslam(_) => "iscso_fastslam",
            EstimatorKind::SimpleFastslam(_) => "simple_fastslam",
            EstimatorKind::Smoother(_) => "smoother",
        }
    }

    /// The occupancy-map resolution this estimator needs, metres per cell (`amcl`), or `None` if
    /// it uses no occupancy map.
    pub fn map_resolution(&self) -> Option<f64> {
        match self {
            EstimatorKind::Amcl(c) => Some(c.map_resolution),
            _ => None,
        }
    }

    /// Whether the kind localises against the reference-scan database of a training round
    /// (`mcl`, `dpso_tracker`).
    pub fn needs_reference_db(&self) -> bool {
        matches!(self, EstimatorKind::Mcl(_) | EstimatorKind::DpsoTracker(_))
    }

    /// Whether the kind is offline: it revises its estimates after the run
    /// ([`crate::Estimator::finish`]), so tables mark it as a reference, not a filter.
    pub fn is_offline(&self) -> bool {
        matches!(self, EstimatorKind::Smoother(_))
    }

    /// Whether the kind works on lidar scans (and so needs `[sensors.lidar]`).
    pub fn needs_lidar(&self) -> bool {
        matches!(
            self,
            EstimatorKind::Amcl(_)
                | EstimatorKind::Mcl(_)
                | EstimatorKind::DpsoTracker(_)
                | EstimatorKind::GridScanmatchSlam(_)
                | EstimatorKind::SimpleFastslam(_)
        )
    }

    /// Every kind with a one-line description (for `swarmslam list`).
    pub fn catalogue() -> &'static [(&'static str, &'static str)] {
        &[
            (
                "dead_reckoning",
                "odometry integration with first-order covariance; ignores observations",
            ),
            (
                "fastslam1",
                "FastSLAM 1.0: particle filter with per-particle landmark EKFs (known/ml/two_gate DA)",
            ),
            (
                "fastslam2",
                "FastSLAM 2.0: improved proposal, joint marginal weight (known/ml/two_gate DA)",
            ),
            (
                "ekf_slam",
                "EKF-SLAM: joint pose-landmark EKF, known or two-gate association",
            ),
            (
                "mcl",
                "Monte Carlo localisation against a reference-scan database (P3 baseline)",
            ),
            (
                "amcl",
                "adaptive MCL on the floor plan's occupancy map (ROS amcl: likelihood field, KLD)",
            ),
            (
                "dpso_tracker",
                "dynamic PSO location tracker against a reference-scan database (P3)",
            ),
            (
                "grid_scanmatch_slam",
                "binary-grid scan-matching SLAM without odometry, PSO or FA matcher (P4)",
            ),
            (
                "pso_fastslam",
                "PSO-FastSLAM: FastSLAM 1.0 with a PSO pose refinement before weighting (P0)",
            ),
            (
                "woa_fastslam",
                "WOA-FastSLAM: FastSLAM 1.0 with a whale-optimisation pose refinement (P1)",
            ),
            (
                "scso_fastslam",
                "SCSO-FastSLAM: FastSLAM 1.0 with a sand-cat-swarm pose refinement (P1)",
            ),
            (
                "iscso_fastslam",
                "ISCSO-FastSLAM: improved SCSO refinement, low-weight particle optimisation (P1)",
            ),
            (
                "simple_fastslam",
                "FastSLAM 1.0 preset with ML association on landmarks extracted from lidar scans (P2)",
            ),
            (
                "smoother",
                "offline reference: full-SLAM least squares (LM, sparse Cholesky) after the run",
            ),
        ]
    }
}

impl EstimatorConfig {
    /// A `dead_reckoning` entry.
    pub fn dead_reckoning() -> Self {
        Self {
            id: None,
            kind: EstimatorKind::DeadReckoning(DeadReckoningConfig {}),
        }
    }

    /// The entry's id: `id` if set, else the kind's name.
    pub fn id(&self) -> &str {
        self.id.as_deref().unwrap_or(self.kind.name())
    }

    /// Checks the parameters without building (used by `swarmslam validate`).
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the offending field.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        match &self.kind {
            EstimatorKind::DeadReckoning(_) => Ok(()),
            EstimatorKind::Fastslam1(c) => c.validate(false),
            EstimatorKind::Fastslam2(c) => c.validate(true),
            EstimatorKind::EkfSlam(c) => c.validate(),
            EstimatorKind::Mcl(c) => c.validate(),
            EstimatorKind::Amcl(c) => c.validate(),
            EstimatorKind::DpsoTracker(c) => c.validate(),
            EstimatorKind::GridScanmatchSlam(c) => c.validate(),
            EstimatorKind::PsoFastslam(c) => c.validate(SwarmVariant::Pso),
            EstimatorKind::WoaFastslam(c) => c.validate(SwarmVariant::Woa),
            EstimatorKind::ScsoFastslam(c) => c.validate(SwarmVariant::Scso),
            EstimatorKind::IscsoFastslam(c) => c.validate(SwarmVariant::Iscso),
            EstimatorKind::SimpleFastslam(c) => c.validate(),
            EstimatorKind::Smoother(c) => c.validate(),
        }
    }

    /// Builds the estimator for one trial.
    ///
    /// # Errors
    /// As [`Self::validate`], or [`EstimatorError::MissingSensor`].
    pub fn build(&self, ctx: &EstimatorContext) -> Result<Box<dyn Estimator>, EstimatorError> {
        self.validate()?;
        Ok(match &self.kind {
            EstimatorKind::DeadReckoning(_) => Box::new(DeadReckoning::new(ctx)),
            EstimatorKind::Fastslam1(c) => Box::new(FastSlam1::new(c, ctx)?),
            EstimatorKind::Fastslam2(c) => Box::new(FastSlam2::new(c, ctx)?),
            EstimatorKind::EkfSlam(c) => Box::new(EkfSlam::new(c, ctx)?),
            EstimatorKind::Mcl(c) => Box::new(Mcl::new(c, ctx)?),
            EstimatorKind::Amcl(c) => Box::new(Amcl::new(c, ctx)?),
            EstimatorKind::DpsoTracker(c) => Box::new(DpsoTracker::new(c, ctx)?),
            EstimatorKind::GridScanmatchSlam(c) => Box::new(GridScanMatchSlam::new(c, ctx)?),
            EstimatorKind::PsoFastslam(c) => {
                Box::new(SwarmFastSlam::new(c, SwarmVariant::Pso, ctx)?)
            }
            EstimatorKind::WoaFastslam(c) => {
                Box::new(SwarmFastSlam::new(c, SwarmVariant::Woa, ctx)?)
            }
            EstimatorKind::ScsoFastslam(c) => {
                Box::new(SwarmFastSlam::new(c, SwarmVariant::Scso, ctx)?)
            }
            EstimatorKind::IscsoFastslam(c) => {
                Box::new(SwarmFastSlam::new(c, SwarmVariant::Iscso, ctx)?)
            }
            EstimatorKind::SimpleFastslam(c) => Box::new(SimpleFastSlam::new(c, ctx)?),
            EstimatorKind::Smoother(c) => Box::new(Smoother::new(c, ctx)?),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_parse_with_optional_id_and_reject_unknown_keys() {
        let c: EstimatorConfig = toml::from_str("kind = \"dead_reckoning\"\nid = \"dr\"").unwrap();
        assert_eq!(c.id(), "dr");
        let c: EstimatorConfig = toml::from_str("kind = \"dead_reckoning\"").unwrap();
        assert_eq!(c.id(), "dead_reckoning");
        let e = toml::from_str::<EstimatorConfig>("kind = \"dead_reckoning\"\nparticles = 3")
            .unwrap_err();
        assert!(e.to_string().contains("unknown field"), "{e}");
        let e = toml::from_str::<EstimatorConfig>("kind = \"dead_reckonin\"").unwrap_err();
        assert!(e.to_string().contains("unknown variant"), "{e}");
    }
}
