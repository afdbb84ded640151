//! The physical quadruped's legs (docs/models.md#quadruped, D5 and D28): four feet tracked in the
//! world, a trot planner placing them, stance legs pushing the base through hip-to-foot
//! spring-dampers and inclined struts, friction-limited feet that are dragged when they slip, and
//! the leg-kinematics odometry the joint encoders give.
//!
//! Feet, in order: front-left, front-right, rear-left, rear-right; hip `i` sits at body-frame
//! `r_i = (±l/2, ±w/2)`. Pair A = {FL, RR} is in stance in even phases, pair B = {FR, RL} in odd
//! ones, each phase lasting `T_s = 1/(2 f_g)`.
//!
//! The parameters are tuned to the docs/models.md#quadruped slip-model bands (measured figures
//! there): a soft stance (ω_n = 7 rad/s, ζ = 0.4) whose lag behind the plan, restarted at each
//! touchdown, and the struts' braking and pushing give the 2 % under-travel and the heading lag in
//! turns; splayed footholds make the struts push sideways and turn the base, alternately for the
//! two pairs: the sideways push of a pair is `±N (d_rear − d_front)/z_h` (sway), its torque
//! `∓ l N (d_front + d_rear)/(2 z_h)` (wobble). The legs' net stiffness `K − N/z_h` =
//! `m (ω_n²/2 − g/(2 z_h))` stays positive for any mass.

use super::ground::{cross, perp, unit};
use super::rigid::RigidState;
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{Control, MotionModel, Point2, Pose2, SimRng};

/// Natural frequency ω_n of the base on its two stance legs, rad/s: per-leg stiffness
/// `K = m ω_n² / 2` (the pair gives `2K = m ω_n²`).
pub(crate) const STANCE_OMEGA: f64 = 7.0;
/// Damping ratio ζ of the stance legs: per-leg damping `D = ζ m ω_n`.
pub(crate) const DAMPING_RATIO: f64 = 0.4;
/// Hip height z_h, metres: a stance leg is a strut from the foot to the hip, so its share of the
/// weight `N` pushes the hip horizontally by `N (h − a)/z_h` (the inverted pendulum).
pub(crate) const HIP_HEIGHT: f64 = 0.3;
/// Outward lateral offset of the front feet's footholds from their hips, metres (negative:
/// inboard). With [`REAR_SPLAY`] it sets the struts' sideways push and torque (module doc).
pub(crate) const FRONT_SPLAY: f64 = -0.013;
/// Outward lateral offset of the rear feet's footholds from their hips, metres.
pub(crate) const REAR_SPLAY: f64 = 0.058;

/// Stance pairs: feet indices of pair A (even phases) and pair B (odd phases).
const PAIRS: [[usize; 2]; 2] = [[0, 3], [1, 2]];

/// The gait and feet of the physical quadruped.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Legs {
    /// World position of each foot: a stance foot's anchor; a swing foot stays where it lifted off.
    feet: [Point2; 4],
    /// The planner's spot for each foot at its last touchdown (`feet − spots` is the placement
    /// error plus the drag since).
    spots: [Point2; 4],
    /// The planned body pose of this stance, advanced with the command every physics step.
    plan: Pose2,
    /// Index of the current stance phase, once the first touchdown happened.
    phase: Option<u64>,
    /// Body-frame positions of the two stance feet at the start of the current physics step.
    encoders: [Point2; 2],
    /// Leg odometry accumulated this control step: displacement in the step's starting body frame
    /// and rotation.
    odometry: (Point2, f64),
    /// Physics steps accumulated into `odometry`.
    odometry_steps: u32,
}

/// The quadruped parameters the legs need.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Gait {
    /// Base mass, kg.
    pub mass: f64,
    /// Body length and width, metres.
    pub body: [f64; 2],
    /// Foot friction μ.
    pub friction: f64,
    /// Gait frequency, Hz.
    pub gait_hz: f64,
    /// Placement error σ as a fraction of the stride.
    pub stride_noise: f64,
    /// Standard gravity times the foot's share of the mass: the stance foot's load N, newtons.
    pub load: f64,
}

