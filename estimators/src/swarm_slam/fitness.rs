//! The swarm-FastSLAM fitness (docs/estimators.md#swarm-refined-fastslam decision 2): the log-likelihood of the
//! landmarks associated at this step, from one particle's own map, at a candidate pose.

use super::config::FitnessCov;
use crate::slam::{Association, Chol2, Landmark, LandmarkMap, Linearised, SensorMount};
use nalgebra::{Matrix2, Matrix3};
use swarmslam_core::{Pose2, RangeBearing, Real, range_bearing};

/// What the fitness of one particle reads at one scan: its sensor mount, its own map, the
/// observations with its association set, `R_e` and which covariance the terms use.
#[derive(Clone, Copy, Debug)]
pub struct FitnessTerms<'a> {
    /// The landmark sensor's mount `l`.
    pub mount: &'a SensorMount,
    /// The particle's map.
    pub map: &'a LandmarkMap<Landmark>,
    /// The observations.
    pub zs: &'a [RangeBearing],
    /// The particle's association set for them.
    pub assoc: &'a [Association],
    /// `R_e`.
    pub r: &'a Matrix2<Real>,
    /// `C = S_j` or `C = R_e`.
    pub cov: FitnessCov,
}

impl FitnessTerms<'_> {
    /// `F(x) = Σ_{(z, j) ∈ A} [−½ νᵀ C⁻¹ ν − ½ log det(2π C)]`, `ν = z − h(x ⊕ l, μ_j)` (bearing
    /// wrapped), over the `Update` entries of the association set (created or ignored
    /// observations do not depend on the pose and are left out). `C = S_j = H_m Σ_j H_mᵀ + R_e`
    /// or `C = R_e` (`r_chol` is its factor). Returns `−∞` if a landmark is missing or `S_j`
    /// cannot be factored.
    pub fn log_likelihood(&self, pose: &Pose2, r_chol: &Chol2) -> Real {
        let mut f = 0.0;
        for (z, a) in self.zs.iter().zip(self.assoc) {
            let Association::Update(slot) = *a else {
                continue;
            };
            let Some(lm) = self.map.get(slot) else {
                return Real::NEG_INFINITY;
            };
            match self.cov {
                FitnessCov::S => {
                    let lin = Linearised::new(pose, self.mount, lm, z, self.r);
                    match Chol2::new(&lin.s) {
                        Some(c) => f += c.log_density(&lin.nu),
                        None => return Real::NEG_INFINITY,
                    }
                }
                FitnessCov::R => {
                    let zhat = self.mount.observe(pose, &lm.mean);
                    f += r_chol.log_density(&range_bearing::innovation(z, &zhat));
                }
            }
        }
        f
    }

    /// The Gauss–Newton information of the same terms at `pose`: `Σ_j H_x,jᵀ C_j⁻¹ H_x,j`.
    /// `None` if a landmark is missing or a `C_j` cannot be factored.
    pub fn information(&self, pose: &Pose2) -> Option<Matrix3<Real>> {
        let mut info = Matrix3::zeros();
        for (z, a) in self.zs.iter().zip(self.assoc) {
            let Association::Update(slot) = *a else {
                continue;
            };
            let lm = self.map.get(slot)?;
            let lin = Linearised::new(pose, self.mount, lm, z, self.r);
            let c = match self.cov {
                FitnessCov::S => lin.s,
                FitnessCov::R => *self.r,
            };
            info += lin.hx.transpose() * Chol2::new(&c)?.inverse() * lin.hx;
        }
        Some(info)
    }
}

/// Whether an association set has at least one pose-dependent term.
pub fn has_terms(assoc: &[Association]) -> bool {
    assoc.iter().any(|a| matches!(a, Association::Update(_)))
}
