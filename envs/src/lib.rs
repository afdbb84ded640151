//! # swarmslam_envs — scenarios composed into episodes with the estimators in the loop
//!
//! Loads and validates scenario files, runs trials (simulator + estimators on the same data),
//! computes the metrics and writes the outputs; the Gym-style core lives here too.

pub mod atomic_write;
pub mod export;
pub mod foxglove;
pub mod gym;
pub mod output;
pub mod replay;
pub mod rounds;
pub mod runner;
pub mod scenario;
pub mod trial_setup;

pub use trial_setup::TrialSetup;
