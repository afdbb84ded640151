//! Recorded rounds and localisation restarted along them: P3's experiment protocol
//! (docs/protocols.md#p3).
//!
//! A [`Round`] is one drive of a scenario's route, recorded frame by frame with its truth. P3 pairs
//! a *training* round, whose scans and true poses become the reference-scan database, with a
//! different *test* round, and localises on the test round many times: starting at every
//! `start_stride`-th scan, each time from a fresh estimator, and running once round the loop
//! ([`replay`]). Optionally the test index jumps half a loop ahead after half the scans, without
//! the estimator being told: P3's kidnap, which comes after the filter has converged instead of
//! confounding the kidnap with the initial localisation.
//!
//! Replays run on recorded frames, so every estimator of every start sees exactly the same data,
//! and the physics runs once per round rather than once per start.

mod cycle;
mod replay;
mod round;

pub use cycle::{Cycle, Kidnap};
pub use replay::{ReplayRun, replay};
pub use round::Round;
