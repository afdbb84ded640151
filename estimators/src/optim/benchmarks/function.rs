//! [`BenchmarkFunction`]: the closed-form test functions (docs/estimators.md#benchmark-functions and the usual
//! companions from Jamil & Yang 2013).

use std::f64::consts::{E, PI, TAU};

/// A benchmark function `f: R^d → R` (minimisation). Domains and optima are attached by
/// [`super::Benchmark`]; see there for the table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BenchmarkFunction {
    /// `f = Σ_i x_i²`. Any d. Minimum 0 at the origin.
    Sphere,
    /// `f = a (x² + y²) − 0.48 x y`, d = 2. The standard coefficient is `a = 0.26` (D25); P4
    /// prints 0.6. For `a > 0.24` the quadratic form is positive definite: minimum 0 at the
    /// origin.
    Matyas {
        /// The coefficient a.
        a: f64,
    },
    /// `f = 0.5 + (sin²(x² − y²) − 0.5) / (1 + 0.001 (x² + y²))²`, d = 2. Minimum 0 at the
    /// origin.
    SchafferN2,
    /// `f = −Σ_{i=1}^{d} sin(x_i) sin^{2μ}(i x_i² / π)`, any d. Separable; minima depend on the
    /// domain and d (see [`super::Benchmark`]).
    Michalewicz {
        /// The steepness μ (P4 and the standard: 10; P4 calls it n).
        mu: u32,
    },
    /// `f = 10 d + Σ_i (x_i² − 10 cos(2π x_i))`. Any d. Minimum 0 at the origin.
    Rastrigin,
    /// `f = −20 exp(−0.2 √(Σ x_i² / d)) − exp(Σ cos(2π x_i) / d) + 20 + e`. Any d. Minimum 0 at
    /// the origin.
    Ackley,
    /// `f = Σ_{i=1}^{d−1} 100 (x_{i+1} − x_i²)² + (1 − x_i)²`, d ≥ 2. Minimum 0 at (1, …, 1).
    Rosenbrock,
}

impl BenchmarkFunction {
    /// The value at `x` (length d; the caller checks the dimension).
    #[inline]
    pub fn value(&self, x: &[f64]) -> f64 {
        match *self {
            Self::Sphere => x.iter().map(|v| v * v).sum(),
            Self::Matyas { a } => {
                let (u, v) = (x[0], x[1]);
                a * (u * u + v * v) - 0.48 * u * v
            }
            Self::SchafferN2 => {
                let (u2, v2) = (x[0] * x[0], x[1] * x[1]);
                let s = (u2 - v2).sin();
                let den = 1.0 + 0.001 * (u2 + v2);
                0.5 + (s * s - 0.5) / (den * den)
            }
            Self::Michalewicz { mu } => {
                let exponent = i32::try_from(2 * u64::from(mu)).unwrap_or(i32::MAX);
                -x.iter()
                    .enumerate()
                    .map(|(i, &v)| v.sin() * ((i + 1) as f64 * v * v / PI).sin().powi(exponent))
                    .sum::<f64>()
            }
            Self::Rastrigin => {
                10.0 * x.len() as f64
                    + x.iter()
                        .map(|&v| v * v - 10.0 * (TAU * v).cos())
                        .sum::<f64>()
            }
            Self::Ackley => {
                let n = x.len() as f64;
                let sq = x.iter().map(|v| v * v).sum::<f64>() / n;
                let cs = x.iter().map(|&v| (TAU * v).cos()).sum::<f64>() / n;
                -20.0 * (-0.2 * sq.sqrt()).exp() - cs.exp() + 20.0 + E
            }
            Self::Rosenbrock => x
                .windows(2)
                .map(|w| {
                    let (a, b) = (w[0], w[1]);
                    100.0 * (b - a * a).powi(2) + (1.0 - a).powi(2)
                })
                .sum(),
        }
    }

    /// Whether the function is defined for dimension `d`.
    pub fn supports_dim(&self, d: usize) -> bool {
        match self {
            Self::Matyas { .. } | Self::SchafferN2 => d == 2,
            Self::Rosenbrock => d >= 2,
            _ => d >= 1,
        }
    }

    /// The dimensions the function supports, in words (for error messages).
    pub fn dim_rule(&self) -> &'static str {
        match self {
            Self::Matyas { .. } | Self::SchafferN2 => "exactly 2",
            Self::Rosenbrock => "at least 2",
            _ => "at least 1",
        }
    }
}
