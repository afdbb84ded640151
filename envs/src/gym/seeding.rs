//! Episode seeds: Gymnasium's rule that `reset(seed)` reseeds and `reset()` continues the stream.

use rand::RngCore;
use swarmslam_core::{SimRng, stream_rng};

/// Name of the RNG stream episode seeds are drawn from.
const STREAM: &str = "gym/episode_seeds";

/// Hands out one seed per episode.
///
/// `next(Some(s))` returns `s` and reseeds the stream from `s`; `next(None)` returns the next
/// draw of the stream. Before any explicit seed the stream behaves as if seeded with the default
/// seed, and the first unseeded episode *is* that seed, so an environment that is never seeded
/// is still deterministic.
#[derive(Clone, Debug)]
pub(crate) struct SeedStream {
    rng: SimRng,
    pending: Option<u64>,
}

impl SeedStream {
    /// A stream whose first unseeded episode uses `default_seed`.
    pub(crate) fn new(default_seed: u64) -> Self {
        Self {
            rng: stream_rng(default_seed, STREAM),
            pending: Some(default_seed),
        }
    }

    /// The seed of the next episode.
    pub(crate) fn next(&mut self, seed: Option<u64>) -> u64 {
        match seed {
            Some(s) => {
                self.rng = stream_rng(s, STREAM);
                self.pending = None;
                s
            }
            None => self.pending.take().unwrap_or_else(|| self.rng.next_u64()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn explicit_seeds_restart_the_stream_and_unseeded_resets_continue_it() {
        let mut a = SeedStream::new(1);
        let mut b = SeedStream::new(99);
        assert_eq!(
            a.next(None),
            1,
            "first unseeded episode uses the default seed"
        );
        let a2 = a.next(None);
        assert_eq!(b.next(Some(1)), 1);
        assert_eq!(b.next(None), a2, "same stream after the same explicit seed");
        assert_ne!(a2, 1);
        assert_eq!(a.next(Some(7)), 7);
        let a3 = a.next(None);
        assert_eq!(SeedStream::new(7).next(Some(7)), 7);
        let mut c = SeedStream::new(0);
        c.next(Some(7));
        assert_eq!(c.next(None), a3);
    }
}
