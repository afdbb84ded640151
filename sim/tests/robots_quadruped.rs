//! The trotting quadruped: odometry drift on a turn against the docs/models.md#quadruped slip model, and the
//! reduced model (`enabled = false`).

use swarmslam_core::MotionModel;
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Drive, Simulation};

/// A 20 s turn (v = 0.5 m/s, ω = 0.2 rad/s: 229° on a 2.5 m radius) in the open P1 block.
fn turn_sim(truth: &str, seed: u64, extra: &str) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        max_time = 20.0
        [start]
        position = [10.0, 7.5]
        [robot]
        kind = "quadruped"
        {extra}
        [world]
        kind = "pipeline_district"
        layout = "open"
        [route]
        kind = "script"
        segments = [{{ duration = 20.0, v = 0.5, w = 0.2 }}]
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, seed).unwrap()
}

/// Final distance (m) between the odometry-integrated pose (midpoint unicycle from the shared
/// initial pose) and the true sensor pose after the turn.
fn final_drift(s: &mut Simulation) -> f64 {
    let mut dr = s.initial_pose();
    loop {
        let done = s.step(None).is_terminal();
        let f = s.frame();
        dr = MotionModel::Unicycle.predict(&dr, &f.control, f.dt);
        if done {
            break;
        }
    }
    assert_eq!(s.step_index(), 200);
    (dr.position() - s.truth().position()).norm()
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

/// The band: the docs/models.md#quadruped kinematic truth (its table defaults) driven by the same command sequence
/// over 200 seeds gives the reference distribution of the final drift of its odometry, the
/// commanded strides (odometry noise σ_v = σ_ω = 0.05 included); its 5–95 % range was
/// 0.09–0.62 m, median 0.32 m. The physics quadruped (driven through its feet, its odometry the
/// leg kinematics with the same noise) over 20 seeds must have its median within ×0.5–×2.5 of the
/// kinematic median and its whole 5–95 % range inside [kinematic p5 / 3, 3 × kinematic p95].
/// (Measured: physics median 0.30 m, 5–95 % 0.10–0.40 m: the leg odometry sees the base's
/// under-travel and heading lag, which the commanded strides do not, so what is left is mostly the
/// odometry noise and the sideways motion a unicycle report cannot carry.)
#[test]
fn quadruped_odometry_drift_on_a_turn_matches_the_slip_model_band() {
    let mut kin: Vec<f64> = (0..200)
        .map(|seed| final_drift(&mut turn_sim("kinematic", seed, "")))
        .collect();
    let mut phy: Vec<f64> = (1000..1020)
        .map(|seed| final_drift(&mut turn_sim("physics", seed, "")))
        .collect();
    let (k5, k50, k95) = (
        quantile(&mut kin, 0.05),
        quantile(&mut kin, 0.5),
        quantile(&mut kin, 0.95),
    );
    let (p5, p50, p95) = (
        quantile(&mut phy, 0.05),
        quantile(&mut phy, 0.5),
        quantile(&mut phy, 0.95),
    );
    assert!(k5 > 0.02 && k95 < 2.0, "kinematic band {k5}..{k95}");
    assert!(
        (0.5 * k50..=2.5 * k50).contains(&p50),
        "physics median {p50} vs kinematic {k50}"
    );
    assert!(
        p5 >= k5 / 3.0 && p95 <= 3.0 * k95,
        "physics {p5}..{p95} vs kinematic {k5}..{k95}"
    );
}

/// Without foot-placement error and odometry noise the leg odometry tracks the physical trot
/// through the turn, no foot slipping (the stance legs accelerate the base from rest gradually):
/// its drift stays under 20 cm (measured 13 cm), what is left being the base's sideways motion
/// (sway, and crabbing in the turn), which a unicycle `(v, ω)` report cannot carry.
#[test]
fn quadruped_without_noise_leg_odometry_tracks_the_turn() {
    let extra = "stride_noise = 0.0\n[sensors.odometry]\nsigma_v = 0.0\nsigma_w = 0.0";
    let mut s = turn_sim("physics", 1, extra);
    let drift = final_drift(&mut s);
    assert!(drift < 0.2, "{drift}");
    let Drive::Quadruped(q) = s.robot().drive() else {
        panic!()
    };
    let slips = q.slip_steps();
    assert_eq!(slips, 0, "{slips} slipping physics steps");
}

/// The reduced model's truth after each step of a turn, against the docs/models.md#unicycle-and-differential-drive midpoint unicycle of
/// the applied commands from the previous truth: returns the largest position and heading
/// deviation over steps `from..`, and the odometry errors `(v_o − v_c, ω_o − ω_c)` of every step.
fn unicycle_deviation(s: &mut Simulation, from: u64) -> (f64, f64, Vec<(f64, f64)>) {
    let (mut dp, mut dth, mut odo) = (0.0_f64, 0.0_f64, Vec::new());
    loop {
        let before = s.truth();
        let k = s.step_index();
        let done = s.step(None).is_terminal();
        let u = s.robot().last_command();
        let f = s.frame();
        odo.push((f.control.v - u.v, f.control.w - u.w));
        if k >= from {
            let want = MotionModel::Unicycle.predict(&before, &u, f.dt);
            dp = dp.max((want.position() - s.truth().position()).norm());
            dth = dth.max(swarmslam_core::wrap_angle(want.theta - s.truth().theta).abs());
        }
        if done {
            break;
        }
    }
    (dp, dth, odo)
}

/// `enabled = false` (docs/models.md#quadruped: "reduces this model to docs/models.md#unicycle-and-differential-drive with the odometry noise above").
/// Kinematic truth: every step is exactly the midpoint unicycle of the command, while the full
/// model (same seed) departs from it by its slip. Physics truth: once the start-up is over
/// (t ≥ 1 s), each 0.1 s step follows the unicycle within 0.5 mm and 0.001° (measured 0.09 mm,
/// 7e-5°: the physics integrates the same motion in ten 0.01 s steps; the full model departs by
/// 14 mm), with no sway, the same truth for any seed
/// (no actuator draws), and the odometry error is the `[sensors.odometry]` noise, σ = 0.05.
#[test]
fn disabled_quadruped_moves_as_the_unicycle_with_odometry_noise() {
    let (dp, dth, _) = unicycle_deviation(&mut turn_sim("kinematic", 4, "enabled = false"), 0);
    assert!(dp < 1e-12 && dth < 1e-12, "{dp} m, {dth} rad");
    let (dp, _, _) = unicycle_deviation(&mut turn_sim("kinematic", 4, ""), 0);
    assert!(dp > 1e-3, "the full model slips: {dp} m");

    let mut a = turn_sim("physics", 5, "enabled = false");
    let (dp, dth, odo) = unicycle_deviation(&mut a, 10);
    assert!(dp < 5e-4 && dth < 2e-5, "{dp} m, {dth} rad");
    let mut b = turn_sim("physics", 6, "enabled = false");
    while !b.step(None).is_terminal() {}
    assert_eq!(a.truth(), b.truth(), "no random draws in the reduced truth");
    let rms = |e: &dyn Fn(&(f64, f64)) -> f64| {
        (odo.iter().map(|o| e(o).powi(2)).sum::<f64>() / odo.len() as f64).sqrt()
    };
    let (sd_v, sd_w) = (rms(&|o| o.0), rms(&|o| o.1));
    assert!((0.04..0.06).contains(&sd_v), "σ_v = {sd_v}");
    assert!((0.04..0.06).contains(&sd_w), "σ_w = {sd_w}");
    // The full physical model on the same turn does not follow the unicycle this closely.
    let (dp, _, _) = unicycle_deviation(&mut turn_sim("physics", 5, ""), 10);
    assert!(dp > 5e-3, "full model {dp} m");
}
