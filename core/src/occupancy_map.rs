//! [`OccupancyMap`]: the floor plan a map-based localiser is given, as a grid of occupied and free
//! cells (what an AMCL user loads from a map server).

use crate::Real;

/// A binary occupancy grid over `[origin.x, origin.x + width·resolution) × [origin.y, …)`.
///
/// Cell `(i, j)` covers `[origin.x + i·res, origin.x + (i+1)·res) × [origin.y + j·res, …)` and is
/// stored at `j · width + i` as [`OccupancyMap::FREE`], [`OccupancyMap::OCCUPIED`] (a surface a beam
/// can hit) or [`OccupancyMap::INTERIOR`] (inside a solid: neither free nor a surface, as the
/// unknown inside of a building in a recorded map). Everything outside the grid counts as unknown:
/// [`OccupancyMap::cell`] returns `None` there.
#[derive(Clone, Debug, PartialEq)]
pub struct OccupancyMap {
    origin: [Real; 2],
    resolution: Real,
    width: usize,
    height: usize,
    cells: Vec<u8>,
}

impl OccupancyMap {
    /// Cell value of free space.
    pub const FREE: u8 = 0;
    /// Cell value of an obstacle's surface.
    pub const OCCUPIED: u8 = 1;
    /// Cell value of the inside of a solid obstacle.
    pub const INTERIOR: u8 = 2;

    /// An all-free map of `width × height` cells of side `resolution` metres, lower-left corner at
    /// `origin`. `None` if the resolution is not finite and positive, the origin is not finite, or
    /// a dimension is zero.
    pub fn free(origin: [Real; 2], resolution: Real, width: usize, height: usize) -> Option<Self> {
        let ok = resolution.is_finite()
            && resolution > 0.0
            && origin.iter().all(|v| v.is_finite())
            && width > 0
            && height > 0;
        ok.then(|| Self {
            origin,
            resolution,
            width,
            height,
            cells: vec![0; width * height],
        })
    }

    /// Lower-left corner of cell `(0, 0)`, metres.
    pub fn origin(&self) -> [Real; 2] {
        self.origin
    }

    /// Side of a cell, metres.
    pub fn resolution(&self) -> Real {
        self.resolution
    }

    /// `(width, height)` in cells.
    pub fn dims(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// The cells, row by row from the bottom (`j · width + i`): [`Self::FREE`], [`Self::OCCUPIED`]
    /// or [`Self::INTERIOR`].
    pub fn cells(&self) -> &[u8] {
        &self.cells
    }

    /// The cell holding the point `(x, y)`, or `None` outside the grid.
    #[inline]
    pub fn cell(&self, x: Real, y: Real) -> Option<(usize, usize)> {
        let u = (x - self.origin[0]) / self.resolution;
        let v = (y - self.origin[1]) / self.resolution;
        if u >= 0.0 && v >= 0.0 {
            let (i, j) = (u as usize, v as usize);
            if i < self.width && j < self.height {
                return Some((i, j));
            }
        }
        None
    }

    /// The centre of cell `(i, j)`, metres.
    #[inline]
    pub fn cell_center(&self, i: usize, j: usize) -> [Real; 2] {
        [
            self.origin[0] + (i as Real + 0.5) * self.resolution,
            self.origin[1] + (j as Real + 0.5) * self.resolution,
        ]
    }

    /// Whether cell `(i, j)` blocks a beam: a surface or the inside of a solid (`false` outside
    /// the grid).
    #[inline]
    pub fn is_occupied(&self, i: usize, j: usize) -> bool {
        i < self.width && j < self.height && self.cells[j * self.width + i] != Self::FREE
    }

    /// Whether cell `(i, j)` is free space (`false` outside the grid).
    #[inline]
    pub fn is_free(&self, i: usize, j: usize) -> bool {
        i < self.width && j < self.height && self.cells[j * self.width + i] == Self::FREE
    }

    /// Marks cell `(i, j)` as a surface (ignored outside the grid).
    pub fn set_occupied(&mut self, i: usize, j: usize) {
        if i < self.width && j < self.height {
            self.cells[j * self.width + i] = Self::OCCUPIED;
        }
    }

    /// Marks cell `(i, j)` as the inside of a solid, unless it is a surface (ignored outside the
    /// grid).
    pub fn set_interior(&mut self, i: usize, j: usize) {
        if i < self.width && j < self.height {
            let c = &mut self.cells[j * self.width + i];
            if *c == Self::FREE {
                *c = Self::INTERIOR;
            }
        }
    }

    /// The number of free cells.
    pub fn free_count(&self) -> usize {
        self.cells.iter().filter(|&&c| c == Self::FREE).count()
    }

    /// The number of surface cells.
    pub fn occupied_count(&self) -> usize {
        self.cells.iter().filter(|&&c| c == Self::OCCUPIED).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_indexed_from_the_lower_left_corner() {
        let mut m = OccupancyMap::free([-1.0, 2.0], 0.5, 4, 3).unwrap();
        assert_eq!(m.cell(-1.0, 2.0), Some((0, 0)));
        assert_eq!(m.cell(0.99, 3.49), Some((3, 2)));
        assert_eq!(m.cell(1.0, 2.0), None);
        assert_eq!(m.cell(-1.01, 2.0), None);
        assert_eq!(m.cell_center(1, 2), [-0.25, 3.25]);
        m.set_occupied(1, 2);
        m.set_occupied(9, 9);
        m.set_interior(2, 2);
        m.set_interior(1, 2);
        assert!(m.is_occupied(1, 2) && m.is_occupied(2, 2));
        assert!(!m.is_free(2, 2) && m.is_free(0, 0));
        assert!(!m.is_occupied(9, 9));
        assert_eq!(m.free_count(), 10);
        assert_eq!(m.occupied_count(), 1, "a surface stays a surface");
    }

    #[test]
    fn degenerate_maps_are_refused() {
        assert!(OccupancyMap::free([0.0, 0.0], 0.0, 4, 4).is_none());
        assert!(OccupancyMap::free([0.0, 0.0], f64::NAN, 4, 4).is_none());
        assert!(OccupancyMap::free([f64::INFINITY, 0.0], 0.1, 4, 4).is_none());
        assert!(OccupancyMap::free([0.0, 0.0], 0.1, 0, 4).is_none());
    }
}
