//! The reference-scan database of P3 (docs/estimators.md#reference-scans-and-similarity, D23): the scans of a training round
//! at their true poses. This is the prior map the localisers are given, not truth leakage.

use super::{KdTree2, ScanMatcher, Similarity, SimilarityParams};
use crate::EstimatorError;
use rand::Rng;
use std::sync::Arc;
use swarmslam_core::{Pose2, ScanLayout, stream_rng};

/// Margin `g` of the search area around the reference positions, metres (docs/estimators.md#reference-scans-and-similarity).
pub const SEARCH_MARGIN: f64 = 5.0;
/// `m_bad` when too few far-apart reference pairs exist (docs/estimators.md#reference-scans-and-similarity).
pub const M_BAD_FALLBACK: f64 = 0.15;
/// Minimum distance between the two references of an `m_bad` calibration pair, metres.
pub const M_BAD_MIN_DISTANCE: f64 = 20.0;
/// Largest number of pairs used to calibrate `m_bad`.
pub const M_BAD_MAX_PAIRS: usize = 2000;
/// Fewer far-apart pairs than this: use [`M_BAD_FALLBACK`].
pub const M_BAD_MIN_PAIRS: usize = 20;

/// `DB = {(p_k, S_k)}` with a k-d tree over the positions, the similarity kernel, the search area
/// `X` and the auto-calibrated bad-match threshold `m_bad`.
#[derive(Clone, Debug)]
pub struct ReferenceDb {
    layout: Arc<ScanLayout>,
    poses: Vec<Pose2>,
    /// Scans, row-major `R × B`.
    ranges: Vec<f64>,
    tree: KdTree2,
    matcher: ScanMatcher,
    lo: [f64; 2],
    hi: [f64; 2],
    m_bad: f64,
}

impl ReferenceDb {
    /// Builds the database with the default similarity parameters (τ0 = 0.2 m, τ1 = 0.02,
    /// ψ_max = 10°).
    ///
    /// # Errors
    /// See [`Self::with_params`].
    pub fn new(
        layout: Arc<ScanLayout>,
        entries: Vec<(Pose2, Vec<f64>)>,
    ) -> Result<Self, EstimatorError> {
        Self::with_params(layout, entries, SimilarityParams::default())
    }

    /// Builds the database: checks it, builds the k-d tree, the search area
    /// `X = [min x − g, max x + g] × [min y − g, max y + g]` (g = 5 m) and calibrates `m_bad`.
    ///
    /// **`m_bad = auto`** (docs/estimators.md#reference-scans-and-similarity): the 95th percentile (nearest rank) of `m` over reference pairs
    /// at least 20 m apart, clamped to [0.05, 0.5]. **Decision:** if there are at most 2000 such
    /// pairs all are used, otherwise 2000 pairs are drawn from the fixed stream
    /// `stream_rng(0, "reference_db_m_bad")`, so a database is a pure function of its scans. With
    /// fewer than 20 pairs, `m_bad = 0.15`.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] (field `reference_db`) if there are no entries, a scan's
    /// length differs from `layout.beams`, a pose is not finite, or a range is NaN or negative.
    pub fn with_params(
        layout: Arc<ScanLayout>,
        entries: Vec<(Pose2, Vec<f64>)>,
        params: SimilarityParams,
    ) -> Result<Self, EstimatorError> {
        let bad = |message: String| EstimatorError::InvalidParameter {
            field: "reference_db".into(),
            message,
        };
        if let Err((key, message)) = params.check() {
            return Err(EstimatorError::InvalidParameter {
                field: format!("reference_db.{key}"),
                message,
            });
        }
        if entries.is_empty() {
            return Err(bad("the database has no reference scans".into()));
        }
        if layout.beams == 0 {
            return Err(bad("the lidar layout has no beams".into()));
        }
        let b = layout.beams;
        let mut poses = Vec::with_capacity(entries.len());
        let mut ranges = Vec::with_capacity(entries.len() * b);
        for (k, (pose, scan)) in entries.into_iter().enumerate() {
            if scan.len() != b {
                return Err(bad(format!(
                    "scan {k} has {} beams, the layout has {b}",
                    scan.len()
                )));
            }
            if !(pose.x.is_finite() && pose.y.is_finite() && pose.theta.is_finite()) {
                return Err(bad(format!("pose {k} is not finite")));
            }
            if scan.iter().any(|r| r.is_nan() || *r < 0.0) {
                return Err(bad(format!("scan {k} has a NaN or negative range")));
            }
            poses.push(pose);
            ranges.extend_from_slice(&scan);
        }
        let pts: Vec<[f64; 2]> = poses.iter().map(|p| [p.x, p.y]).collect();
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in &pts {
            for d in 0..2 {
                lo[d] = lo[d].min(p[d] - SEARCH_MARGIN);
                hi[d] = hi[d].max(p[d] + SEARCH_MARGIN);
            }
        }
        let mut db = Self {
            matcher: ScanMatcher::new(&layout, params),
            layout,
            poses,
            ranges,
            tree: KdTree2::new(&pts),
            lo,
            hi,
            m_bad: M_BAD_FALLBACK,
        };
        db.m_bad = db.calibrate_m_bad();
        Ok(db)
    }

