//! FastSLAM 1.0 (`fastslam1`, docs/estimators.md#fastslam1; Montemerlo et al. 2002; *Probabilistic
//! Robotics* Tables 13.1/13.2; Bailey's `fastslam1_sim`).
//!
//! The proposal is the motion model: every particle drives with its own perturbed control
//! `u_i ~ N(u, Q_e)` (Bailey's `SWITCH_PREDICT_NOISE = 1`), and at an observation step its weight
//! gains `log N(ν; 0, S)` for every associated observation (from the prior landmark, docs/estimators.md#landmark-ekf) and
//! `log p0` for every new landmark in `ml` mode.
//!
//! Sensor mount: observations are modelled as `h(x ⊕ l, m)` with `l =
//! EstimatorContext::sensor_offset` (docs/models.md#frames-poses-and-angles, docs/models.md#landmark-detector; [`super::SensorMount`]) in
//! association, weights, landmark updates, initialisation and pruning; a zero offset is the plain
//! model, bit for bit.
//!
//! The filter cycle is `fastslam_core`'s, the per-particle update `fastslam_update`'s.

use super::config::FastSlamConfig;
use super::fastslam_core::FastSlamCore;
use super::fastslam_update::Variant;
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, SensorFrame};

/// The FastSLAM 1.0 estimator. Build it with [`FastSlam1::new`] or through
/// [`crate::EstimatorConfig`] with `kind = "fastslam1"`.
pub struct FastSlam1 {
    core: FastSlamCore,
}

impl FastSlam1 {
    /// Builds the filter for one trial; its RNG is `stream_rng(ctx.trial_seed, &ctx.id)`.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for an invalid `cfg`;
    /// [`EstimatorError::MissingSensor`] if the scenario has no landmark sensor.
    pub fn new(cfg: &FastSlamConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        Ok(Self {
            core: FastSlamCore::new(cfg, ctx, Variant::V1)?,
        })
    }
}

impl Estimator for FastSlam1 {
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
