//! `sphere`: a pendulum-driven sphere rolling on the floor of an oil-filled tank (docs/protocols.md
//! docs/models.md#sphere-in-oil, D6).
//!
//! **Physics truth.** The Rapier body is a disc of the sphere's diameter and mass `m`. Rolling
//! (inertia factor 7/5) and the oil's added mass (½ρV) make the sphere respond like a mass
//! `m_eff = 1.4 m + ½ ρ V`; the force law is written for `m_eff` and the force applied to the
//! Rapier body (mass `m`) is scaled by `m / m_eff`, so the body accelerates at `F / m_eff` while its
//! contacts with walls use the true mass. The sphere presses on the floor with its weight less its
//! buoyancy, `N = (m − ρV) g` (a sphere not heavier than the oil it displaces would float, and is
//! refused by validation). Each physics step:
//! - *drive*: the pendulum (free to tilt in any direction) pushes the sphere toward the set-point
//!   velocity `u_v·(cos θ, sin θ)` with lag τ_v: `F_d = m_eff (u_v ĥ − v) / τ_v`, clamped to
//!   `|F_d| ≤ min(max_drive_force, μ N)` (the shell's traction on the floor); the sideways part of
//!   the same loop keeps the motion along the heading;
//! - *oil drag*: `F_q = −½ ρ C_d(Re) A |v − d| (v − d)` relative to the oil current `d`, with
//!   `Re = ρ |v − d| D / μ` and [`drag_coefficient`] (Schiller–Naumann, floored at the configured
//!   `C_d`): Stokes' linear drag `3πμD(v − d)` in a very viscous oil, quadratic drag with the
//!   configured `C_d` in the default oil (Re ≈ 2 700 at cruise, where the floor applies);
//! - *rolling resistance*: `C_rr N` against the motion over the floor;
//! - *yaw*: the drive turns the sphere toward the yaw-rate set-point with lag τ_ω,
//!   `T = I (u_ω − ω) / τ_ω`;
//! - *oil current*: `d` is the 2-D Gauss–Markov drift of docs/models.md#sphere-in-oil (`τ_c`, `σ_c` of the world's oil),
//!   advanced every physics step. Because the current acts through the drag and the drive loop
//!   resists it, the sphere drifts much less than the full current: holding still in a steady
//!   current `d`, it settles where `m_eff v/τ_v + C_rr N = ½ρC_d A (|d| − v)²`.
//!
//! The time constants are floored at one physics step (a deadbeat loop at worst) so the explicit
//! update never overshoots, and the rolling resistance never exceeds what stops the sphere within
//! the step.
//!
//! **Steady speed.** The physics settles where `m_eff (u_v − v)/τ_v = ½ρC_d(Re)A v² + C_rr N`; the
//! kinematic form (docs/models.md#sphere-in-oil verbatim) where `m_eff (u_v − v)/τ_v = ½ρC_dA v²`.
//! For the defaults (D = 0.2 m, m = 5 kg, ρ = 880 kg/m³, μ = 0.012 Pa·s, C_d = 0.47, C_rr = 0.005,
//! τ_v = 0.6 s) and `u_v = 0.2 m/s`: v ≈ 0.181 m/s in the physics, ≈ 0.185 m/s in the kinematic form
//! (measured in `sim/tests/robots_sphere.rs`).
//!
//! **Kinematic truth** is docs/models.md#sphere-in-oil verbatim at the control step. Without oil in the world
//! (`layout.oil = None`) the sphere rolls dry: no drag, no added mass, no buoyancy, no current.
//!
//! **Odometry** (physics truth) reads the drive: the pendulum motor's encoder gives the shell's
//! rolling rate about the drive axis, i.e. the surface speed `s` of the shell along the heading,
//! and the drive's yaw gyro gives the yaw rate; both are averaged over the control step. While the
//! shell grips the floor, `s` is the body's velocity along its heading `v·ĥ` at the end of each
//! physics step: the sideways roll the oil current causes is invisible to it, and against a wall
//! it reads (nearly) zero. When the pendulum's force exceeds the floor's grip (`max_drive_force >
//! μ N` and a demand above `μ N`) the shell slips: the part of the motor's force the floor does not
//! pass spins the shell up, `0.4 m ṡ = (F_m − F_floor)·ĥ` (solid-sphere inertia), at most to the
//! set-point's surface speed (the drive's speed loop), and the encoder reads more than the sphere
//! moved. The shell grips again as soon as the demand fits the grip
//! (its spin-down, `0.4 m Δs / μN`, is neglected: computed, 0.1 s for a 5 kg sphere
//! spinning 0.2 m/s too fast on the default floor). With the defaults
//! (`max_drive_force` 2 N below `μ N` = 3.9 N) the default sphere never slips. Kinematic truth reports
//! the commanded set-points (Bailey's "controls, not odometry").

