//! `sphere`: a pendulum-driven sphere rolling on the floor of an oil-filled tank (docs/protocols.md
//! docs/models.md#sphere-in-oil, D6).
//!
//! **Physics truth.** The Rapier body is a disc of the sphere's diameter and mass `m`. Rolling
//! (inertia factor 7/5) and the oil's added mass (½ρV) make the sphere respond like a mass
//! `m_eff = 1.4 m + ½ ρ V`; the force law is written for `m_eff` and the force applied to the
//! Rapier body (mass `m`) is scaled by `m / m_eff`, so the body accelerates at `F / m_eff` while its
//! contacts with walls use the true mass. Each physics step:
//! - *drive*: the pendulum (free to tilt in any direction) pushes the sphere toward the set-point
//!   velocity `u_v·(cos θ, sin θ)` with lag τ_v: `F_d = m_eff (u_v ĥ − v) / τ_v`, clamped to
//!   `|F_d| ≤ max_drive_force`; the sideways part of the same loop keeps the motion along the heading;
//! - *oil drag*: quadratic, `F_q = −½ ρ C_d A (v − d)|v − d|` relative to the oil current `d`;
//! - *yaw*: the drive turns the sphere toward the yaw-rate set-point with lag τ_ω,
//!   `T = I (u_ω − ω) / τ_ω`;
//! - *oil current*: `d` is the 2-D Gauss–Markov drift of docs/models.md#sphere-in-oil (`τ_c`, `σ_c` of the world's oil),
//!   advanced every physics step. Because the current acts through the drag and the drive loop
//!   resists it, the sphere drifts much less than the full current (about `½ρC_dA|v| / (m_eff/τ_v)`
//!   of it at cruise, ≈ 15 % with the defaults).
//!
//! The time constants are floored at one physics step (a deadbeat loop at worst) so the explicit
//! update never overshoots. Buoyancy is not modelled: docs/models.md#sphere-in-oil takes the floor contact as given
//! (with its defaults the sphere is lighter than the oil it displaces, ρV ≈ 3.7 kg > 2 kg, so a real
//! one must be ballasted or held down), and the floor's friction limit `μ m g` lies above the
//! drive-force limit for any plausible μ, so `max_drive_force` is the only traction limit.
//!
//! **Steady speed.** Both forms settle where `m_eff (u_v − v)/τ_v = ½ρC_dA v²`: for the defaults
//! (D = 0.2 m, m = 2 kg, ρ = 880 kg/m³, C_d = 0.47, τ_v = 0.6 s) and `u_v = 0.2 m/s`, v ≈ 0.174 m/s,
//! docs/models.md#sphere-in-oil's "about 0.17 m/s, a 14 % loss".
//!
//! **Kinematic truth** is docs/models.md#sphere-in-oil verbatim at the control step. Without oil in the world
//! (`layout.oil = None`) the sphere rolls dry: no drag, no added mass, no current.
//!
//! **Odometry** reports the commanded set-points (Bailey's "controls, not odometry").

use super::ground::unit;
use super::rigid::RigidState;
use crate::config::SphereConfig;
use crate::convert::f32_of;
use crate::world::Oil;
use rand::Rng;
use rand_distr::StandardNormal;
use rapier2d::prelude::ColliderBuilder;
use swarmslam_core::{Control, MotionModel, Point2, Pose2, SimRng, wrap_angle};

/// Yaw-rate command limit, rad/s (above the D4 controller's default ω_max = 1 rad/s).
const MAX_YAW_RATE: f64 = 2.0;

/// Validated parameters and state of the oil-immersed sphere.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    /// Diameter D, metres.
    pub diameter: f64,
    /// Mass m, kg.
    pub mass: f64,
    /// Nominal (and largest) speed set-point, m/s.
    pub speed: f64,
    /// Speed-loop lag τ_v, seconds.
    pub tau_v: f64,
    /// Yaw-loop lag τ_ω, seconds.
    pub tau_w: f64,
    /// Drive-force limit, newtons.
    pub max_drive_force: f64,
    /// Effective mass `1.4 m + ½ρV`, kg.
    pub effective_mass: f64,
    /// Quadratic drag factor `½ ρ C_d A`, kg/m.
    pub drag: f64,
    /// Oil-current σ_c, m/s, and correlation time τ_c, s.
    current: (f64, f64),
    /// Oil-current drift velocity d, m/s.
    drift: Point2,
    /// Kinematic-truth speed v_k, m/s.
    v: f64,
    /// Kinematic-truth yaw rate ω_k, rad/s.
    w: f64,
}