impl Gait {
    /// Per-leg stiffness K, N/m.
    fn stiffness(&self) -> f64 {
        0.5 * self.mass * STANCE_OMEGA * STANCE_OMEGA
    }

    /// Per-leg damping D, N·s/m.
    fn damping(&self) -> f64 {
        DAMPING_RATIO * self.mass * STANCE_OMEGA
    }

    /// Body-frame position of hip `i`.
    fn hip(&self, i: usize) -> Point2 {
        let [l, w] = self.body;
        let x = if i < 2 { 0.5 * l } else { -0.5 * l };
        let y = if i.is_multiple_of(2) {
            0.5 * w
        } else {
            -0.5 * w
        };
        Point2::new(x, y)
    }

    /// Body-frame neutral foothold of foot `i`: under its hip, splayed outward.
    fn foothold(&self, i: usize) -> Point2 {
        let splay = if i < 2 { FRONT_SPLAY } else { REAR_SPLAY };
        let h = self.hip(i);
        h + Point2::new(0.0, splay * h.y.signum())
    }

    /// Half the body diagonal ℓ, metres: the legs' horizontal reach.
    fn reach(&self) -> f64 {
        0.5 * self.body[0].hypot(self.body[1])
    }
}

/// A planar rotation by an angle, its sine and cosine computed once.
#[derive(Clone, Copy)]
struct Rot {
    /// Sine and cosine of the angle.
    sc: (f64, f64),
}

impl Rot {
    /// The rotation by `a` radians.
    fn new(a: f64) -> Self {
        Self { sc: a.sin_cos() }
    }

    /// `v` rotated.
    fn apply(self, v: Point2) -> Point2 {
        let (s, c) = self.sc;
        Point2::new(c * v.x - s * v.y, s * v.x + c * v.y)
    }

    /// `v` rotated back.
    fn invert(self, v: Point2) -> Point2 {
        let (s, c) = self.sc;
        Point2::new(c * v.x + s * v.y, -s * v.x + c * v.y)
    }
}

impl Legs {
    /// Legs before the first touchdown.
    pub fn new() -> Self {
        Self {
            feet: [Point2::zeros(); 4],
            spots: [Point2::zeros(); 4],
            plan: Pose2::new(0.0, 0.0, 0.0),
            phase: None,
            encoders: [Point2::zeros(); 2],
            odometry: (Point2::zeros(), 0.0),
            odometry_steps: 0,
        }
    }

    /// The stance feet of the current phase.
    fn stance(&self) -> [usize; 2] {
        PAIRS[(self.phase.unwrap_or(0) % 2) as usize]
    }

    /// World positions of the four feet (stance anchors and lifted swing feet).
    pub fn feet(&self) -> &[Point2; 4] {
        &self.feet
    }

    /// Touchdown of the stance pair of the current phase: the plan restarts from the body's pose,
    /// and each foot lands at its Raibert spot (the neutral foothold of the body's planned pose at
    /// mid-stance, i.e. half the commanded stride ahead) off by `N(0, σ_f²)` per axis,
    /// `σ_f = stride_noise × (|v_c| + ℓ|ω_c|) T_s` (two draws per foot).
    fn touchdown(&mut self, g: &Gait, s: &RigidState, u: Control, rng: &mut SimRng) {
        let stance = 0.5 / g.gait_hz;
        self.plan = Pose2::new(s.pos.x, s.pos.y, s.theta);
        let mid = MotionModel::Unicycle.predict(&self.plan, &u, 0.5 * stance);
        let sigma = g.stride_noise * (u.v.abs() + g.reach() * u.w.abs()) * stance;
        for i in self.stance() {
            let spot = mid.position() + Rot::new(mid.theta).apply(g.foothold(i));
            let (nx, ny): (f64, f64) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
            self.spots[i] = spot;
            self.feet[i] = spot + Point2::new(nx, ny) * sigma;
        }
    }

