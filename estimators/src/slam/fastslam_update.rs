//! The per-particle observation update of FastSLAM 1.0 (docs/estimators.md#fastslam1) and of FastSLAM 2.0's improved
//! proposal (docs/estimators.md#fastslam2: joint weight at the predicted mean, sequential pose refinement, a pose draw,
//! then the map updates at the drawn pose); the algorithms are described in the modules
//! `fastslam1` and `fastslam2`.

use super::association::Association;
use super::config::JointWeight;
use super::fastslam_particle::{Particle, Scan, apply_observations};
use super::gaussian::{Chol2, log_density_stacked};
use super::landmark_ekf::Linearised;
use nalgebra::{Matrix2x3, Matrix3, Matrix3x2, Vector3};
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{Pose2, Real, SimRng};

/// Above this many associated observations `joint_weight = "auto"` uses the per-landmark product.
pub const JOINT_WEIGHT_MAX_OBSERVATIONS: usize = 20;

/// Which FastSLAM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Variant {
    /// FastSLAM 1.0: motion-model proposal.
    V1,
    /// FastSLAM 2.0: improved proposal.
    V2(JointWeight),
}

/// Buffers of the per-particle update, reused for every particle and scan (no allocation once
/// warm).
#[derive(Clone, Debug, Default)]
pub(crate) struct UpdateScratch {
    /// Slots updated or created in this scan for the current particle.
    pub touched: Vec<usize>,
    /// `(observation, slot)` of the associated observations (FastSLAM 2.0).
    pairs: Vec<(usize, usize)>,
    /// Their linearisations at the predicted mean.
    lins: Vec<Linearised>,
    nu: Vec<Real>,
    s: Vec<Real>,
    backup: Vec<Real>,
    y: Vec<Real>,
}

impl Variant {
    /// Whether this is FastSLAM 2.0 (which carries `P_v`).
    pub(crate) fn is_v2(self) -> bool {
        matches!(self, Self::V2(_))
    }

    /// The observation update of one particle with its association set `assoc`: adds the weight
    /// term to `logw`, updates and extends the map, and records the touched slots in
    /// `s.touched` (cleared first).
    ///
    /// FastSLAM 1.0: sequential EKF updates with the prior log-likelihoods added to the weight,
    /// and new landmarks from the inverse model. FastSLAM 2.0: see the module doc.
    pub(crate) fn update_particle(
        self,
        p: &mut Particle,
        logw: &mut Real,
        scan: &Scan<'_>,
        assoc: &[Association],
        rng: &mut SimRng,
        s: &mut UpdateScratch,
    ) {
        s.touched.clear();
        match self {
            Self::V1 => *logw += apply_observations(p, scan, assoc, &mut s.touched),
            Self::V2(joint) => update_particle_v2(p, logw, scan, assoc, joint, rng, s),
        }
    }
}

/// The FastSLAM 2.0 observation update of one particle (docs/estimators.md#fastslam2).
fn update_particle_v2(
    p: &mut Particle,
    logw: &mut Real,
    scan: &Scan<'_>,
    assoc: &[Association],
    joint: JointWeight,
    rng: &mut SimRng,
    f: &mut UpdateScratch,
) {
    f.pairs.clear();
    for (k, a) in assoc.iter().enumerate() {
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
    } else if assoc.iter().any(|a| matches!(a, Association::Create(_))) {
        p.pose = sample_pose(&p.pose, &p.pv, rng);
        p.pv = Matrix3::zeros();
    }
    // The landmark log-likelihoods at the sampled pose are not part of the 2.0 weight; only the
    // `ln p0` terms of new landmarks are.
    let mut created = 0.0;
    apply_observations(p, scan, assoc, &mut f.touched);
    for a in assoc {
        if matches!(a, Association::Create(_)) {
            created += scan.create_term;
        }
    }
    *logw += created;
}

/// (a) The importance weight: joint marginal likelihood of the associated observations at the
/// predicted mean, or the per-landmark product.
fn proposal_weight(pv: &Matrix3<Real>, f: &mut UpdateScratch, joint: JointWeight) -> Real {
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
