//! FastSLAM 1.0 / 2.0 and EKF-SLAM on synthetic Bailey-style runs (docs/estimators.md#fastslam, docs/estimators.md#numerics-truth-separation-and-timing).

mod fastslam_support;

use fastslam_support::*;
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate};
use swarmslam_estimators::metrics::{SeenLandmark, score_map_unknown_ids};
use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorError};

fn build(src: &str, p: &BaileyParams, seed: u64) -> Box<dyn Estimator> {
    let cfg: EstimatorConfig = toml::from_str(src).unwrap();
    cfg.build(&p.context(seed, cfg.id())).unwrap()
}

/// Runs `est` over `run`; returns the estimate after every step.
fn drive(est: &mut dyn Estimator, run: &Run) -> Vec<PoseEstimate> {
    run.frames
        .iter()
        .map(|f| {
            est.step(f);
            est.pose()
        })
        .collect()
}

fn seen(run: &Run) -> Vec<SeenLandmark> {
    run.seen
        .iter()
        .map(|&id| SeenLandmark {
            id,
            position: run.landmarks[id as usize],
        })
        .collect()
}

fn max_err(run: &Run, est: &[PoseEstimate]) -> f64 {
    run.truth
        .iter()
        .zip(est)
        .map(|(t, e)| t.distance(&e.pose).max(t.diff(&e.pose)[2].abs()))
        .fold(0.0, f64::max)
}

#[test]
fn fastslam1_with_zero_noise_and_known_association_reproduces_the_true_path() {
    let p = BaileyParams {
        loops: 1,
        max_steps: Some(3000),
        ..Default::default()
    }
    .noiseless();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 5);
    for kind in ["fastslam1", "fastslam2"] {
        let mut est = build(&format!("kind = \"{kind}\"\nparticles = 5"), &p, 5);
        let e = drive(est.as_mut(), &run);
        assert!(max_err(&run, &e) < 1e-9, "{kind}: {}", max_err(&run, &e));
        let lms = est.landmarks();
        assert_eq!(lms.len(), run.seen.len());
        for l in &lms {
            let id = l.id.expect("known association reports ids") as usize;
            assert!((l.mean - run.landmarks[id]).norm() < 1e-9);
        }
    }
}

#[test]
fn same_seed_gives_identical_estimates_and_another_seed_differs() {
    let p = BaileyParams {
        max_steps: Some(800),
        ..Default::default()
    };
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 11);
    for kind in ["fastslam1", "fastslam2", "ekf_slam"] {
        let extra = if kind == "ekf_slam" {
            ""
        } else {
            "\nparticles = 20"
        };
        let src = format!("kind = \"{kind}\"{extra}");
        let mut built = build(&src, &p, 11);
        let a = drive(built.as_mut(), &run);
        let b = drive(build(&src, &p, 11).as_mut(), &run);
        assert_eq!(a, b, "{kind}");
        // The allocation-free accessor reports the same map, reusing (and clearing) its buffer.
        let mut into = vec![built.landmarks()[0]; 3];
        built.landmarks_into(&mut into);
        assert!(!into.is_empty());
        assert_eq!(into, built.landmarks(), "{kind}");
        if kind != "ekf_slam" {
            let c = drive(build(&src, &p, 12).as_mut(), &run);
            assert_ne!(
                a, c,
                "{kind}: the estimator's own stream depends on the trial seed"
            );
        }
    }
}

#[test]
fn known_association_tracks_the_bailey_loop_and_reports_ids_and_particles() {
    let p = BaileyParams {
        loops: 1,
        ..Default::default()
    };
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 21);
    for (src, bound) in [
        ("kind = \"fastslam1\"\nparticles = 50", 3.0),
        ("kind = \"fastslam2\"\nparticles = 20", 3.0),
        ("kind = \"ekf_slam\"", 3.0),
    ] {
        let mut est = build(src, &p, 21);
        let e = drive(est.as_mut(), &run);
        let rmse = (run
            .truth
            .iter()
            .zip(&e)
            .map(|(t, e)| t.distance(&e.pose).powi(2))
            .sum::<f64>()
            / e.len() as f64)
            .sqrt();
        assert!(rmse < bound, "{src}: position RMSE {rmse}");
        let lms: Vec<LandmarkEstimate> = est.landmarks();
        assert_eq!(lms.len(), 35, "{src}");
        assert!(lms.iter().all(|l| l.id.is_some()));
        let last = e.last().unwrap();
        assert!(last.cov.cholesky().is_some() || last.cov == nalgebra::Matrix3::zeros());
        if !src.contains("ekf_slam") {
            let mut parts = Vec::new();
            est.particles(&mut parts);
            let w: f64 = parts.iter().map(|p| p.1).sum();
            assert!((w - 1.0).abs() < 1e-9);
            let neff = est.diagnostics().neff.unwrap();
            assert!(neff >= 1.0 && neff <= parts.len() as f64 + 1e-9);
        }
    }
}

