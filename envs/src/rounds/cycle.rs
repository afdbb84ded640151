//! [`Cycle`]: the scans of a round in P3's cyclic order, and the order a replay visits them in.

use super::Round;
use std::ops::Range;

/// P3's kidnap inside a replay: after `after` scans the test index jumps `jump` scans ahead
/// (modulo the cycle), and the estimator is not told (docs/protocols.md#p3: after k/2 scans, by k/2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Kidnap {
    /// Scans replayed before the jump.
    pub after: usize,
    /// Scans skipped by the jump.
    pub jump: usize,
}

impl Kidnap {
    /// P3's kidnap on a cycle of `len` scans: after half of them, half a loop ahead.
    pub fn half_way(len: usize) -> Self {
        Self {
            after: len / 2,
            jump: len / 2,
        }
    }
}

/// The scans of a round that form a closed loop, as segments of frames: segment `i` is the
/// control steps that lead to scan `i` of the cycle, ending with it.
///
/// **Decision.** The route of a loop scenario ends near, not at, its start (the robot starts
/// before the first waypoint and stops within `at_waypoint` of the last). So that wrapping from
/// the last scan to the first moves the robot about one scan's travel, like any other step, the
/// cycle starts after the scan, among the first tenth, whose true position is nearest the last
/// scan's; the scans before it are left out.
#[derive(Clone, Debug)]
pub struct Cycle {
    /// Frame index of each scan of the cycle.
    scans: Vec<usize>,
    /// Frame index of the scan just before the cycle's first one.
    before_first: usize,
}

impl Cycle {
    /// The cycle of `round`, or `None` with fewer than 3 scans.
    pub fn of(round: &Round) -> Option<Self> {
        let scans = round.scans();
        let k = scans.len();
        if k < 3 {
            return None;
        }
        let last = round.truth()[scans[k - 1]];
        let head = (k / 10).clamp(1, k - 2);
        let j0 = (0..head)
            .min_by(|&a, &b| {
                let d = |j: usize| {
                    let p = round.truth()[scans[j]];
                    (p.x - last.x).hypot(p.y - last.y)
                };
                d(a).total_cmp(&d(b))
            })
            .unwrap_or(0);
        Some(Self {
            scans: scans[j0 + 1..].to_vec(),
            before_first: scans[j0],
        })
    }

    /// Scans in the cycle (P3's k).
    pub fn len(&self) -> usize {
        self.scans.len()
    }

    /// True if the cycle has no scan (never for a cycle built by [`Self::of`]).
    pub fn is_empty(&self) -> bool {
        self.scans.is_empty()
    }

    /// Frame index of scan `i` of the cycle.
    pub fn scan_frame(&self, i: usize) -> usize {
        self.scans[i]
    }

    /// The frames of segment `i`: the control steps after the previous scan, up to and including
    /// scan `i`.
    pub fn segment(&self, i: usize) -> Range<usize> {
        let from = match i.checked_sub(1) {
            Some(p) => self.scans[p] + 1,
            None => self.before_first + 1,
        };
        from..self.scans[i] + 1
    }

    /// The cycle position of the `t`-th scan replayed from start `start`, with the kidnap's jump
    /// applied from scan `kidnap.after` on.
    pub fn position(&self, start: usize, t: usize, kidnap: Option<Kidnap>) -> usize {
        let jump = kidnap.map_or(0, |k| if t >= k.after { k.jump } else { 0 });
        (start + t + jump) % self.scans.len()
    }

    /// The start positions of P3's protocol: every `stride`-th scan of the cycle (1: every scan).
    pub fn starts(&self, stride: usize) -> impl Iterator<Item = usize> {
        (0..self.scans.len()).step_by(stride.max(1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cycle(scans: &[usize], before_first: usize) -> Cycle {
        Cycle {
            scans: scans.to_vec(),
            before_first,
        }
    }

    #[test]
    fn segments_tile_the_frames_between_scans() {
        let c = cycle(&[19, 29, 39], 9);
        assert_eq!(c.segment(0), 10..20);
        assert_eq!(c.segment(1), 20..30);
        assert_eq!(c.segment(2), 30..40);
        assert_eq!(c.len(), 3);
    }

    #[test]
    fn positions_wrap_and_the_kidnap_jumps_half_a_loop() {
        let c = cycle(&[1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 0);
        let plain: Vec<usize> = (0..10).map(|t| c.position(7, t, None)).collect();
        assert_eq!(plain, [7, 8, 9, 0, 1, 2, 3, 4, 5, 6]);
        let k = Kidnap::half_way(10);
        let kid: Vec<usize> = (0..10).map(|t| c.position(0, t, Some(k))).collect();
        assert_eq!(kid, [0, 1, 2, 3, 4, 0, 1, 2, 3, 4]);
        assert_eq!(c.starts(3).collect::<Vec<_>>(), [0, 3, 6, 9]);
        assert_eq!(c.starts(0).count(), 10, "stride 0 is read as 1");
    }
}
