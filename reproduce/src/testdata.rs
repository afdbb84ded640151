//! A hand-made [`RunResult`] with known errors, for the unit tests of the derived metrics.

use nalgebra::{Matrix2, Matrix3};
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate};
use swarmslam_envs::runner::{EstimatorTrack, RunResult, TrialRecord};
use swarmslam_estimators::metrics::SeenLandmark;
use swarmslam_sim::WorldLayout;

/// Two trials, evaluation steps at t = 1…7 s, truth at the origin.
///
/// - `loc`: position errors 1, 1, 20, 9, 2, 2, 2 m (trial 0) and 1, 1, 20, 9, 9, 9, 9 m (trial 1).
/// - `slam`: error 1 m at every step with covariance diag(1, 1, 1); map with ids: landmark 0 off by
///   0.1 m and a spurious id 5; landmarks 0 and 1 seen.
pub(crate) fn two_trial_result() -> RunResult {
    let trials = (0..2u32)
        .map(|m| {
            let eval_t: Vec<f64> = (1..=7).map(f64::from).collect();
            let eval_truth = vec![Pose2::new(0.0, 0.0, 0.0); 7];
            let errors: [f64; 7] = if m == 0 {
                [1.0, 1.0, 20.0, 9.0, 2.0, 2.0, 2.0]
            } else {
                [1.0, 1.0, 20.0, 9.0, 9.0, 9.0, 9.0]
            };
            let at = |x: f64| PoseEstimate {
                pose: Pose2::new(x, 0.0, 0.0),
                cov: Matrix3::identity(),
            };
            let loc = EstimatorTrack {
                eval: errors.iter().map(|&e| at(e)).collect(),
                steps: 7,
                step_time_us: 7.0,
                ..EstimatorTrack::default()
            };
            let lm = |id: u32, x: f64, y: f64| LandmarkEstimate {
                id: Some(id),
                mean: Point2::new(x, y),
                cov: Matrix2::identity(),
            };
            let slam = EstimatorTrack {
                eval: (0..7).map(|_| at(1.0)).collect(),
                landmarks: vec![lm(0, 0.1, 0.0), lm(5, 50.0, 50.0)],
                steps: 7,
                step_time_us: 70.0,
                ..EstimatorTrack::default()
            };
            TrialRecord {
                trial: m,
                seed: u64::from(m),
                eval_t,
                eval_truth,
                estimators: vec![loc, slam],
                seen_landmarks: vec![
                    SeenLandmark {
                        id: 0,
                        position: Point2::new(0.0, 0.0),
                    },
                    SeenLandmark {
                        id: 1,
                        position: Point2::new(10.0, 0.0),
                    },
                ],
                steps: 7,
                route_complete: true,
                ..TrialRecord::default()
            }
        })
        .collect();
    RunResult {
        scenario: "two-trial".to_owned(),
        seed: 0,
        estimator_ids: vec!["loc".to_owned(), "slam".to_owned()],
        offline: vec![false; 2],
        d_gate: 3.0,
        trials_planned: 2,
        trials,
        world: WorldLayout::default(),
    }
}
