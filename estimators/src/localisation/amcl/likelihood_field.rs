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
    /// The beam score per cell (display and [`Self::score`]).
    score: Vec<f32>,
    /// `p_z³` per cell in units of `cubed_unit` (what the filter sums), two bytes a cell.
    cubed: Vec<u16>,
    /// The value of one unit of `cubed`: the largest `p_z³` over 65 535.
    cubed_unit: Real,
    /// `p_z³` off the map.
    cubed_off_map: Real,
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
        let score: Vec<f32> = distance.iter().map(|&d| score_of(Real::from(d))).collect();
        let cube = |p: f32| Real::from(p).powi(3);
        let largest = Real::from(score_of(0.0)).powi(3);
        let cubed_unit = if largest > 0.0 {
            largest / Real::from(u16::MAX)
        } else {
            1.0
        };
        let cubed = score
            .iter()
            .map(|&p| (cube(p) / cubed_unit).round().clamp(0.0, 65_535.0) as u16)
            .collect();
        let off_map = score_of(max_dist);
        Some(Self {
            origin: map.origin(),
            inv_res: 1.0 / res,
            width,
            height,
            distance,
            score,
            cubed,
            cubed_unit,
            cubed_off_map: cube(off_map),
            off_map,
            max_dist,
        })
    }

    /// The row-major index of the cell holding `(x, y)`, `None` off the map.
    #[inline]
    fn cell(&self, x: Real, y: Real) -> Option<usize> {
        let u = (x - self.origin[0]) * self.inv_res;
        let v = (y - self.origin[1]) * self.inv_res;
        if u >= 0.0 && v >= 0.0 {
            let (i, j) = (u as usize, v as usize);
            if i < self.width && j < self.height {
                return Some(j * self.width + i);
            }
        }
        None
    }

    /// The beam score of an end point at `(x, y)`.
    #[inline]
    pub fn score(&self, x: Real, y: Real) -> f32 {
        self.cell(x, y).map_or(self.off_map, |k| self.score[k])
    }

    /// The cube `p_z³` of the beam score of an end point at `(x, y)`, stored per cell in 65 535ths
    /// of the largest cube (an absolute error below 10⁻⁵ per beam in a sum `1 + Σ p_z³`): two
    /// bytes per cell keep the field half the size of [`Self::score`]'s floats, which is what the
    /// filter's cache misses cost, and the cube is read rather than computed.
    #[inline]
    pub fn cubed_score(&self, x: Real, y: Real) -> Real {
        self.cell(x, y).map_or(self.cubed_off_map, |k| {
            Real::from(self.cubed[k]) * self.cubed_unit
        })
    }

    /// The capped distance to the nearest occupied cell at `(x, y)`, metres (`max_dist` off the
    /// map).
    pub fn distance(&self, x: Real, y: Real) -> Real {
        self.cell(x, y)
            .map_or(self.max_dist, |k| Real::from(self.distance[k]))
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
        for (x, y) in [
            (0.05, 0.5),
            (0.25, 0.5),
            (0.33, 0.2),
            (1.05, 0.5),
            (5.05, 0.5),
            (-1.0, 0.5),
        ] {
            let exact = f64::from(f.score(x, y)).powi(3);
            let cubed = f.cubed_score(x, y);
            assert!(
                (cubed - exact).abs() < 1e-5,
                "({x}, {y}): {cubed} vs {exact}"
            );
        }
        assert!((f.cubed_score(-1.0, 0.5) - f.cubed_score(5.05, 0.5)).abs() < 1e-5);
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
