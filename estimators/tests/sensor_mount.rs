//! The sensor mount `sensors.offset` (docs/models.md#frames-poses-and-angles, docs/models.md#landmark-detector) in the landmark estimators: with
//! the true mount a noiseless run is reproduced exactly; told a zero mount instead, the map is
//! biased (the wiring matters).

mod fastslam_support;

use fastslam_support::*;
use nalgebra::Matrix2;
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate, RangeBearing, range_bearing};
use swarmslam_estimators::slam::{Association, Chol2, Landmark, LandmarkMap, SensorMount};
use swarmslam_estimators::swarm_slam::{FitnessCov, FitnessTerms};
use swarmslam_estimators::{Estimator, EstimatorConfig};

/// A mount ahead, to the right and turned left of the vehicle origin.
const MOUNT: Pose2 = Pose2 {
    x: 0.8,
    y: -0.5,
    theta: 0.3,
};

fn run_filter(
    src: &str,
    p: &BaileyParams,
    run: &Run,
) -> (Vec<PoseEstimate>, Vec<LandmarkEstimate>) {
    let cfg: EstimatorConfig = toml::from_str(src).unwrap();
    let mut est: Box<dyn Estimator> = cfg.build(&p.context(5, cfg.id())).unwrap();
    let poses = run
        .frames
        .iter()
        .map(|f| {
            est.step(f);
            est.pose()
        })
        .collect();
    (poses, est.landmarks())
}

/// Largest position or heading error of the path, and largest landmark position error.
fn errors(run: &Run, poses: &[PoseEstimate], lms: &[LandmarkEstimate]) -> (f64, f64) {
    let path = run
        .truth
        .iter()
        .zip(poses)
        .map(|(t, e)| t.distance(&e.pose).max(t.diff(&e.pose)[2].abs()))
        .fold(0.0, f64::max);
    assert_eq!(lms.len(), run.seen.len());
    let map = lms
        .iter()
        .map(|l| (l.mean - run.landmarks[l.id.expect("known ids") as usize]).norm())
        .fold(0.0, f64::max);
    (path, map)
}

#[test]
fn landmark_filters_reproduce_a_noiseless_mounted_run_only_when_they_know_the_mount() {
    let truth = BaileyParams {
        loops: 1,
        max_steps: Some(1200),
        sensor_offset: MOUNT,
        ..Default::default()
    }
    .noiseless();
    let run = simulate(&truth, &bailey_waypoints(), &bailey_landmarks(), 5);
    assert!(run.seen.len() > 10);
    let unaware = BaileyParams {
        sensor_offset: Pose2::default(),
        ..truth
    };
    for src in [
        "kind = \"fastslam1\"\nparticles = 5",
        "kind = \"fastslam2\"\nparticles = 5",
        "kind = \"ekf_slam\"",
    ] {
        let (poses, lms) = run_filter(src, &truth, &run);
        let (path, map) = errors(&run, &poses, &lms);
        assert!(path < 1e-9 && map < 1e-9, "{src}: path {path}, map {map}");
        // Without the mount every landmark is placed from the wrong sensor pose: a heading
        // offset of 0.3 rad at ranges of several metres moves it by metres.
        let (poses, lms) = run_filter(src, &unaware, &run);
        let (_, map) = errors(&run, &poses, &lms);
        assert!(map > 1.0, "{src}: zero mount map error only {map}");
    }
}

