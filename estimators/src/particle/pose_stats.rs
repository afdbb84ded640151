//! Weighted pose mean and covariance of a particle set (docs/models.md#frames-poses-and-angles, docs/estimators.md#what-a-particle-filter-reports).

use nalgebra::{Matrix3, Vector3};
use swarmslam_core::{Pose2, Real, wrap_angle};

/// The weighted mean pose and covariance of a particle set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseMoments {
    /// `x̄ = (Σ w̃ x, Σ w̃ y, atan2(Σ w̃ sin θ, Σ w̃ cos θ))`.
    pub mean: Pose2,
    /// `P̄ = Σ w̃ (e eᵀ + P_i)` with `e = (x − x̄, y − ȳ, wrap(θ − θ̄))`, symmetrised; m², m·rad, rad².
    pub cov: Matrix3<Real>,
}

/// Weighted mean and covariance of `(pose_i, P_i)` with normalised weights `w̃_i`.
///
/// `P_i` is a per-particle pose covariance (FastSLAM 2.0's predicted `P_v,i`; zero for particles that
/// are point hypotheses), so the result is the covariance of the Gaussian mixture. With every
/// `P_i = 0` it is the weighted sample covariance of docs/models.md#frames-poses-and-angles. Weights are used as given.
pub fn weighted_pose_moments<'a>(
    particles: impl Iterator<Item = (&'a Pose2, Option<&'a Matrix3<Real>>)> + Clone,
    weights: &[Real],
) -> PoseMoments {
    let (mut sx, mut sy, mut ss, mut sc) = (0.0, 0.0, 0.0, 0.0);
    for ((p, _), &w) in particles.clone().zip(weights) {
        sx += w * p.x;
        sy += w * p.y;
        let (s, c) = p.theta.sin_cos();
        ss += w * s;
        sc += w * c;
    }
    let mean = Pose2 {
        x: sx,
        y: sy,
        theta: wrap_angle(ss.atan2(sc)),
    };
    let mut cov = Matrix3::zeros();
    for ((p, pc), &w) in particles.zip(weights) {
        if w == 0.0 {
            continue;
        }
        let e = Vector3::new(p.x - mean.x, p.y - mean.y, wrap_angle(p.theta - mean.theta));
        cov += w * (e * e.transpose());
        if let Some(pc) = pc {
            cov += w * pc;
        }
    }
    PoseMoments {
        mean,
        cov: 0.5 * (cov + cov.transpose()),
    }
}
