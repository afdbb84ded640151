//! `dpso_tracker` (docs/estimators.md#dpso_tracker) on a synthetic loop with a reference database: tracking,
//! kidnap recovery, evaluation counting, determinism.

mod mcl_support;

use mcl_support::{Round, database, frames, lidar_360, loop_length, loop_world, route_pose};
use std::sync::Arc;
use swarmslam_core::{MotionModel, Pose2};
use swarmslam_estimators::localisation::{DpsoConfig, DpsoTracker, ReferenceDb, TrackerMode};
use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorContext, EstimatorError};

/// Speed 0.6 m/s, ±0.3 m weave; from control step `kidnap` on, the truth is half a loop ahead.
fn truth(t: usize, kidnap: Option<usize>) -> Pose2 {
    let mut s = 0.06 * t as f64;
    if kidnap.is_some_and(|k| t >= k) {
        s += 0.5 * loop_length();
    }
    route_pose(s, 0.3 * (std::f64::consts::TAU * s / 20.0).sin())
}

fn db() -> Arc<ReferenceDb> {
    Arc::new(database(&loop_world(), &lidar_360(), 1.0, 11))
}

fn context(db: &Arc<ReferenceDb>, seed: u64) -> EstimatorContext {
    EstimatorContext {
        lidar_layout: Some(lidar_360()),
        reference_db: Some(db.clone()),
        id: "dpso_tracker".into(),
        ..EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, seed)
    }
}

struct Trace {
    err: Vec<f64>,
    evals: Vec<u64>,
    poses: Vec<Pose2>,
    modes: Vec<TrackerMode>,
}

fn run(
    db: &Arc<ReferenceDb>,
    cfg: &DpsoConfig,
    seed: u64,
    scans: usize,
    kidnap: Option<usize>,
) -> Trace {
    let mut est = DpsoTracker::new(cfg, &context(db, seed)).unwrap();
    let round = Round {
        steps: 10 * scans,
        dt: 0.1,
        scan_every: 10,
        sigma: 0.03,
        seed: 100 + seed,
    };
    let (fr, poses) = frames(&loop_world(), &lidar_360(), &|t| truth(t, kidnap), round);
    let mut tr = Trace {
        err: vec![],
        evals: vec![],
        poses: vec![],
        modes: vec![],
    };
    for (f, p) in fr.iter().zip(&poses) {
        est.step(f);
        if f.lidar.is_some() {
            let e = est.pose().pose;
            tr.err.push((e.x - p.x).hypot(e.y - p.y));
            tr.evals.push(est.diagnostics().evaluations);
            tr.poses.push(e);
            tr.modes.push(est.mode());
        }
    }
    tr
}

#[test]
fn dpso_tracks_the_loop_with_fewer_evaluations_than_individuals() {
    let db = db();
    let scans = (loop_length() / 0.6) as usize;
    let tr = run(&db, &DpsoConfig::default(), 1, scans, None);
    let tail = &tr.err[30..];
    // The loop world is nearly mirror-symmetric, so the tracker sometimes jumps to the mirrored
    // side for a few scans and recovers; the bounds are on the median and the fraction tracked.
    let mut sorted = tail.to_vec();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    assert!(median < 1.0, "median error after 30 scans {median:.2} m");
    let within = tail.iter().filter(|&&e| e < 3.0).count() as f64 / tail.len() as f64;
    assert!(within > 0.75, "fraction within 3 m: {within:.2}");
    let ev = tr.evals[30..].iter().sum::<u64>() as f64 / (tr.evals.len() - 30) as f64;
    assert!(ev > 1.0 && ev < 80.0, "mean evaluations per scan {ev}");
    // The heading comes from the reference and the rotation search.
    let truth_th: Vec<f64> = (30..scans)
        .map(|k| truth(10 * (k + 1), None).theta)
        .collect();
    let good_heading = tr.poses[30..]
        .iter()
        .zip(&truth_th)
        .filter(|(p, t)| swarmslam_core::wrap_angle(p.theta - **t).abs() < 0.2)
        .count() as f64
        / truth_th.len() as f64;
    assert!(
        good_heading > 0.8,
        "headings within 0.2 rad: {good_heading:.2}"
    );
}

#[test]
fn dpso_recovers_after_a_kidnap_in_most_runs() {
    let db = db();
    let (scans, k) = (160, 60);
    let mut recovered = 0;
    for seed in 0..4 {
        let tr = run(
            &db,
            &DpsoConfig::default(),
            seed,
            scans,
            Some(10 * (k + 1) - 5),
        );
        // Recovery time (docs/estimators.md#kidnap-recovery): steps until the error is below 5 m for 5 consecutive steps.
        let after = &tr.err[k..];
        let jumped = after[0] > 10.0;

        let t_rec =
            (0..after.len().saturating_sub(5)).find(|&i| after[i..i + 5].iter().all(|&e| e < 5.0));
        if jumped && t_rec.is_some_and(|t| t <= 60) {
            recovered += 1;
        }
        assert!(tr.modes[k..].contains(&TrackerMode::Recovery) || !jumped);
    }
    assert!(recovered >= 3, "recovered in {recovered} of 4 runs");
}

#[test]
fn same_seed_same_run() {
    let db = db();
    let a = run(&db, &DpsoConfig::default(), 7, 40, None);
    let b = run(&db, &DpsoConfig::default(), 7, 40, None);
    let c = run(&db, &DpsoConfig::default(), 8, 40, None);
    assert_eq!(a.poses, b.poses);
    assert_eq!(a.evals, b.evals);
    assert_ne!(a.poses, c.poses);
}

#[test]
fn dpso_needs_a_database_and_rejects_bad_keys() {
    let db = db();
    let cfg: EstimatorConfig =
        toml::from_str("kind = \"dpso_tracker\"\nn_individuals = 30").unwrap();
    assert!(cfg.build(&context(&db, 1)).is_ok());
    let no_db = EstimatorContext {
        reference_db: None,
        ..context(&db, 1)
    };
    assert!(matches!(
        cfg.build(&no_db).err(),
        Some(EstimatorError::MissingSensor { .. })
    ));
    for bad in [
        "kappa = 2.0",
        "v0_min = 0.5",
        "quantum_frac = 0.6\nfast_frac = 0.6",
        "sigma_pen = 0.0",
    ] {
        let cfg: EstimatorConfig =
            toml::from_str(&format!("kind = \"dpso_tracker\"\n{bad}")).unwrap();
        assert!(cfg.validate().is_err(), "{bad}");
    }
}
