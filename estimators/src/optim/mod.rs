//! # Swarm optimisers
//!
//! Population-based minimisers over a box ([`Bounds`]), driven one generation at a time through
//! the [`Optimiser`] trait: [`Pso`] (docs/estimators.md#pso), [`Woa`] (docs/estimators.md#woa), [`Scso`] (docs/estimators.md#scso), [`Iscso`] (docs/estimators.md#iscso) and
//! [`Fa`] (docs/estimators.md#fa) of docs/protocols.md, plus the P4 benchmark functions ([`Benchmark`], docs/estimators.md#benchmark-functions) and
//! the P4 Table I comparison ([`compare`], [`render_table`]; run by run, resumable: [`compare_runs`]).
//!
//! * **Objective.** [`Fitness`] (one cost function, any closure `FnMut(&[f64]) -> f64`) or
//!   [`AgentFitness`] (a cost per individual, for swarm-FastSLAM where each individual is scored
//!   against its own particle's map). Everything minimises; NaN costs count as `+∞`.
//! * **State.** [`Population`]: positions (row-major `n × d`), costs, personal bests, best,
//!   evaluation counter, convergence curve.
//! * **Determinism.** Every draw comes from the caller's `&mut SimRng`
//!   ([`swarmslam_core::stream_rng`]); same seed ⇒ bit-identical runs.
//! * **Performance.** `new` allocates every buffer; `start` and `iterate` allocate nothing.
//! * **Parameters.** `*Config` structs with the papers' defaults, `serde` with
//!   `deny_unknown_fields`; [`OptimiserConfig`] selects one by `kind` and builds an
//!   [`AnyOptimiser`].
//!
//! ## Step-wise use (inspector, swarm-FastSLAM)
//!
//! The swarm-FastSLAM framework (docs/estimators.md#swarm-refined-fastslam) keeps one optimiser per filter, and at every observation
//! step: sets the adaptive box `B`, starts the swarm at the predicted particles' offsets `y_i^0`,
//! iterates T = 10 times on a per-particle cost, and writes the personal bests back.
//!
//! ```
//! use swarmslam_core::stream_rng;
//! use swarmslam_estimators::optim::{
//!     AgentFitness, Bounds, Optimiser, OptimiserConfig, Start,
//! };
//!
//! /// Individual i is scored against its own "map": a target t_i (think: particle i's landmarks).
//! struct PerParticleCost<'a> {
//!     targets: &'a [[f64; 3]],
//! }
//! impl AgentFitness for PerParticleCost<'_> {
//!     fn eval_agent(&mut self, agent: usize, y: &[f64]) -> f64 {
//!         let t = self.targets[agent];
//!         (0..3).map(|d| (y[d] - t[d]).powi(2)).sum() // −log-likelihood up to a constant
//!     }
//!     fn is_per_agent(&self) -> bool {
//!         true // copied positions are re-evaluated for the receiver (docs/estimators.md#swarm-refined-fastslam decision 9)
//!     }
//! }
//!
//! let n = 20;
//! // Built once per filter (allocates); the box is replaced in place at every step.
//! let mut swarm = OptimiserConfig::by_name("iscso")?
//!     .build(n, Bounds::symmetric(&[2.0, 2.0, 0.35])?)?;
//! let mut rng = stream_rng(42, "iscso_fastslam");
//!
//! // One observation step.
//! swarm.set_bounds(&[-0.5, -0.5, -0.1], &[0.5, 0.5, 0.1])?; // B = Π [−b_d, b_d]
//! let y0: Vec<f64> = (0..n).flat_map(|i| [0.01 * i as f64, 0.0, 0.0]).collect();
//! let targets: Vec<[f64; 3]> = (0..n).map(|i| [0.2, -0.1 + 0.001 * i as f64, 0.05]).collect();
//! let mut cost = PerParticleCost { targets: &targets };
//! swarm.start(Start::Positions(&y0), 10, &mut cost, &mut rng)?;
//! let start_costs = swarm.population().costs().to_vec();
//! while !swarm.is_finished() {
//!     swarm.iterate(&mut cost, &mut rng)?;
//!     // An inspector would draw swarm.population().positions() here.
//! }
//! let pop = swarm.population();
//! for i in 0..n {
//!     let pbest = pop.personal_best(i); // x_i ← x_ref ⊞ pbest_i
//!     assert!(pop.bounds().contains(pbest));
//!     assert!(pop.personal_best_costs()[i] <= start_costs[i]); // never worse than the start
//! }
//! # Ok::<(), swarmslam_estimators::optim::OptimError>(())
//! ```

mod any_optimiser;
mod benchmarks;
mod bounds;
mod compare;
mod compare_runs;
mod error;
mod fa;
mod fitness;
mod iscso;
mod optimiser;
mod param_check;
mod population;
mod pso;
mod scso;
mod woa;

pub use any_optimiser::{ALGORITHMS, AnyOptimiser, OptimiserConfig};
pub use benchmarks::{BENCHMARKS, Benchmark, BenchmarkFunction, KnownOptimum};
pub use bounds::Bounds;
pub use compare::{ComparisonRow, compare, compare_configs, compare_on, render_table};
pub use compare_runs::{
    CompareSettings, Comparison, OnRun, RunControl, RunOutcome, check_comparison, compare_runs,
};
pub use error::OptimError;
pub use fa::{Fa, FaAlpha, FaConfig, FaEvalPolicy};
pub use fitness::{AgentFitness, Fitness, PerAgent};
pub use iscso::{ElitismReplace, Iscso, IscsoConfig};
pub use optimiser::{Optimiser, Start};
pub use population::{MAX_POPULATION, MAX_POPULATION_VALUES, Population};
pub use pso::{InertiaSchedule, Pso, PsoBoundary, PsoConfig};
pub use scso::{Scso, ScsoConfig, SearchPartner};
pub use woa::{SpiralSchedule, Woa, WoaConfig};
