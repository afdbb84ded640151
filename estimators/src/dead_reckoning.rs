//! Dead reckoning (`dead_reckoning`, docs/estimators.md#dead-reckoning): integrate the noisy controls, ignore observations.

use crate::{Estimator, EstimatorContext};
use nalgebra::Matrix3;
use swarmslam_core::{MotionModel, Pose2, PoseEstimate, Real, SensorFrame};

/// Integrates odometry with the filter-form motion model and propagates a first-order covariance
/// `P ← G_x P G_xᵀ + G_u Q G_uᵀ` with the scenario's control noise as Q.
#[derive(Clone, Debug)]
pub struct DeadReckoning {
    motion: MotionModel,
    pose: Pose2,
    cov: Matrix3<Real>,
    noise: crate::ControlNoise,
}

impl DeadReckoning {
    /// Starts at the context's initial pose with zero covariance.
    pub fn new(ctx: &EstimatorContext) -> Self {
        Self {
            motion: ctx.motion,
            pose: ctx.initial_pose,
            cov: Matrix3::zeros(),
            noise: ctx.control_noise,
        }
    }
}

impl Estimator for DeadReckoning {
    fn step(&mut self, frame: &SensorFrame) {
        let u = frame.control;
        let gx = self.motion.jacobian_state(&self.pose, &u, frame.dt);
        let gu = self.motion.jacobian_control(&self.pose, &u, frame.dt);
        let n = &self.noise;
        let sv = n.sigma_v + n.k_v * u.v.abs();
        let sw = n.sigma_w + n.k_w * u.w.abs() + n.k_wv * u.v.abs();
        let q = nalgebra::Matrix2::new(sv * sv, 0.0, 0.0, sw * sw);
        self.cov = gx * self.cov * gx.transpose() + gu * q * gu.transpose();
        self.cov = 0.5 * (self.cov + self.cov.transpose());
        self.pose = self.motion.predict(&self.pose, &u, frame.dt);
    }

    fn pose(&self) -> PoseEstimate {
        PoseEstimate {
            pose: self.pose,
            cov: self.cov,
        }
    }
}
