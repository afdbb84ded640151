//! [`GridHistory`]: an occupancy grid through time, from the step each cell was first marked.

use swarmslam_estimators::grid_slam::OccupancyGrid;

/// A grid SLAM estimator's map at every recorded step. Grid SLAM only ever sets cells, so the
/// grid at step k is exactly the cells first marked at or before k: one `u32` per cell instead
/// of one grid per step.
#[derive(Clone, Debug, PartialEq)]
pub struct GridHistory {
    /// Lower-left corner, metres.
    pub origin: [f64; 2],
    /// Cell size, metres.
    pub cell: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Step at which each cell (row-major from y_min) was first seen occupied, `u32::MAX` never.
    first_marked: Vec<u32>,
    /// Occupied cells seen so far (to skip unchanged grids cheaply).
    marked: usize,
}

impl GridHistory {
    /// An empty history shaped like `grid`.
    pub fn new(grid: &OccupancyGrid) -> Self {
        let (nx, ny) = grid.dims();
        Self {
            origin: grid.origin(),
            cell: grid.cell_size(),
            nx,
            ny,
            first_marked: vec![u32::MAX; nx * ny],
            marked: 0,
        }
    }

    /// Records the cells of `grid` occupied after `step` that were not occupied before.
    pub fn record(&mut self, grid: &OccupancyGrid, step: u64) {
        let step = u32::try_from(step).unwrap_or(u32::MAX - 1);
        let cells = grid.cells();
        if cells.len() != self.first_marked.len() {
            return;
        }
        for (first, &c) in self.first_marked.iter_mut().zip(cells) {
            if c != 0 && *first == u32::MAX {
                *first = step;
                self.marked += 1;
            }
        }
    }

    /// True if cell `(i, j)` was occupied after step `step`.
    pub fn occupied_at(&self, i: usize, j: usize, step: u64) -> bool {
        i < self.nx
            && j < self.ny
            && u64::from(self.first_marked[j * self.nx + i]) <= step
            && self.first_marked[j * self.nx + i] != u32::MAX
    }

    /// Number of cells occupied after step `step`.
    pub fn count_at(&self, step: u64) -> usize {
        self.first_marked
            .iter()
            .filter(|&&f| f != u32::MAX && u64::from(f) <= step)
            .count()
    }

    /// Occupied cells recorded so far (the latest step's count).
    pub fn marked(&self) -> usize {
        self.marked
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn earlier_steps_see_only_earlier_marks() {
        let mut grid = OccupancyGrid::new(0.0, 0.0, 4.0, 4.0, 1.0);
        let mut h = GridHistory::new(&grid);
        grid.mark(0.5, 0.5, 0);
        h.record(&grid, 3);
        grid.mark(2.5, 1.5, 0);
        h.record(&grid, 7);
        assert_eq!((h.count_at(2), h.count_at(3), h.count_at(7)), (0, 1, 2));
        assert!(h.occupied_at(2, 1, 7) && !h.occupied_at(2, 1, 6));
        assert!(h.occupied_at(0, 0, 100) && !h.occupied_at(9, 9, 100));
        assert_eq!(h.marked(), 2);
    }
}
