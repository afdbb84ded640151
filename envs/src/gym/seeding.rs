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
    state: SeedState,
}

/// Where an environment's stream of episode seeds stands, enough to rebuild it exactly
/// (pickling an environment; see [`crate::gym::Env::snapshot`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SeedState {
    /// The seed the stream was last (re)started from.
    pub origin: u64,
    /// Whether the stream's first unseeded episode (`origin` itself) is still to come: true
    /// only for a stream that was never seeded explicitly and has not handed out a seed yet.
    pub pending: bool,
    /// How many seeds have been drawn from the stream since it was started.
    pub draws: u64,
}

impl SeedStream {
    /// A stream whose first unseeded episode uses `default_seed`.
    pub(crate) fn new(default_seed: u64) -> Self {
        Self {
            rng: stream_rng(default_seed, STREAM),
            pending: Some(default_seed),
            state: SeedState {
                origin: default_seed,
                pending: true,
                draws: 0,
            },
        }
    }

    /// The seed of the next episode.
    pub(crate) fn next(&mut self, seed: Option<u64>) -> u64 {
        match seed {
            Some(s) => {
                self.rng = stream_rng(s, STREAM);
                self.pending = None;
                self.state = SeedState {
                    origin: s,
                    pending: false,
                    draws: 0,
                };
                s
            }
            None => match self.pending.take() {
                Some(s) => {
                    self.state.pending = false;
                    s
                }
                None => {
                    self.state.draws += 1;
                    self.rng.next_u64()
                }
            },
        }
    }

    /// Where the stream stands.
    pub(crate) fn state(&self) -> SeedState {
        self.state
    }

    /// The stream at `state` (the same future seeds as the stream `state` was taken from).
    pub(crate) fn from_state(state: SeedState) -> Self {
        let mut s = Self::new(state.origin);
        if !state.pending {
            s.pending = None;
            s.state.pending = false;
        }
        for _ in 0..state.draws {
            s.rng.next_u64();
        }
        s.state.draws = state.draws;
        s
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

    #[test]
    fn a_stream_rebuilt_from_its_state_hands_out_the_same_seeds() {
        for explicit in [None, Some(11)] {
            for draws in 0..4 {
                let mut a = SeedStream::new(3);
                if let Some(s) = explicit {
                    a.next(Some(s));
                }
                for _ in 0..draws {
                    a.next(None);
                }
                let mut b = SeedStream::from_state(a.state());
                assert_eq!(b.state(), a.state());
                let ahead: Vec<_> = (0..3).map(|_| a.next(None)).collect();
                let rebuilt: Vec<_> = (0..3).map(|_| b.next(None)).collect();
                assert_eq!(ahead, rebuilt, "explicit {explicit:?}, {draws} draws");
            }
        }
    }
}
