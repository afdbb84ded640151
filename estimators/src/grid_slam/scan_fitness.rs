//! The scan-matching objective `f(z) = (N_valid − N_fit(z)) / N_valid` (ALGORITHMS.md §2.15).

use super::OccupancyGrid;
use crate::optim::Fitness;

/// The objective for one scan: valid beams `(d_i, φ_i)` projected from `(x_0 + δx, y_0 + δy,
/// θ_0 + δθ)` onto the grid. Evaluation allocates nothing: O(N_valid).
#[derive(Clone, Copy, Debug)]
pub struct ScanFitness<'a> {
    /// The map built from the previous scans.
    pub grid: &'a OccupancyGrid,
    /// The previous pose `(x_0, y_0, θ_0)`.
    pub pose: [f64; 3],
    /// Valid beams `(d_i, φ_i)`, metres and sensor-frame radians.
    pub beams: &'a [(f64, f64)],
}

impl ScanFitness<'_> {
    /// `N_fit(z)`: valid beam endpoints that fall on occupied cells.
    pub fn fits(&self, z: &[f64]) -> usize {
        let (x, y, th) = (
            self.pose[0] + z[0],
            self.pose[1] + z[1],
            self.pose[2] + z[2],
        );
        self.beams
            .iter()
            .filter(|(d, phi)| {
                let (s, c) = (th + phi).sin_cos();
                self.grid.occupied(x + d * c, y + d * s)
            })
            .count()
    }
}

impl Fitness for ScanFitness<'_> {
    /// `f(z) ∈ [0, 1]`; 1 when no beam is valid.
    fn eval(&mut self, z: &[f64]) -> f64 {
        let n = self.beams.len();
        if n == 0 {
            return 1.0;
        }
        (n - self.fits(z)) as f64 / n as f64
    }
}
