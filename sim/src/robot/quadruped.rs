//! `quadruped`: a trotting base driven through its feet (docs/models.md#quadruped, D5, D28).
//!
//! **Physics truth.** The base is a box `body[0] × body[1]` of mass `m` on four legs whose feet
//! are tracked points in the world ([`Quadruped::feet`]; the stance law is in `legs.rs`). The
//! trot alternates the diagonal pairs {front-left, rear-right} and {front-right, rear-left}, each
//! in stance for half a gait period `T_s = 1 / (2 f_g)`; swing feet apply nothing.
//!
//! *Touchdown.* The planner restarts the stance's planned body pose `B(τ)` from the body's pose and
//! advances it with the command (midpoint unicycle); each new stance foot lands at its Raibert
//! spot, the neutral foothold (under the hip, splayed outward by `FRONT_SPLAY` / `REAR_SPLAY`) of
//! the planned mid-stance pose `B(T_s/2)`, i.e. half the commanded stride ahead, off by
//! `N(0, σ_f²)` per axis, `σ_f = stride_noise × (|v_c| + ℓ|ω_c|)·T_s` (ℓ: half the body
//! diagonal). Two draws per foot from the robot's stream.
//!
//! *Stance.* Each stance leg pushes its hip `h` with an impedance controller making the hip follow
//! its planned trajectory relative to the planted foot `a`, plus the horizontal part of the
//! weight it carries as a strut from foot to hip:
//! `F = K (h* − h) + D (ḣ* − ḣ) + N (h − a)/z_h`, with `h* = B(τ) ⊕ r + (a − a_plan)`,
//! `K = m ω_n²/2`, `D = ζ m ω_n`, `N = m g / 2`; the base gets `ΣF` and the torque `Σ r × F`.
//! *Slip.* A foot transmits at most `μ N`: beyond it the force is clipped to the friction circle
//! and the foot is dragged by the excess over the leg's net stiffness, `(|F| − μN)/(K − N/z_h)`,
//! in the direction of its pull. A foot out of the leg's reach ℓ (after a kidnap) is replanted.
//!
//! Under-travel, heading drift in turns, sway and yaw wobble come out of these dynamics: the
//! struts brake the base in the first half of each stance and push it in the second, the
//! impedance controller lags (the base's velocity command is re-tracked from its pose at every
//! touchdown), and the splayed struts push the base sideways and turn it, alternately for the two
//! pairs. Nothing is added to the body pose: the sensor pose is the body pose (D5).
//!
//! **Odometry** with physics truth is the leg kinematics ([`Quadruped::odometry`]): every physics
//! step the body-frame positions of the two stance feet before and after are fitted as a rigid
//! motion, feet assumed fixed (a slipping foot is invisible), and a control step's motion is
//! reported as the unicycle `(v, ω)` reproducing its rotation and its travel along the midpoint
//! heading.
//!
//! **Kinematic truth** is the full docs/models.md#quadruped slip model with its table defaults
//! ([`TrotSlip`]), per control step, plus the gait's lateral sway `e_y = A_y sin φ_g` and yaw
//! wobble `e_ψ = A_ψ sin(φ_g + π/2)`, `φ_g = 2π f_g t`, added to give the sensor pose
//! ([`Quadruped::sensor_pose`]); its odometry is the commanded strides.
//!
//! **`enabled = false`** reduces the model to the docs/models.md#unicycle-and-differential-drive unicycle (as docs/models.md#quadruped says): the
//! kinematic truth is the noiseless midpoint unicycle, and the physical base has no legs: two
//! feet push it to the commanded `(v_c, ω_c)` within each physics step (the minimum-norm pair of
//! foot forces); neither form sways or wobbles, no random draws are made, and the odometry is
//! the commanded strides. The feet keep their friction limit `μN`, because that is the contact
//! law that keeps the base from pushing through obstacles; on free ground it only shapes the
//! first steps of an acceleration (≤ `μ g` = 4.9 m/s² with the defaults).

use super::ground::{GRAVITY, cross, friction_circle, perp, unit};
use super::legs::{Gait, Legs};
use super::rigid::RigidState;
use crate::config::QuadrupedConfig;
use crate::convert::f32_of;
use rand::Rng;
use rand_distr::StandardNormal;
use rapier2d::prelude::ColliderBuilder;
use std::f64::consts::PI;
use swarmslam_core::{Control, MotionModel, Point2, Pose2, SimRng, wrap_angle};

/// Yaw-rate command limit, rad/s (above the D4 controller's default ω_max = 1 rad/s).
const MAX_YAW_RATE: f64 = 2.0;

