//! Control inputs as the estimators receive them.

use crate::Real;
use serde::{Deserialize, Serialize};

/// One control or odometry input `u = (v, w)`, held for one control step.
///
/// `v` is the forward speed in m/s. `w` is the second input of the robot's [`crate::MotionModel`]:
/// the steering angle G in radians for [`crate::MotionModel::Bicycle`], the yaw rate ω in rad/s for
/// [`crate::MotionModel::Unicycle`]. The meaning is fixed by the scenario's robot, not by this type.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Control {
    /// Forward speed, m/s.
    pub v: Real,
    /// Steering angle (rad) or yaw rate (rad/s), depending on the motion model.
    pub w: Real,
}

impl Control {
    /// A control `(v, w)`.
    #[inline]
    pub const fn new(v: Real, w: Real) -> Self {
        Self { v, w }
    }

    /// True if both components are finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.v.is_finite() && self.w.is_finite()
    }
}
