//! Gaussian log-densities through Cholesky factors (docs/models.md#frames-poses-and-angles), for 2×2 and stacked innovations.
//!
//! Nothing here forms an explicit inverse of an ill-conditioned matrix or `exp()` of a product of
//! densities. A covariance that is not numerically positive definite is regularised with
//! `δ I`, `δ = JITTER · max(1, tr S / n)`, before giving up; this only triggers for degenerate
//! inputs (zero noise, collapsed covariances) where it keeps the filters finite.

use nalgebra::{Matrix2, Vector2};
use swarmslam_core::Real;

/// Relative diagonal jitter used when a covariance is not positive definite.
pub const JITTER: Real = 1e-12;

/// `ln(2π)`.
pub const LN_2PI: Real = 1.837_877_066_409_345_5;

/// The Cholesky factor `L` of a 2×2 symmetric positive definite matrix (lower triangle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chol2 {
    l11: Real,
    l21: Real,
    l22: Real,
}

impl Chol2 {
    /// Factors `s` (its lower triangle is read), regularising once with jitter if needed.
    /// Returns `None` if `s` is non-finite or still not positive definite.
    pub fn new(s: &Matrix2<Real>) -> Option<Self> {
        Self::try_factor(s).or_else(|| {
            let d = JITTER * (0.5 * (s[(0, 0)] + s[(1, 1)]).abs()).max(1.0);
            Self::try_factor(&(s + Matrix2::identity() * d))
        })
    }

    /// Factors `s` exactly as given (no jitter): `None` unless it is numerically positive
    /// definite. This is the positive-definiteness test of the landmark covariances.
    pub fn factor(s: &Matrix2<Real>) -> Option<Self> {
        Self::try_factor(s)
    }

    fn try_factor(s: &Matrix2<Real>) -> Option<Self> {
        let a = s[(0, 0)];
        if !(a.is_finite() && a > 0.0) {
            return None;
        }
        let l11 = a.sqrt();
        let l21 = s[(1, 0)] / l11;
        let d = s[(1, 1)] - l21 * l21;
        if !(d.is_finite() && d > 0.0 && l21.is_finite()) {
            return None;
        }
        Some(Self {
            l11,
            l21,
            l22: d.sqrt(),
        })
    }

    /// `ln det S`.
    pub fn ln_det(&self) -> Real {
        2.0 * (self.l11 * self.l22).ln()
    }

    /// Solves `L y = v`.
    fn forward(&self, v: &Vector2<Real>) -> Vector2<Real> {
        let y0 = v[0] / self.l11;
        Vector2::new(y0, (v[1] - self.l21 * y0) / self.l22)
    }

    /// Solves `S x = v`.
    pub fn solve(&self, v: &Vector2<Real>) -> Vector2<Real> {
        let y = self.forward(v);
        let x1 = y[1] / self.l22;
        Vector2::new((y[0] - self.l21 * x1) / self.l11, x1)
    }

    /// `S⁻¹` (from the factor; 2×2, well conditioned whenever the factor exists).
    pub fn inverse(&self) -> Matrix2<Real> {
        let c0 = self.solve(&Vector2::new(1.0, 0.0));
        let c1 = self.solve(&Vector2::new(0.0, 1.0));
        let m = Matrix2::from_columns(&[c0, c1]);
        0.5 * (m + m.transpose())
    }

    /// Squared Mahalanobis distance `D² = νᵀ S⁻¹ ν`.
    pub fn mahalanobis2(&self, nu: &Vector2<Real>) -> Real {
        self.forward(nu).norm_squared()
    }

    /// `log N(ν; 0, S) = −½ D² − ½ ln det(2π S)`.
    pub fn log_density(&self, nu: &Vector2<Real>) -> Real {
        -0.5 * self.mahalanobis2(nu) - LN_2PI - 0.5 * self.ln_det()
    }
}

/// In-place Cholesky factorisation of the `n × n` row-major symmetric matrix in `a[..n*n]`
/// (lower triangle read, `L` written to the lower triangle). Returns `ln det` or `None` if not
/// positive definite. Allocates nothing.
pub fn cholesky_in_place(a: &mut [Real], n: usize) -> Option<Real> {
    let mut ln_det = 0.0;
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= a[j * n + k] * a[j * n + k];
        }
        if !(d.is_finite() && d > 0.0) {
            return None;
        }
        let ljj = d.sqrt();
        a[j * n + j] = ljj;
        ln_det += 2.0 * ljj.ln();
        for i in (j + 1)..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / ljj;
        }
    }
    Some(ln_det)
}

/// `log N(ν; 0, S)` for a stacked innovation `ν` (length `n`) and its `n × n` row-major covariance
/// in `s`, which is overwritten by its factor. `y` is scratch of length ≥ `n`. Regularises once with
/// jitter (which needs the original matrix: a copy is kept in `backup`, also scratch, length ≥ n²).
/// Returns `−∞` if the covariance cannot be factored.
pub fn log_density_stacked(
    nu: &[Real],
    s: &mut [Real],
    backup: &mut [Real],
    y: &mut [Real],
) -> Real {
    let n = nu.len();
    backup[..n * n].copy_from_slice(&s[..n * n]);
    let ln_det = match cholesky_in_place(s, n) {
        Some(l) => l,
        None => {
            s[..n * n].copy_from_slice(&backup[..n * n]);
            let tr: Real = (0..n).map(|i| s[i * n + i]).sum::<Real>() / n.max(1) as Real;
            let d = JITTER * tr.abs().max(1.0);
            for i in 0..n {
                s[i * n + i] += d;
            }
            match cholesky_in_place(s, n) {
                Some(l) => l,
                None => return Real::NEG_INFINITY,
            }
        }
    };
    let mut d2 = 0.0;
    for i in 0..n {
        let mut v = nu[i];
        for k in 0..i {
            v -= s[i * n + k] * y[k];
        }
        y[i] = v / s[i * n + i];
        d2 += y[i] * y[i];
    }
    -0.5 * d2 - 0.5 * n as Real * LN_2PI - 0.5 * ln_det
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chol2_matches_direct_formulas() {
        let s = Matrix2::new(2.0, 0.3, 0.3, 0.5);
        let c = Chol2::new(&s).unwrap();
        let nu = Vector2::new(0.4, -0.7);
        let inv = s.try_inverse().unwrap();
        let d2 = (nu.transpose() * inv * nu)[0];
        assert!((c.mahalanobis2(&nu) - d2).abs() < 1e-12);
        assert!((c.ln_det() - s.determinant().ln()).abs() < 1e-12);
        assert!((c.inverse() - inv).norm() < 1e-12);
        assert!((c.solve(&nu) - inv * nu).norm() < 1e-12);
        let mut a = [2.0, 0.3, 0.3, 0.5];
        let (mut b, mut y) = ([0.0; 4], [0.0; 2]);
        let l = log_density_stacked(&[0.4, -0.7], &mut a, &mut b, &mut y);
        assert!((l - c.log_density(&nu)).abs() < 1e-12);
    }
}
