//! Swarm-refined FastSLAM (docs/estimators.md#swarm-refined-fastslam): `pso_fastslam` (P0), `woa_fastslam`,
//! `scso_fastslam` and `iscso_fastslam` (P1) on one framework, the FastSLAM core with a swarm
//! step between data association and weighting.

mod config;
mod estimator;
mod fitness;
mod lwpo;
mod refiner;

pub use config::{
    FitnessCov, LwpoConfig, SwarmBase, SwarmFastSlamConfig, SwarmParams, SwarmVariant,
};
pub use estimator::SwarmFastSlam;
pub use fitness::{has_terms, log_likelihood};
pub use lwpo::lwpo;
pub use refiner::SwarmStepReport;