impl Sphere {
    /// The sphere of a validated `robot` ([`SphereConfig::validate`]) in the world's oil (of a
    /// validated `world.oil`), if any.
    pub fn from_config(c: &SphereConfig, oil: Option<&Oil>) -> Self {
        debug_assert_eq!(c.validate("robot"), Ok(()), "unvalidated robot");
        let (density, cd, sigma_c, tau_c) = match oil {
            Some(o) => (
                o.density,
                o.drag_coefficient,
                o.current_sigma,
                o.current_tau,
            ),
            None => (0.0, 0.0, 0.0, 1.0),
        };
        let r = 0.5 * c.diameter;
        let volume = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
        let area = std::f64::consts::PI * r * r;
        Self {
            diameter: c.diameter,
            mass: c.mass,
            speed: c.speed,
            tau_v: c.tau_v,
            tau_w: c.tau_w,
            max_drive_force: c.max_drive_force,
            effective_mass: 1.4 * c.mass + 0.5 * density * volume,
            drag: 0.5 * density * cd * area,
            current: (sigma_c, tau_c),
            drift: Point2::zeros(),
            v: 0.0,
            w: 0.0,
        }
    }

    /// `(v_max, ω_max)` = `(nominal speed, 2 rad/s)`.
    pub fn command_limits(&self) -> (f64, f64) {
        (self.speed, MAX_YAW_RATE)
    }

    /// Clamps the set-points to the command limits.
    pub fn limit_command(&self, u: Control) -> Control {
        let (v, w) = self.command_limits();
        Control::new(u.v.clamp(-v, v), u.w.clamp(-w, w))
    }

    /// The filter form: the unicycle with the set-points as controls.
    pub fn motion_model(&self) -> MotionModel {
        MotionModel::Unicycle
    }

    /// docs/models.md#sphere-in-oil's `k_q = ½ρC_dA / m_eff`, 1/m.
    pub fn drag_per_mass(&self) -> f64 {
        self.drag / self.effective_mass
    }

    /// The oil-current drift velocity d, m/s.
    pub fn drift(&self) -> Point2 {
        self.drift
    }

    /// The body's collider, mass and yaw inertia (solid sphere, `2/5 m r²`).
    pub(crate) fn collider(&self) -> (ColliderBuilder, f64, f64) {
        let r = 0.5 * self.diameter;
        (
            ColliderBuilder::ball(f32_of(r)),
            self.mass,
            0.4 * self.mass * r * r,
        )
    }

    /// Advances the Gauss–Markov current by `dt`: `d ← (1 − dt/τ_c) d + N(0, σ_c² 2dt/τ_c)`.
    fn advance_current(&mut self, dt: f64, rng: &mut SimRng) {
        let (sigma, tau) = self.current;
        let s = sigma * (2.0 * dt / tau).sqrt();
        let nx: f64 = rng.sample(StandardNormal);
        let ny: f64 = rng.sample(StandardNormal);
        self.drift = self.drift * (1.0 - dt / tau) + Point2::new(nx, ny) * s;
    }

    /// Force (N, already scaled by `m / m_eff`) and torque (N·m) for one physics step of `dt`
    /// under set-points `u`, with inertia `inertia` (kg·m²); advances the oil current.
    pub(crate) fn forces(
        &mut self,
        s: &RigidState,
        u: Control,
        inertia: f64,
        dt: f64,
        rng: &mut SimRng,
    ) -> (Point2, f64) {
        let h = unit(s.theta);
        let drive_demand = (h * u.v - s.vel) * (self.effective_mass / self.tau_v.max(dt));
        let norm = drive_demand.norm();
        let drive = if norm > self.max_drive_force {
            drive_demand * (self.max_drive_force / norm)
        } else {
            drive_demand
        };
        let rel = s.vel - self.drift;
        let drag = rel * (-self.drag * rel.norm());
        let torque = inertia * (u.w - s.omega) / self.tau_w.max(dt);
        self.advance_current(dt, rng);
        ((drive + drag) * (self.mass / self.effective_mass), torque)
    }

    /// One control step of the kinematic truth, docs/models.md#sphere-in-oil verbatim (position from the old v, ω, d;
    /// the lags floored at one step as in the physics).
    pub(crate) fn kinematic_step(
        &mut self,
        pose: &Pose2,
        u: Control,
        dt: f64,
        rng: &mut SimRng,
    ) -> Pose2 {
        let tm = pose.theta + self.w * dt / 2.0;
        let (v, w, d) = (self.v, self.w, self.drift);
        let next = Pose2 {
            x: pose.x + (v * tm.cos() + d.x) * dt,
            y: pose.y + (v * tm.sin() + d.y) * dt,
            theta: wrap_angle(pose.theta + w * dt),
        };
        let kq = self.drag_per_mass();
        self.v = v + dt * ((u.v - v) / self.tau_v.max(dt) - kq * v * v.abs());
        self.w = w + dt * (u.w - w) / self.tau_w.max(dt);
        self.advance_current(dt, rng);
        next
    }

    /// Zeroes the kinematic-truth velocities (after a kidnap).
    pub(crate) fn stop(&mut self) {
        self.v = 0.0;
        self.w = 0.0;
    }
}
