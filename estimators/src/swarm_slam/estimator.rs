//! [`SwarmFastSlam`]: the estimator behind `pso_fastslam`, `woa_fastslam`, `scso_fastslam` and
//! `iscso_fastslam` (docs/estimators.md#swarm-refined-fastslam).
//!
//! Sensor mount: the FastSLAM core and the swarm fitness both use `h(x ⊕ l, m)` with
//! `l = EstimatorContext::sensor_offset` ([`crate::slam::SensorMount`]).

use super::config::{SwarmBase, SwarmFastSlamConfig, SwarmVariant};
use super::refiner::{SwarmRefiner, SwarmStepReport};
use crate::slam::JointWeight;
use crate::slam::fastslam_core::FastSlamCore;
use crate::slam::fastslam_update::Variant;
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, SensorFrame};

/// A swarm-refined FastSLAM filter: the FastSLAM core (prediction, association, weights, maps,
/// resampling) with the swarm step of docs/estimators.md#swarm-refined-fastslam between association and weighting, and for
/// `iscso_fastslam` LWPO instead of resampling (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
///
/// [`Diagnostics::evaluations`] is the number of fitness evaluations of the last observation
/// step: `N (T + 1)` for PSO (without early stop), WOA and SCSO; `N (T + 1) + Σ_t (1 + S_t)`
/// for ISCSO (Cauchy mutant plus the re-evaluated elites, [`crate::optim::Iscso`]); 0 when the
/// swarm is skipped (no associated landmark) and on prediction-only steps.
pub struct SwarmFastSlam {
    core: FastSlamCore,
    variant: SwarmVariant,
    observed: bool,
}

impl SwarmFastSlam {
    /// Builds the filter for one trial; its RNG is `stream_rng(ctx.trial_seed, &ctx.id)`.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for an invalid `cfg`;
    /// [`EstimatorError::MissingSensor`] if the scenario has no landmark sensor.
    pub fn new(
        cfg: &SwarmFastSlamConfig,
        variant: SwarmVariant,
        ctx: &EstimatorContext,
    ) -> Result<Self, EstimatorError> {
        cfg.validate(variant)?;
        let base = match cfg.swarm.base {
            SwarmBase::Fastslam1 => Variant::V1,
            SwarmBase::Fastslam2 => {
                Variant::V2(cfg.filter.joint_weight.unwrap_or(JointWeight::Auto))
            }
        };
        let hook = SwarmRefiner::new(cfg, variant, cfg.filter.particles)?;
        Ok(Self {
            core: FastSlamCore::with_hook(&cfg.filter, ctx, base, Box::new(hook))?,
            variant,
            observed: false,
        })
    }

    /// Which of the four variants this is.
    pub fn variant(&self) -> SwarmVariant {
        self.variant
    }

    /// What the last observation step's swarm step and LWPO did.
    pub fn last_swarm_step(&self) -> &SwarmStepReport {
        self.core
            .hook()
            .and_then(|h| h.as_any().downcast_ref::<SwarmRefiner>())
            .map(SwarmRefiner::report)
            .expect("a swarm filter always carries its refiner")
    }
}

impl Estimator for SwarmFastSlam {
    fn step(&mut self, frame: &SensorFrame) {
        self.observed = frame.landmarks.as_ref().is_some_and(|o| !o.z.is_empty());
        self.core.step(frame);
    }

    fn pose(&self) -> PoseEstimate {
        self.core.pose()
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        self.core.landmarks()
    }

    fn diagnostics(&self) -> Diagnostics {
        let mut d = self.core.diagnostics();
        if !self.observed {
            d.evaluations = 0;
        }
        let r = self.last_swarm_step();
        d.on_box_face = Some(if self.observed && r.ran { r.on_face } else { 0 });
        d
    }

    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        self.core.particles(out);
    }

    fn swarm(&self, out: &mut Vec<Pose2>) -> usize {
        let r = self.last_swarm_step();
        if !self.observed || !r.ran || r.start_costs.is_empty() {
            return 0;
        }
        out.extend_from_slice(&r.trace);
        r.start_costs.len()
    }
}
