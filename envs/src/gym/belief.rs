//! [`Belief`]: what the estimator in the loop believes after a step (pose, pose covariance, map)
//! and the landmark observations it was given, held in buffers reused every step, so the active
//! SLAM task's observation and reward read estimator outputs only and the step allocates
//! nothing once the buffers have grown.

use swarmslam_core::{LandmarkEstimate, LandmarkObservations, PoseEstimate, RangeBearing};
use swarmslam_estimators::Estimator;

/// Floor added to every covariance's diagonal before a log-determinant, (m or rad)²: a
/// particle set collapsed onto one pose (or a landmark seen very often) then has a finite
/// entropy, 1 cm and 0.01 rad per axis at the least.
pub(crate) const ENTROPY_FLOOR: f64 = 1.0e-4;

/// The estimator's belief after the latest step and the observations of that step.
#[derive(Clone, Debug)]
pub(crate) struct Belief {
    /// The pose estimate (mean and 3 × 3 covariance).
    pub pose: PoseEstimate,
    /// The map the estimator reports, in its order (FastSLAM: the highest-weight particle's).
    pub map: Vec<LandmarkEstimate>,
    /// This step's landmark observations in the sensor frame, nearest first (empty on a step
    /// without a landmark scan).
    pub observations: Vec<RangeBearing>,
}

impl Belief {
    /// The belief of `estimator` before its first step, with room for `capacity` landmarks and
    /// observations (more only allocate once, when first seen).
    pub(crate) fn new(estimator: &dyn Estimator, capacity: usize) -> Self {
        let mut map = Vec::with_capacity(capacity);
        estimator.landmarks_into(&mut map);
        Self {
            pose: estimator.pose(),
            map,
            observations: Vec::with_capacity(capacity),
        }
    }

    /// Reads `estimator`'s belief after a step whose landmark scan (if any) was `landmarks`.
    pub(crate) fn update(
        &mut self,
        estimator: &dyn Estimator,
        landmarks: Option<&LandmarkObservations>,
    ) {
        self.pose = estimator.pose();
        estimator.landmarks_into(&mut self.map);
        self.observations.clear();
        if let Some(obs) = landmarks {
            self.observations.extend_from_slice(&obs.z);
            self.observations
                .sort_unstable_by(|a, b| a.range.total_cmp(&b.range));
        }
    }

    /// `½ ln det(Σ + εI)` of the pose covariance (nats, without the constant `(3/2) ln 2πe`).
    pub(crate) fn pose_entropy(&self) -> f64 {
        let c = &self.pose.cov;
        let f = ENTROPY_FLOOR;
        let m = nalgebra::Matrix3::new(
            c[(0, 0)] + f,
            c[(0, 1)],
            c[(0, 2)],
            c[(1, 0)],
            c[(1, 1)] + f,
            c[(1, 2)],
            c[(2, 0)],
            c[(2, 1)],
            c[(2, 2)] + f,
        );
        half_log_det(m.determinant(), 3)
    }

    /// The `k ≤ out.len()` map landmarks nearest the estimated position, nearest first, as
    /// indices into [`Self::map`] written to `out[..k]`; returns `k`. No allocation.
    pub(crate) fn nearest(&self, out: &mut [(f64, usize)]) -> usize {
        let p = self.pose.pose.position();
        let mut k = 0;
        for (i, l) in self.map.iter().enumerate() {
            let d2 = (l.mean - p).norm_squared();
            let d2 = if d2.is_finite() { d2 } else { f64::INFINITY };
            // Insertion into the sorted prefix, dropping the farthest when full.
            let mut at = k;
            while at > 0 && out[at - 1].0 > d2 {
                at -= 1;
            }
            if at == out.len() {
                continue;
            }
            let end = if k < out.len() { k } else { k - 1 };
            out.copy_within(at..end, at + 1);
            out[at] = (d2, i);
            k = (k + 1).min(out.len());
        }
        k
    }
}

/// `½ ln det(Σ + εI)` of a landmark's 2 × 2 covariance (nats, without the constant).
pub(crate) fn landmark_entropy(l: &LandmarkEstimate) -> f64 {
    let c = &l.cov;
    let f = ENTROPY_FLOOR;
    let det = (c[(0, 0)] + f) * (c[(1, 1)] + f) - c[(0, 1)] * c[(1, 0)];
    half_log_det(det, 2)
}

/// `½ ln det` of an `n × n` covariance from its determinant, kept finite: at least the floor's
/// `½ n ln ε`, at most `½ n ln 10¹²` (also for a NaN or non-positive determinant, a diverged
/// estimator: the most uncertain value).
fn half_log_det(det: f64, n: u32) -> f64 {
    let n = f64::from(n);
    let lo = 0.5 * n * ENTROPY_FLOOR.ln();
    let hi = 0.5 * n * 1.0e12f64.ln();
    if det.is_finite() && det > 0.0 {
        (0.5 * det.ln()).clamp(lo, hi)
    } else {
        hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3};
    use swarmslam_core::{Point2, Pose2};

    fn belief(points: &[[f64; 2]]) -> Belief {
        Belief {
            pose: PoseEstimate {
                pose: Pose2::new(0.0, 0.0, 0.0),
                cov: Matrix3::from_diagonal_element(0.01),
            },
            map: points
                .iter()
                .map(|p| LandmarkEstimate {
                    id: None,
                    mean: Point2::new(p[0], p[1]),
                    cov: Matrix2::identity(),
                })
                .collect(),
            observations: Vec::new(),
        }
    }

    #[test]
    fn nearest_keeps_the_k_closest_in_order() {
        let b = belief(&[
            [5.0, 0.0],
            [1.0, 0.0],
            [9.0, 0.0],
            [2.0, 0.0],
            [f64::NAN, 0.0],
        ]);
        let mut out = [(0.0, 0); 3];
        assert_eq!(b.nearest(&mut out), 3);
        assert_eq!(out.map(|(_, i)| i), [1, 3, 0]);
        let mut wide = [(0.0, 0); 8];
        assert_eq!(b.nearest(&mut wide), 5);
        assert_eq!(
            wide[..5].iter().map(|(_, i)| *i).collect::<Vec<_>>(),
            [1, 3, 0, 2, 4]
        );
        assert_eq!(belief(&[]).nearest(&mut out), 0);
    }

    #[test]
    fn entropies_are_finite_and_monotone() {
        let mut b = belief(&[]);
        let h = b.pose_entropy();
        b.pose.cov *= 4.0;
        assert!(b.pose_entropy() > h);
        b.pose.cov = Matrix3::zeros();
        assert_eq!(b.pose_entropy(), 1.5 * ENTROPY_FLOOR.ln());
        b.pose.cov = Matrix3::from_diagonal_element(f64::NAN);
        assert!(b.pose_entropy().is_finite());
        let l = |s: f64| LandmarkEstimate {
            id: Some(1),
            mean: Point2::new(0.0, 0.0),
            cov: Matrix2::from_diagonal_element(s),
        };
        assert!(landmark_entropy(&l(0.1)) < landmark_entropy(&l(0.2)));
        assert!(landmark_entropy(&l(-1.0)).is_finite());
    }
}
