//! Whale optimisation algorithm (`woa`, docs/estimators.md#woa; Mirjalili & Lewis 2016 and their
//! reference code).

use super::optimiser::UpdateRule;
use super::param_check::finite;
use super::population::buffer;
use super::{AgentFitness, Bounds, OptimError, Population};
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use swarmslam_core::SimRng;

/// How the spiral parameter `l` is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpiralSchedule {
    /// `l ~ U(−1, 1)` (the paper; default, D15).
    Uniform,
    /// The reference code's `l = (a2 − 1)·U + 1` with `a2 = −1 − t/T`, i.e. `l ~ U(a2, 1)`.
    ReferenceCode,
}

/// Parameters of [`Woa`]. Defaults are Mirjalili & Lewis's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WoaConfig {
    /// Spiral shape constant b. Default: 1.0.
    pub b: f64,
    /// How `l` is drawn. Default: uniform on (−1, 1) (D15).
    pub l_schedule: SpiralSchedule,
}

impl Default for WoaConfig {
    fn default() -> Self {
        Self {
            b: 1.0,
            l_schedule: SpiralSchedule::Uniform,
        }
    }
}

impl WoaConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] (`woa.b`) if `b` is not finite.
    pub fn validate(&self) -> Result<(), OptimError> {
        finite("woa.b", self.b)
    }
}

/// The whale optimisation algorithm, synchronous update (docs/estimators.md#woa, D15).
///
/// Iteration `t = 0..T−1` uses `a = 2 − 2t/T`. For each agent `i`, with `r1, r2, p ~ U(0,1)` and
/// `l` (drawn in that order), `A = 2 a r1 − a` and `C = 2 r2` (scalars per agent, as in the
/// reference code), and for every dimension:
///
/// ```text
/// p < 0.5, |A| < 1:  X_i ← X* − A |C X* − X_i|                 (encircling)
/// p < 0.5, |A| ≥ 1:  X_i ← X_r − A |C X_r − X_i|, r = randint(n) (random search, one r per agent)
/// p ≥ 0.5:           X_i ← |X* − X_i| e^{b l} cos(2π l) + X*     (bubble-net spiral)
/// ```
///
/// then clamp, and evaluate all. `X*` is the best so far ([`Population::best_position`]); `X_r`
/// is read from the population as it was at the start of the iteration.
///
/// **Evaluations:** n at the start, n per iteration: `n (K + 1)`.
///
/// **Origin bias.** `C X*` and `C X_r` depend on where the origin is (docs/estimators.md#woa, docs/estimators.md#scso): benchmark on
/// shifted functions too, and run it in an offset frame inside filters (docs/estimators.md#swarm-refined-fastslam).
#[derive(Clone, Debug)]
pub struct Woa {
    config: WoaConfig,
    pop: Population,
    previous: Vec<f64>,
}

impl Woa {
    /// A WOA of `population` agents in `bounds`. Allocates every buffer.
    ///
    /// # Errors
    /// [`WoaConfig::validate`], and the population limits of [`Population`].
    pub fn new(config: WoaConfig, population: usize, bounds: Bounds) -> Result<Self, OptimError> {
        config.validate()?;
        let pop = Population::new(population, bounds)?;
        Ok(Self {
            config,
            previous: buffer(pop.positions.len(), "previous positions")?,
            pop,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &WoaConfig {
        &self.config
    }
}

impl UpdateRule for Woa {
    const NAME: &'static str = "woa";

    fn population_state(&self) -> &Population {
        &self.pop
    }

    fn population_state_mut(&mut self) -> &mut Population {
        &mut self.pop
    }

    fn generation<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng) {
        let pop = &mut self.pop;
        let frac = pop.iteration as f64 / pop.horizon as f64;
        let a = 2.0 - 2.0 * frac;
        let a2 = -1.0 - frac;
        let b = self.config.b;
        let (n, d) = (pop.size, pop.dim());
        self.previous.copy_from_slice(&pop.positions);
        for i in 0..n {
            let (r1, r2, p): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
            let u: f64 = rng.random();
            let l = match self.config.l_schedule {
                SpiralSchedule::Uniform => 2.0 * u - 1.0,
                SpiralSchedule::ReferenceCode => (a2 - 1.0) * u + 1.0,
            };
            let big_a = 2.0 * a * r1 - a;
            let c = 2.0 * r2;
            let x = &mut pop.positions[i * d..(i + 1) * d];
            if p < 0.5 {
                let leader: &[f64] = if big_a.abs() < 1.0 {
                    &pop.best
                } else {
                    let r = rng.random_range(0..n);
                    &self.previous[r * d..(r + 1) * d]
                };
                for (xd, &ld) in x.iter_mut().zip(leader) {
                    *xd = ld - big_a * (c * ld - *xd).abs();
                }
            } else {
                let spiral = (b * l).exp() * (TAU * l).cos();
                for (xd, &bd) in x.iter_mut().zip(&pop.best) {
                    *xd = (bd - *xd).abs() * spiral + bd;
                }
            }
            pop.bounds.clamp(x);
        }
        pop.evaluate_all(fitness);
    }
}
