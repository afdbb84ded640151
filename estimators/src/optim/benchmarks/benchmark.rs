//! [`Benchmark`]: a benchmark function with its domain and known optimum, looked up by name.

use super::BenchmarkFunction;
use crate::optim::{Bounds, Fitness, OptimError};
use std::f64::consts::{FRAC_PI_2, PI};

/// Every name [`Benchmark::by_name`] accepts.
pub const BENCHMARKS: [&str; 9] = [
    "sphere",
    "matyas",
    "matyas_p4",
    "schaffer_n2",
    "michalewicz",
    "michalewicz_standard",
    "rastrigin",
    "ackley",
    "rosenbrock",
];

/// Michalewicz (μ = 10, d = 2) on P4's `[0, 10]²`: the first coordinate of the minimiser.
/// The function is separable, so this is the 1-D minimiser of `−sin(x) sin²⁰(x²/π)` on [0, 10]
/// (near `π √6.5`, where the second factor is 1), found by a 2·10⁶-point grid plus golden-section
/// refinement; the second coordinate is exactly π/2.
const MICHALEWICZ_P4_X1: f64 = 8.009_220_147_046_637;
/// The minimum on `[0, 10]²`: −0.987951412991357 − 1.
const MICHALEWICZ_P4_MIN: f64 = -1.987_951_412_991_357;
/// The standard `[0, π]²` minimiser's first coordinate (same procedure).
const MICHALEWICZ_STD_X1: f64 = 2.202_905_522_421_607;
/// The standard minimum on `[0, π]²` (literature: −1.8013).
const MICHALEWICZ_STD_MIN: f64 = -1.801_303_410_098_553;

/// The documented global optimum of a benchmark.
#[derive(Clone, Debug, PartialEq)]
pub struct KnownOptimum {
    /// The minimum value `f*`.
    pub value: f64,
    /// A minimiser `x*` (inside the domain).
    pub minimiser: Vec<f64>,
}

/// A benchmark problem: function, domain, known optimum and an optional shift.
///
/// | name | function | d | domain | minimum | minimiser |
/// |---|---|---|---|---|---|
/// | `sphere` | Σ x_i² | any | [−5.12, 5.12]^d (P4) | 0 | origin |
/// | `matyas` | 0.26 (x² + y²) − 0.48 xy (D25) | 2 | [−10, 10]² | 0 | origin |
/// | `matyas_p4` | 0.6 (x² + y²) − 0.48 xy (P4's print) | 2 | [−10, 10]² | 0 | origin |
/// | `schaffer_n2` | Schaffer N.2 | 2 | [−100, 100]² | 0 | origin |
/// | `michalewicz` | Michalewicz μ = 10 | any | [0, 10]^d (P4, D25) | −1.987951 (d = 2) | (8.009220, π/2) |
/// | `michalewicz_standard` | Michalewicz μ = 10 | any | [0, π]^d | −1.801303 (d = 2) | (2.202906, π/2) |
/// | `rastrigin` | 10d + Σ (x_i² − 10 cos 2πx_i) | any | [−5.12, 5.12]^d | 0 | origin |
/// | `ackley` | Ackley (a = 20, b = 0.2, c = 2π) | any | [−32.768, 32.768]^d | 0 | origin |
/// | `rosenbrock` | Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)² | ≥ 2 | [−5, 10]^d | 0 | (1, …, 1) |
///
/// The Michalewicz optimum is only documented for d = 2 ([`Benchmark::optimum`] is `None`
/// otherwise). With a shift `o` ([`Benchmark::with_shift`]) the problem is `f(x − o)` on the same
/// domain, with minimiser `x* + o`; use it to test the origin-biased WOA/SCSO/ISCSO (docs/estimators.md#scso).
///
/// ```
/// use swarmslam_estimators::optim::{Benchmark, Fitness};
/// let mut f = Benchmark::by_name("matyas", 2).unwrap();
/// let opt = f.optimum().unwrap().clone();
/// assert_eq!(f.eval(&opt.minimiser), opt.value);
/// assert!(Benchmark::by_name("sphere2", 2).unwrap_err().to_string().contains("rastrigin"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Benchmark {
    name: &'static str,
    function: BenchmarkFunction,
    bounds: Bounds,
    optimum: Option<KnownOptimum>,
    shift: Option<Vec<f64>>,
    scratch: Vec<f64>,
}

