//! `mcl` (docs/estimators.md#mcl) on a synthetic loop with a reference database.

mod mcl_support;

use mcl_support::{Round, database, frames, lidar_360, loop_length, loop_world, route_pose};
use std::sync::Arc;
use swarmslam_core::{MotionModel, Pose2};
use swarmslam_estimators::localisation::{Mcl, MclConfig};
use swarmslam_estimators::{
    ControlNoise, Estimator, EstimatorConfig, EstimatorContext, EstimatorError,
};

/// The test round: 0.6 m/s with a ±0.3 m weave, 10 Hz controls, a scan per second.
pub fn truth(t: usize) -> Pose2 {
    let s = 0.06 * t as f64;
    route_pose(s, 0.3 * (std::f64::consts::TAU * s / 20.0).sin())
}

fn context(seed: u64) -> EstimatorContext {
    let world = loop_world();
    let layout = lidar_360();
    EstimatorContext {
        lidar_layout: Some(layout.clone()),
        reference_db: Some(Arc::new(database(&world, &layout, 1.0, 11))),
        control_noise: ControlNoise {
            sigma_v: 0.05,
            k_v: 0.1,
            sigma_w: 0.02,
            k_w: 0.1,
            k_wv: 0.0,
        },
        id: "mcl".into(),
        ..EstimatorContext::new(truth(0), MotionModel::Unicycle, 0.1, seed)
    }
}

fn run(cfg: &str, seed: u64, steps: usize) -> (Vec<f64>, Vec<u64>, Vec<Pose2>) {
    let ctx = context(seed);
    let cfg: EstimatorConfig = toml::from_str(cfg).unwrap();
    let mut est = cfg.build(&ctx).unwrap();
    let world = loop_world();
    let round = Round {
        steps,
        dt: 0.1,
        scan_every: 10,
        sigma: 0.03,
        seed: 100 + seed,
    };
    let (fr, poses) = frames(&world, &lidar_360(), &truth, round);
    let (mut err, mut evals, mut est_poses) = (Vec::new(), Vec::new(), Vec::new());
    for (f, p) in fr.iter().zip(&poses) {
        est.step(f);
        if f.lidar.is_some() {
            let e = est.pose().pose;
            err.push((e.x - p.x).hypot(e.y - p.y));
            evals.push(est.diagnostics().evaluations);
            est_poses.push(e);
        }
    }
    (err, evals, est_poses)
}

