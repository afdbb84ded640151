//! [`Population`]: the swarm state every optimiser shares — positions, costs, personal bests,
//! the best-so-far, the evaluation counter and the convergence curve.

use super::fitness::sanitize;
use super::{AgentFitness, Bounds, OptimError, Start};
use swarmslam_core::SimRng;

/// Largest population any optimiser accepts.
pub const MAX_POPULATION: usize = 1_000_000;
/// Largest `population × dimension` any optimiser accepts (each buffer holds this many `f64`).
pub const MAX_POPULATION_VALUES: usize = 10_000_000;

/// The state of a swarm of `n` individuals in `d` dimensions, read through accessors.
///
/// Positions are stored row-major: individual `i` occupies `positions()[i*d .. (i+1)*d]`.
///
/// * **Cost** `costs()[i]`: the cost of individual `i`'s current position, from its last
///   evaluation (or copied with the position; see [`crate::optim::Iscso`]).
/// * **Personal best** `personal_best(i)`: the best position individual `i` has held, including
///   its start. The swarm-FastSLAM framework writes these back into the particles (docs/estimators.md#swarm-refined-fastslam,
///   decision 6): no individual ever ends worse than it started.
/// * **Best** `best_position()` / `best_cost()`: the best (individual, position) pair evaluated so
///   far, `best_agent()` being the individual whose evaluation produced it (the "carrier" `i_b`
///   of ISCSO). Ties keep the earlier one; if every cost is `+∞` (or NaN) it is individual 0's
///   start. This is PSO's `g`, WOA's `X*`, SCSO's `X_b` and FA's best-ever solution.
/// * **Evaluations** `evaluations()`: calls to the objective since the last `start`.
/// * **Convergence** `convergence()`: `best_cost()` after the start and after every iteration
///   (length `iteration() + 1`).
#[derive(Clone, Debug)]
pub struct Population {
    pub(super) bounds: Bounds,
    pub(super) size: usize,
    pub(super) positions: Vec<f64>,
    pub(super) costs: Vec<f64>,
    pub(super) pbest: Vec<f64>,
    pub(super) pbest_costs: Vec<f64>,
    pub(super) best: Vec<f64>,
    pub(super) best_cost: f64,
    pub(super) best_agent: usize,
    pub(super) evaluations: u64,
    pub(super) iteration: usize,
    pub(super) horizon: usize,
    pub(super) started: bool,
    pub(super) convergence: Vec<f64>,
}

impl Population {
    /// An unstarted population of `size` individuals in `bounds`; every buffer is allocated here.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] (`population`) if `size` is 0, above [`MAX_POPULATION`],
    /// or `size × d` is above [`MAX_POPULATION_VALUES`]; [`OptimError::Allocation`] if memory
    /// cannot be reserved.
    pub(super) fn new(size: usize, bounds: Bounds) -> Result<Self, OptimError> {
        let values = checked_values(size, bounds.dim())?;
        let dim = bounds.dim();
        Ok(Self {
            size,
            positions: buffer(values, "positions")?,
            costs: buffer(size, "costs")?,
            pbest: buffer(values, "personal bests")?,
            pbest_costs: buffer(size, "personal best costs")?,
            best: buffer(dim, "best position")?,
            best_cost: f64::INFINITY,
            best_agent: 0,
            evaluations: 0,
            iteration: 0,
            horizon: 0,
            started: false,
            convergence: Vec::new(),
            bounds,
        })
    }

    /// Number of individuals n.
    pub fn len(&self) -> usize {
        self.size
    }

    /// Always false (a population has at least one individual); provided for clippy's sake.
    pub fn is_empty(&self) -> bool {
        self.size == 0
    }

    /// Number of dimensions d.
    pub fn dim(&self) -> usize {
        self.bounds.dim()
    }

    /// The search box.
    pub fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// All positions, row-major (`n × d`).
    pub fn positions(&self) -> &[f64] {
        &self.positions
    }

