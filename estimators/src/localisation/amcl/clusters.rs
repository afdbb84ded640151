//! The pose AMCL reports: particles grouped into clusters of adjacent histogram bins (ROS
//! `pf_cluster_stats`), and the weighted mean and covariance of the heaviest cluster. A global
//! start or a kidnap leaves several hypotheses; their common mean would lie between them.

use super::kld::PoseBins;
use crate::particle::{PoseMoments, weighted_pose_moments};
use rustc_hash::FxHashMap;
use swarmslam_core::{Pose2, Real};

type Key = (i32, i32, i32);

/// The 13 neighbour offsets `(dx, dy, dθ)` that come after `(0, 0, 0)` in lexicographic order:
/// half of the 26-neighbourhood, enough for a union–find, since adjacency is symmetric.
const FORWARD: [Key; 13] = {
    let mut out = [(0, 0, 0); 13];
    let mut n = 0;
    let mut dx = -1;
    while dx <= 1 {
        let mut dy = -1;
        while dy <= 1 {
            let mut dt = -1;
            while dt <= 1 {
                if dx > 0 || (dx == 0 && (dy > 0 || (dy == 0 && dt > 0))) {
                    out[n] = (dx, dy, dt);
                    n += 1;
                }
                dt += 1;
            }
            dy += 1;
        }
        dx += 1;
    }
    out
};

/// Reusable buffers of the clustering (no allocation once they have grown to the particle count).
#[derive(Clone, Debug, Default)]
pub struct Clusterer {
    /// Bin key → index into `bins`, in order of first occupation.
    index: FxHashMap<Key, u32>,
    bins: Vec<Key>,
    parent: Vec<u32>,
    mass: Vec<Real>,
    bin_of: Vec<u32>,
    members: Vec<Pose2>,
    member_w: Vec<Real>,
}

/// What the clustering found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClusterStats {
    /// Mean and covariance of the heaviest cluster, its weights renormalised.
    pub best: PoseMoments,
    /// Total weight of the heaviest cluster.
    pub best_weight: Real,
    /// Number of clusters.
    pub clusters: usize,
}

impl Clusterer {
    /// Clusters `particles` with normalised `weights` over the bins of `bins` (26-connected,
    /// headings wrapped). Ties between equally heavy clusters go to the one whose first bin was
    /// occupied first (in particle order).
    pub fn cluster(
        &mut self,
        particles: &[Pose2],
        weights: &[Real],
        bins: &PoseBins,
    ) -> ClusterStats {
        self.index.clear();
        self.bins.clear();
        self.bin_of.clear();
        // Room for one bin per particle at once, so that a later set spread over more bins
        // than any before does not reallocate.
        let size = particles.len();
        self.index.reserve(size);
        self.bins.reserve(size);
        self.parent.reserve(size);
        self.mass.reserve(size);
        for p in particles {
            let k = bins.key(p);
            let next = self.bins.len() as u32;
            let b = *self.index.entry(k).or_insert(next);
            if b == next {
                self.bins.push(k);
            }
            self.bin_of.push(b);
        }
        let n = self.bins.len();
        self.parent.clear();
        self.parent.extend(0..n as u32);
        let nt = bins.n_theta();
        for b in 0..n {
            let (x, y, t) = self.bins[b];
            for &(dx, dy, dt) in &FORWARD {
                // Saturating: a particle far outside any map (huge noise) has a key at the
                // i32 limits, and its neighbour there is itself. The heading bin `t` is in
                // `0..nt`, so `t + dt` wraps by one turn at most.
                let t = match t + dt {
                    -1 => nt - 1,
                    n if n == nt => 0,
                    n => n,
                };
                let k = (x.saturating_add(dx), y.saturating_add(dy), t);
                if let Some(&o) = self.index.get(&k) {
                    union(&mut self.parent, b as u32, o);
                }
            }
        }
        self.mass.clear();
        self.mass.resize(n, 0.0);
        for (i, &w) in weights.iter().enumerate() {
            let root = find(&mut self.parent, self.bin_of[i]);
            self.mass[root as usize] += w;
        }
        let clusters = (0..n).filter(|&b| self.parent[b] == b as u32).count();
        let best_root = (0..n)
            .filter(|&b| self.parent[b] == b as u32)
            .max_by(|&a, &b| self.mass[a].total_cmp(&self.mass[b]).then(b.cmp(&a)))
            .unwrap_or(0);
        let best_weight = self.mass.get(best_root).copied().unwrap_or(0.0);
        self.members.clear();
        self.member_w.clear();
        for (i, (p, &w)) in particles.iter().zip(weights).enumerate() {
            if find(&mut self.parent, self.bin_of[i]) as usize == best_root {
                self.members.push(*p);
                self.member_w.push(if best_weight > 0.0 {
                    w / best_weight
                } else {
                    0.0
                });
            }
        }
        let best = weighted_pose_moments(self.members.iter().map(|p| (p, None)), &self.member_w);
        ClusterStats {
            best,
            best_weight,
            clusters,
        }
    }
}

