//! The swarm-FastSLAM fitness (docs/estimators.md#swarm-refined-fastslam decision 2): the log-likelihood of the
//! landmarks associated at this step, from one particle's own map, at a candidate pose.

use super::config::FitnessCov;
use crate::slam::{Association, Chol2, Landmark, LandmarkMap, Linearised, SensorMount};
use nalgebra::Matrix2;
use swarmslam_core::{Pose2, RangeBearing, Real, range_bearing};

/// `F(x) = Σ_{(z, j) ∈ A} [−½ νᵀ C⁻¹ ν − ½ log det(2π C)]`, `ν = z − h(x ⊕ l, μ_j)` (bearing
/// wrapped; `l` is the sensor `mount`), over the `Update` entries of `assoc` (created or ignored observations do not depend
/// on the pose and are left out). `C = S_j = H_m Σ_j H_mᵀ + R_e` or `C = R_e` (`r_chol` is its
/// factor). Returns `−∞` if a landmark is missing or `S_j` cannot be factored.
#[allow(clippy::too_many_arguments)]
pub fn log_likelihood(
    pose: &Pose2,
    mount: &SensorMount,
    map: &LandmarkMap<Landmark>,
    zs: &[RangeBearing],
    assoc: &[Association],
    r: &Matrix2<Real>,
    cov: FitnessCov,
    r_chol: &Chol2,
) -> Real {
    let mut f = 0.0;
    for (z, a) in zs.iter().zip(assoc) {
        let Association::Update(slot) = *a else {
            continue;
        };
        let Some(lm) = map.get(slot) else {
            return Real::NEG_INFINITY;
        };
        match cov {
            FitnessCov::S => {
                let lin = Linearised::new(pose, mount, lm, z, r);
                match Chol2::new(&lin.s) {
                    Some(c) => f += c.log_density(&lin.nu),
                    None => return Real::NEG_INFINITY,
                }
            }
            FitnessCov::R => {
                let zhat = mount.observe(pose, &lm.mean);
                f += r_chol.log_density(&range_bearing::innovation(z, &zhat));
            }
        }
    }
    f
}

/// Whether an association set has at least one pose-dependent term.
pub fn has_terms(assoc: &[Association]) -> bool {
    assoc.iter().any(|a| matches!(a, Association::Update(_)))
}
