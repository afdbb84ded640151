//! FastSLAM 2.0 (`fastslam2`, docs/estimators.md#fastslam2 and D13; Montemerlo et al. 2003;
//! *Probabilistic Robotics* Table 13.3; Bailey's `fastslam2_sim`).
//!
//! Each particle propagates its mean with the measured control and accumulates the predicted
//! pose covariance `P_v`. At an observation step with associated landmarks it
//!
//! 1. adds the joint marginal log-likelihood `log N(ν; 0, H_X P_v H_Xᵀ + blockdiag(S_f,j))` at
//!    the predicted mean (or, above 20 observations with `joint_weight = "auto"`, the sum of the
//!    per-landmark marginals);
//! 2. refines the pose with a sequential Kalman update, re-linearised after each landmark;
//! 3. samples its new pose from the resulting Gaussian and resets `P_v`;
//! 4. updates the observed landmarks at the sampled pose and adds new ones.
//!
//! Decision: the pose covariance of step 2 is updated in Joseph form
//! `P ← (I − K H_x) P (I − K H_x)ᵀ + K S_f Kᵀ` (algebraically equal to `(I − K H_x) P`, but it
//! stays symmetric positive semi-definite under rounding).
//!
//! Sensor mount: `h(x ⊕ l, m)` with `l = EstimatorContext::sensor_offset` ([`super::SensorMount`]);
//! the proposal's `H_x` includes the mount's lever arm. A zero offset is the plain model, bit for
//! bit.
//!
//! The filter cycle is `fastslam_core`'s, steps 1–4 are `fastslam_update`'s.

use super::config::FastSlamConfig;
use super::fastslam_core::FastSlamCore;
use super::fastslam_update::Variant;
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, SensorFrame};

/// The FastSLAM 2.0 estimator. Build it with [`FastSlam2::new`] or through
/// [`crate::EstimatorConfig`] with `kind = "fastslam2"`.
pub struct FastSlam2 {
    core: FastSlamCore,
}

impl FastSlam2 {
    /// Builds the filter for one trial; its RNG is `stream_rng(ctx.trial_seed, &ctx.id)`.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for an invalid `cfg`;
    /// [`EstimatorError::MissingSensor`] if the scenario has no landmark sensor.
    pub fn new(cfg: &FastSlamConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        let joint = cfg.joint_weight.unwrap_or_default();
        Ok(Self {
            core: FastSlamCore::new(cfg, ctx, Variant::V2(joint))?,
        })
    }
}

impl Estimator for FastSlam2 {
    fn step(&mut self, frame: &SensorFrame) {
        self.core.step(frame);
    }

    fn pose(&self) -> PoseEstimate {
        self.core.pose()
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        self.core.landmarks()
    }

    fn landmarks_into(&self, out: &mut Vec<LandmarkEstimate>) {
        self.core.landmarks_into(out);
    }

    fn diagnostics(&self) -> Diagnostics {
        self.core.diagnostics()
    }

    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        self.core.particles(out);
    }
}
