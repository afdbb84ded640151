//! The P3 training round (docs/estimators.md#reference-scans-and-similarity, docs/protocols.md#p3): the reference-scan database of
//! `mcl` and `dpso_tracker`, recorded along the training route.
//!
//! **Decisions** (docs/protocols.md#p3 leaves the mechanics to the testbed):
//! - *One training round per trial.* docs/protocols.md#p3: "a run pairs a training round, which builds the
//!   database, with a different test round"; a P3 run is one of our trials, so every trial records
//!   its own database and the spread over trials includes the database's. The database is a pure
//!   function of the trial seed, so a trial still depends on its seed only.
//! - *The training round is the scenario's own route without its scripted events* (no kidnap: the
//!   database is the undisturbed route), same world, robot, speed and lidar (same condition and
//!   noise), driven by a simulation seeded [`training_seed`]`(s_m)`, a seed drawn from the trial's
//!   own stream [`TRAINING_STREAM`]. Its odometry, lidar noise and dropouts are therefore
//!   independent of the test round's ("different noise seeds", docs/protocols.md#p3).
//! - *Reference poses are the true poses* (`ref_pose_noise = 0`, docs/protocols.md#p3): at every scan step the
//!   database stores the simulation's ground truth ([`swarmslam_sim::Simulation::truth`], the pose
//!   the metrics compare estimates with) and the scan's ranges.
//! - The round ends where the test round's would (route complete or the time limit, with the
//!   run's overrides applied), so a shortened test run also has a shortened database.
//!
//! The training round is not timed: building a prior map is not part of the estimators' cost.

use super::SetupError;
use rand::Rng;
use swarmslam_core::stream_rng;
use swarmslam_estimators::EstimatorConfig;
use swarmslam_estimators::localisation::ReferenceDb;
use swarmslam_sim::config::SimConfig;

/// Name of the stream (docs/models.md#seeding-and-monte-carlo-trials) the training round's simulation seed is drawn from.
pub const TRAINING_STREAM: &str = "training_round";

/// True if some estimator of the list localises against the reference-scan database
/// (`mcl`, `dpso_tracker`), i.e. the trial needs a training round.
pub fn needs_reference_db(estimators: &[EstimatorConfig]) -> bool {
    estimators.iter().any(|e| e.kind.needs_reference_db())
}

/// The seed of the training round of the trial seeded `trial_seed`: the first `u64` of the
/// stream `stream_rng(trial_seed, "training_round")`.
pub fn training_seed(trial_seed: u64) -> u64 {
    stream_rng(trial_seed, TRAINING_STREAM).random()
}

/// The physical side of the training round: `sim` without its scripted events.
pub fn training_config(sim: &SimConfig) -> SimConfig {
    let mut cfg = sim.clone();
    cfg.events.clear();
    cfg
}

/// Drives the training round of the trial seeded `trial_seed` and returns its reference-scan
/// database, or `None` if the scenario has no lidar (the localisers then report the missing
/// sensor themselves).
///
/// # Errors
/// [`SetupError::Simulation`] if the training simulation cannot be built,
/// [`SetupError::Estimator`] with id `reference_db` if the round produced no usable scan.
pub fn record_reference_db(
    sim: &SimConfig,
    trial_seed: u64,
) -> Result<Option<ReferenceDb>, SetupError> {
    if sim.sensors.lidar.is_none() {
        return Ok(None);
    }
    crate::rounds::Round::record(&training_config(sim), training_seed(trial_seed))?.reference_db()
}