impl Benchmark {
    /// The benchmark called `name` (one of [`BENCHMARKS`]) in `dim` dimensions (P4 uses 2).
    ///
    /// # Errors
    /// [`OptimError::UnknownFunction`] listing the valid names; [`OptimError::InvalidParameter`]
    /// (`dimension`) if the function does not exist in `dim` dimensions.
    pub fn by_name(name: &str, dim: usize) -> Result<Self, OptimError> {
        use BenchmarkFunction as F;
        let (canonical, function, lo, hi) = match name {
            "sphere" => ("sphere", F::Sphere, -5.12, 5.12),
            "matyas" => ("matyas", F::Matyas { a: 0.26 }, -10.0, 10.0),
            "matyas_p4" => ("matyas_p4", F::Matyas { a: 0.6 }, -10.0, 10.0),
            "schaffer_n2" => ("schaffer_n2", F::SchafferN2, -100.0, 100.0),
            "michalewicz" => ("michalewicz", F::Michalewicz { mu: 10 }, 0.0, 10.0),
            "michalewicz_standard" => ("michalewicz_standard", F::Michalewicz { mu: 10 }, 0.0, PI),
            "rastrigin" => ("rastrigin", F::Rastrigin, -5.12, 5.12),
            "ackley" => ("ackley", F::Ackley, -32.768, 32.768),
            "rosenbrock" => ("rosenbrock", F::Rosenbrock, -5.0, 10.0),
            _ => {
                return Err(OptimError::UnknownFunction {
                    name: name.to_owned(),
                    valid: BENCHMARKS.join(", "),
                });
            }
        };
        if !function.supports_dim(dim) {
            return Err(OptimError::param(
                "dimension",
                format!(
                    "`{name}` needs {} dimensions, got {dim}",
                    function.dim_rule()
                ),
            ));
        }
        let bounds = Bounds::uniform(dim, lo, hi)?;
        let optimum = match (canonical, dim) {
            ("michalewicz", 2) => Some(KnownOptimum {
                value: MICHALEWICZ_P4_MIN,
                minimiser: vec![MICHALEWICZ_P4_X1, FRAC_PI_2],
            }),
            ("michalewicz_standard", 2) => Some(KnownOptimum {
                value: MICHALEWICZ_STD_MIN,
                minimiser: vec![MICHALEWICZ_STD_X1, FRAC_PI_2],
            }),
            ("michalewicz" | "michalewicz_standard", _) => None,
            ("rosenbrock", _) => Some(KnownOptimum {
                value: 0.0,
                minimiser: vec![1.0; dim],
            }),
            _ => Some(KnownOptimum {
                value: 0.0,
                minimiser: vec![0.0; dim],
            }),
        };
        Ok(Self {
            name: canonical,
            function,
            bounds,
            optimum,
            shift: None,
            scratch: vec![0.0; dim],
        })
    }

    /// A custom problem: `function` on `bounds`, with no documented optimum.
    ///
    /// # Errors
    /// [`OptimError::InvalidParameter`] (`dimension`) if the function does not exist in the
    /// box's dimension, or (`matyas.a`) if Matyas' `a ≤ 0.24` or is not finite (the minimum would
    /// no longer be at the origin).
    pub fn custom(function: BenchmarkFunction, bounds: Bounds) -> Result<Self, OptimError> {
        let dim = bounds.dim();
        if !function.supports_dim(dim) {
            return Err(OptimError::param(
                "dimension",
                format!(
                    "the function needs {} dimensions, got {dim}",
                    function.dim_rule()
                ),
            ));
        }
        if let BenchmarkFunction::Matyas { a } = function
            && !(a.is_finite() && a > 0.24)
        {
            return Err(OptimError::param(
                "matyas.a",
                format!("must be finite and > 0.24, got {a}"),
            ));
        }
        Ok(Self {
            name: "custom",
            function,
            bounds,
            optimum: None,
            shift: None,
            scratch: vec![0.0; dim],
        })
    }

    /// The same problem shifted by `o`: `f(x − o)` on the same domain.
    ///
    /// # Errors
    /// [`OptimError::DimensionMismatch`] for a wrong length; [`OptimError::InvalidParameter`]
    /// (`shift`) if an entry is not finite or the shifted minimiser leaves the domain.
    pub fn with_shift(mut self, o: Vec<f64>) -> Result<Self, OptimError> {
        if o.len() != self.dim() {
            return Err(OptimError::DimensionMismatch {
                what: "shift",
                expected: self.dim(),
                found: o.len(),
            });
        }
        if o.iter().any(|v| !v.is_finite()) {
            return Err(OptimError::param("shift", "every entry must be finite"));
        }
        if let Some(opt) = &mut self.optimum {
            for (x, s) in opt.minimiser.iter_mut().zip(&o) {
                *x += s;
            }
            if !self.bounds.contains(&opt.minimiser) {
                return Err(OptimError::param(
                    "shift",
                    "the shifted minimiser must stay inside the domain",
                ));
            }
        }
        self.shift = Some(o);
        Ok(self)
    }

    /// The canonical name (`custom` for [`Benchmark::custom`]).
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// The function.
    pub fn function(&self) -> BenchmarkFunction {
        self.function
    }

    /// Dimension d.
    pub fn dim(&self) -> usize {
        self.bounds.dim()
    }

    /// The domain.
    pub fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The documented optimum (already shifted), if known.
    pub fn optimum(&self) -> Option<&KnownOptimum> {
        self.optimum.as_ref()
    }

    /// The shift `o`, if any.
    pub fn shift(&self) -> Option<&[f64]> {
        self.shift.as_deref()
    }

    /// The value at `x` (length d), shift included. Wrong lengths give NaN (which the optimisers
    /// treat as +∞), never a panic.
    pub fn value(&mut self, x: &[f64]) -> f64 {
        if x.len() != self.dim() {
            return f64::NAN;
        }
        match &self.shift {
            None => self.function.value(x),
            Some(o) => {
                for ((s, v), o) in self.scratch.iter_mut().zip(x).zip(o) {
                    *s = v - o;
                }
                self.function.value(&self.scratch)
            }
        }
    }
}

impl Fitness for Benchmark {
    #[inline]
    fn eval(&mut self, x: &[f64]) -> f64 {
        self.value(x)
    }
}
