//! [`Robot`]: one robot's body (rigid or kinematic), its drive, and one control step of either;
//! [`step_robots`]: a control step of every robot in a shared world.

use super::rigid::RigidRobot;
use super::{Bicycle, DiffDrive, Quadruped, Sphere};
use crate::World;
use crate::config::{RobotConfig, TruthMode};
use crate::geometry::Primitive;
use crate::world::Actuator;
use crate::world::Oil;
use rapier2d::prelude::{ColliderHandle, RigidBodyHandle};
use swarmslam_core::{Control, MotionModel, Point2, Pose2, SimRng};

/// The robot model: parameters and actuator state.
#[derive(Clone, Debug, PartialEq)]
pub enum Drive {
    /// Bailey's car-like vehicle; control `(V, G)` = (speed m/s, steering angle rad).
    Bicycle(Bicycle),
    /// Differential drive; control `(v, ω)`.
    DiffDrive(DiffDrive),
    /// Pendulum-driven sphere in oil; control = set-points `(u_v, u_ω)`.
    Sphere(Sphere),
    /// Trotting quadruped; control `(v_c, ω_c)`.
    Quadruped(Quadruped),
}

impl Drive {
    /// The drive of a validated `robot` ([`RobotConfig::validate`]); the sphere also takes the
    /// world's oil (`layout.oil`).
    pub fn from_config(cfg: &RobotConfig, oil: Option<&Oil>) -> Self {
        match cfg {
            RobotConfig::Bicycle(c) => Drive::Bicycle(Bicycle::from_config(c)),
            RobotConfig::DiffDrive(c) => Drive::DiffDrive(DiffDrive::from_config(c)),
            RobotConfig::Sphere(c) => Drive::Sphere(Sphere::from_config(c, oil)),
            RobotConfig::Quadruped(c) => Drive::Quadruped(Quadruped::from_config(c)),
        }
    }

    /// Nominal speed, m/s: what a route drives at.
    pub fn nominal_speed(&self) -> f64 {
        match self {
            Drive::Bicycle(b) => b.speed,
            Drive::DiffDrive(d) => d.speed,
            Drive::Sphere(s) => s.speed,
            Drive::Quadruped(q) => q.speed,
        }
    }

    /// `(v_max, w_max)` in native units (w: steering angle rad for the bicycle, yaw rate rad/s else).
    pub fn command_limits(&self) -> (f64, f64) {
        match self {
            Drive::Bicycle(b) => b.command_limits(),
            Drive::DiffDrive(d) => d.command_limits(),
            Drive::Sphere(s) => s.command_limits(),
            Drive::Quadruped(q) => q.command_limits(),
        }
    }

    /// The filter-form motion model.
    pub fn motion_model(&self) -> MotionModel {
        match self {
            Drive::Bicycle(b) => b.motion_model(),
            Drive::DiffDrive(d) => d.motion_model(),
            Drive::Sphere(s) => s.motion_model(),
            Drive::Quadruped(q) => q.motion_model(),
        }
    }

    /// The body's outline at reference pose `pose` (the truth the simulation reports): the shape
    /// of its collider, placed where the collider is.
    pub fn footprint(&self, pose: &Pose2) -> Primitive {
        let boxed = |c: Pose2, [l, w]: [f64; 2]| Primitive::Box {
            center: Point2::new(c.x, c.y),
            half_extents: [0.5 * l, 0.5 * w],
            yaw: c.theta,
        };
        let disc = |radius: f64| Primitive::Circle {
            center: Point2::new(pose.x, pose.y),
            radius,
        };
        match self {
            Drive::Bicycle(b) => boxed(b.com_of(pose), b.body_size()),
            Drive::DiffDrive(d) => disc(d.radius),
            Drive::Sphere(s) => disc(0.5 * s.diameter),
            Drive::Quadruped(q) => boxed(*pose, q.body),
        }
    }

