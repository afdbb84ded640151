//! The sensor mount of the landmark models (docs/models.md#frames-poses-and-angles, docs/models.md#landmark-detector): `h(x ⊕ l, m)`, its
//! Jacobians and inverse, with the mount `l = (l_x, l_y, l_θ)` of `EstimatorContext::sensor_offset`.

use crate::EstimatorContext;
use nalgebra::{Matrix2, Matrix2x3};
use swarmslam_core::{Point2, Pose2, RangeBearing, Real, range_bearing};

/// Where the landmark sensor sits in the robot frame, as used by every landmark estimator.
///
/// Decision: a zero mount (the default, every landmark scenario of docs/models.md#landmark-detector) is stored as `None` and
/// calls the plain [`range_bearing::observe`] / [`range_bearing::jacobians`] /
/// [`range_bearing::inverse`] directly, so results with a zero offset are bit-identical to the
/// unmounted model (composing with a zero pose would re-wrap the heading, which can move a
/// heading of exactly `π` to `−π`). A non-zero mount uses the `_mounted` functions of
/// `swarmslam_core::range_bearing`, whose `H_x` includes the lever arm of the mount.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorMount(Option<Pose2>);

impl SensorMount {
    /// The sensor at the robot's reference point, looking along its heading.
    pub const ZERO: Self = Self(None);

    /// A sensor at `offset` (metres, radians) in the robot frame; an all-zero offset gives
    /// [`Self::ZERO`].
    pub fn new(offset: Pose2) -> Self {
        if offset.x == 0.0 && offset.y == 0.0 && offset.theta == 0.0 {
            Self::ZERO
        } else {
            Self(Some(offset))
        }
    }

    /// The mount of the context's `sensor_offset`.
    pub fn from_context(ctx: &EstimatorContext) -> Self {
        Self::new(ctx.sensor_offset)
    }

    /// The offset `(l_x, l_y, l_θ)` (zero for [`Self::ZERO`]).
    pub fn offset(&self) -> Pose2 {
        self.0.unwrap_or_default()
    }

    /// Whether the sensor sits at the robot's reference point.
    pub fn is_zero(&self) -> bool {
        self.0.is_none()
    }

    /// The sensor pose `x ⊕ l` of a robot at `pose` (`pose` itself for a zero mount).
    #[inline]
    pub fn sensor_pose(&self, pose: &Pose2) -> Pose2 {
        match &self.0 {
            None => *pose,
            Some(l) => pose.compose(l),
        }
    }

    /// `h(x ⊕ l, m)`.
    #[inline]
    pub fn observe(&self, pose: &Pose2, landmark: &Point2) -> RangeBearing {
        match &self.0 {
            None => range_bearing::observe(pose, landmark),
            Some(l) => range_bearing::observe_mounted(pose, l, landmark),
        }
    }

    /// `(H_x, H_m)` of [`Self::observe`] with respect to the robot pose and the landmark.
    #[inline]
    pub fn jacobians(&self, pose: &Pose2, landmark: &Point2) -> (Matrix2x3<Real>, Matrix2<Real>) {
        match &self.0 {
            None => range_bearing::jacobians(pose, landmark),
            Some(l) => range_bearing::jacobians_mounted(pose, l, landmark),
        }
    }

    /// The landmark seen at `z` from a robot at `pose`, and `G_z = ∂m/∂z`.
    #[inline]
    pub fn inverse(&self, pose: &Pose2, z: &RangeBearing) -> (Point2, Matrix2<Real>) {
        match &self.0 {
            None => range_bearing::inverse(pose, z),
            Some(l) => range_bearing::inverse_mounted(pose, l, z),
        }
    }

    /// `G_x^g = ∂g/∂x` of the inverse model `g(x, z) = s(x) + r (cos(θ_s + b), sin(θ_s + b))` with
    /// the sensor pose `s(x) = x ⊕ l`: `[[1, 0, −r sin(θ_s + b) + a_x], [0, 1, r cos(θ_s + b) + a_y]]`,
    /// where `(a_x, a_y) = (−sin θ l_x − cos θ l_y, cos θ l_x − sin θ l_y)` is the lever arm.
    pub fn inverse_jacobian_pose(&self, pose: &Pose2, z: &RangeBearing) -> Matrix2x3<Real> {
        match &self.0 {
            None => super::landmark_ekf::inverse_jacobian_pose(pose, z),
            Some(l) => {
                let mut g = super::landmark_ekf::inverse_jacobian_pose(&pose.compose(l), z);
                let (s, c) = pose.theta.sin_cos();
                g[(0, 2)] += -s * l.x - c * l.y;
                g[(1, 2)] += c * l.x - s * l.y;
                g
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_mount_is_the_plain_model_and_inverse_jacobian_matches_finite_differences() {
        let pose = Pose2::new(1.0, -2.0, 2.9);
        let z = RangeBearing {
            range: 4.0,
            bearing: 0.6,
        };
        assert!(SensorMount::new(Pose2::default()).is_zero());
        assert_eq!(
            SensorMount::ZERO.inverse_jacobian_pose(&pose, &z),
            super::super::landmark_ekf::inverse_jacobian_pose(&pose, &z)
        );
        let mount = SensorMount::new(Pose2::new(0.4, -0.3, 0.2));
        let g = mount.inverse_jacobian_pose(&pose, &z);
        let h = 1e-6;
        for k in 0..3 {
            let mut a = [pose.x, pose.y, pose.theta];
            let mut b = a;
            a[k] += h;
            b[k] -= h;
            let ma = mount.inverse(&Pose2::new(a[0], a[1], a[2]), &z).0;
            let mb = mount.inverse(&Pose2::new(b[0], b[1], b[2]), &z).0;
            let d = (ma - mb) / (2.0 * h);
            assert!((d[0] - g[(0, k)]).abs() < 1e-6 && (d[1] - g[(1, k)]).abs() < 1e-6);
        }
    }
}
