//! What an estimator reports.

use crate::{Point2, Pose2, Real};
use nalgebra::{Matrix2, Matrix3};
use serde::{Deserialize, Serialize};

/// A pose estimate with its covariance (state = [x, y, θ] in m, m, rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseEstimate {
    /// Mean pose.
    pub pose: Pose2,
    /// 3×3 covariance of `(x, y, θ)`; zero when the estimator has none (dead reckoning).
    pub cov: Matrix3<Real>,
}

impl PoseEstimate {
    /// A pose with zero covariance.
    pub fn certain(pose: Pose2) -> Self {
        Self {
            pose,
            cov: Matrix3::zeros(),
        }
    }
}

/// One landmark of an estimated map.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandmarkEstimate {
    /// The true id this estimate was created for, in known-association mode only.
    pub id: Option<u32>,
    /// Mean position, metres.
    pub mean: Point2,
    /// 2×2 covariance, m².
    pub cov: Matrix2<Real>,
}