    /// Radius of a circle about the body's centre that contains the body, metres.
    pub fn bounding_radius(&self) -> f64 {
        match self {
            Drive::Bicycle(b) => b.bounding_radius(),
            Drive::DiffDrive(d) => d.radius,
            Drive::Sphere(s) => 0.5 * s.diameter,
            Drive::Quadruped(q) => q.half_diagonal(),
        }
    }
}

/// Where the truth lives.
#[derive(Clone, Copy, Debug)]
enum Body {
    /// A Rapier dynamic body (physics truth).
    Rigid(RigidRobot),
    /// The kinematic-truth reference pose.
    Kinematic(Pose2),
}

/// One robot: its drive and its body, stepped one control step at a time.
///
/// The *reference pose* ([`Robot::pose`]) is the front axle for the bicycle (Bailey) and the body
/// centre otherwise; the *sensor pose* ([`Robot::sensor_pose`]) adds the kinematic quadruped's gait
/// sway and is the ground truth.
///
/// A robot does not step the world: it is an [`Actuator`] of it. A control step is
/// [`Robot::begin_step`] (the command is latched), the world's physics steps
/// ([`World::step_with`], which apply every robot's forces and then step the physics once), and
/// [`Robot::end_step`]; [`step_robots`] does the three for any number of robots sharing a world.
#[derive(Clone, Debug)]
pub struct Robot {
    drive: Drive,
    body: Body,
    /// Control step, seconds.
    dt: f64,
    /// Control steps taken.
    steps: u64,
    /// Physics steps this robot's actuators took part in.
    physics_steps: u64,
    /// The (limited) command of the current (or last) control step.
    command: Control,
    /// What the actuators reported for the last step (before odometry noise).
    reported: Control,
    /// Other colliders touched during the last step (reused buffer).
    touched: Vec<ColliderHandle>,
    /// The actuator noise stream (stride errors, slip, oil current).
    rng: SimRng,
}

impl Robot {
    /// Builds the robot at reference pose `start` with control step `dt`, its actuator noise drawn
    /// from `rng`. With physics truth it inserts a dynamic body into `world`, which the caller
    /// steps `dt / world.dt` times per control step ([`step_robots`]); with kinematic truth the
    /// world is left untouched.
    pub fn new(
        drive: Drive,
        truth: TruthMode,
        world: &mut World,
        start: &Pose2,
        dt: f64,
        rng: SimRng,
    ) -> Self {
        let body = match truth {
            TruthMode::Kinematic => Body::Kinematic(*start),
            TruthMode::Physics => {
                let (shape, mass, inertia) = match &drive {
                    Drive::Bicycle(b) => b.collider(),
                    Drive::DiffDrive(d) => d.collider(),
                    Drive::Sphere(s) => s.collider(),
                    Drive::Quadruped(q) => q.collider(),
                };
                let com = com_of(&drive, start);
                Body::Rigid(RigidRobot::insert(world, shape, mass, inertia, &com))
            }
        };
        Self {
            drive,
            body,
            dt,
            steps: 0,
            physics_steps: 0,
            command: Control::default(),
            reported: Control::default(),
            touched: Vec::with_capacity(16),
            rng,
        }
    }

    /// The drive (parameters and actuator state).
    pub fn drive(&self) -> &Drive {
        &self.drive
    }

    /// True if the robot is a Rapier body (physics truth).
    pub fn is_physical(&self) -> bool {
        matches!(self.body, Body::Rigid(_))
    }

    /// The Rapier body, with physics truth.
    pub fn body_handle(&self) -> Option<RigidBodyHandle> {
        match self.body {
            Body::Rigid(r) => Some(r.handle),
            Body::Kinematic(_) => None,
        }
    }

    /// The robot's collider, with physics truth.
    pub fn collider(&self) -> Option<ColliderHandle> {
        match self.body {
            Body::Rigid(r) => Some(r.collider),
            Body::Kinematic(_) => None,
        }
    }

