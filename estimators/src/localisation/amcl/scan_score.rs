//! The laser models' scan scores `1 + Σ_beams p_z³` of a particle set (ROS `amcl`'s combination,
//! docs/estimators.md#amcl): the likelihood field's, weighed beam-major, and the beam model's.

use super::beam_model::expected_range;
use super::config::AmclConfig;
use super::likelihood_field::LikelihoodField;
use swarmslam_core::{OccupancyMap, Pose2, Real};

/// The likelihood-field score `1 + Σ_beams p_z³` of every particle into `scores`, with the
/// sensor frames (position, cos, sin) of the particles in `frames`.
///
/// Beam-major: the end points of one beam for all particles lie close together when the set is
/// concentrated, so consecutive lookups of the field can hit the same cache lines. (Sorting the
/// particles by heading and position first was tried and measured no faster on the
/// `amcl/500x60` bench.) Each particle sums its beams in order.
pub(super) fn field_scores(
    field: &LikelihoodField,
    particles: &[Pose2],
    offset: &Pose2,
    ends: &[(Real, Real)],
    frames: &mut Vec<[Real; 4]>,
    scores: &mut Vec<Real>,
) {
    frames.clear();
    frames.extend(particles.iter().map(|p| {
        let s = p.compose(offset);
        let (sn, cs) = s.theta.sin_cos();
        [s.x, s.y, cs, sn]
    }));
    scores.clear();
    scores.resize(particles.len(), 1.0);
    for &(ex, ey) in ends {
        for (f, q) in frames.iter().zip(scores.iter_mut()) {
            *q += field.cubed_score(f[0] + f[2] * ex - f[3] * ey, f[1] + f[3] * ex + f[2] * ey);
        }
    }
}

/// The beam model's score of the sensor pose `s`: `1 + Σ p_z³` with ROS's mixture of a hit
/// Gaussian around the expected range, an exponential for short readings, a max-range spike and
/// a uniform part. `ends` holds `(bearing, measured range)` per beam.
pub(super) fn beam_score(
    c: &AmclConfig,
    map: &OccupancyMap,
    s: &Pose2,
    ends: &[(Real, Real)],
    range_max: Real,
) -> Real {
    let denom = 2.0 * c.laser_sigma_hit * c.laser_sigma_hit;
    let mut q = 1.0;
    for &(a, obs) in ends {
        let expected = expected_range(map, s.x, s.y, s.theta + a, range_max);
        let z = obs - expected;
        let mut pz = c.laser_z_hit * (-(z * z) / denom).exp();
        if z < 0.0 {
            pz += c.laser_z_short * c.laser_lambda_short * (-c.laser_lambda_short * obs).exp();
        }
        if obs >= range_max {
            pz += c.laser_z_max;
        } else {
            pz += c.laser_z_rand / range_max;
        }
        q += pz * pz * pz;
    }
    q
}

/// The score `1 + Σ_beams p_z³` of one particle `p` under the configured laser model: the same
/// sum as [`field_scores`] (given the field) or [`beam_score`] (without it) give for it in a set.
pub(super) fn pose_score(
    field: Option<&LikelihoodField>,
    c: &AmclConfig,
    map: &OccupancyMap,
    offset: &Pose2,
    ends: &[(Real, Real)],
    range_max: Real,
    p: &Pose2,
) -> Real {
    let s = p.compose(offset);
    match field {
        Some(field) => {
            let (sn, cs) = s.theta.sin_cos();
            ends.iter().fold(1.0, |q, &(ex, ey)| {
                q + field.cubed_score(s.x + cs * ex - sn * ey, s.y + sn * ex + cs * ey)
            })
        }
        None => beam_score(c, map, &s, ends, range_max),
    }
}