#[test]
fn swarm_fitness_peaks_at_the_true_pose_only_with_the_mount() {
    let pose = Pose2::new(2.0, -1.0, 0.7);
    let mount = SensorMount::new(MOUNT);
    let r = Matrix2::new(0.01, 0.0, 0.0, 1e-4);
    let r_chol = Chol2::new(&r).unwrap();
    let mut map = LandmarkMap::new();
    let mut zs = Vec::new();
    let mut assoc = Vec::new();
    for m in [
        Point2::new(8.0, 3.0),
        Point2::new(-4.0, 6.0),
        Point2::new(5.0, -7.0),
    ] {
        let z: RangeBearing = range_bearing::observe_mounted(&pose, &MOUNT, &m);
        let lm = Landmark::from_observation(&pose, &mount, &z, &r, None);
        assert!((lm.mean - m).norm() < 1e-12);
        assoc.push(Association::Update(map.push(lm)));
        zs.push(z);
    }
    let f = |x: &Pose2, mnt: &SensorMount, cov| {
        FitnessTerms {
            mount: mnt,
            map: &map,
            zs: &zs,
            assoc: &assoc,
            r: &r,
            cov,
        }
        .log_likelihood(x, &r_chol)
    };
    for cov in [FitnessCov::S, FitnessCov::R] {
        let best = f(&pose, &mount, cov);
        for d in [
            [0.05, 0.0, 0.0],
            [0.0, -0.05, 0.0],
            [0.0, 0.0, 0.02],
            [0.8, -0.5, 0.3],
        ] {
            let moved = Pose2::new(pose.x + d[0], pose.y + d[1], pose.theta + d[2]);
            assert!(f(&moved, &mount, cov) < best, "{cov:?} {d:?}");
        }
        // Ignoring the mount, the true pose is far less likely than with it.
        assert!(f(&pose, &SensorMount::ZERO, cov) < best - 10.0, "{cov:?}");
    }
}

#[test]
fn scan_matchers_refuse_a_sensor_offset_instead_of_running_biased() {
    use swarmslam_core::MotionModel;
    use swarmslam_estimators::{EstimatorContext, EstimatorError};
    for kind in ["mcl", "dpso_tracker", "grid_scanmatch_slam"] {
        let cfg: EstimatorConfig = toml::from_str(&format!("kind = \"{kind}\"")).unwrap();
        let mut ctx = EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, 1);
        ctx.id = kind.to_string();
        // Zero offset: the build gets past the offset check (and fails on the missing sensor).
        let err = cfg.build(&ctx).err().expect("no lidar");
        assert!(
            matches!(err, EstimatorError::MissingSensor { .. }),
            "{kind}: {err}"
        );
        for offset in [
            Pose2::new(0.1, 0.0, 0.0),
            Pose2::new(0.0, -0.2, 0.0),
            Pose2::new(0.0, 0.0, 0.05),
        ] {
            ctx.sensor_offset = offset;
            let err = cfg.build(&ctx).err().expect("offset refused");
            assert_eq!(
                err,
                EstimatorError::UnsupportedSensorOffset {
                    estimator: kind.to_string(),
                    kind: kind.to_string(),
                }
            );
            assert!(
                err.to_string()
                    .contains(&format!("sensor offset is not supported by {kind}")),
                "{err}"
            );
        }
    }
}

/// With Bailey's noise (docs/protocols.md#p0) the mount decides whether the filters track at all. Told the mount,
/// each filter is within 1 m (path and map) of its own accuracy on the same run with a centred
/// sensor (measured: 0.20–1.65 m centred, 0.56–2.02 m mounted); told a zero mount, the wrong
/// model drags the path off by tens of metres (measured 22–171 m).
#[test]
fn noisy_mounted_run_is_tracked_only_with_the_mount() {
    let truth = BaileyParams {
        loops: 1,
        max_steps: Some(2400),
        sensor_offset: MOUNT,
        ..Default::default()
    };
    let run = simulate(&truth, &bailey_waypoints(), &bailey_landmarks(), 7);
    let centred = BaileyParams {
        sensor_offset: Pose2::default(),
        ..truth
    };
    let centred_run = simulate(&centred, &bailey_waypoints(), &bailey_landmarks(), 7);
    for src in [
        "kind = \"fastslam1\"\nparticles = 20",
        "kind = \"fastslam2\"\nparticles = 10",
        "kind = \"ekf_slam\"",
        "kind = \"pso_fastslam\"\nfilter = { particles = 10 }",
    ] {
        let (poses, lms) = run_filter(src, &centred, &centred_run);
        let (path0, map0) = errors(&centred_run, &poses, &lms);
        let (poses, lms) = run_filter(src, &truth, &run);
        let (path, map) = errors(&run, &poses, &lms);
        assert!(
            path < path0 + 1.0 && map < map0 + 1.0,
            "{src}: path {path} m, map {map} m (centred sensor: {path0} m, {map0} m)"
        );
        // The same mounted run, but the filter is told a zero mount.
        let (poses, lms) = run_filter(src, &centred, &run);
        let (path, _) = errors(&run, &poses, &lms);
        assert!(path > 5.0, "{src}: zero mount path error only {path} m");
    }
}
