//! Swarm-refined FastSLAM (docs/estimators.md#swarm-refined-fastslam): `pso_fastslam` (P0), `woa_fastslam`,
//! `scso_fastslam` and `iscso_fastslam` (P1) on one framework, the FastSLAM core with a swarm
//! step between data association and weighting.

mod config;
mod estimator;
mod fitness;
mod lwpo;
mod motion_prior;
mod refiner;

pub use config::{
    BoxCentre, FitnessCov, LwpoConfig, Proposal, SwarmBase, SwarmFastSlamConfig, SwarmParams,
    SwarmVariant,
};
pub use estimator::SwarmFastSlam;
pub use fitness::{FitnessTerms, has_terms};
pub use lwpo::lwpo;
pub use refiner::SwarmStepReport;
