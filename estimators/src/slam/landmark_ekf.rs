//! The 2-D landmark EKF inside a particle (docs/estimators.md#landmark-ekf) and landmark initialisation by the inverse
//! observation model (docs/models.md#landmark-detector).

use super::gaussian::Chol2;
use super::landmark_map::Positioned;
use super::sensor_mount::SensorMount;
use nalgebra::{Matrix2, Matrix2x3, Vector2};
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, RangeBearing, Real, range_bearing};

/// One landmark of a particle's map: a Gaussian `N(mean, cov)` plus bookkeeping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Landmark {
    /// Mean position, metres.
    pub mean: Point2,
    /// 2×2 covariance, m².
    pub cov: Matrix2<Real>,
    /// The true id, in known data association only.
    pub id: Option<u32>,
    /// The existence counter of docs/estimators.md#data-association's optional pruning (+1 when associated, −1 when visible but
    /// not associated; deleted below 0).
    pub counter: i32,
}

impl Positioned for Landmark {
    fn position(&self) -> [Real; 2] {
        [self.mean.x, self.mean.y]
    }
}

impl Landmark {
    /// Initialises a landmark from observation `z` at `pose` by a sensor at `mount` (Bailey's
    /// `add_feature`): `m = g(x ⊕ l, z)`, `Σ₀ = G_z R_e G_zᵀ`. The counter starts at 1.
    pub fn from_observation(
        pose: &Pose2,
        mount: &SensorMount,
        z: &RangeBearing,
        r: &Matrix2<Real>,
        id: Option<u32>,
    ) -> Self {
        let (mean, gz) = mount.inverse(pose, z);
        let cov = gz * r * gz.transpose();
        Self {
            mean,
            cov: ensure_positive_definite(0.5 * (cov + cov.transpose())),
            id,
            counter: 1,
        }
    }

    /// As a reported [`LandmarkEstimate`].
    pub fn estimate(&self) -> LandmarkEstimate {
        LandmarkEstimate {
            id: self.id,
            mean: self.mean,
            cov: self.cov,
        }
    }
}

/// The linearised observation of one landmark from one pose: innovation, Jacobians and the
/// innovation covariance `S = H_m Σ H_mᵀ + R_e` (plus, for FastSLAM 2.0, `H_x P_v H_xᵀ`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearised {
    /// `ν = z − h(x, μ)`, bearing wrapped.
    pub nu: Vector2<Real>,
    /// `H_x = ∂h/∂x`.
    pub hx: Matrix2x3<Real>,
    /// `H_m = ∂h/∂m`.
    pub hm: Matrix2<Real>,
    /// Innovation covariance of the landmark alone, `H_m Σ H_mᵀ + R_e`.
    pub s: Matrix2<Real>,
}

impl Linearised {
    /// Linearises `h(x ⊕ l, m)` (sensor at `mount`) at `(pose, landmark.mean)` for observation `z`.
    pub fn new(
        pose: &Pose2,
        mount: &SensorMount,
        lm: &Landmark,
        z: &RangeBearing,
        r: &Matrix2<Real>,
    ) -> Self {
        let zhat = mount.observe(pose, &lm.mean);
        let (hx, hm) = mount.jacobians(pose, &lm.mean);
        let s = hm * lm.cov * hm.transpose() + r;
        Self {
            nu: range_bearing::innovation(z, &zhat),
            hx,
            hm,
            s: 0.5 * (s + s.transpose()),
        }
    }
}

/// EKF update of a landmark from observation `z` at `pose` by a sensor at `mount` (docs/estimators.md#landmark-ekf), Joseph
/// form, symmetrised.
///
/// Returns `log N(ν; 0, S)` computed from the prior, or `−∞` if `S` cannot be factored (the
/// landmark is then left unchanged).
pub fn update_landmark(
    lm: &mut Landmark,
    pose: &Pose2,
    mount: &SensorMount,
    z: &RangeBearing,
    r: &Matrix2<Real>,
) -> Real {
    let lin = Linearised::new(pose, mount, lm, z, r);
    let Some(chol) = Chol2::new(&lin.s) else {
        return Real::NEG_INFINITY;
    };
    apply_update(lm, &lin, &chol, r);
    chol.log_density(&lin.nu)
}

