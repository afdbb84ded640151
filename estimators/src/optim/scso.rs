//! Sand cat swarm optimisation (`scso`, docs/estimators.md#scso; Seyyedabbasi & Kiani 2022 and their
//! reference code).

use super::optimiser::UpdateRule;
use super::param_check::positive;
use super::population::buffer;
use super::{AgentFitness, Bounds, OptimError, Population};
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use swarmslam_core::SimRng;

/// Whose position the search (exploration) move uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SearchPartner {
    /// A random member `X_c`, `c = randint(n)` drawn per dimension (the reference code; default,
    /// D16).
    Random,
    /// The best-so-far `X_b` (the paper's equation).
    Best,
}

/// Parameters of [`Scso`] (and the SCSO part of [`crate::optim::Iscso`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ScsoConfig {
    /// Maximum sensitivity `S_M`; the general sensitivity falls as `r_G = S_M (1 − t/T)`.
    /// Default: 2.
    pub s_m: f64,
    /// Search partner. Default: random member (D16).
    pub search_partner: SearchPartner,
}

impl Default for ScsoConfig {
    fn default() -> Self {
        Self {
            s_m: 2.0,
            search_partner: SearchPartner::Random,
        }
    }
}

impl ScsoConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] (`scso.s_m`) unless `S_M` is finite and > 0.
    pub fn validate(&self) -> Result<(), OptimError> {
        positive("scso.s_m", self.s_m)
    }
}

/// Sand cat swarm optimisation, synchronous update (docs/estimators.md#scso, D16).
///
/// Iteration `t = 0..T−1` uses `r_G = S_M (1 − t/T)`. Each agent draws `r = r_G U` and
/// `R = 2 r_G U − r_G`; then for every dimension, with `θ ~ U(0, 2π)` (uniform angle, D16) and
/// fresh `U ~ U(0,1)`:
///
/// ```text
/// |R| ≤ 1:  X_id ← X_b,d − r |U X_b,d − X_id| cos θ     (attack)
/// |R| > 1:  X_id ← r (X_c,d − U X_id),  c = randint(n)   (search)
/// ```
///
/// then clamp, and evaluate all. `X_b` is the best so far; `X_c` is read from the population as
/// it was at the start of the iteration. Since `|R| ≤ r_G`, the second half of a run is pure
/// attack.
///
/// **Evaluations:** n at the start, n per iteration: `n (K + 1)`.
///
/// **Origin bias.** Both moves scale with the distance to the origin (docs/estimators.md#scso): on benchmarks with
/// the optimum at 0 convergence is extremely fast; compare on shifted functions as well.
#[derive(Clone, Debug)]
pub struct Scso {
    config: ScsoConfig,
    pop: Population,
    previous: Vec<f64>,
}

impl Scso {
    /// An SCSO of `population` sand cats in `bounds`. Allocates every buffer.
    ///
    /// # Errors
    /// [`ScsoConfig::validate`], and the population limits of [`Population`].
    pub fn new(config: ScsoConfig, population: usize, bounds: Bounds) -> Result<Self, OptimError> {
        config.validate()?;
        let pop = Population::new(population, bounds)?;
        Ok(Self {
            config,
            previous: buffer(pop.positions.len(), "previous positions")?,
            pop,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &ScsoConfig {
        &self.config
    }
}

impl UpdateRule for Scso {
    const NAME: &'static str = "scso";

    fn population_state(&self) -> &Population {
        &self.pop
    }

    fn population_state_mut(&mut self) -> &mut Population {
        &mut self.pop
    }

    fn generation<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng) {
        self.previous.copy_from_slice(&self.pop.positions);
        scso_move(&self.config, &mut self.pop, &self.previous, rng);
        self.pop.evaluate_all(fitness);
    }
}

/// The SCSO move of every agent for iteration `pop.iteration` (0-based), clamped, without
/// evaluation. `previous` holds the positions at the start of the iteration (search partners).
pub(super) fn scso_move(
    config: &ScsoConfig,
    pop: &mut Population,
    previous: &[f64],
    rng: &mut SimRng,
) {
    let r_g = config.s_m * (1.0 - pop.iteration as f64 / pop.horizon as f64);
    let (n, d) = (pop.size, pop.dim());
    for i in 0..n {
        let r = r_g * rng.random::<f64>();
        let big_r = 2.0 * r_g * rng.random::<f64>() - r_g;
        let attack = big_r.abs() <= 1.0;
        let x = &mut pop.positions[i * d..(i + 1) * d];
        for (dim, xd) in x.iter_mut().enumerate() {
            let theta = TAU * rng.random::<f64>();
            if attack {
                let b = pop.best[dim];
                let u: f64 = rng.random();
                *xd = b - r * (u * b - *xd).abs() * theta.cos();
            } else {
                let partner = match config.search_partner {
                    SearchPartner::Random => previous[rng.random_range(0..n) * d + dim],
                    SearchPartner::Best => pop.best[dim],
                };
                let u: f64 = rng.random();
                *xd = r * (partner - u * *xd);
            }
        }
        pop.bounds.clamp(x);
    }
}
