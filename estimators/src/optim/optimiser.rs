//! The step-wise [`Optimiser`] interface, [`Start`], and `UpdateRule`: the part that differs
//! between algorithms, over which [`Optimiser`] is implemented once.

use super::{AgentFitness, OptimError, Population};
use swarmslam_core::SimRng;

/// Where the individuals start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start<'a> {
    /// Uniformly in the box: `x_i ~ U(lb, ub)`, individual 0 first, one draw per dimension.
    Uniform,
    /// At given positions, row-major `n × d` (e.g. the predicted particles' offsets `y_i^0` in
    /// swarm-FastSLAM). Each coordinate is clamped to the box; non-finite values are an error.
    /// No random numbers are drawn.
    Positions(&'a [f64]),
}

/// A population-based minimiser driven one generation at a time.
///
/// The life cycle is `new` (allocates every buffer) → [`Optimiser::start`] (places and evaluates
/// the individuals) → [`Optimiser::iterate`] until [`Optimiser::is_finished`], inspecting
/// [`Optimiser::population`] in between (the inspector draws the swarm after every call). The same
/// object can be started again, on new bounds ([`Optimiser::set_bounds`]) and a new objective,
/// without allocating: swarm-FastSLAM keeps one optimiser per filter and restarts it at every
/// observation step.
///
/// The five algorithms share one implementation of this life cycle and define only their update
/// rule; [`crate::optim::AnyOptimiser`] dispatches to them.
///
/// **Randomness.** Every draw comes from the `&mut SimRng` passed to `start`/`iterate`, in a fixed
/// order, so the same seed, objective and call sequence give bit-identical results.
///
/// **Objective order.** Within a generation the objective is called for individual 0, 1, …, n−1
/// (plus any extra calls documented by the algorithm, e.g. ISCSO's Cauchy mutant), after all
/// moves of that generation, unless the algorithm documents otherwise (FA's `per_move` policy).
///
/// **Evaluation count.** `start` costs n evaluations; each algorithm documents the cost of one
/// iteration. [`Population::evaluations`] counts them.
///
/// ```
/// use swarmslam_core::stream_rng;
/// use swarmslam_estimators::optim::{Bounds, Optimiser, Pso, PsoConfig, Start};
/// let bounds = Bounds::uniform(2, -5.12, 5.12)?;
/// let mut pso = Pso::new(PsoConfig::default(), 30, bounds)?;
/// let mut rng = stream_rng(1, "pso");
/// let mut sphere = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>();
/// pso.start(Start::Uniform, 200, &mut sphere, &mut rng)?;
/// while !pso.is_finished() {
///     pso.iterate(&mut sphere, &mut rng)?;
///     // Every individual is inside the box after every iteration.
///     let p = pso.population();
///     assert!((0..p.len()).all(|i| p.bounds().contains(p.position(i))));
/// }
/// assert!(pso.population().best_cost() < 1e-6);
/// assert_eq!(pso.population().evaluations(), 30 * 201);
/// # Ok::<(), swarmslam_estimators::optim::OptimError>(())
/// ```
pub trait Optimiser {
    /// The algorithm's identifier (`pso`, `woa`, `scso`, `iscso`, `fa`).
    fn name(&self) -> &'static str;

    /// The swarm state: positions, costs, personal bests, best, evaluations, convergence curve.
    fn population(&self) -> &Population;

