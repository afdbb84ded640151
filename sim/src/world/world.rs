//! [`World`]: owns the Rapier sets and pipeline and steps at a fixed physics rate.

use crate::convert::{f32_of, vec_to_rapier};
use crate::geometry::Primitive;
use crate::world::{Actuator, Mover, WorldLayout};
use rapier2d::prelude::*;
use swarmslam_core::Point2;

/// A physical world: the analytic [`WorldLayout`] plus the Rapier [`PhysicsWorld`] built from it.
///
/// Seen from above, so gravity is zero; ground friction is applied by each robot's actuator model.
/// Static obstacles are parentless colliders; each of `layout.movers` is a kinematic
/// (position-based) rigid body that [`World::step`] moves along its track. A mover yields: when
/// its next pose would overlap a robot (any dynamic body), it holds its pose and its track clock
/// for that step, as a pedestrian or driver stops for a robot in the way. A kinematic body is
/// never stopped by contacts, so without this it would shove the robot through a wall.
///
/// Rapier fills its broad-phase tree only when collision detection runs, so [`World::new`] runs
/// one collision-detection pass: ray casts and other scene queries work straight after
/// construction. Bodies added later (robots) enter the tree at the next [`World::step`], or
/// at once with [`World::sync_queries`].
pub struct World {
    /// What the world is made of (obstacles, landmarks, plume), in f64 world coordinates.
    pub layout: WorldLayout,
    /// The Rapier state. Public so robots can add their bodies and apply forces.
    pub physics: PhysicsWorld,
    /// The collider of each obstacle of `layout.obstacles`, same order.
    pub obstacle_colliders: Vec<ColliderHandle>,
    /// The kinematic body of each mover of `layout.movers`, same order.
    pub mover_bodies: Vec<RigidBodyHandle>,
    /// Physics steps each mover has advanced along its track: its track clock is this times `dt`
    /// (a product, not a running sum, so it equals the world's time bit for bit while the mover
    /// never yields).
    mover_steps: Vec<u64>,
    /// Physics time step, seconds.
    pub dt: f64,
    /// Physics steps taken so far.
    pub steps: u64,
    /// [`Primitive::aabb`] of each obstacle of `layout.obstacles`, same order.
    obstacle_bounds: Vec<(Point2, Point2)>,
}

