//! `bicycle`: Tim Bailey's car-like vehicle (docs/models.md#bicycle-model), as a rigid body on tyres.
//!
//! **Reference point.** Bailey's pose is the front axle (the velocity points along the steered
//! wheel), so [`Bicycle`]'s reference pose — the ground truth and the sensor pose — is the front
//! axle. The Rapier body's origin is the centre of mass, half a wheelbase behind it.
//!
//! **Physics truth (tyre model).** The body is a box `(wheelbase + 2·0.5 m overhang) × width`
//! with the configured mass, its centre of mass at mid-wheelbase, so each axle carries
//! `N_axle = m g / 2`. Each physics step, at each axle:
//! - *traction* (speed loop, all-wheel drive): `F_t = m (V − u_f) / τ_s` with `τ_s = 0.5 s` and
//!   `u_f` the front wheel's rolling speed (Bailey's V is the front-wheel speed), split half on the
//!   front axle along the steered wheel and half on the rear axle along the body;
//! - *lateral tyre force*: a linear cornering stiffness `C_α = c_α N_axle` with the normalised
//!   stiffness `c_α = 10 /rad` (passenger-car tyres are 8–15 /rad), `F_y = −C_α α`, slip angle
//!   `α ≈ l / max(|u|, 0.5 m/s)` from the axle's lateral velocity `l` and rolling speed `u` (the
//!   0.5 m/s floor regularises α at standstill); in one physics step `F_y` never exceeds what would
//!   cancel the axle's lateral velocity (`(m/2)|l|/Δt`: friction cannot reverse a motion, and this
//!   keeps the explicit update stable at low speed);
//! - the traction share and `F_y` are clamped together to the friction circle `μ N_axle`
//!   (total traction therefore `≤ μ m g`); beyond it the tyre slides.
//!
//! At low slip the rear axle then moves along the body and the front along the wheel, which is
//! the kinematic bicycle: yaw rate `u_f sin G / WB`. The steering servo is ideal within the steering
//! limits: the steering angle equals the (rate- and angle-limited) command.
//!
//! **Kinematic truth** is exactly [`MotionModel::Bicycle`]'s `predict` with the true controls.

use super::ground::{GRAVITY, cross, friction_circle, perp, unit};
use super::rigid::RigidState;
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
/// Rolling-speed floor of the slip-angle estimate, m/s.
const SLIP_SPEED_FLOOR: f64 = 0.5;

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

    /// Force (N) and torque (N·m) of the tyres during one physics step of `dt` under control
    /// `u = (V, G)`, given the body's state: see the module doc for the tyre model.
    pub(crate) fn forces(&self, s: &RigidState, u: Control, dt: f64) -> (Point2, f64) {
        let h = unit(s.theta);
        let hf = unit(s.theta + u.w);
        let r_f = h * (0.5 * self.wheelbase);
        let r_r = -r_f;
        let v_f = s.velocity_at(r_f);
        let v_r = s.velocity_at(r_r);
        let axle_mass = 0.5 * self.mass;
        let grip = self.friction * axle_mass * GRAVITY;
        let stiffness = CORNERING_STIFFNESS * axle_mass * GRAVITY;

        let u_f = v_f.dot(&hf);
        let traction = self.mass * (u.v - u_f) / TAU_SPEED;
        let lateral = |v: Point2, along: Point2| {
            let n = perp(along);
            let l = v.dot(&n);
            let rolling = v.dot(&along).abs().max(SLIP_SPEED_FLOOR);
            let f = (stiffness * l.abs() / rolling).min(axle_mass * l.abs() / dt);
            n * (-f.copysign(l))
        };
        let (front, _) = friction_circle(hf * (0.5 * traction) + lateral(v_f, hf), grip);
        let (rear, _) = friction_circle(h * (0.5 * traction) + lateral(v_r, h), grip);
        (front + rear, cross(r_f, front) + cross(r_r, rear))
    }

    /// One control step of the kinematic truth: Bailey's `vehicle_model`.
    pub(crate) fn kinematic_step(&self, pose: &Pose2, u: Control, dt: f64) -> Pose2 {
        self.motion_model().predict(pose, &u, dt)
    }
}