    /// Replaces the search box (same dimension) without allocating. The optimiser must be
    /// started again afterwards: until then [`Optimiser::iterate`] returns
    /// [`OptimError::NotStarted`].
    ///
    /// # Errors
    /// As [`crate::optim::Bounds::set`]; on error nothing changes.
    fn set_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), OptimError>;

    /// Places the individuals (see [`Start`]), resets the algorithm's state (velocities, counters,
    /// curve) and evaluates every individual once. `iterations` is the horizon T used by the
    /// schedules (`a = 2 − 2t/T`, `r_G`, `S_t`, a linear inertia weight); it may be 0.
    ///
    /// # Errors
    /// [`OptimError::DimensionMismatch`] or [`OptimError::InvalidParameter`] for bad start
    /// positions, [`OptimError::Allocation`] if the convergence curve cannot be reserved.
    fn start<F: AgentFitness + ?Sized>(
        &mut self,
        start: Start<'_>,
        iterations: usize,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError>;

    /// Runs one generation: moves every individual, clamps it into the box and evaluates it.
    /// Allocates nothing.
    ///
    /// # Errors
    /// [`OptimError::NotStarted`] before `start`, [`OptimError::Finished`] once
    /// [`Optimiser::is_finished`].
    fn iterate<F: AgentFitness + ?Sized>(
        &mut self,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError>;

    /// Whether the run is over: the horizon is reached (or an algorithm's own stopping rule, such
    /// as PSO's `f_target`, has fired). False before the first `start`.
    fn is_finished(&self) -> bool {
        let p = self.population();
        p.is_started() && p.iteration() >= p.horizon()
    }

    /// Convenience: [`Start::Uniform`], then [`Optimiser::iterate`] until finished. Returns the
    /// best cost.
    ///
    /// # Errors
    /// As [`Optimiser::start`].
    fn run<F: AgentFitness + ?Sized>(
        &mut self,
        iterations: usize,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<f64, OptimError> {
        self.start(Start::Uniform, iterations, fitness, rng)?;
        while !self.is_finished() {
            self.iterate(fitness, rng)?;
        }
        Ok(self.population().best_cost())
    }
}

/// What an algorithm defines: its identifier, access to its [`Population`], the reset of its own
/// state at a start, and one generation's update rule. [`Optimiser`] is implemented once for
/// every `UpdateRule`, so the life cycle (bounds, start, the iteration checks, the stopping rule)
/// is the same for all.
pub(super) trait UpdateRule {
    /// The algorithm's identifier ([`Optimiser::name`]).
    const NAME: &'static str;

    /// The swarm state.
    fn population_state(&self) -> &Population;

    /// The swarm state, mutable.
    fn population_state_mut(&mut self) -> &mut Population;

    /// Resets the algorithm's own state (velocities, step sizes) after [`Optimiser::start`] has
    /// placed and evaluated the individuals.
    fn restart(&mut self) {}

    /// An algorithm's own stopping rule besides the horizon (PSO's `f_target`).
    fn stopped_early(&self) -> bool {
        false
    }

    /// One generation of a started run below its horizon: moves every individual, clamps it into
    /// the box and evaluates it. The iteration is then closed by the caller. Allocates nothing.
    fn generation<F: AgentFitness + ?Sized>(&mut self, fitness: &mut F, rng: &mut SimRng);
}

impl<T: UpdateRule> Optimiser for T {
    fn name(&self) -> &'static str {
        T::NAME
    }

    fn population(&self) -> &Population {
        self.population_state()
    }

    fn set_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), OptimError> {
        self.population_state_mut().set_bounds(lo, hi)
    }

    fn start<F: AgentFitness + ?Sized>(
        &mut self,
        start: Start<'_>,
        iterations: usize,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError> {
        self.population_state_mut()
            .begin(start, iterations, fitness, rng)?;
        self.restart();
        Ok(())
    }

    fn iterate<F: AgentFitness + ?Sized>(
        &mut self,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError> {
        let pop = self.population_state();
        pop.check_can_iterate()?;
        if self.stopped_early() {
            return Err(OptimError::Finished {
                iterations: pop.horizon,
            });
        }
        self.generation(fitness, rng);
        self.population_state_mut().end_iteration();
        Ok(())
    }

    fn is_finished(&self) -> bool {
        let p = self.population_state();
        p.started && (p.iteration >= p.horizon || self.stopped_early())
    }
}
