//! The range–bearing landmark observation model, its Jacobians and inverse (ALGORITHMS.md §1.4).

use crate::{Point2, Pose2, RangeBearing, Real, wrap_angle};
use nalgebra::{Matrix2, Matrix2x3};

/// `h(x, m) = (‖m − p‖, wrap(atan2(dy, dx) − θ))`.
#[inline]
pub fn observe(pose: &Pose2, landmark: &Point2) -> RangeBearing {
    let dx = landmark.x - pose.x;
    let dy = landmark.y - pose.y;
    RangeBearing {
        range: dx.hypot(dy),
        bearing: wrap_angle(dy.atan2(dx) - pose.theta),
    }
}

/// Jacobians `(H_x, H_m)` of [`observe`] with respect to the pose and the landmark (Bailey's
/// `compute_jacobians`). Undefined (non-finite) when the landmark sits on the pose.
#[inline]
pub fn jacobians(pose: &Pose2, landmark: &Point2) -> (Matrix2x3<Real>, Matrix2<Real>) {
    let dx = landmark.x - pose.x;
    let dy = landmark.y - pose.y;
    let q = dx * dx + dy * dy;
    let d = q.sqrt();
    let hx = Matrix2x3::new(-dx / d, -dy / d, 0.0, dy / q, -dx / q, -1.0);
    let hm = Matrix2::new(dx / d, dy / d, -dy / q, dx / q);
    (hx, hm)
}

/// Inverse model: the landmark position seen at `z` from `pose`, and `G_z = ∂m/∂z`
/// (Bailey's `add_feature`; initial covariance is `G_z R G_zᵀ`).
#[inline]
pub fn inverse(pose: &Pose2, z: &RangeBearing) -> (Point2, Matrix2<Real>) {
    let (s, c) = (pose.theta + z.bearing).sin_cos();
    let m = Point2::new(pose.x + z.range * c, pose.y + z.range * s);
    let gz = Matrix2::new(c, -z.range * s, s, z.range * c);
    (m, gz)
}

/// The innovation `z − ẑ` with the bearing wrapped.
#[inline]
pub fn innovation(z: &RangeBearing, predicted: &RangeBearing) -> nalgebra::Vector2<Real> {
    nalgebra::Vector2::new(
        z.range - predicted.range,
        wrap_angle(z.bearing - predicted.bearing),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobians_match_finite_differences_with_bearing_wrap() {
        let h = 1e-6;
        // Landmark almost straight behind: the bearing sits at ±π where wrapping matters.
        for (pose, lm) in [
            (Pose2::new(0.0, 0.0, 0.0), Point2::new(-5.0, 1e-7)),
            (Pose2::new(1.0, 2.0, 0.7), Point2::new(4.0, -3.0)),
            (
                Pose2::new(1.0, 2.0, std::f64::consts::PI - 1e-7),
                Point2::new(6.0, 2.0),
            ),
        ] {
            let (hx, hm) = jacobians(&pose, &lm);
            for k in 0..3 {
                let mut a = [pose.x, pose.y, pose.theta];
                let mut b = a;
                a[k] += h;
                b[k] -= h;
                let za = observe(
                    &Pose2 {
                        x: a[0],
                        y: a[1],
                        theta: a[2],
                    },
                    &lm,
                );
                let zb = observe(
                    &Pose2 {
                        x: b[0],
                        y: b[1],
                        theta: b[2],
                    },
                    &lm,
                );
                let d = innovation(&za, &zb) / (2.0 * h);
                assert!((d[0] - hx[(0, k)]).abs() < 1e-5 && (d[1] - hx[(1, k)]).abs() < 1e-5);
            }
            for k in 0..2 {
                let (mut a, mut b) = (lm, lm);
                a[k] += h;
                b[k] -= h;
                let d = innovation(&observe(&pose, &a), &observe(&pose, &b)) / (2.0 * h);
                assert!((d[0] - hm[(0, k)]).abs() < 1e-5 && (d[1] - hm[(1, k)]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn inverse_round_trips() {
        let pose = Pose2::new(1.0, -1.0, 2.5);
        let lm = Point2::new(-3.0, 4.0);
        let (m, _) = inverse(&pose, &observe(&pose, &lm));
        assert!((m - lm).norm() < 1e-12);
    }
}
