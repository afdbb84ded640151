//! Particle swarm optimisation (`pso`, docs/estimators.md#pso; Kennedy & Eberhart 1995, inertia
//! weight of Shi & Eberhart 1998, defaults of P4 / Eberhart & Shi 2000).

use super::optimiser::UpdateRule;
use super::param_check::{finite, non_negative, positive};
use super::population::buffer;
use super::{AgentFitness, Bounds, OptimError, Population};
use rand::Rng;
use serde::{Deserialize, Serialize};
use swarmslam_core::SimRng;

/// How the inertia weight evolves over the run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum InertiaSchedule {
    /// `w` stays at [`PsoConfig::w`] (default; P4).
    Constant,
    /// Linear from `start` to `end` (Shi & Eberhart 1999 use 0.9 → 0.4): iteration `t`
    /// (0-based) uses `w = start + (end − start)·t/(T − 1)`, so the first iteration uses `start`
    /// and the last `end` (`T = 1` uses `start`). [`PsoConfig::w`] is then ignored.
    Linear {
        /// Inertia weight of the first iteration.
        start: f64,
        /// Inertia weight of the last iteration.
        end: f64,
    },
}

/// What happens to a particle that leaves the box.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PsoBoundary {
    /// Clamp the coordinate to the box and set that velocity component to 0 (default; D14).
    ClampZeroVelocity,
    /// Clamp the coordinate and keep the velocity (ablation).
    Clamp,
}

/// Parameters of [`Pso`] (TOML keys as the field names). Defaults are P4's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PsoConfig {
    /// Inertia weight w. Default: 0.729 (P4; Eberhart & Shi 2000).
    pub w: f64,
    /// Cognitive coefficient c1 (towards the personal best). Default: 1.4955 (P4; the literature
    /// value is 1.49445, which makes no practical difference).
    pub c1: f64,
    /// Social coefficient c2 (towards the global best). Default: 1.4955 (P4).
    pub c2: f64,
    /// Velocity clamp as a fraction of the box width: `v_max,d = v_max_frac·(ub_d − lb_d)`.
    /// Default: 0.2 (**Decision** D14). PSO-FastSLAM (docs/estimators.md#pso_fastslam) clamps at the box half-width, i.e.
    /// `v_max_frac = 0.5` on its symmetric box.
    pub v_max_frac: f64,
    /// Inertia schedule. Default: constant.
    pub w_schedule: InertiaSchedule,
    /// Boundary rule. Default: clamp and zero the velocity component (D14).
    pub boundary: PsoBoundary,
    /// Stop as soon as `f(g) ≤ f_target` (checked after the start and after every iteration).
    /// Default: none.
    pub f_target: Option<f64>,
}

impl Default for PsoConfig {
    fn default() -> Self {
        Self {
            w: 0.729,
            c1: 1.4955,
            c2: 1.4955,
            v_max_frac: 0.2,
            w_schedule: InertiaSchedule::Constant,
            boundary: PsoBoundary::ClampZeroVelocity,
            f_target: None,
        }
    }
}

impl PsoConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] naming the key (`pso.w`, …): non-finite values, negative
    /// `c1`/`c2`, `v_max_frac ≤ 0`, a NaN `f_target`.
    pub fn validate(&self) -> Result<(), OptimError> {
        finite("pso.w", self.w)?;
        non_negative("pso.c1", self.c1)?;
        non_negative("pso.c2", self.c2)?;
        positive("pso.v_max_frac", self.v_max_frac)?;
        if let InertiaSchedule::Linear { start, end } = self.w_schedule {
            finite("pso.w_schedule.linear.start", start)?;
            finite("pso.w_schedule.linear.end", end)?;
        }
        if let Some(t) = self.f_target
            && t.is_nan()
        {
            return Err(OptimError::param("pso.f_target", "must not be NaN"));
        }
        Ok(())
    }
}

