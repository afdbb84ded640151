//! Robots: a Rapier dynamic body moved only by the forces its actuators apply (physics truth), or
//! the truth form of its docs/models.md#motion-models model (`truth = "kinematic"`).
//!
//! [`Robot`] owns the body and is an actuator of the world it is in ([`crate::world::Actuator`]):
//! [`step_robots`] takes one control step of every robot of a world, one physics step for all of
//! them at a time. [`Drive`] holds the four robot models, one file each: [`Bicycle`] (docs/models.md#bicycle-model), [`DiffDrive`] (docs/models.md#unicycle-and-differential-drive), [`Sphere`] (docs/models.md#sphere-in-oil) and
//! [`Quadruped`] (docs/models.md#quadruped). Ground contact is modelled by each robot (the world is a plan view
//! without gravity): see `ground.rs`.

mod bicycle;
mod diff_drive;
mod ground;
mod legs;
mod quadruped;
mod rigid;
#[allow(clippy::module_inception)]
mod robot;
mod sphere;
mod step_mean;
mod wheel;

pub use bicycle::Bicycle;
pub use diff_drive::DiffDrive;
pub use quadruped::{Quadruped, TrotSlip};
pub use robot::{Drive, Robot, step_robots};
pub use sphere::{Sphere, drag_coefficient};
