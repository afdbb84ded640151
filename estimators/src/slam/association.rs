//! Data association (docs/estimators.md#data-association): the known-id slot table and the unknown-association rules `ml`
//! (maximum likelihood with new-landmark threshold `p0`) and `two_gate` (nearest neighbour with
//! two Mahalanobis gates).
//!
//! Decision (extends D11): an observation step's observations are associated in one batch against
//! the map as it was before the step, so a landmark created from one observation is not a
//! candidate for the others of the same scan. The updates are then applied in observation order,
//! each re-linearised at the current landmark estimate.

use super::config::DataAssociation;
use super::gaussian::Chol2;
use super::landmark_ekf::{Landmark, Linearised};
use super::landmark_map::LandmarkMap;
use super::sensor_mount::SensorMount;
use nalgebra::{Matrix2, Matrix3};
use std::collections::HashMap;
use swarmslam_core::{Pose2, RangeBearing, Real, TrueIds};

/// What one observation does to a particle's map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Association {
    /// Update the landmark in this slot.
    Update(usize),
    /// Create a landmark: in this slot (known association) or in the next free slot.
    Create(Option<usize>),
    /// Discard the observation (clutter in known mode; between the gates of `two_gate`).
    Ignore,
}

/// Known association: the table `true id → slot`, shared by all particles (Bailey's
/// `data_associate_known`). Slots are handed out in order of first sighting. Lookups only; the
/// table is never iterated, so its order cannot leak into results.
#[derive(Clone, Debug, Default)]
pub struct KnownIds {
    slots: HashMap<u32, usize>,
}

impl KnownIds {
    /// Slot of each id of one scan, allocating slots for unseen ids; `None` for clutter
    /// ([`TrueIds::CLUTTER`]), which known association discards. `out` is cleared first.
    pub fn assign(&mut self, ids: &[u32], out: &mut Vec<Option<usize>>) {
        out.clear();
        for &id in ids {
            if id == TrueIds::CLUTTER {
                out.push(None);
                continue;
            }
            let next = self.slots.len();
            out.push(Some(*self.slots.entry(id).or_insert(next)));
        }
    }

    /// Number of distinct ids seen.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// True if no id has been seen.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }
}

/// Parameters of unknown association.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnknownAssociation {
    /// `ml` or `two_gate`.
    pub mode: DataAssociation,
    /// `ln p0` (ml).
    pub ln_p0: Real,
    /// `D²` below which `two_gate` associates.
    pub gate_reject: Real,
    /// `D²` above which (for all landmarks) `two_gate` creates a landmark.
    pub gate_augment: Real,
    /// Only landmarks within this distance of the sensor position are candidates, metres.
    pub search_radius: Real,
    /// One landmark per scan at most (`exclusive_da`).
    pub exclusive: bool,
}

/// Reusable buffers of [`associate_unknown`] (no allocation once warm).
#[derive(Clone, Debug, Default)]
pub struct AssociationScratch {
    /// Candidate pairs `(score, observation, slot)`; the score is `ln L` (ml) or `−D²` (two_gate).
    pairs: Vec<(Real, usize, usize)>,
    /// Per observation: used flag (exclusive mode).
    obs_done: Vec<bool>,
    /// Slots taken in this scan (exclusive mode).
    taken: Vec<usize>,
    /// Per observation: smallest `D²` seen (two_gate).
    min_d2: Vec<Real>,
}

/// Associates the observations `zs` of one scan against `map` at `pose`, seen by a sensor at
/// `mount` (docs/estimators.md#data-association); candidates are searched around the sensor position.
///
/// `pv` is the pose covariance to add to each landmark's innovation covariance (FastSLAM 2.0:
/// `S = H_x P_v H_xᵀ + H_m Σ H_mᵀ + R_e`); `None` for a point pose. Writes one [`Association`] per
/// observation into `out` (cleared first).
///
/// * `ml`: the candidate with the largest `L = N(ν; 0, S)` is associated iff `L ≥ p0`, else the
///   observation creates a landmark.
/// * `two_gate`: the candidate with the smallest `D²` is associated iff `D² < gate_reject`; the
///   observation creates a landmark iff every candidate has `D² > gate_augment`; otherwise it is
///   ignored.
/// * With `exclusive`, pairs are accepted in decreasing score order (ties by observation, then
///   slot) and each landmark is used at most once per scan.
#[allow(clippy::too_many_arguments)]
pub fn associate_unknown(
    map: &LandmarkMap<Landmark>,
    pose: &Pose2,
    mount: &SensorMount,
    pv: Option<&Matrix3<Real>>,
    zs: &[RangeBearing],
    r: &Matrix2<Real>,
    params: &UnknownAssociation,
    scratch: &mut AssociationScratch,
    out: &mut Vec<Association>,
) {
    let n = zs.len();
    scratch.pairs.clear();
    scratch.min_d2.clear();
    scratch.min_d2.resize(n, Real::INFINITY);
    let two_gate = params.mode == DataAssociation::TwoGate;
    let pairs = &mut scratch.pairs;
    let min_d2 = &mut scratch.min_d2;
    let sensor = mount.sensor_pose(pose);
    map.for_each_within([sensor.x, sensor.y], params.search_radius, |slot, lm| {
        for (k, z) in zs.iter().enumerate() {
            let lin = Linearised::new(pose, mount, lm, z, r);
            let s = match pv {
                Some(p) => {
                    let s = lin.hx * p * lin.hx.transpose() + lin.s;
                    0.5 * (s + s.transpose())
                }
                None => lin.s,
            };
            let Some(chol) = Chol2::new(&s) else { continue };
            if two_gate {
                let d2 = chol.mahalanobis2(&lin.nu);
                if d2.is_finite() {
                    min_d2[k] = min_d2[k].min(d2);
                    if d2 < params.gate_reject {
                        pairs.push((-d2, k, slot));
                    }
                }
            } else {
                let l = chol.log_density(&lin.nu);
                if l >= params.ln_p0 {
                    pairs.push((l, k, slot));
                }
            }
        }
    });
    out.clear();
    out.resize(n, Association::Create(None));
    if two_gate {
        for (k, a) in out.iter_mut().enumerate() {
            if min_d2[k] <= params.gate_augment {
                *a = Association::Ignore;
            }
        }
    }
    if params.exclusive {
        pairs.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        scratch.obs_done.clear();
        scratch.obs_done.resize(n, false);
        scratch.taken.clear();
        for &(_, k, slot) in pairs.iter() {
            if scratch.obs_done[k] || scratch.taken.contains(&slot) {
                continue;
            }
            scratch.obs_done[k] = true;
            scratch.taken.push(slot);
            out[k] = Association::Update(slot);
        }
    } else {
        // Best pair per observation; on ties the lower slot wins (pairs arrive in slot order).
        for (k, a) in out.iter_mut().enumerate() {
            let mut best: Option<(Real, usize)> = None;
            for &(score, kk, slot) in pairs.iter() {
                if kk == k && best.is_none_or(|(b, _)| score > b) {
                    best = Some((score, slot));
                }
            }
            if let Some((_, slot)) = best {
                *a = Association::Update(slot);
            }
        }
    }
}
