//! `quadruped`: a trotting base driven through its feet (docs/models.md#quadruped, D5).
//!
//! **Physics truth.** The base is a box `body[0] × body[1]` of mass `m`; the four feet sit under
//! its corners. The trot alternates the diagonal pairs {front-left, rear-right} and {front-right,
//! rear-left}, each in stance for half a gait period `T_s = 1 / (2 f_g)`; swing feet apply nothing.
//! Each physics step of `Δt` the two stance feet push the base with the force and torque needed to
//! reach the target body velocity and yaw rate within that step, `F = m (v* − v)/Δt`,
//! `T = I (ω* − ω)/Δt`, shared between the two feet as the minimum-norm pair (`f_{1,2} = F/2 ± g`,
//! `g ⟂ r` with `2 r × g = T`, `±r` the feet's arms). Each foot carries `N = m g / 2` and transmits
//! at most `μ N` (friction circle): when the demand is larger the foot slips and its force
//! saturates, so the base under-travels (hard accelerations, pushing against an obstacle).
//!
//! *Foot placement error.* At each touchdown the two new stance feet land off their planned spots
//! by independent `N(0, σ_f²)` per axis, `σ_f = stride_noise × stride` with the stride
//! `(|v_c| + ℓ|ω_c|)·T_s` (ℓ: half the body diagonal). The body's displacement over that stance is
//! the rigid fit of the two feet: translation `N(0, σ_f²/2)` per body axis and rotation
//! `N(0, σ_f²/(2ℓ²))`, spread over the stance as a constant velocity and yaw-rate error of the
//! target `v*, ω*`. Draws come from the world RNG, three per stride.
//!
//! *Gait oscillation.* The rigid base does not sway; as in docs/models.md#quadruped the gait's lateral sway
//! `e_y = A_y sin φ_g` and yaw wobble `e_ψ = A_ψ sin(φ_g + π/2)`, `φ_g = 2π f_g t`, are added to the
//! body pose to give the sensor pose, which is the ground truth (D5).
//!
//! **Kinematic truth** is the full docs/models.md#quadruped slip model with its table defaults ([`TrotSlip`]), per
//! control step, plus the same sway and wobble.
//!
//! **Odometry** reports the commanded strides, i.e. the commanded `(v_c, ω_c)`.
//!
//! **`enabled = false`** reduces the model to the docs/models.md#unicycle-and-differential-drive unicycle (as docs/models.md#quadruped says): the
//! kinematic truth is the noiseless midpoint unicycle, and the physical base is pushed to the
//! commanded `(v_c, ω_c)` with no foot-placement error; neither form sways or wobbles, and no
//! random draws are made. The physical feet keep their friction limit `μN`, because that is the
//! contact law that keeps the base from pushing through obstacles; on free ground it only shapes
//! the first steps of an acceleration (≤ `μ g` = 4.9 m/s² with the defaults).

use super::ground::{GRAVITY, cross, friction_circle, perp, unit};
use super::rigid::RigidState;
use crate::config::QuadrupedConfig;
use crate::convert::f32_of;
use rand::Rng;
use rand_distr::StandardNormal;
use rapier2d::prelude::ColliderBuilder;
use std::f64::consts::{FRAC_1_SQRT_2, PI};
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
    /// Index of the current stance phase (physics truth).
    phase: Option<u64>,
    /// This stride's target error: body-frame velocity (m/s) and yaw rate (rad/s).
    stride_error: (Point2, f64),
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
            phase: None,
            stride_error: (Point2::zeros(), 0.0),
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

    /// The sensor (ground-truth) pose of a base at `body` at time `t`: body pose plus gait sway
    /// and yaw wobble (docs/models.md#quadruped); with the gait effects off, the body pose.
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

    /// Draws the target error of a new stride under command `u` (see the module doc).
    fn draw_stride_error(&mut self, u: Control, rng: &mut SimRng) {
        let stance = 0.5 / self.gait_hz;
        let ell = self.half_diagonal();
        let sigma_f = self.stride_noise * (u.v.abs() + ell * u.w.abs()) * stance;
        let (nx, ny, nz): (f64, f64, f64) = (
            rng.sample(StandardNormal),
            rng.sample(StandardNormal),
            rng.sample(StandardNormal),
        );
        let s = sigma_f * FRAC_1_SQRT_2 / stance;
        self.stride_error = (Point2::new(nx * s, ny * s), nz * s / ell);
    }

    /// Stance-feet force (N) and torque (N·m) for the physics step number `k` (from the start) of
    /// length `dt` under command `u`, given the base's state and inertia (kg·m²).
    pub(crate) fn forces(
        &mut self,
        s: &RigidState,
        u: Control,
        inertia: f64,
        k: u64,
        dt: f64,
        rng: &mut SimRng,
    ) -> (Point2, f64) {
        // The 1e-9 keeps phase boundaries that fall on a physics step (25 steps of 0.01 s at 2 Hz)
        // from flickering with rounding.
        let phase = (k as f64 * dt * 2.0 * self.gait_hz + 1e-9).floor() as u64;
        if self.phase != Some(phase) {
            self.phase = Some(phase);
            if self.enabled {
                self.draw_stride_error(u, rng);
            }
        }
        let [l, w] = self.body;
        // Pair A = {front-left, rear-right}, pair B = {front-right, rear-left}: arm of the front foot.
        let side = if phase.is_multiple_of(2) {
            0.5 * w
        } else {
            -0.5 * w
        };
        let h = unit(s.theta);
        let r = h * (0.5 * l) + perp(h) * side;

        let (dv, dw) = self.stride_error;
        let v_target = h * (u.v + dv.x) + perp(h) * dv.y;
        let demand_f = (v_target - s.vel) * (self.mass / dt);
        let demand_t = inertia * (u.w + dw - s.omega) / dt;
        let g = perp(r) * (demand_t / (2.0 * r.norm_squared()));
        let grip = self.friction * 0.5 * self.mass * GRAVITY;
        let (f1, slip1) = friction_circle(demand_f * 0.5 + g, grip);
        let (f2, slip2) = friction_circle(demand_f * 0.5 - g, grip);
        if slip1 || slip2 {
            self.slip_steps += 1;
        }
        (f1 + f2, cross(r, f1 - f2))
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
