//! Offline estimators (the `smoother`): after the last step, their revised estimates replace the
//! ones reported during the run (docs/estimators.md#smoother).

use super::{EstimatorTrack, RunError};
use swarmslam_core::{PoseEstimate, Real};
use swarmslam_estimators::{Estimator, EstimatorError};

/// Calls [`Estimator::finish`] and, for an offline estimator, replaces `track.eval` with its
/// revised estimates and re-anchors `track.control` on them: a control sample at `t` after
/// evaluation step `k` becomes `x̂*_k ∘ (x̂_k⁻¹ ∘ x̂_t)`, the revised pose at `k` composed with
/// the increment the estimator reported online since then (its dead reckoning, for the smoother).
///
/// # Errors
/// [`RunError::Estimator`] if the solve fails, or returns a number of estimates other than the
/// number of evaluation steps.
pub(crate) fn finish_estimator(
    est: &mut dyn Estimator,
    id: &str,
    trial: u32,
    eval_t: &[Real],
    control_t: &[Real],
    track: &mut EstimatorTrack,
) -> Result<(), RunError> {
    let failed = |source| RunError::Estimator {
        trial,
        id: id.to_owned(),
        source,
    };
    let Some(revised) = est.finish().map_err(failed)? else {
        return Ok(());
    };
    if revised.len() != track.eval.len() {
        return Err(failed(EstimatorError::Failed {
            estimator: id.to_owned(),
            message: format!(
                "returned {} estimates for {} evaluation steps",
                revised.len(),
                track.eval.len()
            ),
        }));
    }
    let online: Vec<PoseEstimate> = std::mem::replace(&mut track.eval, revised);
    // Evaluation steps at or before the control sample.
    let mut passed = 0;
    for (t, pose) in control_t.iter().zip(track.control.iter_mut()) {
        while passed < eval_t.len() && eval_t[passed] <= *t {
            passed += 1;
        }
        if let Some(k) = passed.checked_sub(1) {
            let since = online[k].pose.inverse().compose(pose);
            *pose = track.eval[k].pose.compose(&since);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_core::Pose2;

    struct Offline(Vec<PoseEstimate>);

    impl Estimator for Offline {
        fn step(&mut self, _: &swarmslam_core::SensorFrame) {}
        fn pose(&self) -> PoseEstimate {
            PoseEstimate::certain(Pose2::default())
        }
        fn finish(&mut self) -> Result<Option<Vec<PoseEstimate>>, EstimatorError> {
            Ok(Some(self.0.clone()))
        }
    }

    #[test]
    fn revised_estimates_replace_the_online_ones_and_re_anchor_the_control_track() {
        let online = |x: f64| PoseEstimate::certain(Pose2::new(x, 0.0, 0.0));
        let mut track = EstimatorTrack {
            eval: vec![online(1.0), online(2.0)],
            control: vec![
                Pose2::new(0.0, 0.0, 0.0),
                Pose2::new(1.0, 0.0, 0.0),
                Pose2::new(1.5, 0.0, 0.0),
                Pose2::new(2.0, 0.0, 0.0),
                Pose2::new(2.25, 0.0, 0.0),
            ],
            ..EstimatorTrack::default()
        };
        let revised = vec![
            PoseEstimate::certain(Pose2::new(1.0, 1.0, 0.0)),
            PoseEstimate::certain(Pose2::new(2.0, 2.0, std::f64::consts::FRAC_PI_2)),
        ];
        let mut est = Offline(revised.clone());
        let (eval_t, control_t) = ([0.2, 0.6], [0.0, 0.2, 0.4, 0.6, 0.8]);
        finish_estimator(&mut est, "s", 0, &eval_t, &control_t, &mut track).unwrap();
        assert_eq!(track.eval, revised);
        let got: Vec<(f64, f64)> = track.control.iter().map(|p| (p.x, p.y)).collect();
        let want = [(0.0, 0.0), (1.0, 1.0), (1.5, 1.0), (2.0, 2.0), (2.0, 2.25)];
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g.0 - w.0).abs() < 1e-12 && (g.1 - w.1).abs() < 1e-12,
                "{got:?}"
            );
        }
        // A wrong count is an error naming the estimator.
        let mut short = Offline(vec![revised[0]]);
        let e = finish_estimator(&mut short, "s", 3, &eval_t, &[], &mut track).unwrap_err();
        assert!(e.to_string().contains("1 estimates for 2"), "{e}");
    }
}
