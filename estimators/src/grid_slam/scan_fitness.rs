//! The scan-matching objective `f(z) = (N_valid − N_fit(z)) / N_valid` (docs/estimators.md#grid_scanmatch_slam).

use super::OccupancyGrid;
use crate::optim::Fitness;

/// The objective for one scan: valid beam endpoints, given in the robot frame, projected from
/// `(x_0 + δx, y_0 + δy, θ_0 + δθ)` onto the grid. Evaluation allocates nothing and costs one
/// `sin_cos` plus O(N_valid) multiply-adds: the endpoints `(d_i cos φ_i, d_i sin φ_i)` are
/// computed once per scan ([`ScanFitness::beam_point`]) and rotated by `θ` per evaluation, which
/// equals projecting `(d_i, θ + φ_i)` up to rounding.
#[derive(Clone, Copy, Debug)]
pub struct ScanFitness<'a> {
    /// The map built from the previous scans.
    pub grid: &'a OccupancyGrid,
    /// The previous pose `(x_0, y_0, θ_0)`.
    pub pose: [f64; 3],
    /// Valid beam endpoints in the robot frame, metres (see [`ScanFitness::beam_point`]).
    pub points: &'a [[f64; 2]],
}

impl ScanFitness<'_> {
    /// The robot-frame endpoint `(d cos φ, d sin φ)` of a beam of range `d` at bearing `φ`.
    #[inline]
    pub fn beam_point(d: f64, phi: f64) -> [f64; 2] {
        let (s, c) = phi.sin_cos();
        [d * c, d * s]
    }

    /// `N_fit(z)`: valid beam endpoints that fall on occupied cells.
    pub fn fits(&self, z: &[f64]) -> usize {
        let (x, y) = (self.pose[0] + z[0], self.pose[1] + z[1]);
        let (s, c) = (self.pose[2] + z[2]).sin_cos();
        self.points
            .iter()
            .filter(|p| {
                self.grid
                    .occupied(x + c * p[0] - s * p[1], y + s * p[0] + c * p[1])
            })
            .count()
    }
}

impl Fitness for ScanFitness<'_> {
    /// `f(z) ∈ [0, 1]`; 1 when no beam is valid.
    fn eval(&mut self, z: &[f64]) -> f64 {
        let n = self.points.len();
        if n == 0 {
            return 1.0;
        }
        (n - self.fits(z)) as f64 / n as f64
    }
}
