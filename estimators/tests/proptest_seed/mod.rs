//! The proptest configuration of this crate's property tests: deterministic in CI, soakable by
//! hand.

use proptest::test_runner::{Config, RngSeed};

/// The fixed RNG seed used unless `PROPTEST_RNG_SEED` is set.
pub const SEED: u64 = 0x5eed_fa57_51a3;

/// `cases` cases (unless `PROPTEST_CASES` is set, e.g. `PROPTEST_CASES=2000` for a soak run)
/// drawn from the fixed [`SEED`] (unless `PROPTEST_RNG_SEED` is set), so a CI run is
/// reproducible and a failure cannot appear and vanish between runs.
pub fn config(cases: u32) -> Config {
    let mut c = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        c.rng_seed = RngSeed::Fixed(SEED);
    }
    c
}