#[test]
fn mcl_random_walk_tracks_the_loop_after_global_localisation() {
    // With `motion = "odometry"` the filter on this synthetic loop often locks onto a cloud
    // moving backwards (N = 300, seeds 1–5: in 3 of 5 runs every particle has the reversed
    // heading by the 11th scan and the error then grows to 50–80 m). Not a coding error but the
    // docs/estimators.md#mcl design (D22, D23): the weight ignores the heading, the global start leaves only a
    // handful of distinct particles near the truth after the first resampling, and their copies
    // share their headings (the odometry noise never re-diversifies them), so nothing can
    // correct a wrong heading once the right one has died out. The tracking bound is therefore
    // stated for the no-odometry variant, whose headings come from the rotation search; see
    // `augmented_mcl_recovers_from_a_kidnap_that_plain_mcl_does_not` for the optional remedy.
    let steps = (loop_length() / 0.06) as usize; // one loop, 213 scans
    let (err, evals, _) = run(
        "kind = \"mcl\"\nn_particles = 300\nmotion = \"random_walk\"",
        1,
        steps,
    );
    let tail = &err[20..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let worst = tail.iter().copied().fold(0.0, f64::max);
    assert!(err[0] > 10.0, "global start: first error {:.1} m", err[0]);
    assert!(mean < 2.5, "mean error after 20 scans {mean:.2} m");
    assert!(worst < 6.0, "worst error after 20 scans {worst:.2} m");
    // Evaluations = distinct nearest references, at most N and at most R.
    assert!(evals.iter().all(|&e| (1..=128).contains(&e)), "{evals:?}");
    assert!(
        evals[0] > 50,
        "global start touches many references: {}",
        evals[0]
    );
}

/// The truth of the kidnap round: the test round, then at step 600 (scan 60) a jump 60 m ahead
/// along the loop.
fn kidnapped_truth(t: usize) -> Pose2 {
    let s = 0.06 * t as f64 + if t >= 600 { 60.0 } else { 0.0 };
    route_pose(s, 0.3 * (std::f64::consts::TAU * s / 20.0).sin())
}

/// Mean position error over the last 30 scans of the kidnap round and the total number of
/// injected particles.
fn kidnap_run(augmented: bool, seed: u64) -> (f64, usize) {
    let ctx = context(seed);
    let cfg = MclConfig {
        n_particles: 300,
        augmented,
        ..Default::default()
    };
    let mut est = Mcl::new(&cfg, &ctx).unwrap();
    let round = Round {
        steps: 1500,
        dt: 0.1,
        scan_every: 10,
        sigma: 0.03,
        seed: 100 + seed,
    };
    let (fr, poses) = frames(&loop_world(), &lidar_360(), &kidnapped_truth, round);
    let (mut errs, mut injected) = (Vec::new(), 0);
    for (k, (f, p)) in fr.iter().zip(&poses).enumerate() {
        if k + 1 == 600 {
            continue; // the frame across the jump would carry a 60 m control
        }
        est.step(f);
        if f.lidar.is_some() {
            let e = est.pose().pose;
            errs.push((e.x - p.x).hypot(e.y - p.y));
            injected += est.injected();
        }
    }
    let tail = &errs[errs.len() - 30..];
    (tail.iter().sum::<f64>() / 30.0, injected)
}

/// Augmented MCL (*Probabilistic Robotics* Table 8.3, docs/estimators.md#mcl's optional `augmented`) against the
/// plain filter, odometry motion, N = 300, after a kidnap at scan 60 (5 seeds, 150 scans).
/// Measured mean error over the last 30 scans: plain 25.3, 22.3, 35.3, 23.3, 43.7 m (mean 30);
/// augmented 0.1, 2.6, 1.4, 27.7, 11.2 m (mean 8.6). Random injection also re-seeds the headings,
/// which is what rescues the odometry variant from the reversed-heading lock described above.
#[test]
fn augmented_mcl_recovers_from_a_kidnap_that_plain_mcl_does_not() {
    let (mut plain, mut aug) = (0.0, 0.0);
    for seed in 1..=5 {
        let (e, n) = kidnap_run(false, seed);
        assert_eq!(n, 0, "plain MCL never injects");
        plain += e / 5.0;
        let (e, n) = kidnap_run(true, seed);
        assert!(n > 0, "seed {seed}: augmented MCL injected nothing");
        aug += e / 5.0;
    }
    assert!(plain > 15.0, "plain MCL does not recover: {plain:.1} m");
    assert!(
        aug < 0.5 * plain,
        "augmented {aug:.1} m vs plain {plain:.1} m"
    );
}

#[test]
fn same_seed_same_run_different_seed_different_run() {
    let a = run("kind = \"mcl\"", 3, 200);
    let b = run("kind = \"mcl\"", 3, 200);
    let c = run("kind = \"mcl\"", 4, 200);
    assert_eq!(a.2, b.2);
    assert_ne!(a.2, c.2);
}

#[test]
fn mcl_needs_a_lidar_and_a_database_and_checks_its_keys() {
    let cfg: EstimatorConfig = toml::from_str("kind = \"mcl\"").unwrap();
    let no_db = EstimatorContext {
        reference_db: None,
        ..context(1)
    };
    assert!(matches!(
        cfg.build(&no_db).err(),
        Some(EstimatorError::MissingSensor { .. })
    ));
    let no_lidar = EstimatorContext {
        lidar_layout: None,
        ..context(1)
    };
    assert!(matches!(
        cfg.build(&no_lidar).err(),
        Some(EstimatorError::MissingSensor { .. })
    ));
    let cfg: EstimatorConfig = toml::from_str("kind = \"mcl\"\nn_particles = 0").unwrap();
    let e = cfg.validate().unwrap_err();
    assert!(e.to_string().starts_with("n_particles"), "{e}");
    assert!(toml::from_str::<EstimatorConfig>("kind = \"mcl\"\nparticles = 3").is_err());
    let cfg: EstimatorConfig =
        toml::from_str("kind = \"mcl\"\naugmented = true\nalpha_slow = 0.2\nalpha_fast = 0.1")
            .unwrap();
    let e = cfg.validate().unwrap_err();
    assert!(e.to_string().starts_with("alpha_slow"), "{e}");
}
