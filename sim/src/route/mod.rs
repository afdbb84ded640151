//! Routes: what the robot's controller follows, one command per control step.
//!
//! A [`Route`] turns the true pose into the next command in the robot's native units:
//! waypoint lists ([`WaypointRoute`], followed with Bailey's `compute_steering` for the bicycle and
//! the docs/models.md#unicycle-and-differential-drive controller (D4) otherwise), generated waypoint lists (a [`generated_loop`] with
//! narrow passages and a [`lawnmower`] sweep), a circle of constant commands, open-loop script
//! segments, or commands from outside. The route says when it is complete, which ends the episode.

mod bailey_steering;
mod circle;
pub mod generated_loop;
pub mod lawnmower;
#[allow(clippy::module_inception)]
mod route;
mod script;
mod unicycle_controller;
mod waypoints;

pub use bailey_steering::BaileySteering;
pub use circle::CircleRoute;
pub use route::{Route, RouteStep};
pub use script::ScriptRoute;
pub use unicycle_controller::UnicycleController;
pub use waypoints::{Steering, WaypointRoute};