#[test]
fn unknown_association_on_a_well_separated_map_creates_no_spurious_landmarks() {
    // Up to the loop closure (3000 steps = 75 s, 24 of the 35 landmarks, each tracked over tens of
    // scans). Closing the loop is a different matter: there the particle filters' overconfidence
    // (docs/estimators.md#fastslam1 "FastSLAM degenerates over time") makes ML association start duplicates.
    let p = BaileyParams {
        loops: 1,
        max_steps: Some(3000),
        ..Default::default()
    };
    let mut run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 31);
    let truth = seen(&run);
    assert!(truth.len() >= 20, "{}", truth.len());
    strip_ids(&mut run);
    for src in [
        "kind = \"fastslam1\"\nparticles = 30\nda = \"ml\"",
        "kind = \"fastslam2\"\nparticles = 20\nda = \"ml\"",
        "kind = \"fastslam1\"\nparticles = 30\nda = \"ml\"\nexclusive_da = true",
        "kind = \"fastslam2\"\nparticles = 20\nda = \"two_gate\"",
        "kind = \"ekf_slam\"\nda = \"two_gate\"",
    ] {
        let mut est = build(src, &p, 31);
        drive(est.as_mut(), &run);
        let lms = est.landmarks();
        assert!(
            lms.iter().all(|l| l.id.is_none()),
            "{src}: no ids without known DA"
        );
        let s = score_map_unknown_ids(&truth, &lms, 3.0);
        assert_eq!((s.matched(), s.missed), (truth.len(), 0), "{src}");
        // With p0 = 0.001 and S ≈ R the ML gate is D² ≤ 22.6 (docs/estimators.md#data-association), so a correct pairing fails
        // with probability e^{−11.3} ≈ 1.2e-5 per observation: about 3 % per run of ~2 300
        // observations. This seed has one such event (a 5σ range error at step 1831), which
        // duplicates a landmark in `ml` mode; anything beyond that would be an association bug.
        assert!(s.spurious <= 1, "{src}: {} spurious", s.spurious);
        assert!(
            s.rmse().unwrap() < 1.0,
            "{src}: landmark RMSE {:?}",
            s.rmse()
        );
    }
}

#[test]
fn pruning_removes_landmarks_created_by_outliers() {
    let p = BaileyParams {
        loops: 1,
        max_steps: Some(2400),
        outlier_fraction: 0.05,
        ..Default::default()
    };
    let mut run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 41);
    let truth = seen(&run);
    strip_ids(&mut run);
    let mut spurious = Vec::new();
    for prune in [false, true] {
        let src =
            format!("kind = \"fastslam1\"\nparticles = 20\nda = \"ml\"\nprune_counters = {prune}");
        let mut est = build(&src, &p, 41);
        drive(est.as_mut(), &run);
        let s = score_map_unknown_ids(&truth, &est.landmarks(), 3.0);
        assert_eq!(s.missed, 0, "prune = {prune}");
        spurious.push(s.spurious);
    }
    assert!(
        spurious[0] >= 10,
        "outliers create landmarks without pruning: {spurious:?}"
    );
    assert!(
        spurious[1] * 4 <= spurious[0],
        "pruning removes most of them: {spurious:?}"
    );
}

