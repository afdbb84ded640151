//! `diff_drive`: two driven wheels on a round body (Pioneer 3-DX, Roomba), docs/models.md#unicycle-and-differential-drive.
//!
//! **Presets** (fields left unset in `[robot]` come from them):
//!
//! | preset | track b | body radius | mass | max wheel speed | μ |
//! |---|---|---|---|---|---|
//! | `pioneer3dx` | 0.33 m | 0.25 m | 9 kg | 1.2 m/s | 0.8 (rubber tyres on floor) |
//! | `roomba` | 0.235 m | 0.17 m | 3.6 kg | 0.5 m/s | 0.6 (hard-rubber wheels) |
//!
//! The nominal speed defaults to 0.3 m/s and may not exceed the maximum wheel speed.
//!
//! **Physics truth.** The body is a disc with the axle through its centre of mass; the two driven
//! wheels sit at `±b/2` and each carries `N = m g / 2` (the caster's load is neglected). A command
//! `(v, ω)` becomes wheel set-points `v ± ω b/2`, scaled down together if one exceeds the maximum
//! wheel speed (this keeps the turn radius). Each wheel's motor slews the wheel's surface speed
//! towards its set-point at most at `a_w = ½ μ g` (the motor torque limit is chosen so that full
//! acceleration uses half the grip and leaves the rest for cornering). Each physics step, each wheel
//! pushes the ground with
//! - a longitudinal force `C (v_wheel − u)` toward its wheel speed (`u`: the contact point's speed
//!   along the wheel) and
//! - a lateral force `−C l` killing the contact point's sideways velocity `l`,
//!
//! with the slip stiffness `C = m / (2 τ_t)`, `τ_t = max(0.05 s, 2 Δt_physics)` (stiff, and stable for
//! the explicit update), both together limited to the friction circle `μ N`: beyond it the wheel
//! slips (it spins against a wall, or slides sideways in too fast a turn).
//!
//! **Odometry.** The wheel encoders report the wheel speeds the motors achieved, averaged over the
//! control step, as `v = (v_R + v_L)/2`, `ω = (v_R − v_L)/b`: what the wheels did, not what the body
//! did (a spinning wheel against a wall reads as motion).
//!
//! **Kinematic truth** is the docs/models.md#unicycle-and-differential-drive midpoint unicycle with the limited command; the encoders then
//! report that command.

use super::ground::{GRAVITY, cross, friction_circle, perp, unit};
use super::rigid::RigidState;
use super::step_mean::StepMean;
use crate::config::DiffDriveConfig;
use crate::convert::f32_of;
use rapier2d::prelude::ColliderBuilder;
use swarmslam_core::{Control, MotionModel, Point2, Pose2};

/// Nominal wheel slip time constant τ_t, seconds.
const TAU_WHEEL: f64 = 0.05;

/// Validated parameters and wheel state of a differential-drive robot.
#[derive(Clone, Debug, PartialEq)]
pub struct DiffDrive {
    /// Nominal speed, m/s.
    pub speed: f64,
    /// Track width b, metres.
    pub track_width: f64,
    /// Body radius, metres.
    pub radius: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Maximum wheel surface speed, m/s.
    pub max_wheel_speed: f64,
    /// Wheel–ground friction coefficient μ.
    pub friction: f64,
    /// Wheel surface speeds `[left, right]`, m/s (physics truth).
    wheels: [f64; 2],
    /// The wheel speeds' mean over this control step (the encoders).
    wheel_mean: StepMean<2>,
}

impl DiffDrive {
    /// Resolves the preset of a validated `robot` ([`DiffDriveConfig::validate`]).
    pub fn from_config(c: &DiffDriveConfig) -> Self {
        debug_assert_eq!(c.validate("robot"), Ok(()), "unvalidated robot");
        let p = c.resolved();
        Self {
            speed: p.speed,
            track_width: p.track_width,
            radius: p.radius,
            mass: p.mass,
            max_wheel_speed: p.max_wheel_speed,
            friction: p.friction,
            wheels: [0.0; 2],
            wheel_mean: StepMean::new(),
        }
    }

    /// `(v_max, ω_max)` = `(max wheel speed, 2·max wheel speed / b)`.
    pub fn command_limits(&self) -> (f64, f64) {
        (
            self.max_wheel_speed,
            2.0 * self.max_wheel_speed / self.track_width,
        )
    }

    /// The command whose wheel set-points are `u`'s, scaled to the maximum wheel speed if needed.
    pub fn limit_command(&self, u: Control) -> Control {
        let [l, r] = self.set_points(u);
        Control::new(0.5 * (r + l), (r - l) / self.track_width)
    }

    /// Wheel set-points `[left, right]`, m/s, of command `u`, scaled to the maximum wheel speed.
    fn set_points(&self, u: Control) -> [f64; 2] {
        let half = 0.5 * u.w * self.track_width;
        let (l, r) = (u.v - half, u.v + half);
        let peak = l.abs().max(r.abs());
        if peak > self.max_wheel_speed {
            let s = self.max_wheel_speed / peak;
            [l * s, r * s]
        } else {
            [l, r]
        }
    }

    /// The filter form: the midpoint unicycle.
    pub fn motion_model(&self) -> MotionModel {
        MotionModel::Unicycle
    }

    /// The body's collider, mass and yaw inertia (uniform disc).
    pub(crate) fn collider(&self) -> (ColliderBuilder, f64, f64) {
        (
            ColliderBuilder::ball(f32_of(self.radius)),
            self.mass,
            0.5 * self.mass * self.radius * self.radius,
        )
    }

    /// Starts a control step: clears the encoder accumulators.
    pub(crate) fn begin_step(&mut self) {
        self.wheel_mean.clear();
    }

    /// Wheel forces for one physics step of `dt` under command `u`: slews the wheels, then returns
    /// the total force (N) and torque (N·m) they apply to the body.
    pub(crate) fn forces(&mut self, s: &RigidState, u: Control, dt: f64) -> (Point2, f64) {
        let set = self.set_points(u);
        let max_slew = 0.5 * self.friction * GRAVITY * dt;
        for (w, target) in self.wheels.iter_mut().zip(set) {
            *w += (target - *w).clamp(-max_slew, max_slew);
        }
        self.wheel_mean.add(self.wheels);

        let h = unit(s.theta);
        let n = perp(h);
        let stiffness = self.mass / (2.0 * TAU_WHEEL.max(2.0 * dt));
        let grip = self.friction * 0.5 * self.mass * GRAVITY;
        let mut force = Point2::zeros();
        let mut torque = 0.0;
        for (side, wheel) in [(1.0, self.wheels[0]), (-1.0, self.wheels[1])] {
            // Left wheel at +b/2 along n, right wheel at −b/2.
            let r = n * (side * 0.5 * self.track_width);
            let v = s.velocity_at(r);
            let demand = h * (stiffness * (wheel - v.dot(&h))) - n * (stiffness * v.dot(&n));
            let (f, _) = friction_circle(demand, grip);
            force += f;
            torque += cross(r, f);
        }
        (force, torque)
    }

    /// What the encoders report for this control step (see the module doc).
    pub(crate) fn encoders(&self, commanded: Control) -> Control {
        match self.wheel_mean.mean() {
            Some([l, r]) => Control::new(0.5 * (r + l), (r - l) / self.track_width),
            None => self.limit_command(commanded),
        }
    }

    /// One control step of the kinematic truth: the midpoint unicycle.
    pub(crate) fn kinematic_step(&self, pose: &Pose2, u: Control, dt: f64) -> Pose2 {
        MotionModel::Unicycle.predict(pose, &u, dt)
    }
}
