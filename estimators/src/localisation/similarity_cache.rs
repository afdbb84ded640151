//! The per-step similarity cache and evaluation counter (docs/estimators.md#reference-scans-and-similarity).

use super::{ReferenceDb, Similarity};

/// Caches `m(S_k, s_t)` per reference index within one time step; counts the misses, which are the
/// "similarity evaluations per step" metric shared by `dpso_tracker` and `mcl`.
///
/// A step is opened with [`Self::begin_step`]; the cache is invalidated by bumping an epoch, so
/// nothing is cleared or allocated per step.
#[derive(Clone, Debug)]
pub struct SimilarityCache {
    epoch: Vec<u64>,
    value: Vec<Similarity>,
    current: u64,
    misses: u64,
}

impl SimilarityCache {
    /// A cache for a database of `references` entries.
    pub fn new(references: usize) -> Self {
        Self {
            epoch: vec![0; references],
            value: vec![Similarity::default(); references],
            current: 0,
            misses: 0,
        }
    }

    /// Starts a new time step: forgets every cached value and zeroes the miss counter.
    pub fn begin_step(&mut self) {
        self.current += 1;
        self.misses = 0;
    }

    /// `m(S_k, scan)` from the cache, computing (and counting) it on a miss.
    pub fn get(&mut self, db: &ReferenceDb, k: usize, scan: &[f64]) -> Similarity {
        if self.epoch[k] != self.current {
            self.epoch[k] = self.current;
            self.value[k] = db.similarity(k, scan);
            self.misses += 1;
        }
        self.value[k]
    }

    /// Similarity evaluations (cache misses) since the last [`Self::begin_step`].
    pub fn evaluations(&self) -> u64 {
        self.misses
    }
}
