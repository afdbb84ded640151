//! [`World`]: owns the Rapier sets and pipeline and steps at a fixed physics rate.

use crate::convert::{f32_of, vec_to_rapier};
use crate::geometry::Primitive;
use crate::world::WorldLayout;
use rapier2d::prelude::*;

/// A physical world: the analytic [`WorldLayout`] plus the Rapier [`PhysicsWorld`] built from it.
///
/// Seen from above, so gravity is zero; ground friction is applied by each robot's actuator model.
pub struct World {
    /// What the world is made of (obstacles, landmarks, plume), in f64 world coordinates.
    pub layout: WorldLayout,
    /// The Rapier state. Public so robots can add their bodies and apply forces.
    pub physics: PhysicsWorld,
    /// The collider of each obstacle of `layout.obstacles`, same order.
    pub obstacle_colliders: Vec<ColliderHandle>,
    /// Physics time step, seconds.
    pub dt: f64,
    /// Physics steps taken so far.
    pub steps: u64,
}

impl World {
    /// Builds the Rapier colliders of every static obstacle and sets the physics step to `1/physics_hz`.
    pub fn new(layout: WorldLayout, physics_hz: f64) -> Self {
        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::ZERO;
        let dt = 1.0 / physics_hz;
        physics.integration_parameters.dt = dt as f32;
        let obstacle_colliders = layout
            .obstacles
            .iter()
            .map(|o| physics.insert_collider(collider_of(&o.shape), None))
            .collect();
        Self {
            layout,
            physics,
            obstacle_colliders,
            dt,
            steps: 0,
        }
    }

    /// Advances the physics by one step of `self.dt`.
    pub fn step(&mut self) {
        self.physics.step();
        self.steps += 1;
    }

    /// Simulated time, seconds.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }
}

/// The Rapier collider of a primitive.
pub(crate) fn collider_of(shape: &Primitive) -> ColliderBuilder {
    match *shape {
        Primitive::Segment { a, b } => {
            ColliderBuilder::segment(vec_to_rapier(&a), vec_to_rapier(&b))
        }
        Primitive::Circle { center, radius } => {
            ColliderBuilder::ball(f32_of(radius)).translation(vec_to_rapier(&center))
        }
        Primitive::Box {
            center,
            half_extents,
            yaw,
        } => ColliderBuilder::cuboid(f32_of(half_extents[0]), f32_of(half_extents[1]))
            .translation(vec_to_rapier(&center))
            .rotation(f32_of(yaw)),
    }
}
