//! Scenario files: schema, loading (with path resolution) and validation.
//!
//! [`Scenario::load_with`] reads a `scenarios/*.toml` file, writes the caller's overrides into it,
//! reads the data files it names into inline lists and checks it; every problem comes back as one
//! [`ScenarioError`] naming the file, line:column and key path.

mod data_file;
mod error;
mod load;
mod overrides;
pub(crate) mod placement;
mod schema;
mod source_map;
#[cfg(test)]
mod tests;
mod validate;

pub use data_file::DataFileOrigin;
pub use error::{Origin, ScenarioError};
pub use load::{MAX_FILE_BYTES, Scenario};
pub use overrides::{Override, apply_overrides};
pub use schema::{EvaluationConfig, SCHEMA_VERSION, ScenarioFile};
pub use source_map::SourceMap;
pub use validate::{
    MAX_ESTIMATORS, MAX_PARTICLES, MAX_TRIALS, RESERVED_IDS, check_estimator_id, check_trials,
};
