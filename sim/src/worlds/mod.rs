//! World builders: one file per `world.kind`, each turning its config section into a
//! [`WorldLayout`] (obstacles, landmarks, plume, oil, movers), and [`build_layout`] picking one.

mod bounds;
mod building_loop;
mod landmark_field;
mod parts;
mod pipeline_district;
mod transformer_tank;

pub use bounds::{content_box, grow_bounds};
pub use building_loop::LoopRoute;
pub use landmark_field::FIELD_BOUNDS_MARGIN;
pub use pipeline_district::{DISTRICT_KEY_LANDMARKS, DISTRICT_SIZE, STREET_LOOP};

use crate::SimError;
use crate::config::WorldConfig;
use crate::world::WorldLayout;

/// Builds the layout of `[world]`. Data files (`landmarks_file`) are read here; their paths are
/// already resolved by the scenario loader.
///
/// # Errors
/// [`SimError::Invalid`] for invalid values (field = scenario key path, e.g. `world.length`),
/// [`SimError::DataFile`] for an unreadable landmarks file.
pub fn build_layout(cfg: &WorldConfig) -> Result<WorldLayout, SimError> {
    match cfg {
        WorldConfig::TransformerTank(c) => transformer_tank::build(c),
        WorldConfig::PipelineDistrict(c) => pipeline_district::build(c),
        WorldConfig::LandmarkField(c) => landmark_field::build(c),
        WorldConfig::BuildingLoop(c) => Ok(building_loop::build(c)),
    }
}
