//! The trotting quadruped: odometry drift on a turn against the §1.3.3 slip model, and the feet's
//! friction limit.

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

/// The band: the §1.3.3 kinematic truth (its table defaults) driven by the same command sequence
/// over 200 seeds gives the reference distribution of the final drift (odometry noise
/// σ_v = σ_ω = 0.05 included in both); its 5–95 % range was 0.09–0.62 m, median 0.32 m. The
/// physics quadruped (foot forces limited by μN, per-stride foot-placement error, same sway and
/// odometry noise) over 20 seeds must have its median within ×0.5–×2.5 of the kinematic median
/// and its whole 5–95 % range inside [kinematic p5 / 3, 3 × kinematic p95]. (Measured: physics
/// median ≈ 0.42 m, 5–95 % 0.14–1.11 m; the physics drifts more in heading, the rigid fit of two
/// misplaced feet turning the base by ≈ 0.9° per stride, and less in length, having no mean
/// under-travel.)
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

/// Without foot-placement error, gait oscillation and odometry noise the physical trot tracks the
/// commands: the only drift left is the start-up, where the stance feet need more than μN to reach 0.5 m/s at once and
/// slip (the base reaches the speed at ≈ μ g, under-travelling by about v²/(2μg) ≈ 2.5 cm).
#[test]
fn quadruped_without_noise_drifts_only_by_its_start_up_slip() {
    let extra = "stride_noise = 0.0\nsway = 0.0\nyaw_wobble_deg = 0.0\n\
                 [sensors.odometry]\nsigma_v = 0.0\nsigma_w = 0.0";
    let mut s = turn_sim("physics", 1, extra);
    let drift = final_drift(&mut s);
    assert!((0.01..0.05).contains(&drift), "{drift}");
    let Drive::Quadruped(q) = s.robot().drive() else {
        panic!()
    };
    let slips = q.slip_steps();
    assert!((1..=30).contains(&slips), "{slips} slipping physics steps");
}