/// The docs/models.md#quadruped kinematic slip model's parameters (its table defaults, D5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrotSlip {
    /// Mean forward under-travel μ_s (the slip factor is `N(1 − μ_s, σ_s²)`).
    pub mu_s: f64,
    /// Standard deviation σ_s of the slip factor.
    pub sigma_s: f64,
    /// Lateral slip velocity σ_lat, m/s.
    pub sigma_lat: f64,
    /// Yaw slip rate σ_ωs, rad/s.
    pub sigma_ws: f64,
    /// Probability of a slip event per control step.
    pub p_event: f64,
    /// Slip-event displacement σ_ev per body axis, metres.
    pub sigma_event: f64,
    /// Slip-event yaw σ_evθ, radians.
    pub sigma_event_yaw: f64,
}

impl Default for TrotSlip {
    fn default() -> Self {
        Self {
            mu_s: 0.02,
            sigma_s: 0.05,
            sigma_lat: 0.02,
            sigma_ws: 0.02,
            p_event: 0.005,
            sigma_event: 0.05,
            sigma_event_yaw: 2f64.to_radians(),
        }
    }
}

/// Validated parameters and gait state of the trotting quadruped.
#[derive(Clone, Debug, PartialEq)]
pub struct Quadruped {
    /// Nominal (and largest) trot speed, m/s.
    pub speed: f64,
    /// Base mass, kg.
    pub mass: f64,
    /// Body length and width, metres.
    pub body: [f64; 2],
    /// Foot–ground friction coefficient μ.
    pub friction: f64,
    /// Gait frequency f_g, Hz.
    pub gait_hz: f64,
    /// Lateral sway amplitude A_y, metres.
    pub sway: f64,
    /// Yaw wobble amplitude A_ψ, radians.
    pub yaw_wobble: f64,
    /// Foot-placement error, fraction of the stride.
    pub stride_noise: f64,
    /// The kinematic-truth slip model.
    pub slip: TrotSlip,
    /// Gait effects on (`robot.enabled`); off reduces the model to the docs/models.md#unicycle-and-differential-drive unicycle.
    pub enabled: bool,
    /// The feet and the gait planner (physics truth), boxed to keep [`crate::Drive`]'s variants
    /// of similar size.
    legs: Box<Legs>,
    /// Physics steps in which a stance foot slipped, since the start.
    slip_steps: u64,
}

impl Quadruped {
    /// The quadruped of a validated `robot` ([`QuadrupedConfig::validate`]).
    pub fn from_config(c: &QuadrupedConfig) -> Self {
        debug_assert_eq!(c.validate("robot"), Ok(()), "unvalidated robot");
        Self {
            speed: c.speed,
            mass: c.mass,
            body: c.body,
            friction: c.friction,
            gait_hz: c.gait_hz,
            sway: c.sway,
            yaw_wobble: c.yaw_wobble_deg.to_radians(),
            stride_noise: c.stride_noise,
            slip: TrotSlip::default(),
            enabled: c.enabled,
            legs: Box::new(Legs::new()),
            slip_steps: 0,
        }
    }

    /// `(v_max, ω_max)` = `(nominal speed, 2 rad/s)`.
    pub fn command_limits(&self) -> (f64, f64) {
        (self.speed, MAX_YAW_RATE)
    }

    /// Clamps the command to the limits.
    pub fn limit_command(&self, u: Control) -> Control {
        let (v, w) = self.command_limits();
        Control::new(u.v.clamp(-v, v), u.w.clamp(-w, w))
    }

    /// The filter form: the midpoint unicycle.
    pub fn motion_model(&self) -> MotionModel {
        MotionModel::Unicycle
    }

    /// Physics steps so far in which a stance foot slipped (its demand exceeded μN).
    pub fn slip_steps(&self) -> u64 {
        self.slip_steps
    }

    /// Half the body diagonal ℓ, metres.
    pub fn half_diagonal(&self) -> f64 {
        0.5 * self.body[0].hypot(self.body[1])
    }

    /// The base's collider, mass and yaw inertia (uniform box).
    pub(crate) fn collider(&self) -> (ColliderBuilder, f64, f64) {
        let [l, w] = self.body;
        (
            ColliderBuilder::cuboid(f32_of(l / 2.0), f32_of(w / 2.0)),
            self.mass,
            self.mass * (l * l + w * w) / 12.0,
        )
    }

    /// The kinematic truth's sensor (ground-truth) pose of a base at `body` at time `t`: body pose
    /// plus gait sway and yaw wobble (docs/models.md#quadruped); with the gait effects off, the
    /// body pose. (With physics truth the sway and wobble are the body's own motion.)
    pub fn sensor_pose(&self, body: &Pose2, t: f64) -> Pose2 {
        if !self.enabled {
            return *body;
        }
        let phi = 2.0 * PI * self.gait_hz * t;
        let e_y = self.sway * phi.sin();
        let e_psi = self.yaw_wobble * (phi + PI / 2.0).sin();
        let (s, c) = body.theta.sin_cos();
        Pose2::new(body.x - e_y * s, body.y + e_y * c, body.theta + e_psi)
    }

