//! The simulated world: its layout (what it is made of) and the Rapier state (how it moves).

mod actuator;
mod layout;
mod occupancy;
mod overlap;
#[allow(clippy::module_inception)]
mod world;

pub use actuator::Actuator;
pub use layout::{Landmark, Mover, Oil, WorldLayout};
pub use occupancy::MAP_MARGIN;
pub use overlap::Overlap;
pub use world::World;