fn find(parent: &mut [u32], mut a: u32) -> u32 {
    while parent[a as usize] != a {
        let up = parent[parent[a as usize] as usize];
        parent[a as usize] = up;
        a = up;
    }
    a
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        parent[hi as usize] = lo;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_heaviest_of_two_hypotheses_is_reported_not_their_middle() {
        let bins = PoseBins::new(0.5, 10f64.to_radians());
        let mut ps = Vec::new();
        let mut ws = Vec::new();
        for k in 0..30 {
            let d = 0.01 * f64::from(k);
            ps.push(Pose2::new(10.0 + d, 5.0, 0.1));
            ws.push(0.6 / 30.0);
            ps.push(Pose2::new(-20.0 + d, 5.0, 0.1));
            ws.push(0.4 / 30.0);
        }
        let s = Clusterer::default().cluster(&ps, &ws, &bins);
        assert_eq!(s.clusters, 2);
        assert!((s.best_weight - 0.6).abs() < 1e-12);
        assert!((s.best.mean.x - 10.145).abs() < 1e-9, "{}", s.best.mean.x);
        assert!(s.best.cov[(0, 0)] < 0.01);
    }

    /// Found by the fuzz campaign (envs/tests/fuzz_inputs.rs, seed 5005): a valid scenario whose
    /// amcl particles were thrown to coordinates beyond i32 bins overflowed the neighbour search.
    #[test]
    fn regression_particles_at_extreme_coordinates_cluster_without_overflow() {
        let bins = PoseBins::new(0.05, 10f64.to_radians());
        let ps = [
            Pose2::new(1e30, -1e30, 1e30),
            Pose2::new(-1e30, 1e30, -1e30),
            Pose2::new(f64::MAX, f64::MIN, 0.0),
            Pose2::new(0.0, 0.0, 0.0),
        ];
        let s = Clusterer::default().cluster(&ps, &[0.25; 4], &bins);
        // Keys saturate at the i32 limits, so the two particles out there may share a bin; the
        // one at the origin is never merged with them.
        assert!((2..=4).contains(&s.clusters), "{} clusters", s.clusters);
        assert!(
            (0.25..=0.5 + 1e-12).contains(&s.best_weight),
            "{}",
            s.best_weight
        );
    }

    #[test]
    fn headings_either_side_of_pi_are_one_cluster() {
        let bins = PoseBins::new(0.5, 10f64.to_radians());
        let ps = [
            Pose2::new(0.1, 0.1, std::f64::consts::PI - 0.01),
            Pose2::new(0.1, 0.1, -std::f64::consts::PI + 0.01),
        ];
        let s = Clusterer::default().cluster(&ps, &[0.5, 0.5], &bins);
        assert_eq!(s.clusters, 1);
        assert!(s.best.mean.theta.abs() > 3.0);
    }
}
