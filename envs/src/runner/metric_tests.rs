//! Tests of the summary metrics on real runs: map counts and landmark RMSE of a noiseless
//! known-association FastSLAM, keys that do not apply, NEES, evaluations per step, the P3 training
//! round and kidnap recovery.

use super::{RunOptions, run_scenario};
use crate::scenario::Scenario;
use crate::trial_setup::{record_reference_db, training_config, training_seed};
use swarmslam_sim::Simulation;

/// A kinematic-truth bicycle in a landmark field with two landmarks in sensor range and one far
/// away; `extra` (sensors, estimators) is appended.
fn field(extra: &str) -> Scenario {
    let text = swarmslam_testkit::bicycle_field("metric_test", 9, extra);
    Scenario::from_str(&text, "metric_test.toml").unwrap()
}

/// A Roomba-like robot driving 0.2 m/s along +x in a 10 m × 8 m room with boxes, a 360-beam
/// lidar every 0.5 s, kinematic truth; `extra` (events, estimators) is appended.
fn room(extra: &str) -> Scenario {
    let text = format!(
        r#"
        schema_version = 1
        name = "room_test"
        seed = 4
        trials = 2
        truth = "kinematic"
        [timing]
        dt_controls = 0.1
        max_time = 12.0
        [start]
        position = [2.0, 4.0]
        [world]
        kind = "landmark_field"
        bounds = [[-1.0, -1.0], [11.0, 9.0]]
        objects = [
          {{ shape = "room", min = [0.0, 0.0], max = [10.0, 8.0] }},
          {{ shape = "box", center = [2.5, 6.0], size = [1.0, 0.6] }},
          {{ shape = "box", center = [7.0, 6.5], size = [0.8, 0.8] }},
          {{ shape = "box", center = [5.0, 1.0], size = [1.5, 0.5] }},
        ]
        [robot]
        kind = "diff_drive"
        preset = "roomba"
        [route]
        kind = "script"
        segments = [{{ duration = 12.0, v = 0.2, w = 0.0 }}]
        [sensors.odometry]
        sigma_v = 0.01
        sigma_w = 0.01
        [sensors.lidar]
        preset = "generic360"
        beams = 360
        fov_deg = 360.0
        range_min = 0.03
        range_max = 30.0
        sigma0 = 0.02
        dt = 0.5
        {extra}
        "#
    );
    Scenario::from_str(&text, "room_test.toml").unwrap()
}

#[test]
fn noiseless_known_association_fastslam_matches_every_seen_landmark_exactly() {
    let s = field(
        r#"
        [sensors.landmarks]
        max_range = 10.0
        dt = 0.2
        sigma_r = 0.0
        sigma_b_deg = 0.0
        [sensors.odometry]
        sigma_v = 0.0
        sigma_w = 0.0
        [[estimators]]
        kind = "fastslam1"
        particles = 5
        r_sigma_r = 0.1
        r_sigma_b_deg = 1.0
        "#,
    );
    let r = run_scenario(&s, RunOptions::default()).unwrap();
    let summary = r.summary();
    let f = summary.estimator("fastslam1").unwrap();
    assert!(f.position_rmse_m.pooled.unwrap() < 1e-9);
    let lm = f.landmark_rmse_m.as_ref().unwrap();
    assert!(lm.pooled.unwrap() < 1e-9, "{lm:?}");
    let c = f.map_counts.as_ref().unwrap();
    // Landmarks 0 and 1 are seen; the far one is not (so it is not "missed").
    assert_eq!(c.matched.per_trial, vec![Some(2.0), Some(2.0)]);
    assert_eq!(c.missed.per_trial, vec![Some(0.0), Some(0.0)]);
    assert_eq!(c.spurious.per_trial, vec![Some(0.0), Some(0.0)]);
    assert_eq!(c.matched.pooled, Some(2.0));
    // Not a swarm method, no kidnap: no evaluations or recovery.
    assert!(f.evals_per_step.is_none() && f.recovery_s.is_none());
    let json: serde_json::Value = serde_json::from_str(&summary.to_json()).unwrap();
    let e = &json["estimators"]["fastslam1"];
    assert_eq!(e["map_counts"]["matched"]["pooled"], 2.0);
    assert!(e.get("evals_per_step").is_none() && e.get("recovery_s").is_none());
}

#[test]
fn a_run_without_landmarks_has_no_map_keys_and_noisy_dead_reckoning_has_a_nees() {
    let s = field(
        r#"
        [sensors.odometry]
        sigma_v = 0.3
        sigma_w = 0.05
        [[estimators]]
        kind = "dead_reckoning"
        "#,
    );
    let r = run_scenario(
        &s,
        RunOptions {
            trials: Some(8),
            ..RunOptions::default()
        },
    )
    .unwrap();
    let json: serde_json::Value = serde_json::from_str(&r.summary_json()).unwrap();
    let e = &json["estimators"]["dead_reckoning"];
    for key in [
        "landmark_rmse_m",
        "map_counts",
        "evals_per_step",
        "recovery_s",
    ] {
        assert!(e.get(key).is_none(), "{key}: {e}");
    }
    // Dead reckoning propagates the true odometry noise, so over 8 trials its average NEES is
    // mostly inside the 95 % band and its mean is near the 3 degrees of freedom.
    let n = &e["nees"];
    assert_eq!(n["dof"], 3);
    let (lower, upper) = (n["lower"].as_f64().unwrap(), n["upper"].as_f64().unwrap());
    // χ²_{0.025}(24)/8 and χ²_{0.975}(24)/8.
    assert!((lower - 12.401 / 8.0).abs() < 1e-3 && (upper - 39.364 / 8.0).abs() < 1e-3);
    let inside = n["inside"].as_f64().unwrap();
    assert!(inside > 0.6, "{n}");
    let mean = n["mean"].as_f64().unwrap();
    assert!((1.5..6.0).contains(&mean), "{n}");
    assert_eq!(n["per_trial"].as_array().unwrap().len(), 8);
}

