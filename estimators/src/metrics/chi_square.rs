//! χ² quantiles through an exact inverse of the regularised lower incomplete gamma function, for
//! the NEES consistency band of docs/estimators.md#metrics.
//!
//! `P(a, x)` is evaluated by its power series for `x < a + 1` and by Lentz's continued fraction
//! for the complement otherwise (Numerical Recipes §6.2), with `ln Γ` from the Lanczos
//! approximation (g = 7, 9 terms; relative error below 1e-15). The quantile is found by Newton's
//! method on `P(k/2, x/2) = p`, safeguarded by bisection, from a Wilson–Hilferty start.

use swarmslam_core::Real;

/// `ln Γ(x)` for `x > 0` (Lanczos).
pub fn ln_gamma(x: Real) -> Real {
    const G: Real = 7.0;
    const C: [Real; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection: Γ(x) Γ(1 − x) = π / sin(πx).
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, &c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as Real);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularised lower incomplete gamma function `P(a, x) = γ(a, x) / Γ(a)`, `a > 0`, `x ≥ 0`.
pub fn regularised_gamma_p(a: Real, x: Real) -> Real {
    if x <= 0.0 {
        return 0.0;
    }
    let ln_pre = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..10_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (sum.ln() + ln_pre).exp().min(1.0)
    } else {
        // Q(a, x) by the modified Lentz continued fraction.
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as Real) * (i as Real - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let del = d * c;
            h *= del;
            if (del - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (1.0 - (ln_pre.exp() * h)).max(0.0)
    }
}

/// The χ² CDF with `dof` degrees of freedom.
pub fn chi_square_cdf(x: Real, dof: Real) -> Real {
    regularised_gamma_p(0.5 * dof, 0.5 * x)
}

/// The `p`-quantile of the χ² distribution with `dof > 0` degrees of freedom, `0 < p < 1`
/// (NaN outside). Accurate to about 1e-12 relative.
pub fn chi_square_quantile(p: Real, dof: Real) -> Real {
    if !(p > 0.0 && p < 1.0 && dof > 0.0 && dof.is_finite()) {
        return Real::NAN;
    }
    // Wilson–Hilferty start, kept positive.
    let z = standard_normal_quantile(p);
    let h = 2.0 / (9.0 * dof);
    let mut x = (dof * (1.0 - h + z * h.sqrt()).powi(3)).max(1e-8 * dof);
    let (mut lo, mut hi) = (0.0, Real::INFINITY);
    let a = 0.5 * dof;
    for _ in 0..200 {
        let f = chi_square_cdf(x, dof) - p;
        if f > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        // Density of χ²: x^{a−1} e^{−x/2} / (2^a Γ(a)).
        let ln_pdf = (a - 1.0) * x.ln() - 0.5 * x - a * 2f64.ln() - ln_gamma(a);
        let step = f / ln_pdf.exp();
        let mut next = x - step;
        if !(next > lo && next < hi && next.is_finite()) {
            next = if hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                2.0 * x.max(1e-300)
            };
        }
        if (next - x).abs() <= 1e-14 * x.max(1e-300) {
            return next;
        }
        x = next;
    }
    x
}

/// The standard normal quantile by Acklam's rational approximation (relative error ≈ 1e-9): the
/// starting point of the χ² Newton iteration, and `amcl`'s KLD quantile `z_{1−δ}`.
pub(crate) fn standard_normal_quantile(p: Real) -> Real {
    const A: [Real; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [Real; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [Real; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [Real; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    let pl = 0.02425;
    if p < pl {
        let q = (-2.0 * p.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    } else if p <= 1.0 - pl {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        -standard_normal_quantile(1.0 - p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_and_cdf_known_values() {
        assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-13);
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-13);
        // χ²(2) CDF is 1 − e^{−x/2}.
        for x in [0.01, 0.5, 3.0, 20.0] {
            assert!((chi_square_cdf(x, 2.0) - (1.0 - (-0.5 * x).exp())).abs() < 1e-14);
        }
        // Round trip over a range of dof and probabilities.
        for dof in [1.0, 2.0, 3.0, 7.5, 60.0, 150.0, 1000.0] {
            for p in [1e-6, 0.025, 0.5, 0.975, 0.999_999] {
                let x = chi_square_quantile(p, dof);
                assert!(
                    (chi_square_cdf(x, dof) - p).abs() < 1e-12 * p.max(1e-3),
                    "{dof} {p}"
                );
            }
        }
        assert!(chi_square_quantile(1.0, 3.0).is_nan());
    }
}
