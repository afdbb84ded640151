//! Log-domain particle weights, log-sum-exp normalisation, `N_eff` and weight collapse (docs/estimators.md#particle-weights-and-resampling).

use swarmslam_core::Real;

/// `log Σ_i exp(ℓ_i)`, computed stably by factoring out the maximum.
///
/// NaN entries count as `−∞`. Returns `−∞` for an empty slice or when every entry is `−∞`/NaN, and
/// `+∞` if any entry is `+∞`.
pub fn log_sum_exp(log_weights: &[Real]) -> Real {
    let max = log_weights
        .iter()
        .copied()
        .filter(|l| !l.is_nan())
        .fold(Real::NEG_INFINITY, Real::max);
    if !max.is_finite() {
        return max;
    }
    let sum: Real = log_weights
        .iter()
        .filter(|l| !l.is_nan())
        .map(|&l| (l - max).exp())
        .sum();
    max + sum.ln()
}

/// Effective sample size `N_eff = 1 / Σ_i w̃_i²` of normalised weights; it lies in `[1, N]`.
///
/// Returns 0 for an empty slice.
pub fn effective_sample_size(normalised: &[Real]) -> Real {
    let s: Real = normalised.iter().map(|w| w * w).sum();
    if s > 0.0 { 1.0 / s } else { 0.0 }
}

/// The log weights `ℓ_i = log w_i` of a particle set with their normalised linear weights.
///
/// Estimators add log-likelihood terms to [`Self::log_mut`] and then call [`Self::normalise`], which
/// recomputes the linear weights `w̃_i = exp(ℓ_i − L) / Σ_k exp(ℓ_k − L)` (`L = max ℓ`) and shifts the
/// log weights to `ℓ_i ← log w̃_i`, so they never drift towards under- or overflow.
#[derive(Clone, Debug, PartialEq)]
pub struct LogWeights {
    log: Vec<Real>,
    norm: Vec<Real>,
    neff: Real,
    collapse_events: u64,
}

impl LogWeights {
    /// `n` equal weights, `ℓ_i = −log n`.
    pub fn uniform(n: usize) -> Self {
        let mut w = Self {
            log: vec![0.0; n],
            norm: vec![0.0; n],
            neff: 0.0,
            collapse_events: 0,
        };
        w.reset_uniform();
        w
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.log.len()
    }

    /// True if there are no particles.
    pub fn is_empty(&self) -> bool {
        self.log.is_empty()
    }

    /// The log weights, to add log-likelihood terms to. Call [`Self::normalise`] afterwards.
    pub fn log_mut(&mut self) -> &mut [Real] {
        &mut self.log
    }

    /// The log weights (normalised after [`Self::normalise`]).
    pub fn log(&self) -> &[Real] {
        &self.log
    }

    /// The normalised linear weights as of the last [`Self::normalise`] or reset.
    pub fn normalised(&self) -> &[Real] {
        &self.norm
    }

    /// `N_eff` as of the last [`Self::normalise`] or reset.
    pub fn neff(&self) -> Real {
        self.neff
    }

    /// How often the weights collapsed (every `ℓ_i` was `−∞` or NaN) and were reset to uniform.
    pub fn collapse_events(&self) -> u64 {
        self.collapse_events
    }

    /// Resets every weight to `1/n` (after resampling).
    pub fn reset_uniform(&mut self) {
        let n = self.log.len();
        let l = -(n as Real).ln();
        self.log.fill(l);
        self.norm.fill(1.0 / n as Real);
        self.neff = n as Real;
    }

    /// Normalises with log-sum-exp and updates `N_eff`; returns `N_eff`.
    ///
    /// NaN log weights count as `−∞` (the particle is dropped). If every weight is `−∞`/NaN the set
    /// has collapsed: the weights are reset to uniform and [`Self::collapse_events`] goes up by one
    /// (docs/estimators.md#particle-weights-and-resampling). If some log weights are `+∞` (a degenerate density), they share the weight equally.
    pub fn normalise(&mut self) -> Real {
        for l in &mut self.log {
            if l.is_nan() {
                *l = Real::NEG_INFINITY;
            }
        }
        let max = self.log.iter().copied().fold(Real::NEG_INFINITY, Real::max);
        if max == Real::NEG_INFINITY || max.is_nan() {
            self.collapse_events += 1;
            self.reset_uniform();
            return self.neff;
        }
        if max == Real::INFINITY {
            let k = self.log.iter().filter(|&&l| l == Real::INFINITY).count() as Real;
            for (l, w) in self.log.iter_mut().zip(&mut self.norm) {
                *w = if *l == Real::INFINITY { 1.0 / k } else { 0.0 };
                *l = w.ln();
            }
        } else {
            // w̃_i = exp(ℓ_i − L) / Σ exp(ℓ_k − L), from the same differences, so the weights sum
            // to 1 to rounding even when |ℓ| is huge and ℓ_i − L carries an absolute error.
            let mut sum = 0.0;
            for (l, w) in self.log.iter().zip(&mut self.norm) {
                *w = (l - max).exp();
                sum += *w;
            }
            for (l, w) in self.log.iter_mut().zip(&mut self.norm) {
                *w /= sum;
                *l = w.ln();
            }
        }
        self.neff = effective_sample_size(&self.norm);
        self.neff
    }

    /// Index of the highest normalised weight (the first one on ties).
    pub fn argmax(&self) -> usize {
        let mut best = 0;
        for (i, &w) in self.norm.iter().enumerate() {
            if w > self.norm[best] {
                best = i;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalise_is_stable_for_huge_log_weights() {
        let mut w = LogWeights::uniform(3);
        w.log_mut()
            .copy_from_slice(&[-1e6, -1e6 + 2f64.ln(), Real::NAN]);
        let neff = w.normalise();
        let n = w.normalised();
        assert!((n[0] - 1.0 / 3.0).abs() < 1e-9 && (n[1] - 2.0 / 3.0).abs() < 1e-9);
        assert_eq!(n[2], 0.0);
        assert!((neff - 1.0 / (1.0 / 9.0 + 4.0 / 9.0)).abs() < 1e-8);
        assert_eq!(w.collapse_events(), 0);
    }

    #[test]
    fn collapse_resets_to_uniform_and_counts() {
        let mut w = LogWeights::uniform(4);
        w.log_mut().fill(Real::NEG_INFINITY);
        w.log_mut()[1] = Real::NAN;
        assert_eq!(w.normalise(), 4.0);
        assert_eq!(w.collapse_events(), 1);
        assert!(w.normalised().iter().all(|&x| x == 0.25));
    }
}
