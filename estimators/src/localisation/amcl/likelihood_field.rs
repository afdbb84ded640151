//! The likelihood field of a map (*Probabilistic Robotics* §6.4, ROS `amcl`'s
//! `LikelihoodFieldModel`): per cell, the probability density of a beam ending there.

use super::distance_transform::squared_distance_transform;
use swarmslam_core::{OccupancyMap, Real};

/// `p(end point in cell) = z_hit · exp(−d² / 2σ_hit²) + z_rand / range_max`, with `d` the exact
/// Euclidean distance from the cell's centre to the nearest surface cell capped at
/// `laser_likelihood_max_dist` (ROS's `max_occ_dist`), precomputed once per map. An end point
/// off the map scores as `d = max_dist` (ROS).
///
/// The Gaussian is not normalised, as in ROS: with the sum-of-cubes combination
/// ([`super::Amcl`]) only the relative size of `z_hit` and `z_rand` matters.
#[derive(Clone, Debug)]
pub struct LikelihoodField {
    origin: [Real; 2],
    inv_res: Real,
    width: usize,
    height: usize,
    /// Distance to the nearest occupied cell, metres, capped.
    distance: Vec<f32>,
    /// The beam score per cell.
    score: Vec<f32>,
    off_map: f32,
    max_dist: Real,
}

impl LikelihoodField {
    /// Precomputes the field of `map`. `None` if the map has no occupied cell (nothing for a scan
    /// to match).
    pub fn new(
        map: &OccupancyMap,
        max_dist: Real,
        z_hit: Real,
        z_rand: Real,
        sigma_hit: Real,
        range_max: Real,
    ) -> Option<Self> {
        let (width, height) = map.dims();
        // Only surfaces attract end points; the inside of a solid is as far from a fit as its
        // distance to the surface.
        let surfaces: Vec<u8> = map
            .cells()
            .iter()
            .map(|&c| u8::from(c == OccupancyMap::OCCUPIED))
            .collect();
        let d2 = squared_distance_transform(&surfaces, width, height)?;
        let res = map.resolution();
        let denom = 2.0 * sigma_hit * sigma_hit;
        let rand = z_rand / range_max;
        let score_of = |d: Real| (z_hit * (-(d * d) / denom).exp() + rand) as f32;
        let distance: Vec<f32> = d2
            .iter()
            .map(|&c| ((c.sqrt() * res).min(max_dist)) as f32)
            .collect();
        let score = distance.iter().map(|&d| score_of(Real::from(d))).collect();
        Some(Self {
            origin: map.origin(),
            inv_res: 1.0 / res,
            width,
            height,
            distance,
            score,
            off_map: score_of(max_dist),
            max_dist,
        })
    }

    /// The beam score of an end point at `(x, y)`.
    #[inline]
    pub fn score(&self, x: Real, y: Real) -> f32 {
        let u = (x - self.origin[0]) * self.inv_res;
        let v = (y - self.origin[1]) * self.inv_res;
        if u >= 0.0 && v >= 0.0 {
            let (i, j) = (u as usize, v as usize);
            if i < self.width && j < self.height {
                return self.score[j * self.width + i];
            }
        }
        self.off_map
    }

    /// The capped distance to the nearest occupied cell at `(x, y)`, metres (`max_dist` off the
    /// map).
    pub fn distance(&self, x: Real, y: Real) -> Real {
        let u = (x - self.origin[0]) * self.inv_res;
        let v = (y - self.origin[1]) * self.inv_res;
        if u >= 0.0 && v >= 0.0 {
            let (i, j) = (u as usize, v as usize);
            if i < self.width && j < self.height {
                return Real::from(self.distance[j * self.width + i]);
            }
        }
        self.max_dist
    }

    /// `(width, height)` in cells, the grid of [`Self::scores`].
    pub fn dims(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// The score of every cell, row-major from the bottom (for display).
    pub fn scores(&self) -> &[f32] {
        &self.score
    }

    /// The field's lower-left corner and cell size, metres.
    pub fn geometry(&self) -> ([Real; 2], Real) {
        (self.origin, 1.0 / self.inv_res)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scores_fall_with_the_distance_to_the_nearest_wall_and_are_capped() {
        let mut map = OccupancyMap::free([0.0, 0.0], 0.1, 100, 10).unwrap();
        for j in 0..10 {
            map.set_occupied(0, j);
        }
        let f = LikelihoodField::new(&map, 2.0, 0.95, 0.05, 0.2, 30.0).unwrap();
        assert!((f.distance(0.05, 0.5)).abs() < 1e-6);
        assert!((f.distance(1.05, 0.5) - 1.0).abs() < 1e-6);
        assert!((f.distance(5.05, 0.5) - 2.0).abs() < 1e-6, "capped");
        let near = f.score(0.25, 0.5);
        let far = f.score(1.05, 0.5);
        assert!(near > far);
        let expected = 0.95 * (-(0.04_f64) / 0.08).exp() + 0.05 / 30.0;
        assert!((f64::from(near) - expected).abs() < 1e-6);
        assert_eq!(
            f.score(-1.0, 0.5),
            f.score(5.05, 0.5),
            "off the map = max_dist"
        );
        assert!(
            LikelihoodField::new(
                &OccupancyMap::free([0.0, 0.0], 0.1, 4, 4).unwrap(),
                2.0,
                0.95,
                0.05,
                0.2,
                30.0
            )
            .is_none()
        );
    }
}