#[test]
fn without_a_detector_landmarks_inside_a_scan_footprint_count_as_seen() {
    let lidar = |fov: f64| {
        format!(
            "[sensors.lidar]\nbeams = 90\nfov_deg = {fov}\nrange_max = 10.0\ndt = 0.5\n\
             [[estimators]]\nkind = \"dead_reckoning\""
        )
    };
    // 360°: the two landmarks near the route are within 10 m at some scan, (40, 30) never.
    let r = run_scenario(&field(&lidar(360.0)), RunOptions::default()).unwrap();
    let seen: Vec<u32> = r.trials[0].seen_landmarks.iter().map(|l| l.id).collect();
    assert_eq!(seen, [0, 1]);
    // A 20° forward cone along +x: (4, 3) and (8, −3) lie 37° and 21° off the heading at the
    // start and fall further behind, so nothing is seen.
    let r = run_scenario(&field(&lidar(20.0)), RunOptions::default()).unwrap();
    assert!(
        r.trials[0].seen_landmarks.is_empty(),
        "{:?}",
        r.trials[0].seen_landmarks
    );
}

#[test]
fn the_training_round_is_the_route_without_events_on_its_own_stream() {
    let s = room(
        r#"
        [[events]]
        kind = "kidnap"
        t = 5.0
        to = [3.0, 3.0]
        [[estimators]]
        kind = "mcl"
        n_particles = 50
        "#,
    );
    let cfg = s.sim_config();
    assert_eq!(cfg.events.len(), 1);
    let training = training_config(&cfg);
    assert!(training.events.is_empty());
    let trial_seed = swarmslam_core::trial_seed(s.seed(), 0);
    assert_ne!(training_seed(trial_seed), trial_seed);
    let db = record_reference_db(&cfg, trial_seed).unwrap().unwrap();
    // 12 s with a scan every 0.5 s; poses and scans are those of the training simulation.
    assert_eq!(db.len(), 24);
    let mut sim = Simulation::new(&training, training_seed(trial_seed)).unwrap();
    let mut k = 0;
    while !sim.is_done() {
        sim.step(None);
        if let Some(scan) = &sim.frame().lidar {
            assert_eq!(db.pose(k), sim.truth(), "reference {k}");
            assert_eq!(db.scan(k), scan.ranges.as_slice());
            k += 1;
        }
    }
    // No kidnap in the training round: it drives straight on.
    assert!(
        (db.pose(23).x - (2.0 + 0.2 * 12.0)).abs() < 0.05,
        "{:?}",
        db.pose(23)
    );
    // The test round's lidar noise is independent of the training round's.
    let mut test = Simulation::new(&cfg, trial_seed).unwrap();
    while test.frame().lidar.is_none() {
        test.step(None);
    }
    assert_ne!(test.frame().lidar.as_ref().unwrap().ranges, db.scan(0));
    // A scenario without lidar needs no database.
    let no_lidar = field("[[estimators]]\nkind = \"dead_reckoning\"").sim_config();
    assert!(record_reference_db(&no_lidar, 1).unwrap().is_none());
}

#[test]
fn localisers_get_the_database_and_report_evaluations_and_recovery() {
    let s = room(
        r#"
        [[events]]
        kind = "kidnap"
        t = 6.0
        to = [2.0, 4.0]
        [[estimators]]
        kind = "dead_reckoning"
        [[estimators]]
        kind = "mcl"
        n_particles = 60
        [[estimators]]
        kind = "dpso_tracker"
        n_individuals = 30
        "#,
    );
    let r = run_scenario(&s, RunOptions::default()).unwrap();
    assert_eq!(r.trials[0].kidnap_t, vec![6.0]);
    let summary = r.summary();
    for id in ["dead_reckoning", "mcl", "dpso_tracker"] {
        let e = summary.estimator(id).unwrap();
        let rec = e.recovery_s.as_ref().unwrap();
        assert_eq!(rec.kidnaps, 2, "{id}");
        assert_eq!(rec.events.len(), 2);
        assert_eq!(rec.per_trial.len(), 2);
    }
    // Dead reckoning never counts evaluations; each localiser evaluates at most one reference
    // per individual per scan, and at least one.
    assert!(
        summary
            .estimator("dead_reckoning")
            .unwrap()
            .evals_per_step
            .is_none()
    );
    for (id, n) in [("mcl", 60.0), ("dpso_tracker", 30.0)] {
        let e = summary
            .estimator(id)
            .unwrap()
            .evals_per_step
            .as_ref()
            .unwrap();
        let v = e.pooled.unwrap();
        assert!((1.0..=n).contains(&v), "{id}: {v}");
        assert_eq!(e.per_trial.len(), 2);
    }
    // The kidnap puts the robot 2 m back on its own route: the error jump is about that.
    let dr = summary
        .estimator("dead_reckoning")
        .unwrap()
        .recovery_s
        .as_ref()
        .unwrap();
    assert!((1.0..3.0).contains(&dr.jump_m.unwrap()), "{dr:?}");
}