use super::ground::{GRAVITY, unit};
use super::rigid::RigidState;
use super::step_mean::StepMean;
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
    /// Quadratic drag factor `½ ρ C_d A`, kg/m, with the configured (high-Reynolds) `C_d`: the
    /// kinematic truth's drag law.
    pub drag: f64,
    /// The oil's density ρ (kg/m³) and dynamic viscosity μ (Pa·s); ρ = 0 without oil.
    oil: (f64, f64),
    /// The configured drag coefficient `C_d`, the Newton-regime value of [`drag_coefficient`].
    cd: f64,
    /// Normal load on the floor `N = (m − ρV) g`, newtons.
    pub normal_force: f64,
    /// Drive traction limit `min(max_drive_force, μ N)`, newtons.
    traction: f64,
    /// Rolling resistance `C_rr N`, newtons.
    rolling: f64,
    /// Oil-current σ_c, m/s, and correlation time τ_c, s.
    current: (f64, f64),
    /// Oil-current drift velocity d, m/s.
    drift: Point2,
    /// Floor grip `μ N`, newtons.
    floor_grip: f64,
    /// Shell surface speed along the heading (the drive encoder's reading), m/s (physics truth).
    shell: f64,
    /// Whether the shell slipped on the floor in the last physics step.
    slipping: bool,
    /// The shell speed and the yaw rate, their means over this control step (encoder and gyro).
    drive_mean: StepMean<2>,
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
        let (viscosity, r) = (oil.map_or(0.0, |o| o.viscosity), 0.5 * c.diameter);
        let volume = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
        let area = std::f64::consts::PI * r * r;
        let normal_force = (c.mass - density * volume).max(0.0) * GRAVITY;
        Self {
            diameter: c.diameter,
            mass: c.mass,
            speed: c.speed,
            tau_v: c.tau_v,
            tau_w: c.tau_w,
            max_drive_force: c.max_drive_force,
            effective_mass: 1.4 * c.mass + 0.5 * density * volume,
            drag: 0.5 * density * cd * area,
            oil: (density, viscosity),
            cd,
            normal_force,
            traction: c.max_drive_force.min(c.floor_friction * normal_force),
            rolling: c.rolling_resistance * normal_force,
            floor_grip: c.floor_friction * normal_force,
            shell: 0.0,
            slipping: false,
            drive_mean: StepMean::new(),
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

    /// The rolling resistance `C_rr N` while the sphere moves, newtons.
    pub fn rolling_force(&self) -> f64 {
        self.rolling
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

    /// The Reynolds number `Re = ρ |v| D / μ` of the sphere moving at `speed` (m/s) through the
    /// oil; infinite for an inviscid oil (μ = 0), zero without oil.
    pub fn reynolds(&self, speed: f64) -> f64 {
        let (rho, mu) = self.oil;
        if rho == 0.0 {
            0.0
        } else if mu == 0.0 {
            f64::INFINITY
        } else {
            rho * speed * self.diameter / mu
        }
    }

    /// The oil's drag force on the sphere moving at `rel` (m/s) relative to the oil, newtons:
    /// `−½ ρ C_d(Re) A |rel| rel` with [`drag_coefficient`] (Stokes' law `−3πμD·rel` at small Re).
    pub fn drag_force(&self, rel: Point2) -> Point2 {
        let speed = rel.norm();
        if self.drag == 0.0 || speed == 0.0 {
            return Point2::zeros();
        }
        let cd = drag_coefficient(self.reynolds(speed), self.cd);
        rel * (-self.drag * (cd / self.cd) * speed)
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
        let drive = if norm > self.traction {
            drive_demand * (self.traction / norm)
        } else {
            drive_demand
        };
        let drag = self.drag_force(s.vel - self.drift);
        // Against the motion over the floor; never more than stops the sphere within the step.
        let speed = s.vel.norm();
        let rolling = if speed > 0.0 {
            s.vel * (-self.rolling.min(self.effective_mass * speed / dt) / speed)
        } else {
            Point2::zeros()
        };
        self.slipping = norm > self.floor_grip && self.max_drive_force > self.floor_grip;
        if self.slipping {
            let motor = drive_demand * (self.max_drive_force.min(norm) / norm);
            let spun = self.shell + dt * (motor - drive).dot(&h) / (0.4 * self.mass);
            let cap = u.v.abs().max(s.vel.dot(&h).abs());
            self.shell = spun.clamp(-cap, cap);
        }
        let torque = inertia * (u.w - s.omega) / self.tau_w.max(dt);
        self.advance_current(dt, rng);
        (
            (drive + drag + rolling) * (self.mass / self.effective_mass),
            torque,
        )
    }

    /// Starts a control step: clears the odometry accumulators.
    pub(crate) fn begin_step(&mut self) {
        self.drive_mean.clear();
    }

    /// After a physics step that left the body in state `s`: a gripping shell rolls with the body;
    /// the encoder and the gyro are sampled.
    pub(crate) fn after_step(&mut self, s: &RigidState) {
        if !self.slipping {
            self.shell = s.vel.dot(&unit(s.theta));
        }
        self.drive_mean.add([self.shell, s.omega]);
    }

    /// The shell's surface speed along the heading, m/s (physics truth; the drive encoder's reading).
    pub fn shell_speed(&self) -> f64 {
        self.shell
    }

    /// What the drive encoder and the yaw gyro report for this control step (see the module doc);
    /// the set-points `commanded` when no physics step was taken (kinematic truth).
    pub(crate) fn odometry(&self, commanded: Control) -> Control {
        match self.drive_mean.mean() {
            Some([v, w]) => Control::new(v, w),
            None => commanded,
        }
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

    /// Zeroes the kinematic-truth velocities and the shell's spin (after a kidnap).
    pub(crate) fn stop(&mut self) {
        self.v = 0.0;
        self.w = 0.0;
        self.shell = 0.0;
    }
}

/// The drag coefficient of a sphere at Reynolds number `re`: Schiller and Naumann's correlation
/// `C_d = 24/Re · (1 + 0.15 Re^0.687)` (within about 5 % of the measured curve up to Re ≈ 800; it
/// is Stokes' `24/Re` as Re → 0), floored at the Newton-regime value `cd_newton` that it falls to
/// near Re ≈ 1 000 (0.44–0.47 for a smooth sphere). `re` = 0 (no fluid) gives `cd_newton`.
pub fn drag_coefficient(re: f64, cd_newton: f64) -> f64 {
    if re.is_nan() || re <= 0.0 || re.is_infinite() {
        return cd_newton;
    }
    (24.0 / re * (1.0 + 0.15 * re.powf(0.687))).max(cd_newton)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_drag_coefficient_is_stokes_at_low_reynolds_and_newton_at_high() {
        assert!((drag_coefficient(1e-4, 0.47) * 1e-4 / 24.0 - 1.0).abs() < 1e-3);
        assert_eq!(drag_coefficient(1e4, 0.47), 0.47);
        assert_eq!(drag_coefficient(0.0, 0.47), 0.47);
        assert_eq!(drag_coefficient(f64::INFINITY, 0.47), 0.47);
        let mut last = f64::INFINITY;
        for re in [0.1, 1.0, 10.0, 100.0, 500.0, 2000.0] {
            let cd = drag_coefficient(re, 0.47);
            assert!(cd <= last, "C_d must not grow with Re: {re} {cd}");
            last = cd;
        }
        // Schiller–Naumann at Re = 100: 0.24 · (1 + 0.15 · 100^0.687) ≈ 1.09.
        assert!((drag_coefficient(100.0, 0.47) - 1.0917).abs() < 1e-3);
    }
}