    /// Position of individual `i` (length d).
    ///
    /// # Panics
    /// If `i ≥ len()` (a caller bug).
    pub fn position(&self, i: usize) -> &[f64] {
        let d = self.dim();
        &self.positions[i * d..(i + 1) * d]
    }

    /// Costs of the current positions (length n).
    pub fn costs(&self) -> &[f64] {
        &self.costs
    }

    /// Personal best of individual `i` (length d).
    ///
    /// # Panics
    /// If `i ≥ len()` (a caller bug).
    pub fn personal_best(&self, i: usize) -> &[f64] {
        let d = self.dim();
        &self.pbest[i * d..(i + 1) * d]
    }

    /// All personal bests, row-major (`n × d`).
    pub fn personal_bests(&self) -> &[f64] {
        &self.pbest
    }

    /// Costs of the personal bests (length n).
    pub fn personal_best_costs(&self) -> &[f64] {
        &self.pbest_costs
    }

    /// Best position evaluated so far (length d).
    pub fn best_position(&self) -> &[f64] {
        &self.best
    }

    /// Cost of [`Population::best_position`] (`+∞` before the start).
    pub fn best_cost(&self) -> f64 {
        self.best_cost
    }

    /// The individual whose evaluation produced the best (ISCSO's carrier `i_b`).
    pub fn best_agent(&self) -> usize {
        self.best_agent
    }

    /// Objective calls since the last `start`.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Iterations (generations) completed since the last `start`.
    pub fn iteration(&self) -> usize {
        self.iteration
    }

    /// The horizon T given to the last `start` (0 before the first).
    pub fn horizon(&self) -> usize {
        self.horizon
    }

    /// Whether `start` has been called.
    pub fn is_started(&self) -> bool {
        self.started
    }

    /// Best cost after the start and after each iteration (length `iteration() + 1`).
    pub fn convergence(&self) -> &[f64] {
        &self.convergence
    }

    /// Resets the state for a run of `iterations` generations and evaluates the start positions
    /// (`n` evaluations, agent 0 first). Allocates nothing once the convergence curve has room
    /// for `iterations + 1` values.
    pub(super) fn begin<F: AgentFitness + ?Sized>(
        &mut self,
        start: Start<'_>,
        iterations: usize,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError> {
        let d = self.dim();
        // Any error below leaves the population unstarted.
        self.started = false;
        if let Start::Positions(p) = start {
            if p.len() != self.positions.len() {
                return Err(OptimError::DimensionMismatch {
                    what: "start positions",
                    expected: self.positions.len(),
                    found: p.len(),
                });
            }
            if let Some(k) = p.iter().position(|v| !v.is_finite()) {
                return Err(OptimError::param(
                    "start positions",
                    format!("value {} (individual {}) is not finite", p[k], k / d),
                ));
            }
        }
        let curve_len = iterations.checked_add(1).ok_or(OptimError::Allocation {
            what: "convergence curve",
            elements: usize::MAX,
        })?;
        self.convergence.clear();
        self.convergence
            .try_reserve(curve_len)
            .map_err(|_| OptimError::Allocation {
                what: "convergence curve",
                elements: curve_len,
            })?;
        match start {
            Start::Uniform => {
                for x in self.positions.chunks_exact_mut(d) {
                    self.bounds.sample(rng, x);
                }
            }
            Start::Positions(p) => {
                self.positions.copy_from_slice(p);
                for x in self.positions.chunks_exact_mut(d) {
                    self.bounds.clamp(x);
                }
            }
        }
        self.evaluations = 0;
        self.iteration = 0;
        self.horizon = iterations;
        self.started = true;
        self.best_cost = f64::INFINITY;
        self.best_agent = 0;
        self.best.copy_from_slice(&self.positions[..d]);
        self.pbest.copy_from_slice(&self.positions);
        self.pbest_costs.fill(f64::INFINITY);
        for i in 0..self.size {
            let c = self.evaluate(i, fitness);
            // The start is always the personal best, even at +∞.
            self.pbest_costs[i] = c;
        }
        self.convergence.push(self.best_cost);
        Ok(())
    }

    /// Replaces the box in place; the population must be started again.
    pub(super) fn set_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), OptimError> {
        self.bounds.set(lo, hi)?;
        self.started = false;
        Ok(())
    }

