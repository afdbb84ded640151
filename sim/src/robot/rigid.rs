//! The robot's Rapier body: insertion, reading its state in f64, applying one physics step's force.

use crate::World;
use crate::convert::{f32_of, pose_to_rapier, vec_from_rapier, vec_to_rapier};
use rapier2d::prelude::*;
use swarmslam_core::{Point2, Pose2, wrap_angle};

/// A rigid body's planar state at the start of a physics step, in f64 world coordinates.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RigidState {
    /// Centre-of-mass position, metres.
    pub pos: Point2,
    /// Heading, radians.
    pub theta: f64,
    /// Centre-of-mass velocity, m/s.
    pub vel: Point2,
    /// Yaw rate, rad/s.
    pub omega: f64,
}

impl RigidState {
    /// Velocity of the body point at world-frame arm `r` from the centre of mass: `v + ω × r`.
    #[inline]
    pub fn velocity_at(&self, r: Point2) -> Point2 {
        self.vel + super::ground::perp(r) * self.omega
    }
}

/// Handles and inertia of the robot's dynamic body. The body origin is its centre of mass.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RigidRobot {
    /// The Rapier body.
    pub handle: RigidBodyHandle,
    /// Its single collider.
    pub collider: ColliderHandle,
    /// Yaw moment of inertia about the centre of mass, kg·m².
    pub inertia: f64,
}

impl RigidRobot {
    /// Inserts a dynamic body at `com` (centre-of-mass pose) with collider `shape` and explicit mass
    /// properties (mass `mass`, inertia `inertia` about the collider's centre), never sleeping, no
    /// damping: every force on it comes from the robot's actuator model or from contacts.
    pub fn insert(
        world: &mut World,
        shape: ColliderBuilder,
        mass: f64,
        inertia: f64,
        com: &Pose2,
    ) -> Self {
        let body = RigidBodyBuilder::dynamic()
            .pose(pose_to_rapier(com))
            .can_sleep(false)
            .build();
        let handle = world.physics.insert_body(body);
        let collider = shape
            .mass_properties(MassProperties::new(
                Vector::ZERO,
                f32_of(mass),
                f32_of(inertia),
            ))
            .build();
        let collider = world.physics.insert_collider(collider, Some(handle));
        Self {
            handle,
            collider,
            inertia,
        }
    }

    /// The body's state as of the last physics step.
    pub fn state(&self, world: &World) -> RigidState {
        let b = &world.physics.bodies[self.handle];
        let p = b.position();
        RigidState {
            pos: vec_from_rapier(p.translation),
            theta: wrap_angle(f64::from(p.rotation.angle())),
            vel: vec_from_rapier(b.linvel()),
            omega: f64::from(b.angvel()),
        }
    }

    /// Replaces the force and torque acting during the next physics step (Rapier accumulates
    /// user forces until they are reset, so they are reset first).
    pub fn apply(&self, world: &mut World, force: Point2, torque: f64) {
        let b = &mut world.physics.bodies[self.handle];
        b.reset_forces(false);
        b.reset_torques(false);
        b.add_force(vec_to_rapier(&force), true);
        b.add_torque(f32_of(torque), true);
    }

    /// Moves the body to centre-of-mass pose `com` with zero velocity and no force.
    pub fn teleport(&self, world: &mut World, com: &Pose2) {
        let b = &mut world.physics.bodies[self.handle];
        b.set_position(pose_to_rapier(com), true);
        b.set_linvel(Vector::ZERO, true);
        b.set_angvel(0.0, true);
        b.reset_forces(true);
        b.reset_torques(true);
    }
}
