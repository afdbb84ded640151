//! Firefly algorithm (`fa`, docs/estimators.md#fa; Yang 2008/2009, parameters of P4).

use super::optimiser::UpdateRule;
use super::param_check::{non_negative, positive};
use super::population::buffer;
use super::{AgentFitness, Bounds, OptimError, Population};
use rand::Rng;
use serde::{Deserialize, Serialize};
use swarmslam_core::SimRng;

/// The randomisation parameter α of a move.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FaAlpha {
    /// `α ~ U(0,1)`, drawn fresh for every move (P4's "α = rand(0,1)"; default, D24). TOML:
    /// `alpha = "uniform"`.
    Uniform,
    /// A constant α (P4's sweep also tries 0.2). TOML: `alpha = { fixed = 0.2 }`.
    Fixed(f64),
}

/// When fireflies are evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FaEvalPolicy {
    /// Once per generation, after all moves (Yang's MATLAB demo; default, D24).
    PerGeneration,
    /// After every single move (Yang's 2008 pseudo-code).
    PerMove,
}

/// Parameters of [`Fa`]. Defaults are P4's (`β0 = 0.2`, `γ = 6.5`, `α = U(0,1)`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FaConfig {
    /// Attractiveness at distance 0, β0. Default: 0.2 (P4).
    pub beta0: f64,
    /// Light absorption coefficient γ (in 1/distance²; distances are Euclidean in raw
    /// coordinates). Default: 6.5 (P4).
    pub gamma: f64,
    /// Randomisation parameter α. Default: `U(0,1)` per move (P4; D24).
    pub alpha: FaAlpha,
    /// Optional decay `α_t = α θ^t` (t = 0-based iteration); 1 disables it, Yang 2010 uses 0.97.
    /// Default: 1.
    pub alpha_decay: f64,
    /// Random step scale as a fraction of the box width: `ε_d ~ U(−½, ½) · s_d`,
    /// `s_d = step_frac (ub_d − lb_d)`. Default: 0.1 (**Decision** D24; Yang advises 1/10–1/100
    /// of the domain).
    pub step_frac: f64,
    /// Evaluation policy. Default: per generation (D24).
    pub eval_policy: FaEvalPolicy,
    /// Whether a firefly with no brighter firefly random-walks, `x ← x + α ε`. Default: true.
    pub best_moves_randomly: bool,
}

impl Default for FaConfig {
    fn default() -> Self {
        Self {
            beta0: 0.2,
            gamma: 6.5,
            alpha: FaAlpha::Uniform,
            alpha_decay: 1.0,
            step_frac: 0.1,
            eval_policy: FaEvalPolicy::PerGeneration,
            best_moves_randomly: true,
        }
    }
}

impl FaConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] naming the key: negative or non-finite `beta0`, `gamma`,
    /// `step_frac` or fixed `alpha`; `alpha_decay` outside (0, 1].
    pub fn validate(&self) -> Result<(), OptimError> {
        non_negative("fa.beta0", self.beta0)?;
        non_negative("fa.gamma", self.gamma)?;
        non_negative("fa.step_frac", self.step_frac)?;
        if let FaAlpha::Fixed(a) = self.alpha {
            non_negative("fa.alpha.fixed", a)?;
        }
        positive("fa.alpha_decay", self.alpha_decay)?;
        if self.alpha_decay > 1.0 {
            return Err(OptimError::param(
                "fa.alpha_decay",
                format!("must be in (0, 1], got {}", self.alpha_decay),
            ));
        }
        Ok(())
    }
}

