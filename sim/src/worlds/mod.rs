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

pub(crate) use pipeline_district::builtin_landmark_count as district_builtin_landmark_count;

use crate::SimError;
use crate::config::WorldConfig;
use crate::world::WorldLayout;

/// Builds the layout of a validated `[world]` ([`WorldConfig::validate`]; no file is read: the
/// scenario loader has put the points of `landmarks_file` into `landmarks`).
///
/// # Errors
/// [`SimError::Invalid`] for values that contradict each other (a transformer core that does not
/// fit its tank, a key-landmark index past the built-in list).
pub fn build_layout(cfg: &WorldConfig) -> Result<WorldLayout, SimError> {
    debug_assert_eq!(cfg.validate("world"), Ok(()), "unvalidated world");
    match cfg {
        WorldConfig::TransformerTank(c) => transformer_tank::build(c),
        WorldConfig::PipelineDistrict(c) => Ok(pipeline_district::build(c)),
        WorldConfig::LandmarkField(c) => Ok(landmark_field::build(c)),
        WorldConfig::BuildingLoop(c) => Ok(building_loop::build(c)),
    }
}