#[test]
fn configuration_errors_are_reported_not_panicked() {
    let p = BaileyParams::default();
    let ctx = p.context(1, "fastslam1");
    let err = |src: &str| -> EstimatorError {
        let cfg: EstimatorConfig = toml::from_str(src).unwrap();
        assert!(cfg.validate().is_err() || cfg.build(&ctx).is_err());
        cfg.build(&ctx).err().unwrap()
    };
    let field = |e: EstimatorError| match e {
        EstimatorError::InvalidParameter { field, .. } => field,
        other => panic!("{other:?}"),
    };
    assert_eq!(
        field(err("kind = \"fastslam1\"\nparticles = 0")),
        "particles"
    );
    assert_eq!(field(err("kind = \"fastslam2\"\np0 = 1.0")), "p0");
    assert_eq!(field(err("kind = \"fastslam2\"\np0 = 0.0")), "p0");
    assert_eq!(
        field(err("kind = \"fastslam1\"\nq_sigma_v = -1.0")),
        "q_sigma_v"
    );
    assert_eq!(
        field(err("kind = \"fastslam1\"\nr_sigma_b_deg = nan")),
        "r_sigma_b_deg"
    );
    assert_eq!(
        field(err("kind = \"fastslam1\"\nneff_threshold = 101")),
        "neff_threshold"
    );
    assert_eq!(
        field(err("kind = \"fastslam1\"\njoint_weight = \"joint\"")),
        "joint_weight"
    );
    assert_eq!(
        field(err(
            "kind = \"fastslam1\"\nda = \"ml\"\nmap_estimate = \"weighted_mean\""
        )),
        "map_estimate"
    );
    assert_eq!(field(err("kind = \"ekf_slam\"\nda = \"ml\"")), "da");
    assert_eq!(
        field(err("kind = \"ekf_slam\"\ngate_augment = 1.0")),
        "gate_augment"
    );
    let no_sensor = swarmslam_estimators::EstimatorContext {
        landmark_sensor: None,
        ..ctx.clone()
    };
    for kind in ["fastslam1", "fastslam2", "ekf_slam"] {
        let cfg: EstimatorConfig = toml::from_str(&format!("kind = \"{kind}\"")).unwrap();
        assert!(matches!(
            cfg.build(&no_sensor).err(),
            Some(EstimatorError::MissingSensor { .. })
        ));
    }
    // Every documented key parses.
    let cfg: EstimatorConfig = toml::from_str(
        "kind = \"fastslam2\"\nid = \"fs2\"\nparticles = 10\nneff_threshold = \"always\"\n\
         resampler = \"stratified\"\npredict_noise = true\nq_sigma_v = 0.3\nq_sigma_w = 0.05\n\
         r_sigma_r = 0.1\nr_sigma_b_deg = 1.0\ninflate_noise = true\nda = \"gated\"\np0 = 0.01\n\
         gate_reject = 4.0\ngate_augment = 25.0\nexclusive_da = true\nprune_counters = true\n\
         ml_range_margin = 2.0\ninit = \"uniform_box\"\ninit_half_xy = 0.5\n\
         init_half_theta_deg = 2.0\nmap_estimate = \"max_weight\"\njoint_weight = \"marginal\"",
    )
    .unwrap();
    assert!(cfg.build(&p.context(1, "fs2")).is_ok());
    let cfg: EstimatorConfig = toml::from_str(
        "kind = \"fastslam1\"\nneff_threshold = 75\nmap_estimate = \"weighted_mean\"",
    )
    .unwrap();
    assert!(cfg.build(&ctx).is_ok());
}

#[test]
fn weighted_mean_map_and_uniform_box_init_behave() {
    let p = BaileyParams {
        max_steps: Some(1200),
        ..Default::default()
    };
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 51);
    let mut est = build(
        "kind = \"fastslam1\"\nparticles = 30\nmap_estimate = \"weighted_mean\"",
        &p,
        51,
    );
    drive(est.as_mut(), &run);
    let lms = est.landmarks();
    assert_eq!(lms.len(), run.seen.len());
    for l in &lms {
        assert!((l.mean - run.landmarks[l.id.unwrap() as usize]).norm() < 1.0);
        assert!(l.cov.cholesky().is_some());
    }
    let box_est = build(
        "kind = \"fastslam1\"\nparticles = 200\ninit = \"uniform_box\"\ninit_half_xy = 0.5\ninit_half_theta_deg = 10",
        &p,
        51,
    );
    let mut parts = Vec::new();
    box_est.particles(&mut parts);
    let origin = Pose2::default();
    assert!(parts.iter().all(|(q, _)| (q.x - origin.x).abs() <= 0.5
        && (q.y - origin.y).abs() <= 0.5
        && q.theta.abs() <= 10f64.to_radians() + 1e-12));
    let spread = parts.iter().map(|(q, _)| q.x.abs()).fold(0.0, f64::max);
    assert!(spread > 0.4);
}