/// The firefly algorithm (docs/estimators.md#fa, D24). Per iteration:
///
/// ```text
/// x^old = x; c^old = costs                      (attractors are frozen for the generation)
/// for i = 0..n−1:
///    for j = 0..n−1, j ≠ i, with c^old_j < c_i:   (j brighter than i; I = −f)
///       r² = ‖x_i − x^old_j‖²
///       x_i ← x_i + β0 e^{−γ r²} (x^old_j − x_i) + α ε,   ε_d ~ U(−½,½) s_d;  clamp
///    if i never moved and best_moves_randomly: x_i ← clamp(x_i + α ε)
/// evaluate all (per_generation)
/// ```
///
/// `α` is drawn once per move (then `ε` per dimension), and multiplied by `alpha_decay^t`.
/// `c_i` is `c^old_i` under `per_generation`; under `per_move` it is updated by the evaluation
/// after each of `i`'s moves (so the set of brighter fireflies shrinks as `i` improves). The
/// skip of `j = i` only matters under `per_move`.
///
/// **Evaluations:** n at the start plus n per iteration (`n (K + 1)`) under `per_generation`;
/// under `per_move`, one per move (data dependent, at most n(n−1) per iteration).
///
/// **Cost:** O(n² d) per iteration; several times PSO's wall-clock time at n = 100 (P4 Table I).
#[derive(Clone, Debug)]
pub struct Fa {
    config: FaConfig,
    pop: Population,
    previous: Vec<f64>,
    previous_costs: Vec<f64>,
    steps: Vec<f64>,
}

impl Fa {
    /// An FA of `population` fireflies in `bounds`. Allocates every buffer.
    ///
    /// # Errors
    /// [`FaConfig::validate`], and the population limits of [`Population`].
    pub fn new(config: FaConfig, population: usize, bounds: Bounds) -> Result<Self, OptimError> {
        config.validate()?;
        let dim = bounds.dim();
        let pop = Population::new(population, bounds)?;
        Ok(Self {
            config,
            previous: buffer(pop.positions.len(), "previous positions")?,
            previous_costs: buffer(population, "previous costs")?,
            steps: buffer(dim, "step scales")?,
            pop,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &FaConfig {
        &self.config
    }

    /// The random step `α ε` added to `x` (one α, then ε per dimension), clamped.
    #[inline]
    fn random_step(
        alpha: FaAlpha,
        decay: f64,
        steps: &[f64],
        bounds: &Bounds,
        x: &mut [f64],
        rng: &mut SimRng,
    ) {
        let a = decay
            * match alpha {
                FaAlpha::Uniform => rng.random::<f64>(),
                FaAlpha::Fixed(a) => a,
            };
        for (dim, xd) in x.iter_mut().enumerate() {
            let eps = (rng.random::<f64>() - 0.5) * steps[dim];
            *xd = bounds.clamp_coord(dim, *xd + a * eps);
        }
    }
}

impl UpdateRule for Fa {
    const NAME: &'static str = "fa";

    fn population_state(&self) -> &Population {
        &self.pop
    }

    fn population_state_mut(&mut self) -> &mut Population {
        &mut self.pop
    }

    fn restart(&mut self) {
        for (d, s) in self.steps.iter_mut().enumerate() {
            *s = self.config.step_frac * self.pop.bounds.width(d);
        }
    }

    fn generation<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng) {
        let cfg = &self.config;
        let per_move = cfg.eval_policy == FaEvalPolicy::PerMove;
        let decay = cfg
            .alpha_decay
            .powi(self.pop.iteration.min(i32::MAX as usize) as i32);
        let (beta0, gamma) = (cfg.beta0, cfg.gamma);
        let pop = &mut self.pop;
        let (n, d) = (pop.size, pop.dim());
        self.previous.copy_from_slice(&pop.positions);
        self.previous_costs.copy_from_slice(&pop.costs);
        for i in 0..n {
            let mut ci = self.previous_costs[i];
            let mut moved = false;
            for j in 0..n {
                if j == i || self.previous_costs[j] >= ci {
                    continue;
                }
                let xj = &self.previous[j * d..(j + 1) * d];
                let x = &mut pop.positions[i * d..(i + 1) * d];
                let r2: f64 = x.iter().zip(xj).map(|(a, b)| (a - b) * (a - b)).sum();
                let beta = beta0 * (-gamma * r2).exp();
                for (xd, &xjd) in x.iter_mut().zip(xj) {
                    *xd += beta * (xjd - *xd);
                }
                Self::random_step(cfg.alpha, decay, &self.steps, &pop.bounds, x, rng);
                moved = true;
                if per_move {
                    ci = pop.evaluate(i, fitness);
                }
            }
            if !moved && cfg.best_moves_randomly {
                let x = &mut pop.positions[i * d..(i + 1) * d];
                Self::random_step(cfg.alpha, decay, &self.steps, &pop.bounds, x, rng);
                if per_move {
                    pop.evaluate(i, fitness);
                }
            }
        }
        if !per_move {
            pop.evaluate_all(fitness);
        }
    }
}
