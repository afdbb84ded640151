//! The factors' residuals and Jacobians (docs/estimators.md#smoother).
//!
//! - **Odometry** `to − 1 → to` with measured increment `z`: `e = Log(z⁻¹ ∘ (x_{to−1}⁻¹ ∘ x_to))`,
//!   the SE(2) logarithm of the pose error (GTSAM's `BetweenFactor<Pose2>`; g2o's `EDGE_SE2`
//!   takes the plain `(x, y, θ)` of the same pose error, which agrees to first order), weighted by
//!   the inverse of the factor's covariance.
//! - **Observation** of landmark `m` from `x`: `e = h(x ⊕ l, m) − z`, bearing wrapped, weighted by
//!   `diag(1/σ_r², 1/σ_b²)` (GTSAM's `BearingRangeFactor2D`, components swapped).
//!
//! Jacobians are with respect to additive increments of `(x, y, θ)` and `(m_x, m_y)`.

use super::graph::FactorGraph;
use super::solve::ObservationModel;
use nalgebra::{Matrix2, Matrix3, Vector3};
use swarmslam_core::range_bearing::{jacobians_mounted, observe_mounted};
use swarmslam_core::{Point2, Pose2, Real, wrap_angle};

/// One factor linearised: its residual dimension, cost, `Ωe`, `Ω` and the Jacobians of its two
/// variables (`jac[v][row][col]`; rows beyond `dim` and columns beyond the variable's dimension
/// are zero).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Linearised {
    /// Residual dimension (3 odometry, 2 observation).
    pub dim: usize,
    /// `½ eᵀΩe`.
    pub cost: Real,
    /// `Ωe`.
    pub weighted_error: [Real; 3],
    /// `Ω` (the upper-left `dim × dim` block is used).
    pub omega: Matrix3<Real>,
    jac: [[[Real; 3]; 3]; 2],
}

impl Linearised {
    /// `∂e_row/∂(variable v)_col`.
    #[inline]
    pub fn jacobian(&self, v: usize, row: usize, col: usize) -> Real {
        self.jac[v][row][col]
    }
}

/// Factor `k` (odometry factors first, then observations) linearised at `(poses, landmarks)`.
pub(crate) fn linearise(
    graph: &FactorGraph,
    model: &ObservationModel,
    omega_z: &Matrix2<Real>,
    poses: &[Pose2],
    landmarks: &[Point2],
    k: usize,
) -> Linearised {
    let n_odo = graph.odometry.len();
    if k < n_odo {
        let f = &graph.odometry[k];
        let omega = f
            .cov
            .try_inverse()
            .unwrap_or_else(|| Matrix3::from_element(Real::NAN));
        odometry(&poses[f.to - 1], &poses[f.to], &f.delta, &omega)
    } else {
        let f = &graph.observations[k - n_odo];
        let x = &poses[f.pose];
        let m = &landmarks[f.landmark];
        let zhat = observe_mounted(x, &model.mount, m);
        let e = [
            zhat.range - f.z.range,
            wrap_angle(zhat.bearing - f.z.bearing),
        ];
        let (hx, hm) = jacobians_mounted(x, &model.mount, m);
        let mut jac = [[[0.0; 3]; 3]; 2];
        for row in 0..2 {
            for col in 0..3 {
                jac[0][row][col] = hx[(row, col)];
            }
            for col in 0..2 {
                jac[1][row][col] = hm[(row, col)];
            }
        }
        let we = omega_z * nalgebra::Vector2::new(e[0], e[1]);
        let mut omega = Matrix3::zeros();
        omega.fixed_view_mut::<2, 2>(0, 0).copy_from(omega_z);
        Linearised {
            dim: 2,
            cost: 0.5 * (e[0] * we[0] + e[1] * we[1]),
            weighted_error: [we[0], we[1], 0.0],
            omega,
            jac,
        }
    }
}

