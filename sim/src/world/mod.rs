//! The simulated world: its layout (what it is made of) and the Rapier state (how it moves).

mod layout;
#[allow(clippy::module_inception)]
mod world;

pub use layout::{Landmark, Mover, Oil, WorldLayout};
pub use world::World;
