//! Seeding: the one place that turns `(seed, stream)` into an RNG (docs/models.md#seeding-and-monte-carlo-trials).
//!
//! ChaCha8 is platform-independent and bit-reproducible, so the same scenario and seed give the
//! same draws on every machine and whatever the thread count.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The RNG type every random draw in swarmslam comes from.
pub type SimRng = ChaCha8Rng;

/// The seed of trial `m`: `s_m = base_seed + m` (wrapping).
#[inline]
pub fn trial_seed(base_seed: u64, trial: u64) -> u64 {
    base_seed.wrapping_add(trial)
}

/// An independent RNG stream for `(seed, name)`, e.g. `(s_m, "world")` or `(s_m, "fastslam1")`.
///
/// The name is hashed with 64-bit FNV-1a and mixed with the seed through SplitMix64, so distinct
/// names give unrelated streams and the result does not depend on the platform.
pub fn stream_rng(seed: u64, name: &str) -> SimRng {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in name.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    let mut key = [0u8; 32];
    let mut state = seed ^ h.rotate_left(17);
    for chunk in key.chunks_exact_mut(8) {
        chunk.copy_from_slice(&splitmix64(&mut state).to_le_bytes());
    }
    ChaCha8Rng::from_seed(key)
}

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: u64 = stream_rng(7, "world").random();
        let b: u64 = stream_rng(7, "world").random();
        let c: u64 = stream_rng(7, "fastslam1").random();
        let d: u64 = stream_rng(8, "world").random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
    }
}