    /// Limits a command to the robot's range in native units; non-finite components become 0.
    /// For the bicycle the steering change is also rate-limited from the last command.
    pub fn limit_command(&self, u: Control) -> Control {
        let clean = |x: f64| if x.is_finite() { x } else { 0.0 };
        let u = Control::new(clean(u.v), clean(u.w));
        match &self.drive {
            Drive::Bicycle(b) => b.limit_command(self.command, u, self.dt),
            Drive::DiffDrive(d) => d.limit_command(u),
            Drive::Sphere(s) => s.limit_command(u),
            Drive::Quadruped(q) => q.limit_command(u),
        }
    }

    /// The command applied during the last step.
    pub fn last_command(&self) -> Control {
        self.command
    }

    /// What the actuators reported for the last step, before odometry noise. With physics truth:
    /// the wheel encoders (differential drive), the rear encoder and the steering sensor (bicycle),
    /// the drive encoder and yaw gyro (sphere), the leg kinematics (quadruped). With kinematic
    /// truth: the (limited) command.
    pub fn reported(&self) -> Control {
        self.reported
    }

    /// Time simulated by this robot, seconds.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// Distinct other colliders (obstacles, movers) in contact with the robot during the last step.
    pub fn collisions(&self) -> u32 {
        self.touched.len() as u32
    }

    /// Starts a control step under `command` (already limited, see [`Robot::limit_command`]):
    /// latches it for the physics steps to come and clears the last step's contacts. With
    /// kinematic truth the robot makes its whole control step here (the truth form of its model,
    /// drawing actuator noise); with physics truth it moves in the world's physics steps that
    /// follow ([`World::step_with`]), until [`Robot::end_step`].
    pub fn begin_step(&mut self, command: Control) {
        self.command = command;
        self.touched.clear();
        match &mut self.body {
            Body::Rigid(_) => match &mut self.drive {
                Drive::DiffDrive(d) => d.begin_step(),
                Drive::Bicycle(b) => b.begin_step(),
                Drive::Sphere(s) => s.begin_step(),
                Drive::Quadruped(_) => {}
            },
            Body::Kinematic(pose) => {
                let (dt, rng) = (self.dt, &mut self.rng);
                *pose = match &mut self.drive {
                    Drive::Bicycle(b) => b.kinematic_step(pose, command, dt),
                    Drive::DiffDrive(d) => d.kinematic_step(pose, command, dt),
                    Drive::Sphere(s) => s.kinematic_step(pose, command, dt, rng),
                    Drive::Quadruped(q) => q.kinematic_step(pose, command, dt, rng),
                };
            }
        }
    }

    /// Ends the control step [`Robot::begin_step`] started, once the world has taken its physics
    /// steps: counts it and reads the actuators' report ([`Robot::reported`]).
    pub fn end_step(&mut self) {
        self.steps += 1;
        self.reported = match &mut self.drive {
            Drive::DiffDrive(d) => d.encoders(self.command),
            Drive::Bicycle(b) => b.odometry(self.command),
            Drive::Sphere(s) => s.odometry(self.command),
            Drive::Quadruped(q) => q.odometry(self.command, self.dt),
        };
    }

    /// The reference pose now: front axle (bicycle) or body centre.
    pub fn pose(&self, world: &World) -> Pose2 {
        match self.body {
            Body::Kinematic(p) => p,
            Body::Rigid(r) => {
                let s = r.state(world);
                let com = Pose2::new(s.pos.x, s.pos.y, s.theta);
                match &self.drive {
                    Drive::Bicycle(b) => b.front_of(&com),
                    _ => com,
                }
            }
        }
    }

