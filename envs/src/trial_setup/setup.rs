//! [`TrialSetup::new`]: simulation + estimators + the reference-scan database, built once.

use super::{
    OccupancyMaps, SetupError, estimator_context, needs_reference_db, record_reference_db,
};
use std::sync::Arc;
use swarmslam_core::OccupancyMap;
use swarmslam_core::trial_seed;
use swarmslam_estimators::localisation::ReferenceDb;
use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorContext};
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;

/// One trial, ready to step: its simulation and its estimators, in the order of the
/// configurations they were built from.
///
/// Every estimator gets the context [`estimator_context`] fills from the simulation (the same for
/// all of them but the id, which names each one's random stream), plus the trial's reference-scan
/// database when a localiser (`mcl`, `dpso_tracker`) needs one: recorded once on the trial's
/// training round and shared by all of them, and the occupancy map of the world's static
/// geometry when a map-based localiser (`amcl`) needs one: rasterised once per resolution.
///
/// ```
/// use swarmslam_envs::scenario::Scenario;
/// use swarmslam_envs::trial_setup::TrialSetup;
/// let s = Scenario::from_str(r#"
///     schema_version = 1
///     [world]
///     kind = "landmark_field"
///     landmarks = [[5.0, 0.0]]
///     [robot]
///     kind = "bicycle"
///     [route]
///     kind = "waypoints"
///     points = [[20.0, 0.0]]
///     [[estimators]]
///     id = "dr"
///     kind = "dead_reckoning"
/// "#, "tiny.toml").unwrap();
/// let mut trial = TrialSetup::for_trial(&s, 0).unwrap();
/// trial.sim.step(None);
/// let frame = trial.sim.frame();
/// for est in &mut trial.estimators {
///     est.step(frame);
/// }
/// assert_eq!(trial.estimators.len(), 1);
/// ```
pub struct TrialSetup {
    /// The trial seed (`trial_seed(base seed, m)`), which seeds the simulation and names the
    /// estimators' streams.
    pub seed: u64,
    /// The simulation, at t = 0.
    pub sim: Simulation,
    /// The estimators, at t = 0, in configuration order.
    pub estimators: Vec<Box<dyn Estimator>>,
}

impl TrialSetup {
    /// Builds trial `trial` of `scenario`: seed `trial_seed(scenario.seed(), trial)`, the
    /// scenario's physical side and all its estimators.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn for_trial(scenario: &crate::scenario::Scenario, trial: u32) -> Result<Self, SetupError> {
        Self::new(
            &scenario.sim_config(),
            scenario.estimators(),
            trial_seed(scenario.seed(), u64::from(trial)),
        )
    }

    /// Builds the simulation of `sim` seeded `seed` and every estimator of `estimators`.
    ///
    /// # Errors
    /// [`SetupError::Simulation`] if the simulation (or the training round's) cannot be built,
    /// [`SetupError::Estimator`] if an estimator cannot be built or the reference-scan database
    /// cannot be recorded.
    pub fn new(
        sim: &SimConfig,
        estimators: &[EstimatorConfig],
        seed: u64,
    ) -> Result<Self, SetupError> {
        Self::with_reference(sim, estimators, seed, ReferenceScans::Record)
    }

    /// As [`Self::new`], with the reference-scan database `reference` says: recorded on the
    /// trial's training round, or given (a replay hands over the one its log holds).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_reference(
        sim: &SimConfig,
        estimators: &[EstimatorConfig],
        seed: u64,
        reference: ReferenceScans,
    ) -> Result<Self, SetupError> {
        let simulation = Simulation::new(sim, seed).map_err(SetupError::Simulation)?;
        let reference_db = match reference {
            ReferenceScans::Record if needs_reference_db(estimators) => {
                record_reference_db(sim, seed)?.map(Arc::new)
            }
            ReferenceScans::Record => None,
            ReferenceScans::Given(db) => db,
        };
        let mut maps = OccupancyMaps::default();
        let estimators = estimators
            .iter()
            .map(|cfg| {
                build_estimator(
                    estimator_context(&simulation, seed, cfg.id()),
                    cfg,
                    reference_db.clone(),
                    |resolution| maps.get(&simulation.world().layout, resolution, cfg.id()),
                )
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            seed,
            sim: simulation,
            estimators,
        })
    }
}

/// Where the reference-scan database of a trial's localisers (`mcl`, `dpso_tracker`) comes from.
#[derive(Clone, Debug)]
pub enum ReferenceScans {
    /// Recorded on the trial's training round, when an estimator needs one.
    Record,
    /// This one (an exported log's), or none.
    Given(Option<Arc<ReferenceDb>>),
}

/// Builds estimator `cfg` on `ctx` (the robot, sensors, start pose, seed and id already filled),
/// handing it the training round's `reference_db` and, for a map-based localiser, the occupancy map
/// `map` returns for its resolution: how every estimator of a trial or a replay is built.
///
/// # Errors
/// [`SetupError::Estimator`] if the map cannot be had or the estimator cannot be built.
pub fn build_estimator(
    mut ctx: EstimatorContext,
    cfg: &EstimatorConfig,
    reference_db: Option<Arc<ReferenceDb>>,
    map: impl FnOnce(f64) -> Result<Arc<OccupancyMap>, SetupError>,
) -> Result<Box<dyn Estimator>, SetupError> {
    ctx.reference_db = reference_db;
    if let Some(resolution) = cfg.kind.map_resolution() {
        ctx.occupancy_map = Some(map(resolution)?);
    }
    cfg.build(&ctx).map_err(|source| SetupError::Estimator {
        id: cfg.id().to_owned(),
        source,
    })
}
