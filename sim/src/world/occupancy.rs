//! The floor plan of a world as an [`OccupancyMap`]: what a map-based localiser (`amcl`) is given.
//!
//! Only the static obstacles go in: movers (pedestrians, cars) are absent, as they are from the
//! map an AMCL user records once and loads every day.

use super::WorldLayout;
use swarmslam_core::{OccupancyMap, Point2};

/// Margin added around the world's bounds, metres, so that outer walls standing on the bounds are
/// inside the map.
pub const MAP_MARGIN: f64 = 1.0;

impl WorldLayout {
    /// Rasterises the static obstacles at `resolution` metres per cell over the world's bounds
    /// grown by [`MAP_MARGIN`]: a cell is a surface ([`OccupancyMap::OCCUPIED`]) if an obstacle's
    /// boundary comes within half its diagonal of the cell's centre (every cell a wall passes
    /// through, the rim of circles and boxes), and [`OccupancyMap::INTERIOR`] deeper inside a
    /// solid. Only surfaces attract beam end points in the likelihood field; a filled building
    /// would score end points anywhere inside it as perfect fits and pull the particles into it.
    /// Each obstacle only visits the cells of its bounding box, so the cost is the sum of
    /// the obstacles' areas in cells plus one pass to allocate the grid.
    ///
    /// Returns `None` if `resolution` is not finite and positive or the grid would exceed
    /// `max_cells` cells (the caller reports either as a scenario error).
    pub fn occupancy_map(&self, resolution: f64, max_cells: usize) -> Option<OccupancyMap> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return None;
        }
        let (lo, hi) = self.bounds;
        let lo = [lo.x - MAP_MARGIN, lo.y - MAP_MARGIN];
        let hi = [hi.x + MAP_MARGIN, hi.y + MAP_MARGIN];
        let w = ((hi[0] - lo[0]) / resolution).ceil();
        let h = ((hi[1] - lo[1]) / resolution).ceil();
        if !(w >= 1.0 && h >= 1.0 && w * h <= max_cells as f64) {
            return None;
        }
        let mut map = OccupancyMap::free(lo, resolution, w as usize, h as usize)?;
        let (width, height) = map.dims();
        let reach = 0.5 * std::f64::consts::SQRT_2 * resolution;
        let index = |v: f64, o: f64, n: usize| -> usize {
            (((v - o) / resolution).floor().max(0.0) as usize).min(n - 1)
        };
        for o in &self.obstacles {
            let (a, b) = o.shape.aabb();
            let (i0, i1) = (
                index(a.x - reach, lo[0], width),
                index(b.x + reach, lo[0], width),
            );
            let (j0, j1) = (
                index(a.y - reach, lo[1], height),
                index(b.y + reach, lo[1], height),
            );
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let c = map.cell_center(i, j);
                    let d = o.shape.distance(&Point2::new(c[0], c[1]));
                    if d.abs() <= reach {
                        map.set_occupied(i, j);
                    } else if d < 0.0 {
                        map.set_interior(i, j);
                    }
                }
            }
        }
        Some(map)
    }
}

#[cfg(test)]
mod tests {
    use crate::geometry::{Obstacle, ObstacleKind, Primitive};
    use crate::world::WorldLayout;
    use swarmslam_core::Point2;

    fn layout(shapes: Vec<Primitive>) -> WorldLayout {
        WorldLayout {
            bounds: (Point2::new(0.0, 0.0), Point2::new(10.0, 10.0)),
            obstacles: shapes
                .into_iter()
                .map(|shape| Obstacle {
                    shape,
                    kind: ObstacleKind::Object,
                    label: String::new(),
                })
                .collect(),
            ..WorldLayout::default()
        }
    }

    #[test]
    fn solids_are_filled_walls_are_lines_and_the_rest_is_free() {
        let l = layout(vec![
            Primitive::Circle {
                center: Point2::new(3.0, 3.0),
                radius: 1.0,
            },
            Primitive::Segment {
                a: Point2::new(6.0, 1.0),
                b: Point2::new(6.0, 9.0),
            },
        ]);
        let m = l.occupancy_map(0.1, 1_000_000).unwrap();
        assert_eq!(m.dims(), (120, 120));
        let occ = |x: f64, y: f64| {
            let (i, j) = m.cell(x, y).unwrap();
            m.is_occupied(i, j)
        };
        assert!(occ(3.0, 3.0), "inside the disc");
        assert!(occ(3.95, 3.0), "on the rim");
        let cell = |x: f64, y: f64| {
            let (i, j) = m.cell(x, y).unwrap();
            m.cells()[j * 120 + i]
        };
        assert_eq!(cell(3.0, 3.0), swarmslam_core::OccupancyMap::INTERIOR);
        assert_eq!(cell(3.95, 3.0), swarmslam_core::OccupancyMap::OCCUPIED);
        assert!(!occ(4.2, 3.0));
        assert!(occ(6.0, 5.0), "on the wall");
        assert!(
            !occ(6.2, 5.0) && !occ(5.8, 5.0),
            "a wall is about one cell wide"
        );
        assert!(!occ(8.0, 8.0));
        // Between the disc and a one-cell wall, and the disc grown by half a cell diagonal and a
        // two-cell wall (the wall at x = 6 lies on a cell boundary, so both neighbours take it).
        let filled = m.cells().iter().filter(|&&c| c != 0).count() as f64;
        let reach = 0.5 * std::f64::consts::SQRT_2 * 0.1;
        let (lo, hi) = (
            std::f64::consts::PI / 0.01 + 80.0,
            // plus half the rim's cells, for the lattice's rounding at the rim
            std::f64::consts::PI * (1.0 + reach).powi(2) / 0.01
                + 2.0 * 82.0
                + std::f64::consts::PI * (1.0 + reach) / 0.1,
        );
        assert!((lo..=hi).contains(&filled), "{filled} not in [{lo}, {hi}]");
    }

    #[test]
    fn oversized_or_degenerate_grids_are_refused() {
        let l = layout(vec![]);
        assert!(l.occupancy_map(0.001, 1_000_000).is_none());
        assert!(l.occupancy_map(0.0, 1_000_000).is_none());
        assert!(l.occupancy_map(f64::NAN, 1_000_000).is_none());
        assert_eq!(
            l.occupancy_map(0.5, 1_000_000).unwrap().free_count(),
            24 * 24
        );
    }
}
