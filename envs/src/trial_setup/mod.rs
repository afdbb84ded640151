//! [`TrialSetup`]: the one place where a trial's simulation, its estimators and everything those
//! estimators need (the reference-scan database of the P3 localisers, the occupancy map of
//! `amcl`) are built.
//!
//! The trial runner ([`crate::runner`]), the Gym core ([`crate::gym`]) and the inspector all build
//! their trials here, so an estimator that runs in `swarmslam run` also runs, built identically,
//! in a Gym episode and in `swarmslam view`.

mod context;
mod error;
mod occupancy_maps;
mod setup;
mod training;

pub use context::estimator_context;
pub use error::SetupError;
pub use occupancy_maps::OccupancyMaps;
pub use setup::{ReferenceScans, TrialSetup, build_estimator};
pub use training::{
    TRAINING_STREAM, needs_reference_db, record_reference_db, training_config, training_seed,
};
