//! Scenario files: schema, loading (with path resolution) and validation.

mod schema;

pub use schema::{EvaluationConfig, SCHEMA_VERSION, ScenarioFile};
