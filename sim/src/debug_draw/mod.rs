//! A backend-free description of what to draw, shared by every picture of the world: the Gym
//! `rgb_array` frame, `report.svg` and the inspector.
//!
//! [`draw_world`] turns a [`WorldLayout`](crate::WorldLayout) into [`DebugShape`]s in world
//! coordinates (metres) and [`draw_movers`] adds the moving obstacles where they are. Each shape
//! carries a [`DrawRole`]; [`DrawRole::rgb`] is the one colour table, so the three renderers only
//! decide *how* to paint a role (filled or outlined, line width, opacity), never its colour.

mod debug_shape;
mod draw_role;
mod world_shapes;

pub use debug_shape::DebugShape;
pub use draw_role::{DrawRole, Rgb};
pub use world_shapes::{draw_movers, draw_world, mover_shapes, primitive_shape};
