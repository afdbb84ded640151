//! The 2-D landmark EKF inside a particle (§1.8) and landmark initialisation by the inverse
//! observation model (§1.4).

use super::gaussian::Chol2;
use super::landmark_map::Positioned;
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
    /// The existence counter of §1.9's optional pruning (+1 when associated, −1 when visible but
    /// not associated; deleted below 0).
    pub counter: i32,
}

impl Positioned for Landmark {
    fn position(&self) -> [Real; 2] {
        [self.mean.x, self.mean.y]
    }
}

impl Landmark {
    /// Initialises a landmark from observation `z` at `pose` (Bailey's `add_feature`):
    /// `m = g(x, z)`, `Σ₀ = G_z R_e G_zᵀ`. The counter starts at 1.
    pub fn from_observation(
        pose: &Pose2,
        z: &RangeBearing,
        r: &Matrix2<Real>,
        id: Option<u32>,
    ) -> Self {
        let (mean, gz) = range_bearing::inverse(pose, z);
        let cov = gz * r * gz.transpose();
        Self {
            mean,
            cov: 0.5 * (cov + cov.transpose()),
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
    /// Linearises `h` at `(pose, landmark.mean)` for observation `z`.
    pub fn new(pose: &Pose2, lm: &Landmark, z: &RangeBearing, r: &Matrix2<Real>) -> Self {
        let zhat = range_bearing::observe(pose, &lm.mean);
        let (hx, hm) = range_bearing::jacobians(pose, &lm.mean);
        let s = hm * lm.cov * hm.transpose() + r;
        Self {
            nu: range_bearing::innovation(z, &zhat),
            hx,
            hm,
            s: 0.5 * (s + s.transpose()),
        }
    }
}

/// EKF update of a landmark from observation `z` at `pose` (§1.8), Joseph form, symmetrised.
///
/// Returns `log N(ν; 0, S)` computed from the prior, or `−∞` if `S` cannot be factored (the
/// landmark is then left unchanged).
pub fn update_landmark(
    lm: &mut Landmark,
    pose: &Pose2,
    z: &RangeBearing,
    r: &Matrix2<Real>,
) -> Real {
    let lin = Linearised::new(pose, lm, z, r);
    let Some(chol) = Chol2::new(&lin.s) else {
        return Real::NEG_INFINITY;
    };
    apply_update(lm, &lin, &chol, r);
    chol.log_density(&lin.nu)
}

/// Applies the EKF update for a linearisation whose `S` has been factored.
///
/// `K = Σ H_mᵀ S⁻¹`, `μ ← μ + K ν`, `Σ ← (I − K H_m) Σ (I − K H_m)ᵀ + K R_e Kᵀ`.
pub fn apply_update(lm: &mut Landmark, lin: &Linearised, chol: &Chol2, r: &Matrix2<Real>) {
    let k = lm.cov * lin.hm.transpose() * chol.inverse();
    let mean = lm.mean + k * lin.nu;
    let a = Matrix2::identity() - k * lin.hm;
    let cov = a * lm.cov * a.transpose() + k * r * k.transpose();
    if mean.iter().all(|v| v.is_finite()) && cov.iter().all(|v| v.is_finite()) {
        lm.mean = mean;
        lm.cov = 0.5 * (cov + cov.transpose());
    }
}

/// `G_x^g = ∂g/∂x` of the inverse model `g(x, z) = (x + r cos(θ + b), y + r sin(θ + b))` (§2.0,
/// EKF-SLAM augmentation): `[[1, 0, −r s], [0, 1, r c]]` with `c, s = cos, sin(θ + b)`. The
/// companion `G_z` comes from [`range_bearing::inverse`].
pub fn inverse_jacobian_pose(pose: &Pose2, z: &RangeBearing) -> Matrix2x3<Real> {
    let (s, c) = (pose.theta + z.bearing).sin_cos();
    Matrix2x3::new(1.0, 0.0, -z.range * s, 0.0, 1.0, z.range * c)
}
