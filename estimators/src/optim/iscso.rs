//! Improved sand cat swarm optimisation (`iscso`, docs/estimators.md#iscso; P1): SCSO plus a Cauchy
//! mutation of the best and an adaptive elitism parameter `S_t`.
//!
//! P1's third addition, low-weight particle optimisation, acts on the particle filter and lives
//! with ISCSO-FastSLAM (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam), not here.

use super::optimiser::UpdateRule;
use super::param_check::non_negative;
use super::population::buffer;
use super::scso::scso_move;
use super::{AgentFitness, Bounds, OptimError, Population, ScsoConfig, SearchPartner};
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use swarmslam_core::SimRng;

/// When a previous-generation elite replaces one of the worst new individuals.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ElitismReplace {
    /// Always (P1; default).
    Unconditional,
    /// Only if the elite's cost is lower than the replaced individual's (ablation).
    IfBetter,
}

/// Parameters of [`Iscso`]: the SCSO parameters plus P1's additions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IscsoConfig {
    /// Maximum sensitivity `S_M` of the SCSO move. Default: 2.
    pub s_m: f64,
    /// Search partner of the SCSO move. Default: random member (D16).
    pub search_partner: SearchPartner,
    /// Scale of the Cauchy mutation, `X_new = X_b (1 + scale · Cauchy(0,1))`. Default: 1 (P1).
    pub cauchy_scale: f64,
    /// Elitism rule. Default: unconditional (P1).
    pub elitism_replace: ElitismReplace,
}

impl Default for IscsoConfig {
    fn default() -> Self {
        let scso = ScsoConfig::default();
        Self {
            s_m: scso.s_m,
            search_partner: scso.search_partner,
            cauchy_scale: 1.0,
            elitism_replace: ElitismReplace::Unconditional,
        }
    }
}

impl IscsoConfig {
    /// The SCSO part.
    pub fn scso(&self) -> ScsoConfig {
        ScsoConfig {
            s_m: self.s_m,
            search_partner: self.search_partner,
        }
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] (`iscso.s_m`, `iscso.cauchy_scale`).
    pub fn validate(&self) -> Result<(), OptimError> {
        self.scso().validate().map_err(|e| match e {
            OptimError::InvalidParameter { message, .. } => OptimError::param("iscso.s_m", message),
            other => other,
        })?;
        non_negative("iscso.cauchy_scale", self.cauchy_scale)
    }
}

/// ISCSO (docs/estimators.md#iscso, D17). Iteration `t = 1..T` (1-based here; the SCSO move uses
/// `r_G = S_M (1 − (t−1)/T)`):
///
/// 1. `prev` ← the population and its costs, sorted by cost (ties by index).
/// 2. SCSO move of every agent (docs/estimators.md#scso), clamp, evaluate all (agent 0 first).
/// 3. Cauchy mutation of the best: `X_new,d = X_b,d (1 + scale · tan(π(U_d − ½)))`, clamp,
///    evaluated for the carrier `i_b` ([`Population::best_agent`]). If it beats `f(X_b)`, the
///    carrier takes `X_new` as its position (D17), so that swarm-FastSLAM can write it back.
/// 4. Adaptive elitism with `S_t = ceil((N − 1) sin(t π / (2T)))`: the k-th worst individual of the
///    new population (k = 0..S_t−1, ties by index) takes the position of the k-th best entry of
///    `prev`.
///
/// **Costs of copied positions** (docs/estimators.md#swarm-refined-fastslam decision 9). For a shared objective
/// ([`AgentFitness::is_per_agent`] false) the elite's cost is copied with its position. For a
/// per-individual objective the position is re-evaluated for the receiver.
///
/// **Evaluations per iteration:** `n + 1` for a shared objective, so `n (K + 1) + K` in total;
/// `n + 1 + S_t` for a per-individual objective.
///
/// The sorts use preallocated index buffers and `sort_unstable_by` (in place), so an iteration
/// allocates nothing; they cost O(n log n).
#[derive(Clone, Debug)]
pub struct Iscso {
    config: IscsoConfig,
    scso: ScsoConfig,
    pop: Population,
    previous: Vec<f64>,
    previous_costs: Vec<f64>,
    previous_order: Vec<usize>,
    worst_order: Vec<usize>,
    mutant: Vec<f64>,
}

