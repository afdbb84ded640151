//! Scenario files: schema, loading (with path resolution) and validation.
//!
//! [`Scenario::load`] reads a `scenarios/*.toml` file, checks it and resolves its data-file paths;
//! every problem comes back as one [`ScenarioError`] naming the file, line:column and key path.

mod data_file;
mod error;
mod load;
mod placement;
mod schema;
mod source_map;
#[cfg(test)]
mod tests;
mod validate;

pub use error::{Origin, ScenarioError};
pub use load::{MAX_FILE_BYTES, Scenario};
pub use schema::{EvaluationConfig, SCHEMA_VERSION, ScenarioFile};
pub use source_map::SourceMap;
pub use validate::{MAX_ESTIMATORS, MAX_PARTICLES, MAX_TRIALS};