    /// Errors unless another iteration may run (started and below the horizon).
    pub(super) fn check_can_iterate(&self) -> Result<(), OptimError> {
        if !self.started {
            Err(OptimError::NotStarted)
        } else if self.iteration >= self.horizon {
            Err(OptimError::Finished {
                iterations: self.horizon,
            })
        } else {
            Ok(())
        }
    }

    /// Closes an iteration: counts it and records the convergence value.
    pub(super) fn end_iteration(&mut self) {
        self.iteration += 1;
        // Within the capacity reserved by `begin`, so this does not allocate.
        self.convergence.push(self.best_cost);
    }

    /// Evaluates individual `i` at its current position for itself and updates its cost, its
    /// personal best and the best. Returns the (sanitised) cost.
    #[inline]
    pub(super) fn evaluate<F: AgentFitness + ?Sized>(&mut self, i: usize, fitness: &mut F) -> f64 {
        let d = self.dim();
        let c = sanitize(fitness.eval_agent(i, &self.positions[i * d..(i + 1) * d]));
        self.evaluations += 1;
        self.costs[i] = c;
        self.note(i, c);
        c
    }

    /// Evaluates every individual at its current position, agent 0 first ([`Self::evaluate`]).
    pub(super) fn evaluate_all<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F) {
        for i in 0..self.size {
            self.evaluate(i, fitness);
        }
    }

    /// Evaluates a candidate `x` (not yet held by anyone) for individual `i`, counting the call.
    #[inline]
    pub(super) fn evaluate_candidate<F: AgentFitness + ?Sized>(
        &mut self,
        i: usize,
        x: &[f64],
        fitness: &mut F,
    ) -> f64 {
        self.evaluations += 1;
        sanitize(fitness.eval_agent(i, x))
    }

    /// Gives individual `i` position `x` with its already known cost `c` (for `i`), updating the
    /// personal best and the best.
    #[inline]
    pub(super) fn assign(&mut self, i: usize, x: &[f64], c: f64) {
        let d = self.dim();
        self.positions[i * d..(i + 1) * d].copy_from_slice(x);
        self.costs[i] = c;
        self.note(i, c);
    }

    /// Updates the personal best of `i` and the best with individual `i`'s current position.
    #[inline]
    fn note(&mut self, i: usize, c: f64) {
        let d = self.dim();
        let x = &self.positions[i * d..(i + 1) * d];
        if c < self.pbest_costs[i] {
            self.pbest_costs[i] = c;
            self.pbest[i * d..(i + 1) * d].copy_from_slice(x);
        }
        if c < self.best_cost {
            self.best_cost = c;
            self.best_agent = i;
            self.best.copy_from_slice(x);
        }
    }
}

/// `size × dim`, validated against the limits.
pub(super) fn checked_values(size: usize, dim: usize) -> Result<usize, OptimError> {
    if size == 0 {
        return Err(OptimError::param(
            "population",
            "needs at least one individual",
        ));
    }
    if size > MAX_POPULATION {
        return Err(OptimError::param(
            "population",
            format!("{size} is above the limit of {MAX_POPULATION}"),
        ));
    }
    match size.checked_mul(dim) {
        Some(v) if v <= MAX_POPULATION_VALUES => Ok(v),
        _ => Err(OptimError::param(
            "population",
            format!(
                "{size} individuals × {dim} dimensions is above the limit of \
                 {MAX_POPULATION_VALUES} values"
            ),
        )),
    }
}

/// A zeroed buffer of `n` values, reporting allocation failure as an error.
pub(super) fn buffer<T: Default + Clone>(
    n: usize,
    what: &'static str,
) -> Result<Vec<T>, OptimError> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| OptimError::Allocation { what, elements: n })?;
    v.resize(n, T::default());
    Ok(v)
}
