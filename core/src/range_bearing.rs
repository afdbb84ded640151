//! The range–bearing landmark observation model, its Jacobians and inverse (docs/models.md#landmark-detector).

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

/// `h(x ⊕ l, m)`: the observation of a sensor mounted at `mount = (l_x, l_y, l_θ)` in the robot
/// frame of `pose` (docs/models.md#frames-poses-and-angles, docs/models.md#landmark-detector). A zero mount gives [`observe`].
#[inline]
pub fn observe_mounted(pose: &Pose2, mount: &Pose2, landmark: &Point2) -> RangeBearing {
    observe(&pose.compose(mount), landmark)
}

/// Jacobians `(H_x, H_m)` of [`observe_mounted`] with respect to the robot pose and the landmark:
/// `H_x = H_s · ∂(x ⊕ l)/∂x`, where `∂(x ⊕ l)/∂θ = (−sin θ l_x − cos θ l_y, cos θ l_x − sin θ l_y, 1)`
/// (the lever arm of the mount); `H_m` is that of the sensor pose. Undefined (non-finite) when the
/// landmark sits on the sensor.
#[inline]
pub fn jacobians_mounted(
    pose: &Pose2,
    mount: &Pose2,
    landmark: &Point2,
) -> (Matrix2x3<Real>, Matrix2<Real>) {
    let (mut hx, hm) = jacobians(&pose.compose(mount), landmark);
    let (s, c) = pose.theta.sin_cos();
    let ax = -s * mount.x - c * mount.y;
    let ay = c * mount.x - s * mount.y;
    for row in 0..2 {
        hx[(row, 2)] += hx[(row, 0)] * ax + hx[(row, 1)] * ay;
    }
    (hx, hm)
}

/// Inverse of [`observe_mounted`]: the landmark seen at `z` by the sensor mounted at `mount` on a
/// robot at `pose`, and `G_z = ∂m/∂z` (that of [`inverse`] at the sensor pose).
#[inline]
pub fn inverse_mounted(pose: &Pose2, mount: &Pose2, z: &RangeBearing) -> (Point2, Matrix2<Real>) {
    inverse(&pose.compose(mount), z)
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

    #[test]
    fn mounted_model_matches_composition_and_finite_differences() {
        let h = 1e-6;
        let mount = Pose2::new(0.3, -0.2, 0.4);
        for (pose, lm) in [
            (Pose2::new(0.0, 0.0, 0.0), Point2::new(5.0, 1.0)),
            (Pose2::new(1.0, 2.0, 2.7), Point2::new(-4.0, -3.0)),
        ] {
            // Zero mount: the plain model.
            let zero = Pose2::default();
            assert_eq!(observe_mounted(&pose, &zero, &lm), observe(&pose, &lm));
            // The sensor position by hand: p + R(θ) (l_x, l_y).
            let (s, c) = pose.theta.sin_cos();
            let sx = pose.x + c * mount.x - s * mount.y;
            let sy = pose.y + s * mount.x + c * mount.y;
            let z = observe_mounted(&pose, &mount, &lm);
            assert!((z.range - (lm.x - sx).hypot(lm.y - sy)).abs() < 1e-12);
            let b = wrap_angle((lm.y - sy).atan2(lm.x - sx) - pose.theta - mount.theta);
            assert!(wrap_angle(z.bearing - b).abs() < 1e-12);

            let (hx, hm) = jacobians_mounted(&pose, &mount, &lm);
            for k in 0..3 {
                let mut a = [pose.x, pose.y, pose.theta];
                let mut b = a;
                a[k] += h;
                b[k] -= h;
                let pa = Pose2::new(a[0], a[1], a[2]);
                let pb = Pose2::new(b[0], b[1], b[2]);
                let d = innovation(
                    &observe_mounted(&pa, &mount, &lm),
                    &observe_mounted(&pb, &mount, &lm),
                ) / (2.0 * h);
                assert!((d[0] - hx[(0, k)]).abs() < 1e-5 && (d[1] - hx[(1, k)]).abs() < 1e-5);
            }
            for k in 0..2 {
                let (mut a, mut b) = (lm, lm);
                a[k] += h;
                b[k] -= h;
                let d = innovation(
                    &observe_mounted(&pose, &mount, &a),
                    &observe_mounted(&pose, &mount, &b),
                ) / (2.0 * h);
                assert!((d[0] - hm[(0, k)]).abs() < 1e-5 && (d[1] - hm[(1, k)]).abs() < 1e-5);
            }
            let (m, _) = inverse_mounted(&pose, &mount, &z);
            assert!((m - lm).norm() < 1e-12);
        }
    }
}