    /// The stance legs' force (N) and torque (N·m) on the base for physics step `k` (from the
    /// start) of length `dt` under command `u`; also reads the encoders at the step's start.
    /// Returns whether a stance foot slipped.
    pub fn forces(
        &mut self,
        g: &Gait,
        s: &RigidState,
        u: Control,
        k: u64,
        dt: f64,
        rng: &mut SimRng,
    ) -> (Point2, f64, bool) {
        // The 1e-9 keeps phase boundaries that fall on a physics step (25 steps of 0.01 s at 2 Hz)
        // from flickering with rounding.
        let phase = (k as f64 * dt * 2.0 * g.gait_hz + 1e-9).floor() as u64;
        let reach = g.reach();
        let body = Rot::new(s.theta);
        let out_of_reach = self
            .stance()
            .iter()
            .any(|&i| (s.pos + body.apply(g.hip(i)) - self.feet[i]).norm() > reach);
        if self.phase != Some(phase) || out_of_reach {
            self.phase = Some(phase);
            self.touchdown(g, s, u, rng);
        }
        let plan = Rot::new(self.plan.theta);
        let heading = plan.apply(Point2::new(1.0, 0.0));
        let (stiff, damp) = (g.stiffness(), g.damping());
        let strut = g.load / HIP_HEIGHT;
        let grip = g.friction * g.load;
        let (mut force, mut torque, mut slipped) = (Point2::zeros(), 0.0, false);
        for (j, i) in self.stance().into_iter().enumerate() {
            self.encoders[j] = body.invert(self.feet[i] - s.pos);
            let r = body.apply(g.hip(i));
            let hip = s.pos + r;
            let r_plan = plan.apply(g.hip(i));
            let target = self.plan.position() + r_plan + (self.feet[i] - self.spots[i]);
            let target_vel = heading * u.v + perp(r_plan) * u.w;
            let mut f = (target - hip) * stiff
                + (target_vel - s.velocity_at(r)) * damp
                + (hip - self.feet[i]) * strut;
            let norm = f.norm();
            if norm > grip {
                // The foot slides along the leg's pull until its force is back on the friction
                // circle: the anchor moves by the excess over the leg's net stiffness K − N/z_h.
                let dir = f / norm;
                self.feet[i] -= dir * ((norm - grip) / (stiff - strut));
                f = dir * grip;
                slipped = true;
            }
            force += f;
            torque += cross(r, f);
        }
        self.plan = MotionModel::Unicycle.predict(&self.plan, &u, dt);
        (force, torque, slipped)
    }

    /// Reads the encoders after a physics step (`s` is the body's new state) and adds the body's
    /// motion relative to the two stance feet, as the rigid fit of their body-frame positions
    /// before and after (feet assumed fixed: a planted foot's slip is invisible), to this control
    /// step's leg odometry.
    pub fn read_encoders(&mut self, s: &RigidState) {
        if self.phase.is_none() {
            return;
        }
        let [i, j] = self.stance();
        let (b1, b2) = (self.encoders[0], self.encoders[1]);
        let body = Rot::new(s.theta);
        let a1 = body.invert(self.feet[i] - s.pos);
        let a2 = body.invert(self.feet[j] - s.pos);
        // The rotation from the feet's vector after to the one before: angle(db) − angle(da).
        let (db, da) = (b2 - b1, a2 - a1);
        let (sin, cos) = (cross(da, db), da.dot(&db));
        let dth = sin.atan2(cos);
        let norm = (sin * sin + cos * cos).sqrt();
        let turn = if norm > 0.0 {
            Rot {
                sc: (sin / norm, cos / norm),
            }
        } else {
            Rot::new(0.0)
        };
        let t = (b1 + b2) * 0.5 - turn.apply((a1 + a2) * 0.5);
        let (d, th) = self.odometry;
        self.odometry = (d + Rot::new(th).apply(t), th + dth);
        self.odometry_steps += 1;
    }

    /// The leg odometry of the control step of length `dt` just ended, as the unicycle command
    /// `(v, ω)` that reproduces its rotation and its displacement along the midpoint heading, and
    /// restarts the accumulation; `None` if no physics step was read.
    pub fn take_odometry(&mut self, dt: f64) -> Option<Control> {
        if self.odometry_steps == 0 {
            return None;
        }
        let (d, th) = self.odometry;
        self.odometry = (Point2::zeros(), 0.0);
        self.odometry_steps = 0;
        Some(Control::new(d.dot(&unit(0.5 * th)) / dt, th / dt))
    }
}
