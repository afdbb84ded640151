//! `bicycle`: Tim Bailey's car-like vehicle (docs/models.md#bicycle-model), as a rigid body on tyres.
//!
//! **Reference point.** Bailey's pose is the front axle (the velocity points along the steered
//! wheel), so [`Bicycle`]'s reference pose — the ground truth and the sensor pose — is the front
//! axle. The Rapier body's origin is the centre of mass, half a wheelbase behind it.
//!
//! **Physics truth (tyre model).** The body is a box `(wheelbase + 2·0.5 m overhang) × width`
//! with the configured mass, its centre of mass at mid-wheelbase, so each axle carries
//! `N_axle = m g / 2`. Both axles are driven, and each axle's wheels have a spin state of their
//! own (`wheel.rs`): their surface speed `s`, with an equivalent rim mass `m_w = J/r²` of 25 kg per
//! axle (two 0.3 m wheels of about 1.1 kg·m² each). Each physics step, at each axle:
//! - *drive and brakes* (speed loop on the front wheels' speed, Bailey's V being the front-wheel
//!   speed): the rim force `F_m = ½ m (V − s_f) / τ_s` per axle with `τ_s = 0.5 s`, limited to
//!   `max_drive_force / 2` when it pushes the wheels' way and to `max_brake_force / 2` when it
//!   opposes their motion;
//! - *longitudinal tyre force*: `F_x = C_κ (s − u)` towards the wheel's surface speed, `u` the
//!   ground's speed under the axle along its wheels, with the slip stiffness
//!   `C_κ = c_κ N_axle / max(|u|, 0.5 m/s)`, `c_κ = 10` (per unit slip ratio), solved implicitly
//!   with the wheel's spin;
//! - *lateral tyre force*: a linear cornering stiffness `C_α = c_α N_axle` with the normalised
//!   stiffness `c_α = 10 /rad` (passenger-car tyres are 8–15 /rad), `F_y = −C_α α`, slip angle
//!   `α ≈ l / max(|u|, 0.5 m/s)` from the axle's lateral velocity `l` and rolling speed `u` (the
//!   0.5 m/s floor regularises α at standstill); in one physics step `F_y` never exceeds what would
//!   cancel the axle's lateral velocity (`(m/2)|l|/Δt`: friction cannot reverse a motion, and this
//!   keeps the explicit update stable at low speed);
//! - `F_x` and `F_y` are clamped together to the friction circle `μ N_axle`; beyond it the tyre
//!   slides, and the part of `F_m` it did not pass spins the wheels up (traction) or slows them
//!   towards a lock (braking).
//!
//! At low slip the rear axle then moves along the body and the front along the wheel, which is
//! the kinematic bicycle: yaw rate `u_f sin G / WB`. The steering servo is ideal within the steering
//! limits: the steering angle equals the (rate- and angle-limited) command.
//!
//! **Odometry** (physics truth) reads the rear wheels' encoder and the steering sensor, as a car's
//! does: `V = s̄_r / cos G`, with `s̄_r` the rear wheels' surface speed averaged over the control
//! step (the rear axle rolls at `V cos G` in the kinematic bicycle) and `G` the steering angle. A
//! car pushing a wall reads almost nothing (its tyres grip and the wheels stall); a wheel that
//! spins or locks on a slippery floor reads more or less than the car moved.
//!
//! **Kinematic truth** is exactly [`MotionModel::Bicycle`]'s `predict` with the true controls, and
//! odometry reports the command (Bailey's simulator).

use super::ground::{GRAVITY, cross, friction_circle, perp, unit};
use super::rigid::RigidState;
use super::step_mean::StepMean;
use super::wheel::Wheel;
use crate::config::BicycleConfig;
use crate::convert::f32_of;
use rapier2d::prelude::ColliderBuilder;
use swarmslam_core::{Control, MotionModel, Point2, Pose2};