/// The odometry factor `a → b` with measured increment `z` and information `omega`.
fn odometry(a: &Pose2, b: &Pose2, z: &Pose2, omega: &Matrix3<Real>) -> Linearised {
    let (sa, ca) = a.theta.sin_cos();
    let (sz, cz) = z.theta.sin_cos();
    let (tx, ty) = (b.x - a.x, b.y - a.y);
    // d = a⁻¹ ∘ b
    let dx = ca * tx + sa * ty;
    let dy = -sa * tx + ca * ty;
    // e = z⁻¹ ∘ d
    let (ux, uy) = (dx - z.x, dy - z.y);
    let (ex, ey) = (cz * ux + sz * uy, -sz * ux + cz * uy);
    let phi = wrap_angle(b.theta - a.theta - z.theta);
    // ∂d_t/∂t_a = −R_aᵀ, ∂d_t/∂θ_a = ∂R_aᵀ/∂θ · (t_b − t_a), ∂d_t/∂t_b = R_aᵀ; then R_zᵀ.
    let rz = |v: [Real; 2]| [cz * v[0] + sz * v[1], -sz * v[0] + cz * v[1]];
    let col_xa = rz([-ca, sa]);
    let col_ya = rz([-sa, -ca]);
    let col_ta = rz([-sa * tx + ca * ty, -ca * tx - sa * ty]);
    let col_xb = rz([ca, -sa]);
    let col_yb = rz([sa, ca]);
    let plain = [
        Matrix3::new(
            col_xa[0], col_ya[0], col_ta[0], col_xa[1], col_ya[1], col_ta[1], 0.0, 0.0, -1.0,
        ),
        Matrix3::new(
            col_xb[0], col_yb[0], 0.0, col_xb[1], col_yb[1], 0.0, 0.0, 0.0, 1.0,
        ),
    ];
    // The logarithm: ρ = V(φ)⁻¹ t with V⁻¹ = [[α, φ/2], [−φ/2, α]], α = (φ/2)·cot(φ/2).
    let (alpha, dalpha) = log_coefficients(phi);
    let half = 0.5 * phi;
    let e = Vector3::new(alpha * ex + half * ey, -half * ex + alpha * ey, phi);
    let d_log = Matrix3::new(
        alpha,
        half,
        dalpha * ex + 0.5 * ey,
        -half,
        alpha,
        -0.5 * ex + dalpha * ey,
        0.0,
        0.0,
        1.0,
    );
    let mut jac = [[[0.0; 3]; 3]; 2];
    for (v, p) in plain.iter().enumerate() {
        let j = d_log * p;
        for row in 0..3 {
            for col in 0..3 {
                jac[v][row][col] = j[(row, col)];
            }
        }
    }
    let we = omega * e;
    Linearised {
        dim: 3,
        cost: 0.5 * e.dot(&we),
        weighted_error: [we[0], we[1], we[2]],
        omega: *omega,
        jac,
    }
}

/// `α(φ) = (φ/2)·cot(φ/2)` and `dα/dφ`, by their series near 0.
fn log_coefficients(phi: Real) -> (Real, Real) {
    if phi.abs() < 1e-4 {
        let p2 = phi * phi;
        (1.0 - p2 / 12.0, -phi / 6.0)
    } else {
        let half = 0.5 * phi;
        let (s, c) = half.sin_cos();
        (half * c / s, 0.5 * c / s - 0.5 * half / (s * s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_odometry_error_is_the_se2_logarithm() {
        // GTSAM 4.3's BetweenFactorPose2(z).unwhitenedError for these poses (PyPI wheel),
        // [0.10710778, -0.30759168, 0.75]; the plain (x, y, θ) would be [0.2074, -0.2412, 0.75].
        let a = Pose2::new(1.0, -2.0, 0.7);
        let b = Pose2::new(1.8, -1.1, 1.9);
        let z = Pose2::new(0.9, 0.3, 0.45);
        let e = odometry(&a, &b, &z, &Matrix3::identity()).weighted_error;
        for (got, want) in e.iter().zip([0.10710778, -0.30759168, 0.75]) {
            assert!((got - want).abs() < 1e-8, "{e:?}");
        }
        // Small angles take the series; at its threshold it agrees with the closed form.
        let phi: Real = 0.999e-4;
        let (series, dseries) = log_coefficients(phi);
        let (s, c) = (0.5 * phi).sin_cos();
        let exact = 0.5 * phi * c / s;
        let dexact = 0.5 * c / s - 0.25 * phi / (s * s);
        assert!((series - exact).abs() < 1e-12, "{series} vs {exact}");
        assert!((dseries - dexact).abs() < 1e-9, "{dseries} vs {dexact}");
    }

    #[test]
    fn odometry_jacobians_match_finite_differences() {
        let a = Pose2::new(1.0, -2.0, 0.7);
        let b = Pose2::new(1.8, -1.1, 1.2);
        let z = Pose2::new(0.9, 0.3, 0.45);
        let lin = odometry(&a, &b, &z, &Matrix3::identity());
        let err = |a: &Pose2, b: &Pose2| {
            let l = odometry(a, b, &z, &Matrix3::identity());
            Vector3::from(l.weighted_error)
        };
        let h = 1e-7;
        for v in 0..2 {
            for col in 0..3 {
                let mut d = [0.0; 3];
                d[col] = h;
                let bump = |p: &Pose2| Pose2::new(p.x + d[0], p.y + d[1], p.theta + d[2]);
                let (ap, bp) = if v == 0 { (bump(&a), b) } else { (a, bump(&b)) };
                let numeric = (err(&ap, &bp) - err(&a, &b)) / h;
                for row in 0..3 {
                    let analytic = lin.jacobian(v, row, col);
                    assert!(
                        (numeric[row] - analytic).abs() < 1e-6,
                        "v{v} row{row} col{col}: {} vs {analytic}",
                        numeric[row]
                    );
                }
            }
        }
    }
}