/// Applies the EKF update for a linearisation whose `S` has been factored.
///
/// `K = Σ H_mᵀ S⁻¹`, `μ ← μ + K ν`, `Σ ← (I − K H_m) Σ (I − K H_m)ᵀ + K R_e Kᵀ` (docs/estimators.md#landmark-ekf).
///
/// Decision (numerical safeguard): the Joseph form is exact for any gain, but it cancels
/// catastrophically when `‖K H_m‖ ≫ 1`, which happens when both the prior `Σ` and `R_e` are
/// extremely thin in different directions (e.g. a filter `σ_r = 1e-6 m` against a bearing spread
/// `r σ_b` of metres: condition numbers ~1e13, gains ~1e4). The result can then be indefinite
/// with a thin-direction error far larger than the true thin eigenvalue. Whenever the Joseph
/// result is not numerically positive definite, the posterior is recomputed in the algebraically
/// equal information form `Σ⁺ = (Σ⁻¹ + H_mᵀ R_e⁻¹ H_m)⁻¹`, which involves no large gain; if that
/// is unavailable too (singular `Σ` or `R_e`, e.g. a zero-noise filter), the eigenvalue floor of
/// [`ensure_positive_definite`] is applied. Well-conditioned updates never reach the fallback, so
/// they are bit-identical to the plain Joseph form.
pub fn apply_update(lm: &mut Landmark, lin: &Linearised, chol: &Chol2, r: &Matrix2<Real>) {
    let k = lm.cov * lin.hm.transpose() * chol.inverse();
    let mean = lm.mean + k * lin.nu;
    let a = Matrix2::identity() - k * lin.hm;
    let joseph = a * lm.cov * a.transpose() + k * r * k.transpose();
    let mut cov = 0.5 * (joseph + joseph.transpose());
    if Chol2::factor(&cov).is_none() {
        cov = information_posterior(&lm.cov, &lin.hm, r)
            .unwrap_or_else(|| ensure_positive_definite(cov));
    }
    if mean.iter().all(|v| v.is_finite()) && cov.iter().all(|v| v.is_finite()) {
        lm.mean = mean;
        lm.cov = cov;
    }
}

/// The information-form posterior `(Σ⁻¹ + H_mᵀ R_e⁻¹ H_m)⁻¹`, symmetrised; `None` if `Σ` or `R_e`
/// is singular or the result is not positive definite. With 2×2 closed-form inverses it keeps
/// the relative precision of both eigenvalues where the Joseph form cancels.
fn information_posterior(
    sigma: &Matrix2<Real>,
    hm: &Matrix2<Real>,
    r: &Matrix2<Real>,
) -> Option<Matrix2<Real>> {
    let info = sigma.try_inverse()? + hm.transpose() * r.try_inverse()? * hm;
    let post = info.try_inverse()?;
    let post = 0.5 * (post + post.transpose());
    Chol2::factor(&post).map(|_| post)
}

/// Relative eigenvalue floor of [`ensure_positive_definite`]: a landmark covariance keeps a
/// condition number of at most `1 / MIN_RELATIVE_EIGENVALUE`.
pub const MIN_RELATIVE_EIGENVALUE: Real = 1e-12;

/// Returns `cov` unchanged if it is numerically positive definite (a 2×2 Cholesky factor
/// exists); otherwise its eigenvalues are clamped to at least `λ_max · 1e-12` (a covariance that
/// is exactly zero stays zero). Used where a landmark covariance is degenerate by construction
/// (a filter `R_e` with a zero entry gives a rank-1 `Σ₀`) or lost definiteness to rounding.
pub fn ensure_positive_definite(cov: Matrix2<Real>) -> Matrix2<Real> {
    if Chol2::factor(&cov).is_some() || !cov.iter().all(|v| v.is_finite()) {
        return cov;
    }
    let eig = cov.symmetric_eigen();
    let floor = eig.eigenvalues.max().max(0.0) * MIN_RELATIVE_EIGENVALUE;
    let d = eig.eigenvalues.map(|l| l.max(floor));
    let out = eig.eigenvectors * Matrix2::from_diagonal(&d) * eig.eigenvectors.transpose();
    0.5 * (out + out.transpose())
}

/// `G_x^g = ∂g/∂x` of the inverse model `g(x, z) = (x + r cos(θ + b), y + r sin(θ + b))` (docs/estimators.md#baselines,
/// EKF-SLAM augmentation): `[[1, 0, −r s], [0, 1, r c]]` with `c, s = cos, sin(θ + b)`. The
/// companion `G_z` comes from [`range_bearing::inverse`]. For a sensor mount use
/// [`SensorMount::inverse_jacobian_pose`].
pub fn inverse_jacobian_pose(pose: &Pose2, z: &RangeBearing) -> Matrix2x3<Real> {
    let (s, c) = (pose.theta + z.bearing).sin_cos();
    Matrix2x3::new(1.0, 0.0, -z.range * s, 0.0, 1.0, z.range * c)
}
