//! [`OptimiserConfig`] (the scenario/CLI selection of an optimiser and its parameters) and
//! [`AnyOptimiser`] (enum dispatch over the five algorithms).

use super::{
    AgentFitness, Bounds, Fa, FaConfig, Iscso, IscsoConfig, OptimError, Optimiser, Population, Pso,
    PsoConfig, Scso, ScsoConfig, Start, Woa, WoaConfig,
};
use serde::{Deserialize, Serialize};
use swarmslam_core::SimRng;

/// The identifiers of every optimiser, in catalogue order.
pub const ALGORITHMS: [&str; 5] = ["pso", "woa", "scso", "iscso", "fa"];

/// An optimiser and its parameters, selected by `kind` (internally tagged, unknown keys rejected):
///
/// ```
/// use swarmslam_estimators::optim::OptimiserConfig;
/// let c: OptimiserConfig = toml::from_str("kind = \"pso\"\nw = 0.6").unwrap();
/// assert_eq!(c.name(), "pso");
/// assert!(toml::from_str::<OptimiserConfig>("kind = \"pso\"\nomega = 0.6").is_err());
/// assert!(OptimiserConfig::by_name("fa").is_ok());
/// assert!(OptimiserConfig::by_name("ga").unwrap_err().to_string().contains("pso, woa"));
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum OptimiserConfig {
    /// Particle swarm optimisation (docs/estimators.md#pso).
    Pso(PsoConfig),
    /// Whale optimisation algorithm (docs/estimators.md#woa).
    Woa(WoaConfig),
    /// Sand cat swarm optimisation (docs/estimators.md#scso).
    Scso(ScsoConfig),
    /// Improved SCSO (docs/estimators.md#iscso).
    Iscso(IscsoConfig),
    /// Firefly algorithm (docs/estimators.md#fa).
    Fa(FaConfig),
}

impl OptimiserConfig {
    /// The default parameters of the optimiser called `name` (one of [`ALGORITHMS`]).
    ///
    /// # Errors
    /// [`OptimError::UnknownAlgorithm`] listing the valid names.
    pub fn by_name(name: &str) -> Result<Self, OptimError> {
        Ok(match name {
            "pso" => Self::Pso(PsoConfig::default()),
            "woa" => Self::Woa(WoaConfig::default()),
            "scso" => Self::Scso(ScsoConfig::default()),
            "iscso" => Self::Iscso(IscsoConfig::default()),
            "fa" => Self::Fa(FaConfig::default()),
            _ => {
                return Err(OptimError::UnknownAlgorithm {
                    name: name.to_owned(),
                    valid: ALGORITHMS.join(", "),
                });
            }
        })
    }

    /// The optimiser's identifier.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Pso(_) => "pso",
            Self::Woa(_) => "woa",
            Self::Scso(_) => "scso",
            Self::Iscso(_) => "iscso",
            Self::Fa(_) => "fa",
        }
    }

    /// Checks the parameters without building.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] naming the key.
    pub fn validate(&self) -> Result<(), OptimError> {
        match self {
            Self::Pso(c) => c.validate(),
            Self::Woa(c) => c.validate(),
            Self::Scso(c) => c.validate(),
            Self::Iscso(c) => c.validate(),
            Self::Fa(c) => c.validate(),
        }
    }

    /// Builds the optimiser for `population` individuals in `bounds`.
    ///
    /// # Errors
    /// As [`OptimiserConfig::validate`], and the population limits of [`Population`].
    pub fn build(&self, population: usize, bounds: Bounds) -> Result<AnyOptimiser, OptimError> {
        Ok(match self {
            Self::Pso(c) => AnyOptimiser::Pso(Pso::new(c.clone(), population, bounds)?),
            Self::Woa(c) => AnyOptimiser::Woa(Woa::new(c.clone(), population, bounds)?),
            Self::Scso(c) => AnyOptimiser::Scso(Scso::new(c.clone(), population, bounds)?),
            Self::Iscso(c) => AnyOptimiser::Iscso(Iscso::new(c.clone(), population, bounds)?),
            Self::Fa(c) => AnyOptimiser::Fa(Fa::new(c.clone(), population, bounds)?),
        })
    }
}

/// Any of the five optimisers behind one type (enum dispatch: no boxing, no virtual calls to the
/// objective). Built by [`OptimiserConfig::build`].
#[derive(Clone, Debug)]
pub enum AnyOptimiser {
    /// PSO.
    Pso(Pso),
    /// WOA.
    Woa(Woa),
    /// SCSO.
    Scso(Scso),
    /// ISCSO.
    Iscso(Iscso),
    /// FA.
    Fa(Fa),
}

macro_rules! dispatch {
    ($self:expr, $o:ident => $e:expr) => {
        match $self {
            AnyOptimiser::Pso($o) => $e,
            AnyOptimiser::Woa($o) => $e,
            AnyOptimiser::Scso($o) => $e,
            AnyOptimiser::Iscso($o) => $e,
            AnyOptimiser::Fa($o) => $e,
        }
    };
}

impl Optimiser for AnyOptimiser {
    fn name(&self) -> &'static str {
        dispatch!(self, o => o.name())
    }

    fn population(&self) -> &Population {
        dispatch!(self, o => o.population())
    }

    fn set_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), OptimError> {
        dispatch!(self, o => o.set_bounds(lo, hi))
    }

    fn start<F: AgentFitness + ?Sized>(
        &mut self,
        start: Start<'_>,
        iterations: usize,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError> {
        dispatch!(self, o => o.start(start, iterations, fitness, rng))
    }

    fn iterate<F: AgentFitness + ?Sized>(
        &mut self,
        fitness: &mut F,
        rng: &mut SimRng,
    ) -> Result<(), OptimError> {
        dispatch!(self, o => o.iterate(fitness, rng))
    }

    fn is_finished(&self) -> bool {
        dispatch!(self, o => o.is_finished())
    }
}
