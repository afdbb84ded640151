//! One FastSLAM particle and what one scan does to it, whatever the proposal: data association
//! at the particle's pose, the prior weight term, the EKF updates and creations of its map, and
//! landmark pruning (docs/estimators.md#landmark-ekf, docs/estimators.md#data-association).

use super::association::{Association, AssociationScratch, UnknownAssociation, associate_unknown};
use super::gaussian::Chol2;
use super::landmark_ekf::{Landmark, Linearised, update_landmark};
use super::landmark_map::LandmarkMap;
use super::sensor_mount::SensorMount;
use crate::LandmarkSensorSpec;
use nalgebra::{Matrix2, Matrix3};
use swarmslam_core::{Pose2, RangeBearing, Real, wrap_angle};

/// One particle: the latest pose of its sampled path, FastSLAM 2.0's predicted pose covariance
/// `P_v` (zero right after sampling; zero in FastSLAM 1.0 unless a hook asks for the motion
/// prior), the motion prior's mean and its shared map.
#[derive(Clone, Debug)]
pub(crate) struct Particle {
    pub pose: Pose2,
    pub pv: Matrix3<Real>,
    /// The noise-free prediction from the pose after the last observation step: the motion
    /// prior's mean, tracked only for a hook that asks
    /// ([`super::fastslam_hook::UpdateHook::wants_motion_prior`]); else the initial pose.
    pub prior: Pose2,
    pub map: LandmarkMap<Landmark>,
}

/// What the per-particle update of one scan needs besides the particle.
pub(crate) struct Scan<'a> {
    /// The observations.
    pub zs: &'a [RangeBearing],
    /// Their true ids, in known association only.
    pub ids: Option<&'a [u32]>,
    /// `R_e`.
    pub r: &'a Matrix2<Real>,
    /// The landmark sensor's mount (`EstimatorContext::sensor_offset`).
    pub mount: &'a SensorMount,
    /// Log-weight term per created landmark: `ln p0` for `ml`, 0 otherwise.
    pub create_term: Real,
}

/// The association set of one particle: from the shared id table (`slots`, known association)
/// or by [`associate_unknown`] at the particle's pose (with `P_v` if `v2`).
pub(crate) fn associate_particle(
    p: &Particle,
    scan: &Scan<'_>,
    unknown: &UnknownAssociation,
    v2: bool,
    slots: &[Option<usize>],
    buf: &mut AssociationScratch,
    out: &mut Vec<Association>,
) {
    if scan.ids.is_some() {
        out.clear();
        out.extend(slots.iter().map(|s| match *s {
            None => Association::Ignore,
            Some(slot) if p.map.contains(slot) => Association::Update(slot),
            Some(slot) => Association::Create(Some(slot)),
        }));
    } else {
        let pv = v2.then_some(&p.pv);
        associate_unknown(
            &p.map, &p.pose, scan.mount, pv, scan.zs, scan.r, unknown, buf, out,
        );
    }
}

/// FastSLAM 1.0's weight term of one scan from the prior landmarks, without touching the map:
/// `Σ log N(ν; 0, S)` over updates plus `create_term` per creation (docs/estimators.md#fastslam1, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
pub(crate) fn prior_log_likelihood(p: &Particle, scan: &Scan<'_>, assoc: &[Association]) -> Real {
    let mut logl = 0.0;
    for (k, a) in assoc.iter().enumerate() {
        match *a {
            Association::Update(slot) => {
                let Some(lm) = p.map.get(slot) else {
                    return Real::NEG_INFINITY;
                };
                let lin = Linearised::new(&p.pose, scan.mount, lm, &scan.zs[k], scan.r);
                match Chol2::new(&lin.s) {
                    Some(c) => logl += c.log_density(&lin.nu),
                    None => return Real::NEG_INFINITY,
                }
            }
            Association::Create(_) => logl += scan.create_term,
            Association::Ignore => {}
        }
    }
    logl
}

/// Applies the updates and creations of one scan to a particle's map, in observation order.
/// Returns the sum of the update log-likelihoods (docs/estimators.md#landmark-ekf) plus `create_term` per created landmark;
/// records every touched slot.
pub(crate) fn apply_observations(
    p: &mut Particle,
    scan: &Scan<'_>,
    assoc: &[Association],
    touched: &mut Vec<usize>,
) -> Real {
    let mut logl = 0.0;
    let pose = p.pose;
    for (k, a) in assoc.iter().enumerate() {
        let z = &scan.zs[k];
        match *a {
            Association::Update(slot) => {
                logl += p
                    .map
                    .update(slot, |lm| update_landmark(lm, &pose, scan.mount, z, scan.r))
                    .unwrap_or(Real::NEG_INFINITY);
                touched.push(slot);
            }
            Association::Create(slot) => {
                let id = scan.ids.map(|ids| ids[k]);
                let lm = Landmark::from_observation(&pose, scan.mount, z, scan.r, id);
                let slot = match slot {
                    Some(s) => {
                        p.map.insert(s, lm);
                        s
                    }
                    None => p.map.push(lm),
                };
                logl += scan.create_term;
                touched.push(slot);
            }
            Association::Ignore => {}
        }
    }
    logl
}

/// Landmark pruning (docs/estimators.md#data-association, *Probabilistic Robotics* Table 13.2): counters of associated landmarks
/// go up by one; those inside the sensor range and field of view of the particle's sensor pose
/// (`x ⊕ l`) that were not touched go down by one and are deleted below zero. Created landmarks
/// start at 1.
pub(crate) fn prune(
    p: &mut Particle,
    sensor: &LandmarkSensorSpec,
    mount: &SensorMount,
    assoc: &[Association],
    touched: &[usize],
    buf: &mut Vec<usize>,
) {
    buf.clear();
    let pose = mount.sensor_pose(&p.pose);
    let full_circle = sensor.fov >= std::f64::consts::TAU;
    p.map
        .for_each_within([pose.x, pose.y], sensor.max_range, |slot, lm| {
            let b = wrap_angle((lm.mean.y - pose.y).atan2(lm.mean.x - pose.x) - pose.theta);
            if (full_circle || b.abs() <= 0.5 * sensor.fov) && !touched.contains(&slot) {
                buf.push(slot);
            }
        });
    for &slot in buf.iter() {
        let gone = p.map.update(slot, |lm| {
            lm.counter -= 1;
            lm.counter < 0
        });
        if gone == Some(true) {
            p.map.remove(slot);
        }
    }
    for a in assoc {
        if let Association::Update(slot) = *a {
            p.map.update(slot, |lm| lm.counter += 1);
        }
    }
}