impl Iscso {
    /// An ISCSO of `population` sand cats in `bounds`. Allocates every buffer.
    ///
    /// # Errors
    /// [`IscsoConfig::validate`], and the population limits of [`Population`].
    pub fn new(config: IscsoConfig, population: usize, bounds: Bounds) -> Result<Self, OptimError> {
        config.validate()?;
        let dim = bounds.dim();
        let pop = Population::new(population, bounds)?;
        Ok(Self {
            scso: config.scso(),
            config,
            previous: buffer(pop.positions.len(), "previous positions")?,
            previous_costs: buffer(population, "previous costs")?,
            previous_order: buffer(population, "previous order")?,
            worst_order: buffer(population, "worst order")?,
            mutant: buffer(dim, "mutant")?,
            pop,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &IscsoConfig {
        &self.config
    }

    /// The elitism size `S_t = ceil((N − 1) sin(t π / (2T)))` of iteration `t` (1-based) of a run
    /// of `horizon` iterations (≤ N − 1).
    pub fn elitism_size(population: usize, t: usize, horizon: usize) -> usize {
        if horizon == 0 || population < 2 {
            return 0;
        }
        let s = ((population - 1) as f64 * (t as f64 * PI / (2.0 * horizon as f64)).sin()).ceil();
        // sin ≤ 1, so s ≤ N − 1 up to rounding; the min guards the rounding.
        (s.max(0.0) as usize).min(population - 1)
    }

    /// Step 3: the Cauchy mutation of the best, evaluated for the carrier.
    fn mutate_best<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng) {
        let scale = self.config.cauchy_scale;
        for (m, &b) in self.mutant.iter_mut().zip(&self.pop.best) {
            let cauchy = (PI * (rng.random::<f64>() - 0.5)).tan();
            *m = b * (1.0 + scale * cauchy);
        }
        self.pop.bounds.clamp(&mut self.mutant);
        let carrier = self.pop.best_agent;
        let c = self.pop.evaluate_candidate(carrier, &self.mutant, fitness);
        if c < self.pop.best_cost {
            self.pop.assign(carrier, &self.mutant, c);
        }
    }

    /// Step 4: the worst `S_t` new individuals take the best `S_t` positions of `prev`.
    fn elitism<F: AgentFitness + ?Sized>(&mut self, t: usize, fitness: &mut F) {
        let n = self.pop.size;
        let s = Self::elitism_size(n, t, self.pop.horizon);
        if s == 0 {
            return;
        }
        let d = self.pop.dim();
        let costs = &self.pop.costs;
        for (k, o) in self.worst_order.iter_mut().enumerate() {
            *o = k;
        }
        // Worst first; ties by index.
        self.worst_order
            .sort_unstable_by(|&a, &b| costs[b].total_cmp(&costs[a]).then(a.cmp(&b)));
        let per_agent = fitness.is_per_agent();
        for k in 0..s {
            let receiver = self.worst_order[k];
            let donor = self.previous_order[k];
            let x = &self.previous[donor * d..(donor + 1) * d];
            let c = if per_agent {
                self.pop.evaluate_candidate(receiver, x, fitness)
            } else {
                self.previous_costs[donor]
            };
            let accept = match self.config.elitism_replace {
                ElitismReplace::Unconditional => true,
                ElitismReplace::IfBetter => c < self.pop.costs[receiver],
            };
            if accept {
                self.pop.assign(receiver, x, c);
            }
        }
    }
}

impl UpdateRule for Iscso {
    const NAME: &'static str = "iscso";

    fn population_state(&self) -> &Population {
        &self.pop
    }

    fn population_state_mut(&mut self) -> &mut Population {
        &mut self.pop
    }

    fn generation<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng) {
        let t = self.pop.iteration + 1;
        // 1. The previous generation, sorted by cost.
        self.previous.copy_from_slice(&self.pop.positions);
        self.previous_costs.copy_from_slice(&self.pop.costs);
        for (k, o) in self.previous_order.iter_mut().enumerate() {
            *o = k;
        }
        let pc = &self.previous_costs;
        self.previous_order
            .sort_unstable_by(|&a, &b| pc[a].total_cmp(&pc[b]).then(a.cmp(&b)));
        // 2. SCSO move (r_G uses t − 1 = pop.iteration) and evaluation.
        scso_move(&self.scso, &mut self.pop, &self.previous, rng);
        self.pop.evaluate_all(fitness);
        // 3. Cauchy mutation; 4. elitism.
        self.mutate_best(fitness, rng);
        self.elitism(t, fitness);
    }
}
