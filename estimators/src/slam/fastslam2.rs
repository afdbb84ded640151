//! FastSLAM 2.0 (`fastslam2`, docs/estimators.md#fastslam2 and D13; Montemerlo et al. 2003;
//! *Probabilistic Robotics* Table 13.3; Bailey's `fastslam2_sim`).
//!
//! Each particle propagates its mean with the measured control and accumulates the predicted
//! pose covariance `P_v`. At an observation step with associated landmarks it
//!
//! 1. adds the joint marginal log-likelihood `log N(ν; 0, H_X P_v H_Xᵀ + blockdiag(S_f,j))` at
//!    the predicted mean (or, above 20 observations with `joint_weight = "auto"`, the sum of the
//!    per-landmark marginals);
//! 2. refines the pose with a sequential Kalman update, re-linearised after each landmark;
//! 3. samples its new pose from the resulting Gaussian and resets `P_v`;
//! 4. updates the observed landmarks at the sampled pose and adds new ones.
//!
//! Decision: the pose covariance of step 2 is updated in Joseph form
//! `P ← (I − K H_x) P (I − K H_x)ᵀ + K S_f Kᵀ` (algebraically equal to `(I − K H_x) P`, but it
//! stays symmetric positive semi-definite under rounding).
//!
//! Sensor mount: `h(x ⊕ l, m)` with `l = EstimatorContext::sensor_offset` ([`super::SensorMount`]);
//! the proposal's `H_x` includes the mount's lever arm. A zero offset is the plain model, bit for
//! bit.

use super::association::Association;
use super::config::{FastSlamConfig, JointWeight};
use super::fastslam_core::{FastSlamCore, Particle, Scan, Scratch, Variant, apply_observations};
use super::gaussian::{Chol2, log_density_stacked};
use super::landmark_ekf::Linearised;
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use nalgebra::{Matrix2x3, Matrix3, Matrix3x2, Vector3};
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, Real, SensorFrame, SimRng};

/// Above this many associated observations `joint_weight = "auto"` uses the per-landmark product.
pub const JOINT_WEIGHT_MAX_OBSERVATIONS: usize = 20;

/// The FastSLAM 2.0 estimator. Build it with [`FastSlam2::new`] or through
/// [`crate::EstimatorConfig`] with `kind = "fastslam2"`.
pub struct FastSlam2 {
    core: FastSlamCore,
}

impl FastSlam2 {
    /// Builds the filter for one trial; its RNG is `stream_rng(ctx.trial_seed, &ctx.id)`.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for an invalid `cfg`;
    /// [`EstimatorError::MissingSensor`] if the scenario has no landmark sensor.
    pub fn new(cfg: &FastSlamConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        let joint = cfg.joint_weight.unwrap_or_default();
        Ok(Self {
            core: FastSlamCore::new(cfg, ctx, Variant::V2(joint))?,
        })
    }
}

/// Buffers of the FastSLAM 2.0 update (reused; no allocation once warm).
#[derive(Clone, Debug, Default)]
pub(crate) struct Fs2Scratch {
    /// `(observation, slot)` of the associated observations.
    pairs: Vec<(usize, usize)>,
    /// Their linearisations at the predicted mean.
    lins: Vec<Linearised>,
    nu: Vec<Real>,
    s: Vec<Real>,
    backup: Vec<Real>,
    y: Vec<Real>,
}

/// The FastSLAM 2.0 observation update of one particle (docs/estimators.md#fastslam2).
pub(crate) fn update_particle(
    p: &mut Particle,
    logw: &mut Real,
    scan: &Scan<'_>,
    joint: JointWeight,
    rng: &mut SimRng,
    s: &mut Scratch,
) {
    let f = &mut s.fs2;
    f.pairs.clear();
    for (k, a) in s.assoc.iter().enumerate() {
        if let Association::Update(slot) = *a {
            f.pairs.push((k, slot));
        }
    }
    if !f.pairs.is_empty() {
        f.lins.clear();
        for &(k, slot) in &f.pairs {
            if let Some(lm) = p.map.get(slot) {
                f.lins.push(Linearised::new(
                    &p.pose,
                    scan.mount,
                    lm,
                    &scan.zs[k],
                    scan.r,
                ));
            }
        }
        *logw += proposal_weight(&p.pv, f, joint);
        let (mean, cov) = refine_pose(p, scan, &f.pairs);
        p.pose = sample_pose(&mean, &cov, rng);
        p.pv = Matrix3::zeros();
    } else if s.assoc.iter().any(|a| matches!(a, Association::Create(_))) {
        p.pose = sample_pose(&p.pose, &p.pv, rng);
        p.pv = Matrix3::zeros();
    }
    // The landmark log-likelihoods at the sampled pose are not part of the 2.0 weight; only the
    // `ln p0` terms of new landmarks are.
    let mut created = 0.0;
    apply_observations(p, scan, &s.assoc, &mut s.touched);
    for a in &s.assoc {
        if matches!(a, Association::Create(_)) {
            created += scan.create_term;
        }
    }
    *logw += created;
}

