//! A hand-made [`RunResult`] with known errors, for the unit tests of the summary and outputs.

use super::{EstimatorTrack, RunResult, TrialRecord};
use nalgebra::{Matrix2, Matrix3};
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate};
use swarmslam_estimators::metrics::SeenLandmark;
use swarmslam_sim::{Landmark, Obstacle, ObstacleKind, Primitive, WorldLayout};

/// Two trials of four evaluation steps at t = 0.2, 0.4, 0.6, 0.8 s, truth along +x.
///
/// - `dr`: offset by (0.3 m, 0.4 m) at every step (position error 0.5 m) in trial 0 and by
///   (0.6, 0.8) in trial 1 (1.0 m); heading +2° in both; no map.
/// - `slam`: exact in trial 0; in trial 1, 0.1 m off in y and −1°; a map with ids, landmark 0
///   off by (0.3, 0.4) and landmark 1 exact in both trials (landmark RMSE sqrt(0.25 / 2)).
pub(crate) fn synthetic_result() -> RunResult {
    let trials = (0..2u32)
        .map(|m| {
            let eval_t: Vec<f64> = (1..=4).map(|k| 0.2 * f64::from(k)).collect();
            let eval_truth: Vec<Pose2> = eval_t
                .iter()
                .map(|&t| Pose2::new(2.0 * t, 1.0, 0.1 * t))
                .collect();
            let s = if m == 0 { 1.0 } else { 2.0 };
            let shifted = |dx: f64, dy: f64, dth_deg: f64| -> Vec<PoseEstimate> {
                eval_truth
                    .iter()
                    .map(|p| PoseEstimate {
                        pose: Pose2::new(p.x + dx, p.y + dy, p.theta + dth_deg.to_radians()),
                        cov: Matrix3::identity() * 0.01,
                    })
                    .collect()
            };
            let dr = EstimatorTrack {
                eval: shifted(0.3 * s, 0.4 * s, 2.0),
                step_time_us: 40.0,
                steps: 4,
                ..EstimatorTrack::default()
            };
            let slam_eval = if m == 0 {
                shifted(0.0, 0.0, 0.0)
            } else {
                shifted(0.0, 0.1, -1.0)
            };
            let lm = |id: u32, x: f64, y: f64| LandmarkEstimate {
                id: Some(id),
                mean: Point2::new(x, y),
                cov: Matrix2::identity(),
            };
            let slam = EstimatorTrack {
                eval: slam_eval,
                landmarks: vec![lm(0, 5.3, 3.4), lm(1, 0.0, -2.0)],
                step_time_us: 400.0 * s,
                steps: 4,
                ..EstimatorTrack::default()
            };
            let control_t: Vec<f64> = (0..=8).map(|k| 0.1 * f64::from(k)).collect();
            let control_truth: Vec<Pose2> = control_t
                .iter()
                .map(|&t| Pose2::new(2.0 * t, 1.0, 0.1 * t))
                .collect();
            let control_est: Vec<Pose2> = control_truth
                .iter()
                .map(|p| Pose2::new(p.x + 0.3, p.y + 0.4, p.theta))
                .collect();
            let mut estimators = vec![dr, slam];
            for e in &mut estimators {
                e.control = control_est.clone();
            }
            TrialRecord {
                trial: m,
                seed: 7 + u64::from(m),
                eval_t,
                eval_truth,
                control_t,
                control_truth,
                estimators,
                seen_landmarks: vec![
                    SeenLandmark {
                        id: 0,
                        position: Point2::new(5.0, 3.0),
                    },
                    SeenLandmark {
                        id: 1,
                        position: Point2::new(0.0, -2.0),
                    },
                ],
                steps: 8,
                route_complete: true,
                dt_controls: 0.1,
                kidnap_t: Vec::new(),
            }
        })
        .collect();
    let landmark = |id: u32, x: f64, y: f64| Landmark {
        id,
        position: Point2::new(x, y),
        label: String::new(),
    };
    let obstacle = |shape| Obstacle {
        shape,
        kind: ObstacleKind::Object,
        label: String::new(),
    };
    RunResult {
        scenario: "synthetic".into(),
        seed: 7,
        estimator_ids: vec!["dr".into(), "slam".into()],
        offline: vec![false; 2],
        d_gate: 3.0,
        trials_planned: 2,
        trials,
        world: WorldLayout {
            kind: "landmark_field",
            bounds: (Point2::new(-3.0, -3.0), Point2::new(6.0, 4.0)),
            obstacles: vec![
                obstacle(Primitive::Circle {
                    center: Point2::new(3.0, -1.0),
                    radius: 0.5,
                }),
                obstacle(Primitive::Box {
                    center: Point2::new(-1.0, 2.0),
                    half_extents: [0.5, 0.25],
                    yaw: 0.3,
                }),
                obstacle(Primitive::Segment {
                    a: Point2::new(-3.0, -3.0),
                    b: Point2::new(6.0, -3.0),
                }),
            ],
            landmarks: vec![landmark(0, 5.0, 3.0), landmark(1, 0.0, -2.0)],
            ..WorldLayout::default()
        },
    }
}

/// `records` with their timings zeroed: what must not depend on how a run went.
pub(crate) fn without_timings(mut records: Vec<TrialRecord>) -> Vec<TrialRecord> {
    for r in &mut records {
        for e in &mut r.estimators {
            e.step_time_us = 0.0;
        }
    }
    records
}