/// Overhang of the body beyond each axle, metres.
const OVERHANG: f64 = 0.5;
/// Speed-loop time constant τ_s, seconds.
const TAU_SPEED: f64 = 0.5;
/// Normalised cornering stiffness c_α = C_α / N, 1/rad.
const CORNERING_STIFFNESS: f64 = 10.0;
/// Rolling-speed floor of the slip-angle and slip-ratio estimates, m/s.
const SLIP_SPEED_FLOOR: f64 = 0.5;
/// Normalised longitudinal slip stiffness c_κ = C_κ |u| / N, per unit slip ratio.
const LONGITUDINAL_STIFFNESS: f64 = 10.0;
/// Equivalent rim mass `J / r²` of one axle's two wheels, kg.
const WHEEL_MASS: f64 = 25.0;

/// Validated parameters of Bailey's car-like vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct Bicycle {
    /// Wheelbase WB, metres.
    pub wheelbase: f64,
    /// Nominal (and largest) speed V, m/s.
    pub speed: f64,
    /// Steering-angle limit, radians.
    pub max_steer: f64,
    /// Steering-rate limit, rad/s.
    pub max_steer_rate: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Body width, metres.
    pub width: f64,
    /// Tyre–ground friction coefficient μ.
    pub friction: f64,
    /// The motor's traction limit at the wheels, newtons.
    pub max_drive_force: f64,
    /// The brakes' limit at the wheels, newtons.
    pub max_brake_force: f64,
    /// Front and rear axles' wheels (physics truth).
    wheels: [Wheel; 2],
    /// The rear wheels' surface speed, its mean over this control step (the encoder).
    rear_mean: StepMean<1>,
}

impl Bicycle {
    /// The bicycle of a validated `robot` ([`BicycleConfig::validate`]).
    pub fn from_config(c: &BicycleConfig) -> Self {
        debug_assert_eq!(c.validate("robot"), Ok(()), "unvalidated robot");
        Self {
            wheelbase: c.wheelbase,
            speed: c.speed,
            max_steer: c.max_steer_deg.to_radians(),
            max_steer_rate: c.max_steer_rate_deg.to_radians(),
            mass: c.mass,
            width: c.width,
            friction: c.friction,
            max_drive_force: c.max_drive_force,
            max_brake_force: c.max_brake_force,
            wheels: [Wheel::new(WHEEL_MASS); 2],
            rear_mean: StepMean::new(),
        }
    }

    /// `(V_max, G_max)`: speed m/s, steering angle rad.
    pub fn command_limits(&self) -> (f64, f64) {
        (self.speed, self.max_steer)
    }

    /// Clamps `|V| ≤ V_max`, limits the steering change from `previous.w` to `max_steer_rate·dt`
    /// and clamps `|G| ≤ G_max`. A command within the limits is returned unchanged (bit for bit).
    pub fn limit_command(&self, previous: Control, u: Control, dt: f64) -> Control {
        let max_delta = self.max_steer_rate * dt;
        let delta = u.w - previous.w;
        // The 1e-9 slack keeps a rate-limited command of compute_steering exactly as it is.
        let w = if delta.abs() > max_delta * (1.0 + 1e-9) {
            previous.w + max_delta.copysign(delta)
        } else {
            u.w
        };
        Control::new(
            u.v.clamp(-self.speed, self.speed),
            w.clamp(-self.max_steer, self.max_steer),
        )
    }

    /// The filter form: Bailey's bicycle with this wheelbase.
    pub fn motion_model(&self) -> MotionModel {
        MotionModel::Bicycle {
            wheelbase: self.wheelbase,
        }
    }

    /// The body's collider, mass and yaw inertia (uniform box).
    pub(crate) fn collider(&self) -> (ColliderBuilder, f64, f64) {
        let [length, width] = self.body_size();
        let inertia = self.mass * (length * length + width * width) / 12.0;
        (
            ColliderBuilder::cuboid(f32_of(length / 2.0), f32_of(width / 2.0)),
            self.mass,
            inertia,
        )
    }

    /// Half the body's diagonal, metres: the radius of a circle containing it (about the centre).
    pub fn bounding_radius(&self) -> f64 {
        let [length, width] = self.body_size();
        0.5 * length.hypot(width)
    }