/// (a) The importance weight: joint marginal likelihood of the associated observations at the
/// predicted mean, or the per-landmark product.
fn proposal_weight(pv: &Matrix3<Real>, f: &mut Fs2Scratch, joint: JointWeight) -> Real {
    let n = f.lins.len();
    let use_joint = match joint {
        JointWeight::Joint => true,
        JointWeight::Marginal => false,
        JointWeight::Auto => n <= JOINT_WEIGHT_MAX_OBSERVATIONS,
    };
    if !use_joint {
        return f
            .lins
            .iter()
            .map(|l| {
                let sj = l.hx * pv * l.hx.transpose() + l.s;
                Chol2::new(&(0.5 * (sj + sj.transpose())))
                    .map_or(Real::NEG_INFINITY, |c| c.log_density(&l.nu))
            })
            .sum();
    }
    let m = 2 * n;
    f.nu.clear();
    f.s.clear();
    f.s.resize(m * m, 0.0);
    f.backup.resize(m * m, 0.0);
    f.y.resize(m, 0.0);
    for (a, la) in f.lins.iter().enumerate() {
        f.nu.extend_from_slice(la.nu.as_slice());
        let hp: Matrix2x3<Real> = la.hx * pv;
        for (b, lb) in f.lins.iter().enumerate() {
            let mut blk = hp * lb.hx.transpose();
            if a == b {
                blk += la.s;
            }
            for i in 0..2 {
                for j in 0..2 {
                    f.s[(2 * a + i) * m + 2 * b + j] = blk[(i, j)];
                }
            }
        }
    }
    log_density_stacked(&f.nu, &mut f.s, &mut f.backup, &mut f.y)
}

/// (b) Sequential Kalman refinement of the pose, re-linearised after each landmark.
fn refine_pose(p: &Particle, scan: &Scan<'_>, pairs: &[(usize, usize)]) -> (Pose2, Matrix3<Real>) {
    let mut x = p.pose;
    let mut cov = p.pv;
    for &(k, slot) in pairs {
        let Some(lm) = p.map.get(slot) else { continue };
        let lin = Linearised::new(&x, scan.mount, lm, &scan.zs[k], scan.r);
        let sx = lin.hx * cov * lin.hx.transpose() + lin.s;
        let Some(chol) = Chol2::new(&(0.5 * (sx + sx.transpose()))) else {
            continue;
        };
        let k_gain: Matrix3x2<Real> = cov * lin.hx.transpose() * chol.inverse();
        let dx: Vector3<Real> = k_gain * lin.nu;
        let a = Matrix3::identity() - k_gain * lin.hx;
        let new_cov = a * cov * a.transpose() + k_gain * lin.s * k_gain.transpose();
        if !(dx.iter().all(|v| v.is_finite()) && new_cov.iter().all(|v| v.is_finite())) {
            continue;
        }
        x = Pose2::new(x.x + dx[0], x.y + dx[1], x.theta + dx[2]);
        cov = 0.5 * (new_cov + new_cov.transpose());
    }
    (x, cov)
}

/// (c) Draws `x ~ N(mean, cov)` through a Cholesky factor.
///
/// Decision: when `cov` is singular or numerically indefinite (e.g. zero control noise), the draw
/// uses its eigen-decomposition with negative eigenvalues clamped to zero instead of docs/estimators.md#fastslam2's
/// `1e-12·I` jitter: that samples a positive semi-definite covariance exactly (no spread along
/// its null space), so a noiseless filter stays exact.
fn sample_pose(mean: &Pose2, cov: &Matrix3<Real>, rng: &mut SimRng) -> Pose2 {
    let e = Vector3::new(
        rng.sample::<Real, _>(StandardNormal),
        rng.sample::<Real, _>(StandardNormal),
        rng.sample::<Real, _>(StandardNormal),
    );
    let d = if let Some(c) = cov.cholesky() {
        c.l() * e
    } else if cov.iter().all(|v| v.is_finite()) {
        let eig = cov.symmetric_eigen();
        let sd = eig.eigenvalues.map(|l| l.max(0.0).sqrt());
        eig.eigenvectors * sd.component_mul(&e)
    } else {
        Vector3::repeat(Real::NAN)
    };
    Pose2::new(mean.x + d[0], mean.y + d[1], mean.theta + d[2])
}

impl Estimator for FastSlam2 {
    fn step(&mut self, frame: &SensorFrame) {
        self.core.step(frame);
    }

    fn pose(&self) -> PoseEstimate {
        self.core.pose()
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        self.core.landmarks()
    }

    fn diagnostics(&self) -> Diagnostics {
        self.core.diagnostics()
    }

    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        self.core.particles(out);
    }
}
