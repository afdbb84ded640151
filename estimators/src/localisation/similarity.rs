//! The scan similarity `m(S, s)` of docs/estimators.md#reference-scans-and-similarity (D23): beam agreement with a rotation
//! search over beam shifts.

use serde::{Deserialize, Serialize};
use swarmslam_core::ScanLayout;

/// Parameters of the scan similarity (TOML keys as the field names).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimilarityParams {
    /// Constant agreement tolerance τ0, metres. Default: 0.2 (D23).
    pub tau0: f64,
    /// Range-proportional agreement tolerance τ1. Default: 0.02 (D23).
    pub tau1: f64,
    /// Largest heading difference searched, ψ_max, degrees. Default: 10 (D23).
    pub psi_max_deg: f64,
}

impl Default for SimilarityParams {
    fn default() -> Self {
        Self {
            tau0: 0.2,
            tau1: 0.02,
            psi_max_deg: 10.0,
        }
    }
}

impl SimilarityParams {
    /// Checks the parameters; returns the offending key and message.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if !(self.tau0.is_finite() && self.tau0 >= 0.0) {
            return Err(("tau0", format!("must be finite and ≥ 0, got {}", self.tau0)));
        }
        if !(self.tau1.is_finite() && self.tau1 >= 0.0) {
            return Err(("tau1", format!("must be finite and ≥ 0, got {}", self.tau1)));
        }
        if !(self.psi_max_deg.is_finite() && (0.0..=180.0).contains(&self.psi_max_deg)) {
            return Err((
                "psi_max_deg",
                format!("must be in [0, 180], got {}", self.psi_max_deg),
            ));
        }
        Ok(())
    }
}

/// The result of one similarity evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Similarity {
    /// `m(S, s) = max_Δ M_Δ / U_Δ ∈ [0, 1]`.
    pub m: f64,
    /// The maximising beam shift Δ* (ties → smallest |Δ|, then negative first); `ψ* = Δ* Δφ`.
    pub shift: i32,
}

/// The similarity kernel for one beam layout: `K_ψ` and whether the scanner covers 360°.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanMatcher {
    params: SimilarityParams,
    k_psi: i32,
    full_circle: bool,
    beams: usize,
    increment: f64,
}

impl ScanMatcher {
    /// The kernel for `layout`: `K_ψ = round(ψ_max / Δφ)`, capped at `B − 1`; a layout is a full
    /// circle when `|B Δφ − 2π| < Δφ / 2` (then beam indices wrap mod B).
    pub fn new(layout: &ScanLayout, params: SimilarityParams) -> Self {
        let inc = layout.angle_increment.abs();
        let b = layout.beams;
        let k = if inc > 0.0 {
            (params.psi_max_deg.to_radians() / inc).round() as i64
        } else {
            0
        };
        let k_psi = k.clamp(0, b.saturating_sub(1) as i64) as i32;
        let full_circle = inc > 0.0 && (b as f64 * inc - std::f64::consts::TAU).abs() < 0.5 * inc;
        Self {
            params,
            k_psi,
            full_circle,
            beams: b,
            increment: layout.angle_increment,
        }
    }

    /// `K_ψ`, the largest beam shift searched.
    pub fn k_psi(&self) -> i32 {
        self.k_psi
    }

    /// The parameters.
    pub fn params(&self) -> &SimilarityParams {
        &self.params
    }

    /// The heading offset `ψ* = Δ* Δφ` of a shift, radians.
    pub fn shift_angle(&self, shift: i32) -> f64 {
        f64::from(shift) * self.increment
    }

    /// `m(S, s)` of reference scan `reference` (S) and current scan `scan` (s), both of this
    /// layout's length (beams beyond the shorter one are ignored). A beam is valid iff its range is
    /// finite. Allocates nothing; O(B (2K_ψ + 1)).
    pub fn similarity(&self, reference: &[f64], scan: &[f64]) -> Similarity {
        let b = self.beams.min(reference.len()).min(scan.len());
        let mut best = Similarity { m: -1.0, shift: 0 };
        // Order 0, −1, +1, −2, +2, …: a strictly larger score is needed to replace the best, which
        // gives the tie rule (smallest |Δ|, then negative first).
        for step in 0..=(2 * self.k_psi) {
            let delta = if step == 0 {
                0
            } else if step % 2 == 1 {
                -(step + 1) / 2
            } else {
                step / 2
            };
            let m = self.score(reference, scan, b, delta);
            if m > best.m {
                best = Similarity { m, shift: delta };
            }
        }
        best.m = best.m.max(0.0);
        best
    }

    fn score(&self, reference: &[f64], scan: &[f64], b: usize, delta: i32) -> f64 {
        let (tau0, tau1) = (self.params.tau0, self.params.tau1);
        let (mut union, mut matched) = (0u32, 0u32);
        let mut pair = |s: f64, r: f64| {
            let (sv, rv) = (s.is_finite(), r.is_finite());
            if sv || rv {
                union += 1;
            }
            if sv && rv && (s - r).abs() <= tau0 + tau1 * s.min(r) {
                matched += 1;
            }
        };
        let d = delta as isize;
        if self.full_circle {
            let bi = b as isize;
            for (j, &s) in scan[..b].iter().enumerate() {
                let k = (j as isize + d).rem_euclid(bi) as usize;
                pair(s, reference[k]);
            }
        } else {
            let lo = (-d).max(0) as usize;
            let hi = ((b as isize) - d.max(0)).max(0) as usize;
            for j in lo..hi.max(lo) {
                pair(scan[j], reference[(j as isize + d) as usize]);
            }
        }
        if union == 0 {
            0.0
        } else {
            f64::from(matched) / f64::from(union)
        }
    }
}
