//! The laser models' scan scores `1 + Σ_beams p_z³` of a particle set (ROS `amcl`'s combination,
//! docs/estimators.md#amcl): the likelihood field's, weighed beam-major, and the beam model's.

use super::beam_model::expected_range;
use super::config::AmclConfig;
use super::likelihood_field::LikelihoodField;
use swarmslam_core::{OccupancyMap, Pose2, Real, wrap_angle};

/// Reusable buffers of [`field_scores`]: the sensor frames of the particles, one array per
/// coordinate, and the cells of one beam's end points (no allocation once they have grown to the
/// particle count).
#[derive(Clone, Debug, Default)]
pub(super) struct FieldScratch {
    x: Vec<Real>,
    y: Vec<Real>,
    cos: Vec<Real>,
    sin: Vec<Real>,
    cells: Vec<u32>,
}

impl FieldScratch {
    /// Room for `n` particles.
    pub(super) fn with_capacity(n: usize) -> Self {
        Self {
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            cos: Vec::with_capacity(n),
            sin: Vec::with_capacity(n),
            cells: Vec::with_capacity(n),
        }
    }

    /// The sensor frames `p ⊕ offset` of `particles`, as [`Pose2::compose`] computes them, with
    /// one `sin_cos` per particle when the mount does not turn the heading.
    fn set_frames(&mut self, particles: &[Pose2], offset: &Pose2) {
        self.x.clear();
        self.y.clear();
        self.cos.clear();
        self.sin.clear();
        for p in particles {
            let (sn, cs) = p.theta.sin_cos();
            self.x.push(p.x + cs * offset.x - sn * offset.y);
            self.y.push(p.y + sn * offset.x + cs * offset.y);
            let heading = wrap_angle(p.theta + offset.theta);
            let (sn, cs) = if heading == p.theta {
                (sn, cs)
            } else {
                heading.sin_cos()
            };
            self.cos.push(cs);
            self.sin.push(sn);
        }
    }
}

/// The likelihood-field score `1 + Σ_beams p_z³` of every particle into `scores`.
///
/// Beam-major: the end points of one beam for all particles lie close together when the set is
/// concentrated, so consecutive lookups of the field can hit the same cache lines. (Sorting the
/// particles by heading and position first was tried and measured no faster on the
/// `amcl/500x60` bench.) Each beam takes two passes: the cells of all its end points first, then
/// the field's values. The second pass is a few instructions per particle, so the processor
/// keeps many of the field's cache misses in flight at once; in one pass the end point's
/// arithmetic filled its window between two of them. Each particle sums its beams in order, so
/// the scores are those of [`pose_score`] to the last bit.
pub(super) fn field_scores(
    field: &LikelihoodField,
    particles: &[Pose2],
    offset: &Pose2,
    ends: &[(Real, Real)],
    scratch: &mut FieldScratch,
    scores: &mut Vec<Real>,
) {
    scratch.set_frames(particles, offset);
    scores.clear();
    scores.resize(particles.len(), 1.0);
    let FieldScratch {
        x,
        y,
        cos,
        sin,
        cells,
    } = scratch;
    for &(ex, ey) in ends {
        cells.clear();
        cells.extend(x.iter().zip(y.iter()).zip(cos.iter().zip(sin.iter())).map(
            |((&x, &y), (&c, &s))| field.cubed_cell(x + c * ex - s * ey, y + s * ex + c * ey),
        ));
        for (q, &k) in scores.iter_mut().zip(cells.iter()) {
            *q += field.cubed_at(k);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The two-pass, beam-major weighting gives each particle the score the one-particle path
    /// gives it, to the last bit: on and off the map, with a mount that turns the heading and
    /// with one that does not.
    #[test]
    fn set_scores_equal_the_scores_of_single_poses_bit_for_bit() {
        let mut map = OccupancyMap::free([-1.0, -2.0], 0.05, 120, 90).unwrap();
        for k in 0..120 {
            map.set_occupied(k, 10);
            map.set_occupied(k / 2, 70);
        }
        let field = LikelihoodField::new(&map, 2.0, 0.95, 0.05, 0.2, 30.0).unwrap();
        let c = AmclConfig::default();
        let ends: Vec<(Real, Real)> = (0..24)
            .map(|b| {
                let a = Real::from(b) * 0.27 - 3.0;
                let r = 0.3 + 0.4 * Real::from(b);
                (r * a.cos(), r * a.sin())
            })
            .collect();
        let particles: Vec<Pose2> = (0..37)
            .map(|i| {
                let i = Real::from(i);
                Pose2::new(-1.5 + 0.2 * i, -2.5 + 0.13 * i, 0.7 * i)
            })
            .collect();
        let mut scratch = FieldScratch::with_capacity(4);
        let mut scores = Vec::new();
        for offset in [Pose2::new(0.2, -0.1, 0.0), Pose2::new(0.1, 0.05, 0.4)] {
            field_scores(
                &field,
                &particles,
                &offset,
                &ends,
                &mut scratch,
                &mut scores,
            );
            assert_eq!(scores.len(), particles.len());
            for (p, &q) in particles.iter().zip(&scores) {
                let single = pose_score(Some(&field), &c, &map, &offset, &ends, 30.0, p);
                assert_eq!(q.to_bits(), single.to_bits(), "{p:?} with mount {offset:?}");
            }
        }
    }
}