    fn calibrate_m_bad(&self) -> f64 {
        let r = self.len();
        let far = |i: usize, j: usize| {
            let (a, b) = (&self.poses[i], &self.poses[j]);
            (a.x - b.x).hypot(a.y - b.y) >= M_BAD_MIN_DISTANCE
        };
        let mut pairs = Vec::new();
        'all: for i in 0..r {
            for j in i + 1..r {
                if far(i, j) {
                    pairs.push((i, j));
                    if pairs.len() > M_BAD_MAX_PAIRS {
                        break 'all;
                    }
                }
            }
        }
        if pairs.len() > M_BAD_MAX_PAIRS {
            pairs.clear();
            let mut rng = stream_rng(0, "reference_db_m_bad");
            // Rejection sampling of far pairs, with a bounded number of attempts.
            let mut attempts = 0usize;
            while pairs.len() < M_BAD_MAX_PAIRS && attempts < 100 * M_BAD_MAX_PAIRS {
                attempts += 1;
                let i = rng.random_range(0..r);
                let j = rng.random_range(0..r);
                if i != j && far(i, j) {
                    pairs.push((i, j));
                }
            }
        }
        if pairs.len() < M_BAD_MIN_PAIRS {
            return M_BAD_FALLBACK;
        }
        let mut ms: Vec<f64> = pairs
            .iter()
            .map(|&(i, j)| self.matcher.similarity(self.scan(i), self.scan(j)).m)
            .collect();
        ms.sort_by(f64::total_cmp);
        let rank = ((0.95 * ms.len() as f64).ceil() as usize).clamp(1, ms.len());
        ms[rank - 1].clamp(0.05, 0.5)
    }

    /// Number of references R.
    pub fn len(&self) -> usize {
        self.poses.len()
    }

    /// Always false (a database has at least one reference).
    pub fn is_empty(&self) -> bool {
        self.poses.is_empty()
    }

    /// The beam layout every scan shares.
    pub fn layout(&self) -> &Arc<ScanLayout> {
        &self.layout
    }

    /// Pose `p_k` of reference `k`.
    pub fn pose(&self, k: usize) -> Pose2 {
        self.poses[k]
    }

    /// Scan `S_k` of reference `k` (B ranges, metres, `INFINITY` = invalid).
    pub fn scan(&self, k: usize) -> &[f64] {
        let b = self.layout.beams;
        &self.ranges[k * b..(k + 1) * b]
    }

    /// The similarity kernel.
    pub fn matcher(&self) -> &ScanMatcher {
        &self.matcher
    }

    /// `m(S_k, s)` and its shift (not cached; see [`super::SimilarityCache`]).
    pub fn similarity(&self, k: usize, scan: &[f64]) -> Similarity {
        self.matcher.similarity(self.scan(k), scan)
    }

    /// `(k(x), d(x))`: the nearest reference (ties → lowest index) and its distance, metres.
    pub fn nearest(&self, x: f64, y: f64) -> (usize, f64) {
        let (k, d2) = self
            .tree
            .nearest([x, y])
            .expect("a ReferenceDb is never empty");
        (k, d2.sqrt())
    }

    /// Lower corner of the search area X, metres.
    pub fn search_lo(&self) -> [f64; 2] {
        self.lo
    }

    /// Upper corner of the search area X, metres.
    pub fn search_hi(&self) -> [f64; 2] {
        self.hi
    }

    /// Axis ranges `δ = (δ_x, δ_y)` (the widths of X), metres.
    pub fn axis_ranges(&self) -> [f64; 2] {
        [self.hi[0] - self.lo[0], self.hi[1] - self.lo[1]]
    }

    /// The auto-calibrated bad-match threshold `m_bad`.
    pub fn m_bad(&self) -> f64 {
        self.m_bad
    }
}