    /// The sensor pose now (the ground truth): the reference pose, plus the gait's sway and yaw
    /// wobble for the quadruped with kinematic truth (with physics truth they are the body's own
    /// motion). The scenario's sensor mount offset (`sensors.offset`) is composed
    /// on top of it by [`crate::Simulation::sensor_pose`].
    pub fn sensor_pose(&self, world: &World) -> Pose2 {
        let p = self.pose(world);
        match &self.drive {
            Drive::Quadruped(q) if !self.is_physical() => q.sensor_pose(&p, self.time()),
            _ => p,
        }
    }

    /// Teleports the robot's reference pose to `pose` with zero body velocity (a kidnap). Actuator
    /// state (steering, wheel speeds, gait) is kept; the kinematic sphere's velocities are zeroed.
    pub fn teleport(&mut self, world: &mut World, pose: &Pose2) {
        match &mut self.body {
            Body::Kinematic(p) => *p = *pose,
            Body::Rigid(r) => r.teleport(world, &com_of(&self.drive, pose)),
        }
        if let Drive::Sphere(s) = &mut self.drive {
            s.stop();
        }
    }
}

/// Each physics step of a robot with physics truth: the actuator forces under the latched command,
/// recomputed from the body's state (drawing actuator noise), then the contacts the step made.
/// A robot with kinematic truth has no body and does nothing here.
impl Actuator for Robot {
    fn apply_forces(&mut self, world: &mut World) {
        let Body::Rigid(r) = self.body else {
            return;
        };
        let (command, dt, rng) = (self.command, world.dt, &mut self.rng);
        let s = r.state(world);
        let (force, torque) = match &mut self.drive {
            Drive::Bicycle(b) => b.forces(&s, command, dt),
            Drive::DiffDrive(d) => d.forces(&s, command, dt),
            Drive::Sphere(sp) => sp.forces(&s, command, r.inertia, dt, rng),
            Drive::Quadruped(q) => q.forces(&s, command, r.inertia, self.physics_steps, dt, rng),
        };
        r.apply(world, force, torque);
    }

    fn after_step(&mut self, world: &World) {
        let Body::Rigid(r) = self.body else {
            return;
        };
        self.physics_steps += 1;
        match &mut self.drive {
            Drive::Sphere(sp) => sp.after_step(&r.state(world)),
            Drive::Quadruped(q) => q.after_physics_step(&r.state(world)),
            Drive::Bicycle(_) | Drive::DiffDrive(_) => {}
        }
        for pair in world.physics.contact_pairs_with(r.collider) {
            if !pair.has_any_active_contact() {
                continue;
            }
            let other = if pair.collider1 == r.collider {
                pair.collider2
            } else {
                pair.collider1
            };
            if !self.touched.contains(&other) {
                self.touched.push(other);
            }
        }
    }
}

/// One control step of every robot of `robots`, all in `world`: robot `i` begins its step under
/// `commands[i]` (already limited, [`Robot::limit_command`]), the world takes `substeps` physics
/// steps with every robot as an actuator ([`World::step_with`]: each step applies all robots'
/// forces, then steps the physics once), and each robot ends its step. When no robot has a body
/// and the world has no movers, nothing in the world moves and it is not stepped. Allocates
/// nothing of its own.
///
/// # Panics
/// If `commands` and `robots` differ in length (a caller bug).
pub fn step_robots(
    world: &mut World,
    robots: &mut [&mut Robot],
    commands: &[Control],
    substeps: u32,
) {
    assert_eq!(robots.len(), commands.len(), "one command per robot");
    for (robot, &u) in robots.iter_mut().zip(commands) {
        robot.begin_step(u);
    }
    if robots.iter().any(|r| r.is_physical()) || !world.layout.movers.is_empty() {
        for _ in 0..substeps {
            world.step_with(robots);
        }
    }
    for robot in robots.iter_mut() {
        robot.end_step();
    }
}

/// The centre-of-mass pose of a robot whose reference pose is `reference`.
fn com_of(drive: &Drive, reference: &Pose2) -> Pose2 {
    match drive {
        Drive::Bicycle(b) => b.com_of(reference),
        _ => *reference,
    }
}
