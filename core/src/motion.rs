//! Filter-form motion models with their Jacobians (docs/models.md#bicycle-model, docs/models.md#unicycle-and-differential-drive).
//!
//! The same formulas drive the simulator's `truth = "kinematic"` mode, so a kinematic-truth run with
//! zero noise and an estimator using this model agree exactly.

use crate::{Control, Pose2, Real, wrap_angle};
use nalgebra::{Matrix3, Matrix3x2};
use serde::{Deserialize, Serialize};

/// The prediction model an estimator uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum MotionModel {
    /// Bailey's car-like vehicle, front-axle reference; control `(V, G)` = (speed m/s, steer rad).
    Bicycle {
        /// Wheelbase WB, metres.
        wheelbase: Real,
    },
    /// Unicycle / differential drive, midpoint integration (D3); control `(v, ω)`.
    Unicycle,
}

impl MotionModel {
    /// Advances `pose` by control `u` held for `dt` seconds.
    #[inline]
    pub fn predict(&self, pose: &Pose2, u: &Control, dt: Real) -> Pose2 {
        match *self {
            MotionModel::Bicycle { wheelbase } => {
                let a = u.w + pose.theta;
                Pose2 {
                    x: pose.x + u.v * dt * a.cos(),
                    y: pose.y + u.v * dt * a.sin(),
                    theta: wrap_angle(pose.theta + u.v * dt * u.w.sin() / wheelbase),
                }
            }
            MotionModel::Unicycle => {
                let tm = pose.theta + u.w * dt / 2.0;
                Pose2 {
                    x: pose.x + u.v * dt * tm.cos(),
                    y: pose.y + u.v * dt * tm.sin(),
                    theta: wrap_angle(pose.theta + u.w * dt),
                }
            }
        }
    }

    /// Jacobian `G_x = ∂f/∂x` of [`Self::predict`] with respect to the pose.
    pub fn jacobian_state(&self, pose: &Pose2, u: &Control, dt: Real) -> Matrix3<Real> {
        let a = match *self {
            MotionModel::Bicycle { .. } => u.w + pose.theta,
            MotionModel::Unicycle => pose.theta + u.w * dt / 2.0,
        };
        let (s, c) = a.sin_cos();
        Matrix3::new(
            1.0,
            0.0,
            -u.v * dt * s,
            0.0,
            1.0,
            u.v * dt * c,
            0.0,
            0.0,
            1.0,
        )
    }

    /// Jacobian `G_u = ∂f/∂u` of [`Self::predict`] with respect to the control `(v, w)`.
    pub fn jacobian_control(&self, pose: &Pose2, u: &Control, dt: Real) -> Matrix3x2<Real> {
        match *self {
            MotionModel::Bicycle { wheelbase } => {
                let (s, c) = (u.w + pose.theta).sin_cos();
                Matrix3x2::new(
                    dt * c,
                    -u.v * dt * s,
                    dt * s,
                    u.v * dt * c,
                    dt * u.w.sin() / wheelbase,
                    u.v * dt * u.w.cos() / wheelbase,
                )
            }
            MotionModel::Unicycle => {
                let (s, c) = (pose.theta + u.w * dt / 2.0).sin_cos();
                Matrix3x2::new(
                    dt * c,
                    -0.5 * u.v * dt * dt * s,
                    dt * s,
                    0.5 * u.v * dt * dt * c,
                    0.0,
                    dt,
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fd_state(m: &MotionModel, p: &Pose2, u: &Control, dt: Real) -> Matrix3<Real> {
        let h = 1e-6;
        let mut j = Matrix3::zeros();
        for k in 0..3 {
            let mut a = [p.x, p.y, p.theta];
            let mut b = a;
            a[k] += h;
            b[k] -= h;
            let fa = m.predict(
                &Pose2 {
                    x: a[0],
                    y: a[1],
                    theta: a[2],
                },
                u,
                dt,
            );
            let fb = m.predict(
                &Pose2 {
                    x: b[0],
                    y: b[1],
                    theta: b[2],
                },
                u,
                dt,
            );
            let d = fa.diff(&fb);
            for r in 0..3 {
                j[(r, k)] = d[r] / (2.0 * h);
            }
        }
        j
    }

    fn fd_control(m: &MotionModel, p: &Pose2, u: &Control, dt: Real) -> Matrix3x2<Real> {
        let h = 1e-6;
        let mut j = Matrix3x2::zeros();
        for k in 0..2 {
            let (mut a, mut b) = (*u, *u);
            if k == 0 {
                a.v += h;
                b.v -= h;
            } else {
                a.w += h;
                b.w -= h;
            }
            let d = m.predict(p, &a, dt).diff(&m.predict(p, &b, dt));
            for r in 0..3 {
                j[(r, k)] = d[r] / (2.0 * h);
            }
        }
        j
    }

    #[test]
    fn jacobians_match_finite_differences_including_near_pi() {
        let models = [
            MotionModel::Bicycle { wheelbase: 4.0 },
            MotionModel::Unicycle,
        ];
        for m in models {
            for theta in [
                0.3,
                std::f64::consts::PI - 1e-3,
                -std::f64::consts::PI + 1e-3,
                std::f64::consts::PI - 1e-4,
            ] {
                let p = Pose2 {
                    x: 1.0,
                    y: -2.0,
                    theta,
                };
                let u = Control::new(3.0, 0.2);
                let dt = 0.1;
                assert!((m.jacobian_state(&p, &u, dt) - fd_state(&m, &p, &u, dt)).norm() < 1e-6);
                assert!(
                    (m.jacobian_control(&p, &u, dt) - fd_control(&m, &p, &u, dt)).norm() < 1e-6
                );
            }
        }
    }
}