    /// The body's length (wheelbase plus an overhang at each end) and width, metres.
    pub fn body_size(&self) -> [f64; 2] {
        [self.wheelbase + 2.0 * OVERHANG, self.width]
    }

    /// The centre-of-mass pose of the body whose front axle is at `front`.
    pub(crate) fn com_of(&self, front: &Pose2) -> Pose2 {
        let h = unit(front.theta) * (0.5 * self.wheelbase);
        Pose2::new(front.x - h.x, front.y - h.y, front.theta)
    }

    /// The front-axle pose of the body whose centre of mass is at `com`.
    pub(crate) fn front_of(&self, com: &Pose2) -> Pose2 {
        let h = unit(com.theta) * (0.5 * self.wheelbase);
        Pose2::new(com.x + h.x, com.y + h.y, com.theta)
    }

    /// The front and rear wheels' surface speeds, m/s (physics truth).
    pub fn wheel_speeds(&self) -> [f64; 2] {
        [self.wheels[0].speed, self.wheels[1].speed]
    }

    /// Starts a control step: clears the encoder accumulator.
    pub(crate) fn begin_step(&mut self) {
        self.rear_mean.clear();
    }

    /// Force (N) and torque (N·m) of the tyres during one physics step of `dt` under control
    /// `u = (V, G)`, given the body's state, and the wheels' spin over the step: see the module
    /// doc for the tyre model.
    pub(crate) fn forces(&mut self, s: &RigidState, u: Control, dt: f64) -> (Point2, f64) {
        let h = unit(s.theta);
        let hf = unit(s.theta + u.w);
        let r_f = h * (0.5 * self.wheelbase);
        let r_r = -r_f;
        let axle_mass = 0.5 * self.mass;
        let load = axle_mass * GRAVITY;
        let grip = self.friction * load;
        let stiffness = CORNERING_STIFFNESS * load;

        let demand = self.mass * (u.v - self.wheels[0].speed) / TAU_SPEED;
        let limit = if demand * self.wheels[0].speed < 0.0 {
            self.max_brake_force
        } else {
            self.max_drive_force
        };
        let motor = 0.5 * demand.clamp(-limit, limit);
        let lateral = |v: Point2, along: Point2| {
            let n = perp(along);
            let l = v.dot(&n);
            let rolling = v.dot(&along).abs().max(SLIP_SPEED_FLOOR);
            let f = (stiffness * l.abs() / rolling).min(axle_mass * l.abs() / dt);
            n * (-f.copysign(l))
        };
        let (mut force, mut torque) = (Point2::zeros(), 0.0);
        for (wheel, r, along) in [(0, r_f, hf), (1, r_r, h)] {
            let v = s.velocity_at(r);
            let ground = v.dot(&along);
            let c_long = LONGITUDINAL_STIFFNESS * load / ground.abs().max(SLIP_SPEED_FLOOR);
            let wheel = &mut self.wheels[wheel];
            let long = wheel.grip_force(motor, ground, c_long, dt);
            let wanted = along * long + lateral(v, along);
            let (f, slides) = friction_circle(wanted, grip);
            if slides {
                wheel.slide(motor, long * grip / wanted.norm(), dt);
            } else {
                wheel.roll(long, ground, c_long);
            }
            force += f;
            torque += cross(r, f);
        }
        self.rear_mean.add([self.wheels[1].speed]);
        (force, torque)
    }

    /// What the rear encoder and the steering sensor report for this control step under the
    /// (limited) command `commanded` (see the module doc); the command itself when no physics
    /// step was taken (kinematic truth).
    pub(crate) fn odometry(&self, commanded: Control) -> Control {
        match self.rear_mean.mean() {
            Some([rear]) => Control::new(rear / commanded.w.cos(), commanded.w),
            None => commanded,
        }
    }

    /// One control step of the kinematic truth: Bailey's `vehicle_model`.
    pub(crate) fn kinematic_step(&self, pose: &Pose2, u: Control, dt: f64) -> Pose2 {
        self.motion_model().predict(pose, &u, dt)
    }
}