/// Global-best PSO with inertia weight, synchronous update (docs/estimators.md#pso).
///
/// Per iteration, for each particle `i` and dimension `d` with fresh `r1, r2 ~ U(0,1)`
/// (drawn in that order, particle-major):
///
/// ```text
/// v_id ← w v_id + c1 r1 (p_id − x_id) + c2 r2 (g_d − x_id),  clamped to ±v_max,d
/// x_id ← x_id + v_id,  then the boundary rule
/// ```
///
/// then all particles are evaluated and `p_i`, `g` updated. `g` is fixed during the move step.
/// Velocities start at 0 (D14). The personal best `p_i` and `g` are
/// [`Population::personal_best`] and [`Population::best_position`].
///
/// **Evaluations:** n at the start, n per iteration, so `n (K + 1)` for K iterations (fewer if
/// `f_target` stops the run early).
///
/// **Angles.** docs/estimators.md#pso wraps the differences `p − x` and `g − x` of an angle dimension. This
/// implementation does not wrap: in swarm-FastSLAM the heading offset lives in a box of at most
/// ±0.35 rad (docs/estimators.md#swarm-refined-fastslam), so every difference is far below π and wrapping would be the identity.
#[derive(Clone, Debug)]
pub struct Pso {
    config: PsoConfig,
    pop: Population,
    velocities: Vec<f64>,
    v_max: Vec<f64>,
}

impl Pso {
    /// A PSO of `population` particles in `bounds`. Allocates every buffer.
    ///
    /// # Errors
    /// [`PsoConfig::validate`], and the population limits of [`Population`].
    pub fn new(config: PsoConfig, population: usize, bounds: Bounds) -> Result<Self, OptimError> {
        config.validate()?;
        let dim = bounds.dim();
        let pop = Population::new(population, bounds)?;
        Ok(Self {
            config,
            velocities: buffer(pop.positions.len(), "velocities")?,
            v_max: buffer(dim, "velocity clamp")?,
            pop,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &PsoConfig {
        &self.config
    }

    /// Velocities, row-major `n × d` (for display).
    pub fn velocities(&self) -> &[f64] {
        &self.velocities
    }

    /// The inertia weight iteration `t` (0-based) uses.
    fn inertia(&self, t: usize) -> f64 {
        match self.config.w_schedule {
            InertiaSchedule::Constant => self.config.w,
            InertiaSchedule::Linear { start, end } => {
                let span = self.pop.horizon.saturating_sub(1).max(1);
                start + (end - start) * (t.min(span) as f64 / span as f64)
            }
        }
    }

    fn target_met(&self) -> bool {
        self.config
            .f_target
            .is_some_and(|t| self.pop.started && self.pop.best_cost <= t)
    }
}

impl UpdateRule for Pso {
    const NAME: &'static str = "pso";

    fn population_state(&self) -> &Population {
        &self.pop
    }

    fn population_state_mut(&mut self) -> &mut Population {
        &mut self.pop
    }

    fn restart(&mut self) {
        self.velocities.fill(0.0);
        for (d, v) in self.v_max.iter_mut().enumerate() {
            *v = self.config.v_max_frac * self.pop.bounds.width(d);
        }
    }

    fn stopped_early(&self) -> bool {
        self.target_met()
    }

    fn generation<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng) {
        let w = self.inertia(self.pop.iteration);
        let (c1, c2) = (self.config.c1, self.config.c2);
        let zero_velocity = self.config.boundary == PsoBoundary::ClampZeroVelocity;
        let d = self.pop.dim();
        let pop = &mut self.pop;
        for (k, (x, v)) in pop
            .positions
            .iter_mut()
            .zip(self.velocities.iter_mut())
            .enumerate()
        {
            let dim = k % d;
            let (r1, r2): (f64, f64) = (rng.random(), rng.random());
            let vm = self.v_max[dim];
            let vel = w * *v + c1 * r1 * (pop.pbest[k] - *x) + c2 * r2 * (pop.best[dim] - *x);
            // NaN is only possible through overflow on enormous boxes: stop the particle.
            *v = if vel.is_nan() {
                0.0
            } else {
                vel.clamp(-vm, vm)
            };
            let moved = *x + *v;
            let clamped = pop.bounds.clamp_coord(dim, moved);
            if clamped != moved && zero_velocity {
                *v = 0.0;
            }
            *x = clamped;
        }
        pop.evaluate_all(fitness);
    }
}