    /// World positions of the four feet (front-left, front-right, rear-left, rear-right) with
    /// physics truth: the stance feet's anchors and where the swing feet lifted off.
    pub fn feet(&self) -> &[Point2; 4] {
        self.legs.feet()
    }

    /// The parameters the legs use.
    fn gait(&self) -> Gait {
        Gait {
            mass: self.mass,
            body: self.body,
            friction: self.friction,
            gait_hz: self.gait_hz,
            stride_noise: self.stride_noise,
            load: 0.5 * self.mass * GRAVITY,
        }
    }

    /// Stance-feet force (N) and torque (N·m) for the physics step number `k` (from the start) of
    /// length `dt` under command `u`, given the base's state and inertia (kg·m²): the stance legs
    /// ([`Legs`], see the module doc), or with the gait effects off the ideal push to the command.
    pub(crate) fn forces(
        &mut self,
        s: &RigidState,
        u: Control,
        inertia: f64,
        k: u64,
        dt: f64,
        rng: &mut SimRng,
    ) -> (Point2, f64) {
        let (force, torque, slipped) = if self.enabled {
            let gait = self.gait();
            self.legs.forces(&gait, s, u, k, dt, rng)
        } else {
            self.ideal_push(s, u, inertia, k, dt)
        };
        if slipped {
            self.slip_steps += 1;
        }
        (force, torque)
    }

    /// The reduced model's force law: the two stance feet push the base to the commanded velocity
    /// and yaw rate within the step, as the minimum-norm pair of foot forces, each limited by μN.
    fn ideal_push(
        &self,
        s: &RigidState,
        u: Control,
        inertia: f64,
        k: u64,
        dt: f64,
    ) -> (Point2, f64, bool) {
        let phase = (k as f64 * dt * 2.0 * self.gait_hz + 1e-9).floor() as u64;
        let [l, w] = self.body;
        // Pair A = {front-left, rear-right}, pair B = {front-right, rear-left}: arm of the front foot.
        let side = if phase.is_multiple_of(2) {
            0.5 * w
        } else {
            -0.5 * w
        };
        let h = unit(s.theta);
        let r = h * (0.5 * l) + perp(h) * side;
        let demand_f = (h * u.v - s.vel) * (self.mass / dt);
        let demand_t = inertia * (u.w - s.omega) / dt;
        let g = perp(r) * (demand_t / (2.0 * r.norm_squared()));
        let grip = self.friction * 0.5 * self.mass * GRAVITY;
        let (f1, slip1) = friction_circle(demand_f * 0.5 + g, grip);
        let (f2, slip2) = friction_circle(demand_f * 0.5 - g, grip);
        (f1 + f2, cross(r, f1 - f2), slip1 || slip2)
    }

    /// After a physics step (`s`: the base's new state): the joint encoders' reading of it, with
    /// the gait effects on.
    pub(crate) fn after_physics_step(&mut self, s: &RigidState) {
        if self.enabled {
            self.legs.read_encoders(s);
        }
    }

    /// The odometry of the control step of length `dt` that just ended under `command`: with
    /// physics truth and the gait effects on, the leg kinematics (the base's motion relative to
    /// its stance feet, blind to their slip); otherwise the commanded strides.
    pub(crate) fn odometry(&mut self, command: Control, dt: f64) -> Control {
        self.legs.take_odometry(dt).unwrap_or(command)
    }

    /// One control step of the docs/models.md#quadruped kinematic truth (base pose, before sway and wobble); with
    /// the gait effects off, of the noiseless docs/models.md#unicycle-and-differential-drive unicycle.
    pub(crate) fn kinematic_step(
        &self,
        pose: &Pose2,
        u: Control,
        dt: f64,
        rng: &mut SimRng,
    ) -> Pose2 {
        if !self.enabled {
            return MotionModel::Unicycle.predict(pose, &u, dt);
        }
        let m = &self.slip;
        let n = |rng: &mut SimRng| -> f64 { rng.sample(StandardNormal) };
        let s = 1.0 - m.mu_s + m.sigma_s * n(rng);
        let nu = m.sigma_lat * n(rng);
        let w = u.w + m.sigma_ws * n(rng);
        let tm = pose.theta + w * dt / 2.0;
        let (st, ct) = tm.sin_cos();
        let mut next = Pose2 {
            x: pose.x + (s * u.v * ct - nu * st) * dt,
            y: pose.y + (s * u.v * st + nu * ct) * dt,
            theta: wrap_angle(pose.theta + w * dt),
        };
        if rng.random::<f64>() < m.p_event {
            let (ex, ey) = (m.sigma_event * n(rng), m.sigma_event * n(rng));
            let eth = m.sigma_event_yaw * n(rng);
            let (s1, c1) = next.theta.sin_cos();
            next = Pose2::new(
                next.x + c1 * ex - s1 * ey,
                next.y + s1 * ex + c1 * ey,
                next.theta + eth,
            );
        }
        next
    }
}
