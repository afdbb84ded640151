//! The objective traits: [`Fitness`] (one cost function for the whole swarm) and [`AgentFitness`]
//! (a cost function per individual, as in the swarm-FastSLAM framework of docs/estimators.md#swarm-refined-fastslam).
//!
//! Every optimiser minimises. Costs are `f64`; a NaN cost is treated as `+∞` (worse than every
//! other value) so that it can never become a best and sorting stays total.
//!
//! **Why `&mut self`.** Objectives are called sequentially, in a documented order (agent 0, 1, …
//! within a generation), so they may keep scratch buffers, caches or counters without interior
//! mutability, e.g. the scan matcher's projected points or a per-particle likelihood cache.

/// A cost function `f: R^d → R` shared by every individual (stand-alone optimisation).
///
/// Implemented for every closure `FnMut(&[f64]) -> f64` and for the benchmark functions.
///
/// ```
/// use swarmslam_estimators::optim::Fitness;
/// let mut sphere = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>();
/// assert_eq!(sphere.eval(&[1.0, 2.0]), 5.0);
/// ```
pub trait Fitness {
    /// The cost of position `x` (length d). Lower is better.
    fn eval(&mut self, x: &[f64]) -> f64;
}

impl<F: FnMut(&[f64]) -> f64> Fitness for F {
    #[inline]
    fn eval(&mut self, x: &[f64]) -> f64 {
        self(x)
    }
}

/// A cost function that may depend on which individual holds the position: `J_i(x)`.
///
/// In swarm-FastSLAM each individual carries one particle and is scored against that particle's
/// own map (docs/estimators.md#swarm-refined-fastslam, decision 9), so the same position has a different cost for
/// different individuals. Every [`Fitness`] is an `AgentFitness` that ignores the index.
///
/// When [`AgentFitness::is_per_agent`] is true the optimisers never copy a cost from one
/// individual to another: a position copied between individuals (ISCSO elitism) is re-evaluated
/// for the receiver, which changes the evaluation count (see [`crate::optim::Iscso`]).
///
/// ```
/// use swarmslam_estimators::optim::{AgentFitness, PerAgent};
/// // Individual i is pulled towards its own target (i, 0).
/// let mut f = PerAgent(|i: usize, x: &[f64]| (x[0] - i as f64).powi(2) + x[1] * x[1]);
/// assert_eq!(f.eval_agent(2, &[2.0, 0.0]), 0.0);
/// assert!(f.is_per_agent());
/// ```
pub trait AgentFitness {
    /// The cost of position `x` (length d) for individual `agent` (0-based). Lower is better.
    fn eval_agent(&mut self, agent: usize, x: &[f64]) -> f64;

    /// Whether the cost depends on `agent`. Default: false.
    fn is_per_agent(&self) -> bool {
        false
    }
}

impl<F: Fitness + ?Sized> AgentFitness for F {
    #[inline]
    fn eval_agent(&mut self, _agent: usize, x: &[f64]) -> f64 {
        self.eval(x)
    }
}

/// Adapts a closure `FnMut(agent, &[f64]) -> f64` into a per-individual [`AgentFitness`]
/// (`is_per_agent() == true`).
#[derive(Clone, Debug)]
pub struct PerAgent<F>(pub F);

impl<F: FnMut(usize, &[f64]) -> f64> AgentFitness for PerAgent<F> {
    #[inline]
    fn eval_agent(&mut self, agent: usize, x: &[f64]) -> f64 {
        (self.0)(agent, x)
    }

    fn is_per_agent(&self) -> bool {
        true
    }
}

/// Maps NaN to `+∞` (see the module docs).
#[inline]
pub(crate) fn sanitize(cost: f64) -> f64 {
    if cost.is_nan() { f64::INFINITY } else { cost }
}
