//! Particle weights, N_eff and the resamplers (docs/estimators.md#particle-weights-and-resampling, docs/estimators.md#numerics-truth-separation-and-timing unit checks).

mod proptest_seed;

use proptest::prelude::*;
use rand::Rng;
use swarmslam_core::stream_rng;
use swarmslam_estimators::particle::{LogWeights, Resampler, effective_sample_size};

#[test]
fn neff_is_n_for_uniform_and_one_for_a_single_nonzero_weight() {
    let mut w = LogWeights::uniform(50);
    assert!((w.normalise() - 50.0).abs() < 1e-9);
    w.log_mut().fill(f64::NEG_INFINITY);
    w.log_mut()[17] = -3.0;
    assert!((w.normalise() - 1.0).abs() < 1e-12);
    assert_eq!(w.argmax(), 17);
    assert_eq!(effective_sample_size(&[0.25; 4]), 4.0);
}

/// Mean copy counts over many resamplings equal `N w̃_i` (Monte Carlo, 4σ tolerance).
fn check_expected_counts(resampler: Resampler) {
    let weights = [0.05, 0.3, 0.0, 0.15, 0.01, 0.49];
    let n = weights.len();
    let trials = 20_000;
    let mut rng = stream_rng(3, "resampling-test");
    let mut counts = vec![0usize; n];
    let mut sq = vec![0.0; n];
    let mut out = Vec::new();
    for _ in 0..trials {
        resampler.resample(&weights, &mut rng, &mut out);
        assert_eq!(out.len(), n);
        let mut c = vec![0usize; n];
        for &i in &out {
            c[i] += 1;
        }
        for i in 0..n {
            counts[i] += c[i];
            sq[i] += (c[i] * c[i]) as f64;
        }
        if resampler == Resampler::Systematic {
            // Low variance: each count is ⌊N w⌋ or ⌈N w⌉.
            for i in 0..n {
                let e = n as f64 * weights[i];
                assert!(
                    c[i] as f64 >= e.floor() && c[i] as f64 <= e.ceil(),
                    "{i}: {}",
                    c[i]
                );
            }
        }
    }
    for i in 0..n {
        let mean = counts[i] as f64 / trials as f64;
        let var = sq[i] / trials as f64 - mean * mean;
        let se = (var / trials as f64).sqrt().max(1e-12);
        let expected = n as f64 * weights[i];
        assert!(
            (mean - expected).abs() <= 4.0 * se + 1e-9,
            "{resampler:?} particle {i}: mean {mean} vs {expected} (se {se})"
        );
    }
    assert_eq!(counts[2], 0, "a zero weight is never selected");
}

#[test]
fn systematic_copy_counts_equal_n_w_in_expectation() {
    check_expected_counts(Resampler::Systematic);
}

#[test]
fn stratified_copy_counts_equal_n_w_in_expectation() {
    check_expected_counts(Resampler::Stratified);
}

proptest! {
    #![proptest_config(proptest_seed::config(64))]

    #[test]
    fn normalised_weights_sum_to_one_and_resampling_stays_in_range(
        logs in proptest::collection::vec(prop_oneof![
            -1e300f64..1e300,
            Just(f64::NEG_INFINITY),
            Just(f64::NAN),
            -50.0f64..50.0,
        ], 1..40),
        seed in 0u64..1000,
    ) {
        let mut w = LogWeights::uniform(logs.len());
        w.log_mut().copy_from_slice(&logs);
        let neff = w.normalise();
        let s: f64 = w.normalised().iter().sum();
        prop_assert!((s - 1.0).abs() < 1e-9, "sum {s}");
        prop_assert!(neff >= 1.0 - 1e-9 && neff <= logs.len() as f64 + 1e-9);
        prop_assert!(w.normalised().iter().all(|x| x.is_finite() && *x >= 0.0));
        let mut rng = stream_rng(seed, "prop");
        let mut out = Vec::new();
        for r in [Resampler::Systematic, Resampler::Stratified] {
            r.resample(w.normalised(), &mut rng, &mut out);
            prop_assert_eq!(out.len(), logs.len());
            prop_assert!(out.iter().all(|&i| i < logs.len() && w.normalised()[i] > 0.0));
            prop_assert!(out.windows(2).all(|p| p[0] <= p[1]));
        }
        let _ = rng.random::<u8>();
    }
}
