//! The physical trot's errors against the docs/models.md#quadruped slip-model bands (the kinematic
//! model's table, [`swarmslam_sim::robot::TrotSlip`]): under-travel, gait sway and yaw wobble and
//! heading drift in turns come out of the feet's dynamics, not out of drawn velocity errors.

mod trot;

use swarmslam_core::wrap_angle;
use swarmslam_sim::robot::TrotSlip;
use trot::{drive, mean_sd, oscillation, step_figures, trace};

/// Band amplitudes of the sway A_y (metres) and yaw wobble A_ψ (radians) (docs/models.md#quadruped).
const SWAY: f64 = 0.01;
const WOBBLE: f64 = 1.5 * std::f64::consts::PI / 180.0;

/// Per-step figures and oscillation amplitudes of straight 30 s trots at 0.5 m/s over `seeds`,
/// sampled every physics step, from t = 2 s: (mean under-travel, σ of the slip factor per 0.1 s,
/// σ of the lateral velocity per 0.1 s, sway amplitude, wobble amplitude).
fn straight(seeds: std::ops::Range<u64>, extra: &str) -> [f64; 5] {
    let (mut factors, mut lateral, mut sway, mut wobble) = (vec![], vec![], vec![], vec![]);
    for seed in seeds {
        let t = trace(&mut drive("physics", seed, (0.5, 0.0), 30.0, 0.01, extra));
        for [s, lat, _] in step_figures(&t, (0.5, 0.0), 200, 10) {
            factors.push(s);
            lateral.push(lat);
        }
        let (a_y, a_psi) = oscillation(&t, 0.5, 200);
        sway.push(a_y);
        wobble.push(a_psi);
    }
    let (s_mean, s_sd) = mean_sd(&factors);
    [
        1.0 - s_mean,
        s_sd,
        mean_sd(&lateral).1,
        mean_sd(&sway).0,
        mean_sd(&wobble).0,
    ]
}

/// Measured over 4 seeds (docs/models.md#quadruped): mean under-travel 2.6 % (band μ_s = 2 %),
/// slip-factor σ 0.057 per 0.1 s step (band σ_s = 0.05), sway amplitude 9.8 mm (band A_y = 10 mm),
/// wobble 1.50° (band A_ψ = 1.5°). Required: under-travel within [½, 2]× μ_s, σ_s within
/// [½, 2]×, and each amplitude within [½, 2]× its band.
#[test]
fn straight_trot_under_travels_sways_and_wobbles_within_the_bands() {
    let band = TrotSlip::default();
    let [under, sigma_s, _, sway, wobble] = straight(0..4, "");
    let within = |x: f64, b: f64| (0.5 * b..=2.0 * b).contains(&x);
    assert!(within(under, band.mu_s), "under-travel {under}");
    assert!(within(sigma_s, band.sigma_s), "σ_s {sigma_s}");
    assert!(within(sway, SWAY), "sway {sway} m");
    assert!(within(wobble, WOBBLE), "wobble {} deg", wobble.to_degrees());
}

/// No drawn velocity error is needed for them: with no foot-placement error the trot makes no
/// random draws (two seeds give the same truth) and still under-travels by 1–4 % (measured 2.7 %),
/// sways and wobbles within [½, 2]× the bands (9.8 mm, 1.50°).
#[test]
fn the_errors_emerge_without_placement_noise() {
    let quiet = "stride_noise = 0.0";
    let [under, _, _, sway, wobble] = straight(0..1, quiet);
    assert!((0.01..0.04).contains(&under), "under-travel {under}");
    assert!((0.5 * SWAY..2.0 * SWAY).contains(&sway), "sway {sway} m");
    assert!(
        (0.5 * WOBBLE..2.0 * WOBBLE).contains(&wobble),
        "wobble {wobble} rad"
    );
    let a = trace(&mut drive("physics", 1, (0.5, 0.0), 5.0, 0.1, quiet));
    let b = trace(&mut drive("physics", 2, (0.5, 0.0), 5.0, 0.1, quiet));
    assert_eq!(a.truth, b.truth);
}

/// Final heading error (degrees) of the 20 s turn (v = 0.5 m/s, ω = 0.2 rad/s: 229°).
fn turn_heading_error(truth: &str, seed: u64, extra: &str) -> f64 {
    let t = trace(&mut drive(truth, seed, (0.5, 0.2), 20.0, 0.1, extra));
    wrap_angle(t.truth.last().unwrap().theta - t.truth[0].theta - 4.0).to_degrees()
}

/// Heading drift in turns. The band: the kinematic slip model on the same turn over 100 seeds at
/// the 0.1 s control step (measured σ 2.6°, wobble and slip events included). The physical trot
/// over 32 seeds has a systematic heading lag within 2 σ of the band (measured mean −2.0°: the
/// stance legs lag the commanded rotation, which restarts from the body's heading at every
/// touchdown) and a spread of [½, 2]× σ (measured 2.4°, from the placement errors). With no
/// placement error the drift is the systematic part alone, a heading loss of 0.5–6° (measured
/// 2.2°), where a trot pushed to the commanded yaw rate would turn exactly.
#[test]
fn turns_drift_in_heading_within_the_slip_model_band() {
    let kin: Vec<f64> = (0..100)
        .map(|seed| turn_heading_error("kinematic", seed, ""))
        .collect();
    let (_, k_sd) = mean_sd(&kin);
    let phy: Vec<f64> = (100..132)
        .map(|seed| turn_heading_error("physics", seed, ""))
        .collect();
    let (p_mean, p_sd) = mean_sd(&phy);
    assert!(
        p_mean.abs() < 2.0 * k_sd,
        "physics mean {p_mean}° vs kinematic σ {k_sd}°"
    );
    assert!(
        (0.5 * k_sd..2.0 * k_sd).contains(&p_sd),
        "physics σ {p_sd}° vs kinematic σ {k_sd}°"
    );
    let quiet = turn_heading_error("physics", 1, "stride_noise = 0.0");
    assert!((-6.0..-0.5).contains(&quiet), "{quiet}°");
}
