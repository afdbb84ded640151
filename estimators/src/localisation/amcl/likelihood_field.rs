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
    /// `width` and `height` as the types [`Self::cubed_cell`] tests and indexes with.
    width_real: Real,
    height_real: Real,
    width_u32: u32,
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
    ///
    /// # Panics
    /// If the map has [`Self::OFF_MAP`] cells or more (the filter refuses maps above
    /// [`super::MAX_MAP_CELLS`] cells before it builds a field).
    pub fn new(
        map: &OccupancyMap,
        max_dist: Real,
        z_hit: Real,
        z_rand: Real,
        sigma_hit: Real,
        range_max: Real,
    ) -> Option<Self> {
        let (width, height) = map.dims();
        assert!(
            width * height < Self::OFF_MAP as usize,
            "a likelihood field of {width} × {height} cells"
        );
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
            width_real: width as Real,
            height_real: height as Real,
            width_u32: width as u32,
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
        let k = self.cubed_cell(x, y);
        (k != Self::OFF_MAP).then_some(k as usize)
    }

    /// What [`Self::cubed_cell`] returns for an end point off the map; [`Self::cubed_at`] scores it
    /// as `d = max_dist`. No cell has this index ([`Self::new`]).
    pub const OFF_MAP: u32 = u32::MAX;

    /// The row-major index of the cell holding `(x, y)`, [`Self::OFF_MAP`] off the map: the first
    /// half of [`Self::cubed_score`], which the filter runs for a whole beam before it reads the
    /// field, so that many reads are in flight at once.
    ///
    /// The bounds are tested on the scaled coordinates `u, v` rather than on the converted
    /// `⌊u⌋, ⌊v⌋`: for `u ≥ 0` and an integer width `w`, `u < w` holds exactly when `⌊u⌋ < w`, so
    /// both tests accept the same cells.
    #[inline]
    pub fn cubed_cell(&self, x: Real, y: Real) -> u32 {
        let u = (x - self.origin[0]) * self.inv_res;
        let v = (y - self.origin[1]) * self.inv_res;
        // `&` rather than `&&` and wrapping arithmetic: no branch, so that a beam's cells are
        // computed two particles at a time.
        let inside = (u >= 0.0) & (u < self.width_real) & (v >= 0.0) & (v < self.height_real);
        let k = (v as u32)
            .wrapping_mul(self.width_u32)
            .wrapping_add(u as u32);
        if inside { k } else { Self::OFF_MAP }
    }

    /// The cube `p_z³` stored for cell `k` (an index from [`Self::cubed_cell`]; off the map for
    /// [`Self::OFF_MAP`] or any other index past the last cell): the second half of
    /// [`Self::cubed_score`].
    #[inline]
    pub fn cubed_at(&self, k: u32) -> Real {
        self.cubed
            .get(k as usize)
            .map_or(self.cubed_off_map, |&c| Real::from(c) * self.cubed_unit)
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
        self.cubed_at(self.cubed_cell(x, y))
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

    /// The branch-free cell test finds the cell the saturating conversion `⌊u⌋ < width` finds,
    /// at the map's edges, just outside them, far outside and for NaN.
    #[test]
    fn cells_are_those_of_the_saturating_conversion() {
        let mut map = OccupancyMap::free([-1.0, 2.0], 0.1, 30, 20).unwrap();
        map.set_occupied(3, 4);
        let f = LikelihoodField::new(&map, 2.0, 0.95, 0.05, 0.2, 30.0).unwrap();
        let reference = |x: Real, y: Real| -> u32 {
            let u = (x - -1.0) * (1.0 / 0.1);
            let v = (y - 2.0) * (1.0 / 0.1);
            if u >= 0.0 && v >= 0.0 && (u as usize) < 30 && (v as usize) < 20 {
                (v as usize * 30 + u as usize) as u32
            } else {
                LikelihoodField::OFF_MAP
            }
        };
        let coords = [
            -1e30,
            -2.0,
            -1.0 - 1e-12,
            -1.0,
            -0.95,
            0.0,
            1.0,
            1.95,
            1.999_999,
            2.0,
            2.0 + 1e-12,
            3.9,
            4.0,
            4.05,
            1e30,
            f64::NAN,
            f64::INFINITY,
        ];
        for &x in &coords {
            for &y in &coords {
                assert_eq!(f.cubed_cell(x, y), reference(x, y), "({x}, {y})");
            }
        }
    }
}
