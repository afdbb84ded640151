//! The simulation loop: one [`Simulation`] per trial, stepped one control step at a time.

mod events;
mod schedule;
mod sensors;
#[allow(clippy::module_inception)]
mod simulation;
mod status;

pub use schedule::Schedule;
pub use simulation::Simulation;
pub use status::StepStatus;