impl World {
    /// Builds the Rapier colliders of every static obstacle and the kinematic bodies of the movers
    /// (placed at their t = 0 poses), sets the physics step to `1/physics_hz` (`physics_hz` > 0,
    /// checked by the scenario validation) and runs one collision-detection pass so that scene
    /// queries see everything at once.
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
        let mover_bodies = layout
            .movers
            .iter()
            .map(|m| {
                let (p, yaw) = m.pose_at(0.0);
                let body = RigidBodyBuilder::kinematic_position_based()
                    .pose(Pose::new(vec_to_rapier(&p), f32_of(yaw)));
                physics.insert(body, mover_collider(m)).0
            })
            .collect();
        let obstacle_bounds = layout.obstacles.iter().map(|o| o.shape.aabb()).collect();
        let mut world = Self {
            mover_steps: vec![0; layout.movers.len()],
            obstacle_bounds,
            layout,
            physics,
            obstacle_colliders,
            mover_bodies,
            dt,
            steps: 0,
        };
        world.sync_queries();
        world
    }

    /// The axis-aligned bounding box `(min, max)` of each static obstacle of `layout.obstacles`,
    /// same order, computed once by [`World::new`] (the layout's obstacles do not change after).
    pub fn obstacle_bounds(&self) -> &[(Point2, Point2)] {
        &self.obstacle_bounds
    }

    /// Advances the physics by one step of `self.dt` with no actuator: [`World::step_with`] of
    /// none. Movers move; robots coast under the forces they last applied (Rapier keeps user forces
    /// until they are replaced).
    pub fn step(&mut self) {
        self.step_with::<&mut dyn Actuator>(&mut []);
    }

    /// Advances the physics by one step of `self.dt` for every body at once: every actuator of
    /// `actuators` applies its forces ([`Actuator::apply_forces`], in slice order), each mover is
    /// moved one step along its track (or held where it is when that step would put it into a
    /// robot), Rapier steps once, the step counter advances by one, and every actuator reads the
    /// result ([`Actuator::after_step`], in slice order). Allocates nothing of its own.
    ///
    /// `actuators` is a slice of anything that actuates: `&mut [&mut a, &mut b]` for robots held
    /// apart, `&mut robots[..]` for a slice of them, `&mut [&mut dyn Actuator]` for mixed kinds.
    pub fn step_with<A: Actuator>(&mut self, actuators: &mut [A]) {
        for a in actuators.iter_mut() {
            a.apply_forces(self);
        }
        self.set_mover_targets();
        self.physics.step();
        self.steps += 1;
        for a in actuators.iter_mut() {
            a.after_step(self);
        }
    }

    /// Sets each mover's kinematic target for the next physics step: one step further along its
    /// track, or where it is when that would put it into a robot.
    fn set_mover_targets(&mut self) {
        for i in 0..self.mover_bodies.len() {
            let t_next = (self.mover_steps[i] + 1) as f64 * self.dt;
            let (p, yaw) = self.layout.movers[i].pose_at(t_next);
            let next = Pose::new(vec_to_rapier(&p), f32_of(yaw));
            let h = self.mover_bodies[i];
            let hold = self.would_hit_a_robot(h, &next);
            if let Some(body) = self.physics.bodies.get_mut(h) {
                if hold {
                    let here = *body.position();
                    body.set_next_kinematic_position(here);
                } else {
                    body.set_next_kinematic_position(next);
                    self.mover_steps[i] += 1;
                }
            }
        }
    }

    /// Each mover's track clock, seconds, same order as `layout.movers`: mover `i` is at
    /// `layout.movers[i].pose_at(t)` for the `i`-th clock `t`, which lags the world's time by the
    /// time the mover spent yielding to robots.
    pub fn mover_times(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        self.mover_steps.iter().map(|&n| n as f64 * self.dt)
    }

    /// Whether the colliders of mover body `mover`, placed at `next`, would overlap a collider of
    /// any dynamic body (a robot).
    fn would_hit_a_robot(&self, mover: RigidBodyHandle, next: &Pose) -> bool {
        let Some(body) = self.physics.bodies.get(mover) else {
            return false;
        };
        body.colliders().iter().any(|&c| {
            let Some(collider) = self.physics.colliders.get(c) else {
                return false;
            };
            let at = *next * collider.position_wrt_parent().copied().unwrap_or_default();
            self.physics.bodies.iter().any(|(_, other)| {
                other.is_dynamic()
                    && other.colliders().iter().any(|&oc| {
                        self.physics.colliders.get(oc).is_some_and(|o| {
                            // From the body's pose, not the collider's: a body moved by hand
                            // since the last step (a kidnap) has its collider there only after it.
                            let pose = *other.position()
                                * o.position_wrt_parent().copied().unwrap_or_default();
                            rapier2d::parry::query::intersection_test(
                                &at,
                                collider.shape(),
                                &pose,
                                o.shape(),
                            )
                            .is_ok_and(|i| i.intersecting)
                        })
                    })
            })
        })
    }

    /// Runs Rapier's collision detection without advancing time, so that scene queries (ray
    /// casts) see bodies added or moved since the last step.
    pub fn sync_queries(&mut self) {
        self.physics.detect_collisions(&(), &());
    }

    /// Simulated time, seconds.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// Whether `p` lies inside the world's bounds (inclusive).
    pub fn contains(&self, p: Point2) -> bool {
        let (lo, hi) = self.layout.bounds;
        p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y
    }

    /// Whether a disc of radius `clearance` (metres) centred at `p` is clear of every static
    /// obstacle: `p` is strictly outside each one (not on a wall either) and at least `clearance`
    /// from it.
    /// Movers are not considered (they move); use it to validate starts and waypoints.
    pub fn is_free(&self, p: Point2, clearance: f64) -> bool {
        self.layout.obstacles.iter().all(|o| {
            let d = o.shape.distance(&p);
            d > 0.0 && d >= clearance
        })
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

/// The collider of a mover, in its body frame.
fn mover_collider(m: &Mover) -> ColliderBuilder {
    match m.half_width {
        None => ColliderBuilder::ball(f32_of(m.radius)),
        Some(w) => ColliderBuilder::cuboid(f32_of(m.radius), f32_of(w)),
    }
}
