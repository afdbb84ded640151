//! [`Actuator`]: what pushes bodies of a [`World`] in every physics step ([`World::step_with`]).

use crate::World;

/// Something that drives bodies of a [`World`]: a robot's motors, feet or pendulum.
///
/// [`World::step_with`] calls [`Actuator::apply_forces`] on every actuator before its single
/// Rapier step and [`Actuator::after_step`] on every actuator after it, so any number of robots
/// share one world and each physics step moves all of them once. An actuator draws its own
/// random numbers (each robot owns its noise stream), so the order of the actuators in the slice
/// does not change what any of them draws.
pub trait Actuator {
    /// Sets the forces and torques its bodies feel during the coming physics step of `world`
    /// (`world.dt` long), from their state as of the last step.
    fn apply_forces(&mut self, world: &mut World);

    /// Reads what the physics step just taken did (`world.steps` already counts it): contacts,
    /// counters.
    fn after_step(&mut self, world: &World);
}

impl<A: Actuator + ?Sized> Actuator for &mut A {
    fn apply_forces(&mut self, world: &mut World) {
        (**self).apply_forces(world);
    }

    fn after_step(&mut self, world: &World) {
        (**self).after_step(world);
    }
}
