//! Grid-based scan-matching SLAM without odometry (P4, docs/estimators.md#grid_scanmatch_slam): the binary
//! occupancy grid, the scan-matching objective and the estimator.

mod grid_scanmatch_slam;
mod occupancy_grid;
mod scan_fitness;

pub use grid_scanmatch_slam::{
    GridOptimizer, GridScanMatchConfig, GridScanMatchSlam, MAX_GRID_CELLS,
};
pub use occupancy_grid::OccupancyGrid;
pub use scan_fitness::ScanFitness;
