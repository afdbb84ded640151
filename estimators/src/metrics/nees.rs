//! Normalised estimation error squared (NEES, docs/estimators.md#metrics; Bar-Shalom, Li & Kirubarajan 2001) and its
//! χ² consistency band.

use super::chi_square::chi_square_quantile;
use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use swarmslam_core::{Pose2, PoseEstimate, Real};

/// Added to a pose covariance that is not positive definite (m², m², rad²), docs/estimators.md#metrics.
pub const POSE_REGULARISATION: [Real; 3] = [1e-6, 1e-6, 1e-8];

/// One NEES value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nees {
    /// `ε = eᵀ P⁻¹ e` (NaN if the covariance could not be made positive definite or the error is
    /// not finite).
    pub value: Real,
    /// True if the covariance needed the regularisation (count these events).
    pub regularised: bool,
}

/// Pose NEES (3 dof): `e = (x − x̂, y − ŷ, wrap(θ − θ̂))`, `ε = eᵀ P̄⁻¹ e` through a Cholesky
/// factor. A covariance that is not positive definite gets [`POSE_REGULARISATION`] added.
pub fn pose_nees(truth: &Pose2, estimate: &PoseEstimate) -> Nees {
    let e = Vector3::from(truth.diff(&estimate.pose));
    let reg = Matrix3::from_diagonal(&Vector3::from(POSE_REGULARISATION));
    let sym = 0.5 * (estimate.cov + estimate.cov.transpose());
    quadratic(&e, &sym, &reg)
}

/// Position NEES (2 dof) on the `(x, y)` block of the covariance, regularised with
/// `diag(1e-6, 1e-6)` m² when needed.
pub fn position_nees(truth: &Pose2, estimate: &PoseEstimate) -> Nees {
    let e = Vector2::new(truth.x - estimate.pose.x, truth.y - estimate.pose.y);
    let c = estimate.cov.fixed_view::<2, 2>(0, 0).into_owned();
    let sym: Matrix2<Real> = 0.5 * (c + c.transpose());
    let reg = Matrix2::from_diagonal(&Vector2::new(
        POSE_REGULARISATION[0],
        POSE_REGULARISATION[1],
    ));
    quadratic(&e, &sym, &reg)
}

fn quadratic<const N: usize>(
    e: &nalgebra::SVector<Real, N>,
    p: &nalgebra::SMatrix<Real, N, N>,
    reg: &nalgebra::SMatrix<Real, N, N>,
) -> Nees
where
    nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
{
    if !e.iter().all(|v| v.is_finite()) || !p.iter().all(|v| v.is_finite()) {
        return Nees {
            value: Real::NAN,
            regularised: false,
        };
    }
    let (chol, regularised) = match p.cholesky() {
        Some(c) => (Some(c), false),
        None => ((p + reg).cholesky(), true),
    };
    let value = chol.map_or(Real::NAN, |c| e.dot(&c.solve(e)));
    Nees { value, regularised }
}

/// The two-sided consistency band of the average NEES over `trials` Monte Carlo runs:
/// `[χ²_{α/2}(n M) / M, χ²_{1−α/2}(n M) / M]` with `α = 1 − confidence`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeesBand {
    /// Lower bound (below it the filter is pessimistic).
    pub lower: Real,
    /// Upper bound (above it the filter is overconfident).
    pub upper: Real,
}

impl NeesBand {
    /// The band for state dimension `dof` (3 pose, 2 position), `trials ≥ 1` and a confidence
    /// in (0, 1) (0.95 in docs/estimators.md#metrics). NaN bounds for invalid arguments.
    pub fn new(dof: usize, trials: usize, confidence: Real) -> Self {
        let m = trials as Real;
        let k = (dof * trials) as Real;
        let alpha = 1.0 - confidence;
        Self {
            lower: chi_square_quantile(0.5 * alpha, k) / m,
            upper: chi_square_quantile(1.0 - 0.5 * alpha, k) / m,
        }
    }

    /// Fractions of the values of a series (e.g. `ε̄_k` per evaluation step) above, inside and
    /// below the band. NaN values are counted separately and excluded from the fractions.
    pub fn classify(&self, series: &[Real]) -> BandFractions {
        let (mut above, mut below, mut inside, mut nan) = (0usize, 0usize, 0usize, 0usize);
        for &v in series {
            if v.is_nan() {
                nan += 1;
            } else if v > self.upper {
                above += 1;
            } else if v < self.lower {
                below += 1;
            } else {
                inside += 1;
            }
        }
        let n = (above + below + inside).max(1) as Real;
        BandFractions {
            above: above as Real / n,
            inside: inside as Real / n,
            below: below as Real / n,
            nan,
        }
    }
}

/// Where a NEES series lies relative to a [`NeesBand`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandFractions {
    /// Fraction above the upper bound (overconfident).
    pub above: Real,
    /// Fraction inside the band.
    pub inside: Real,
    /// Fraction below the lower bound (pessimistic).
    pub below: Real,
    /// Number of NaN values left out.
    pub nan: usize,
}

/// The average NEES per step over trials, `ε̄_k = (1/M) Σ_m ε_{k,m}`; `trials[m][k]`. Steps that
/// not every trial reached are averaged over the trials that did.
pub fn average_over_trials(trials: &[Vec<Real>]) -> Vec<Real> {
    let len = trials.iter().map(Vec::len).max().unwrap_or(0);
    (0..len)
        .map(|k| {
            let (s, n) = trials
                .iter()
                .filter_map(|t| t.get(k))
                .fold((0.0, 0usize), |(s, n), &v| (s + v, n + 1));
            s / n as Real
        })
        .collect()
}
