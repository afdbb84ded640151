//! Resampling schemes (docs/estimators.md#particle-weights-and-resampling): systematic (low-variance, the default) and stratified.

use rand::Rng;
use serde::{Deserialize, Serialize};
use swarmslam_core::Real;

/// How a particle set is resampled; `resampler = "systematic" | "stratified"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Resampler {
    /// Low-variance resampling (*Probabilistic Robotics* Table 4.4): one `u_0 ~ U(0, 1/N)`, then
    /// `u_k = u_0 + k/N`.
    #[default]
    Systematic,
    /// Bailey's `stratified_resample`: `u_k = (k + U_k)/N` with independent `U_k ~ U(0, 1)`.
    Stratified,
}

impl Resampler {
    /// Draws `n = weights.len()` ancestor indices into `out` (cleared first; no allocation once
    /// `out` has capacity `n`).
    ///
    /// `weights` must be normalised (non-negative, summing to 1 up to rounding). Each index `i` is
    /// selected `N w̃_i` times in expectation; with systematic resampling the count is
    /// `⌊N w̃_i⌋` or `⌈N w̃_i⌉`. A zero weight is never selected (unless every weight is zero).
    pub fn resample<R: Rng + ?Sized>(&self, weights: &[Real], rng: &mut R, out: &mut Vec<usize>) {
        out.clear();
        let n = weights.len();
        if n == 0 {
            return;
        }
        // Never select a zero weight, even when rounding leaves the total short of 1.
        let last = weights.iter().rposition(|&w| w > 0.0).unwrap_or(n - 1);
        let inv_n = 1.0 / n as Real;
        let u0 = rng.random::<Real>() * inv_n;
        let mut i = 0;
        let mut c = weights[0];
        for k in 0..n {
            let u = match self {
                Resampler::Systematic => u0 + k as Real * inv_n,
                Resampler::Stratified => (k as Real + rng.random::<Real>()) * inv_n,
            };
            while i < last && (u > c || weights[i] <= 0.0) {
                i += 1;
                c += weights[i];
            }
            out.push(i);
        }
    }
}
