//! KLD-sampling (Fox, "Adapting the sample size in particle filters through KLD-sampling", IJRR
//! 2003; *Probabilistic Robotics* Table 8.4): the particle count that bounds, with probability
//! `1 − δ`, the Kullback–Leibler divergence between the sample-based and the true posterior by
//! `ε`, given the number `k` of histogram bins the samples occupy.

use rustc_hash::FxHashSet;
use swarmslam_core::{Pose2, Real};

/// The KLD bound `n = (k − 1) / (2ε) · (1 − 2/(9(k−1)) + √(2/(9(k−1))) · z)³`, rounded up and
/// clamped to `[min, max]`; `min` for `k ≤ 1`.
///
/// Decision (docs/DECISIONS.md): *Probabilistic Robotics* Table 8.4 leaves the bound at 0 until a
/// second bin is occupied, so a set inside one bin keeps `min` particles; ROS's
/// `pf_resample_limit` returns `max` there, which would hold a filter converged into one bin at
/// its largest set.
pub fn kld_limit(k: usize, err: Real, z: Real, min: usize, max: usize) -> usize {
    if k <= 1 {
        return min.min(max);
    }
    let km1 = (k - 1) as Real;
    let b = 2.0 / (9.0 * km1);
    let x = 1.0 - b + b.sqrt() * z;
    let n = (km1 / (2.0 * err) * x * x * x).ceil();
    if n >= max as Real {
        max
    } else {
        (n as usize).max(min)
    }
}

/// The pose histogram: bins of `bin_xy × bin_xy × bin_theta`, headings wrapped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseBins {
    inv_xy: Real,
    inv_theta: Real,
    n_theta: i32,
}

impl PoseBins {
    /// Bins of `bin_xy` metres and `bin_theta` radians (both > 0).
    pub fn new(bin_xy: Real, bin_theta: Real) -> Self {
        let n_theta = ((2.0 * std::f64::consts::PI / bin_theta).ceil() as i32).max(1);
        Self {
            inv_xy: 1.0 / bin_xy,
            inv_theta: Real::from(n_theta) / (2.0 * std::f64::consts::PI),
            n_theta,
        }
    }

    /// The bin of a pose.
    #[inline]
    pub fn key(&self, p: &Pose2) -> (i32, i32, i32) {
        let t = floor_i32((p.theta + std::f64::consts::PI) * self.inv_theta);
        (
            floor_i32(p.x * self.inv_xy),
            floor_i32(p.y * self.inv_xy),
            t.rem_euclid(self.n_theta),
        )
    }

    /// Number of heading bins.
    pub fn n_theta(&self) -> i32 {
        self.n_theta
    }
}

/// `x.floor() as i32` (saturating at the `i32` limits, 0 for NaN) without a call to `floor`, which
/// the x86-64 baseline has no instruction for: the truncation `t` of `x` is its floor unless `x`
/// is negative and not an integer, then the floor is `t − 1`. Exact, since `t` converts back to
/// `x` itself wherever `x` has a fraction (`|x| < 2⁵³`).
#[inline]
fn floor_i32(x: Real) -> i32 {
    let t = x as i64;
    let floor = if (t as Real) > x {
        t.saturating_sub(1)
    } else {
        t
    };
    floor.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
}

/// The set of occupied bins while a new particle set is drawn; keeps its capacity between uses.
#[derive(Clone, Debug, Default)]
pub struct BinSet {
    bins: FxHashSet<(i32, i32, i32)>,
}

impl BinSet {
    /// An empty set with room for `n` bins.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            bins: FxHashSet::with_capacity_and_hasher(n, Default::default()),
        }
    }

    /// Forgets every bin (capacity kept).
    pub fn clear(&mut self) {
        self.bins.clear();
    }

    /// Adds a bin; returns the number of occupied bins.
    pub fn insert(&mut self, key: (i32, i32, i32)) -> usize {
        self.bins.insert(key);
        self.bins.len()
    }

    /// Number of occupied bins.
    pub fn len(&self) -> usize {
        self.bins.len()
    }

    /// True before the first insertion.
    pub fn is_empty(&self) -> bool {
        self.bins.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::chi_square::standard_normal_quantile as normal_quantile;

    #[test]
    fn the_bound_grows_with_the_bins_and_falls_with_the_error() {
        let z = normal_quantile(0.99);
        assert!((z - 2.326_347_874).abs() < 1e-8, "{z}");
        assert!((normal_quantile(0.5)).abs() < 1e-9);
        assert!((normal_quantile(0.025) + 1.959_963_985).abs() < 1e-8);
        assert_eq!(kld_limit(1, 0.01, z, 100, 5000), 100, "one bin: min");
        let two = kld_limit(2, 0.01, z, 1, 100_000);
        let many = kld_limit(200, 0.01, z, 1, 100_000);
        assert!(two < many);
        assert!(kld_limit(200, 0.05, z, 1, 100_000) < many);
        // 200 bins: χ²₁₉₉(0.99) / 2ε ≈ 248.3 / 0.02 (Wilson–Hilferty, worked by hand).
        assert!((many as f64 - 12_416.0).abs() < 5.0, "{many}");
        assert_eq!(kld_limit(3, 0.01, z, 500, 5000), 500, "floored at min");
    }

    #[test]
    fn the_integer_floor_is_the_float_floor_saturated() {
        for x in [
            0.0,
            -0.0,
            0.5,
            -0.5,
            -1.0,
            1.0 - 1e-16,
            -1e-300,
            2.5e9,
            -2.5e9,
            2_147_483_647.5,
            -2_147_483_648.5,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
            9.3e18,
            -9.3e18,
            1e30,
            -1e30,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            assert_eq!(floor_i32(x), x.floor() as i32, "{x}");
        }
    }

    #[test]
    fn bins_wrap_the_heading_and_count_distinct_cells() {
        let b = PoseBins::new(0.5, 10f64.to_radians());
        assert_eq!(b.n_theta(), 36);
        let k1 = b.key(&Pose2::new(0.1, 0.1, std::f64::consts::PI - 1e-9));
        let k2 = b.key(&Pose2::new(0.2, 0.4, -std::f64::consts::PI));
        assert_eq!((k1.0, k1.1), (k2.0, k2.1));
        assert_eq!(k1.2, 35);
        assert_eq!(k2.2, 0);
        let mut s = BinSet::with_capacity(8);
        assert!(s.is_empty());
        s.insert(k1);
        s.insert(k1);
        assert_eq!(s.insert(k2), 2);
        assert_eq!(s.len(), 2);
    }
}
