//! Degeneracy diagnostics of a particle set (docs/estimators.md#particle-set-health): the number
//! of distinct poses and the surviving lineages of the initial set. With `N_eff` and the
//! resampling events they show whether a filter still holds a spread of hypotheses or has
//! collapsed onto a few copies of one.

use swarmslam_core::Pose2;

/// The ancestor of a particle that does not descend from the initial set (a pose injected by
/// augmented MCL's recovery, or drawn afresh by a swarm step that replaces resampling).
pub const NO_LINEAGE: u32 = u32::MAX;

/// For each particle, the index of the particle of the initial set it descends from.
///
/// Resampling copies particles, and with them their ancestor; a lineage dies when no particle
/// descends from it any longer. The count of surviving lineages is the path-degeneracy measure of
/// FastSLAM's consistency analysis (Bailey, Nieto and Nebot, ICRA 2006): once it is 1, every
/// particle shares one history and the map's past can no longer be revised.
#[derive(Clone, Debug, Default)]
pub struct Lineages {
    ancestor: Vec<u32>,
    next: Vec<u32>,
    seen: Vec<bool>,
    surviving: usize,
}

impl Lineages {
    /// `n` particles, each its own lineage.
    pub fn new(n: usize) -> Self {
        let mut l = Self::default();
        l.reset(n);
        l
    }

    /// Restarts with `n` particles, each its own lineage (a new initial set).
    pub fn reset(&mut self, n: usize) {
        self.ancestor.clear();
        self.ancestor
            .extend((0..n).map(|i| u32::try_from(i).unwrap_or(NO_LINEAGE)));
        self.seen.clear();
        self.seen.resize(n, false);
        self.recount();
    }

    /// After resampling: particle `k` of the new set is a copy of particle `parents[k]` of the old
    /// one. No allocation once the buffers have grown to the set size.
    pub fn resampled(&mut self, parents: &[usize]) {
        self.next.clear();
        let ancestor = &self.ancestor;
        self.next.extend(
            parents
                .iter()
                .map(|&p| ancestor.get(p).copied().unwrap_or(NO_LINEAGE)),
        );
        std::mem::swap(&mut self.ancestor, &mut self.next);
        self.recount();
    }

    /// Starts a new set built one particle at a time ([`Self::push_copy`], [`Self::push_new`]),
    /// for filters whose set size changes (KLD-sampling); [`Self::finish`] makes it current.
    pub fn begin(&mut self) {
        self.next.clear();
    }

    /// The next particle of the set under construction copies old particle `parent`.
    pub fn push_copy(&mut self, parent: usize) {
        let a = self.lineage_of(parent);
        self.next.push(a);
    }

    /// The next particle of the set under construction takes the lineage of particle `k` of the
    /// same set, pushed earlier ([`NO_LINEAGE`] if `k` has not been pushed yet).
    pub fn push_like(&mut self, k: usize) {
        let a = self.next.get(k).copied().unwrap_or(NO_LINEAGE);
        self.next.push(a);
    }

    /// The next particle of the set under construction descends from no initial particle.
    pub fn push_new(&mut self) {
        self.next.push(NO_LINEAGE);
    }

    /// Makes the set built since [`Self::begin`] current.
    pub fn finish(&mut self) {
        std::mem::swap(&mut self.ancestor, &mut self.next);
        self.recount();
    }

    /// The lineage of particle `k` ([`NO_LINEAGE`] if out of range).
    pub fn lineage_of(&self, k: usize) -> u32 {
        self.ancestor.get(k).copied().unwrap_or(NO_LINEAGE)
    }

    /// Number of lineages of the initial set that some particle still descends from.
    pub fn surviving(&self) -> usize {
        self.surviving
    }

    fn recount(&mut self) {
        self.seen.iter_mut().for_each(|s| *s = false);
        let mut n = 0;
        for &a in &self.ancestor {
            if let Some(s) = self.seen.get_mut(a as usize)
                && !*s
            {
                *s = true;
                n += 1;
            }
        }
        self.surviving = n;
    }
}

/// Number of distinct poses among `poses` (bit-exact: two copies of a resampled particle are one
/// pose until the motion model moves them apart; `-0.0` and `0.0` count as one). `scratch` is
/// reused, so the count allocates nothing once it has grown to the set size.
pub fn distinct_poses<'a>(
    poses: impl IntoIterator<Item = &'a Pose2>,
    scratch: &mut Vec<[u64; 3]>,
) -> usize {
    scratch.clear();
    let bits = |v: f64| (v + 0.0).to_bits();
    scratch.extend(
        poses
            .into_iter()
            .map(|p| [bits(p.x), bits(p.y), bits(p.theta)]),
    );
    scratch.sort_unstable();
    scratch.dedup();
    scratch.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lineages_die_out_under_resampling_and_injected_particles_have_none() {
        let mut l = Lineages::new(4);
        assert_eq!(l.surviving(), 4);
        l.resampled(&[0, 0, 2, 3]);
        assert_eq!(l.surviving(), 3);
        l.resampled(&[3, 2, 2, 2]);
        assert_eq!((l.surviving(), l.lineage_of(0), l.lineage_of(1)), (2, 3, 2));
        l.begin();
        l.push_copy(1);
        l.push_new();
        l.push_copy(9);
        l.push_like(0);
        l.finish();
        assert_eq!(l.surviving(), 1);
        assert_eq!(l.lineage_of(3), l.lineage_of(0));
        assert_eq!(l.lineage_of(1), NO_LINEAGE);
        assert_eq!(
            l.lineage_of(2),
            NO_LINEAGE,
            "a parent out of range has no lineage"
        );
        l.reset(2);
        assert_eq!(l.surviving(), 2);
    }

    #[test]
    fn copies_are_one_pose_and_signed_zeros_too() {
        let a = Pose2::new(1.0, 2.0, 0.5);
        let b = Pose2::new(1.0, 2.0, 0.5 + 1e-15);
        let z = Pose2::new(0.0, 0.0, 0.0);
        let nz = Pose2::new(-0.0, 0.0, -0.0);
        let mut s = Vec::new();
        assert_eq!(distinct_poses(&[a, a, b, z, nz], &mut s), 3);
        assert_eq!(distinct_poses(&[], &mut s), 0);
    }
}
