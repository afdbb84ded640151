//! The active-SLAM fields of the observation: this step's landmark observations and the
//! estimator's map around the robot, both padded to a fixed size with a mask.
//!
//! | name | shape | unit | content |
//! |---|---|---|---|
//! | `landmark_range` | `[M]` | m | ranges of this step's observations, nearest first |
//! | `landmark_bearing` | `[M]` | rad | their bearings, sensor frame |
//! | `landmark_mask` | `[M]` | 1 | 1 for a real observation, 0 for padding |
//! | `map_size` | `[1]` | 1 | landmarks in the estimator's map |
//! | `map_landmarks` | `[K, 2]` | m | the K map landmarks nearest the estimated pose, in its frame |
//! | `map_landmark_cov` | `[K, 3]` | m² | their covariances `(xx, xy, yy)` in that frame |
//! | `map_mask` | `[K]` | 1 | 1 for a map landmark, 0 for padding |
//!
//! Padding rows are all 0. Everything comes from [`Belief`], i.e. from the estimator's outputs
//! and the measurements it was given.

use crate::gym::belief::Belief;
use crate::gym::obs::{COV_BOUND, ObsField};

/// Largest `M` and `K` (task parameters `max_observations`, `nearest_landmarks`).
pub(crate) const MAX_ROWS: usize = 64;

/// Highest `map_size` the observation reports (larger maps read this).
pub(crate) const MAP_SIZE_BOUND: f64 = 1.0e6;

/// The sizes of the active-SLAM fields.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SlamShape {
    /// `M`: observation rows.
    pub observations: usize,
    /// `K`: map rows.
    pub nearest: usize,
    /// The landmark sensor's range, metres (the bound of `landmark_range`).
    pub range_max: f64,
    /// Bound on a robot-frame map coordinate, metres.
    pub map_bound: f64,
}

impl SlamShape {
    /// The fields, in observation order.
    pub(crate) fn fields(&self) -> Vec<ObsField> {
        let (m, k) = (self.observations, self.nearest);
        let pi = std::f32::consts::PI;
        vec![
            field(
                "landmark_range",
                vec![m],
                0.0,
                self.range_max as f32,
                "m",
                "ranges of this step's landmark observations, nearest first; 0 = padding",
            ),
            field(
                "landmark_bearing",
                vec![m],
                -pi,
                pi,
                "rad",
                "bearings of those observations in the sensor frame (left positive)",
            ),
            field(
                "landmark_mask",
                vec![m],
                0.0,
                1.0,
                "1",
                "1 where the landmark_* row is an observation, 0 for padding",
            ),
            field(
                "map_size",
                vec![1],
                0.0,
                MAP_SIZE_BOUND as f32,
                "1",
                "number of landmarks in the estimator's map",
            ),
            field(
                "map_landmarks",
                vec![k, 2],
                -(self.map_bound as f32),
                self.map_bound as f32,
                "m",
                "the nearest map landmarks' means in the estimated robot frame, nearest first",
            ),
            field(
                "map_landmark_cov",
                vec![k, 3],
                -(COV_BOUND as f32),
                COV_BOUND as f32,
                "m^2",
                "their covariances (xx, xy, yy) rotated into the estimated robot frame",
            ),
            field(
                "map_mask",
                vec![k],
                0.0,
                1.0,
                "1",
                "1 where the map_* row is a map landmark, 0 for padding",
            ),
        ]
    }

    /// Number of values the fields hold.
    pub(crate) fn len(&self) -> usize {
        3 * self.observations + 1 + 6 * self.nearest
    }

    /// Writes the fields of `belief` (all 0 without one) through `put(value, low, high)`.
    pub(crate) fn write(&self, belief: Option<&Belief>, put: &mut impl FnMut(f64, f64, f64)) {
        let Some(b) = belief else {
            (0..self.len()).for_each(|_| put(0.0, 0.0, 0.0));
            return;
        };
        let pi = std::f64::consts::PI;
        let n = b.observations.len().min(self.observations);
        let obs = &b.observations[..n];
        let pad = self.observations - n;
        for z in obs {
            put(z.range, 0.0, self.range_max);
        }
        (0..pad).for_each(|_| put(0.0, 0.0, 0.0));
        for z in obs {
            put(z.bearing, -pi, pi);
        }
        (0..pad).for_each(|_| put(0.0, 0.0, 0.0));
        (0..n).for_each(|_| put(1.0, 0.0, 1.0));
        (0..pad).for_each(|_| put(0.0, 0.0, 0.0));
        put(b.map.len() as f64, 0.0, MAP_SIZE_BOUND);
        let mut near = [(0.0, 0usize); MAX_ROWS];
        let near = &mut near[..self.nearest];
        let k = b.nearest(near);
        let pose = b.pose.pose;
        let (s, c) = pose.theta.sin_cos();
        let mb = self.map_bound;
        for &(_, i) in &near[..k] {
            let d = b.map[i].mean - pose.position();
            put(c * d.x + s * d.y, -mb, mb);
            put(-s * d.x + c * d.y, -mb, mb);
        }
        (0..2 * (self.nearest - k)).for_each(|_| put(0.0, 0.0, 0.0));
        for &(_, i) in &near[..k] {
            // Rᵀ Σ R with R the rotation by θ.
            let m = &b.map[i].cov;
            let (xx, xy, yy) = (m[(0, 0)], 0.5 * (m[(0, 1)] + m[(1, 0)]), m[(1, 1)]);
            put(
                c * c * xx + 2.0 * c * s * xy + s * s * yy,
                -COV_BOUND,
                COV_BOUND,
            );
            put(
                (c * c - s * s) * xy + c * s * (yy - xx),
                -COV_BOUND,
                COV_BOUND,
            );
            put(
                s * s * xx - 2.0 * c * s * xy + c * c * yy,
                -COV_BOUND,
                COV_BOUND,
            );
        }
        (0..3 * (self.nearest - k)).for_each(|_| put(0.0, 0.0, 0.0));
        (0..k).for_each(|_| put(1.0, 0.0, 1.0));
        (0..self.nearest - k).for_each(|_| put(0.0, 0.0, 0.0));
    }
}

/// One field (a shorter constructor for the table above).
fn field(
    name: &'static str,
    shape: Vec<usize>,
    low: f32,
    high: f32,
    unit: &'static str,
    doc: &'static str,
) -> ObsField {
    ObsField {
        name,
        shape,
        low,
        high,
        unit,
        doc,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3};
    use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate, RangeBearing};

    fn shape() -> SlamShape {
        SlamShape {
            observations: 3,
            nearest: 2,
            range_max: 15.0,
            map_bound: 100.0,
        }
    }

    fn collect(shape: &SlamShape, b: Option<&Belief>) -> Vec<f64> {
        let mut out = Vec::new();
        shape.write(b, &mut |v: f64, lo: f64, hi: f64| out.push(v.clamp(lo, hi)));
        out
    }

    #[test]
    fn rows_are_padded_masked_and_in_the_robot_frame() {
        let s = shape();
        let total: usize = s.fields().iter().map(ObsField::len).sum();
        assert_eq!(total, s.len());
        assert_eq!(collect(&s, None), vec![0.0; s.len()]);
        let lm = |x: f64, y: f64, cov: Matrix2<f64>| LandmarkEstimate {
            id: None,
            mean: Point2::new(x, y),
            cov,
        };
        let b = Belief {
            // At (1, 1) facing +y: world +y is robot +x, world +x is robot −y.
            pose: PoseEstimate {
                pose: Pose2::new(1.0, 1.0, std::f64::consts::FRAC_PI_2),
                cov: Matrix3::identity(),
            },
            map: vec![
                lm(1.0, 4.0, Matrix2::new(4.0, 0.0, 0.0, 1.0)),
                lm(50.0, 1.0, Matrix2::identity()),
                lm(3.0, 1.0, Matrix2::new(1.0, 0.5, 0.5, 2.0)),
            ],
            observations: vec![RangeBearing {
                range: 20.0,
                bearing: 0.5,
            }],
        };
        let v = collect(&s, Some(&b));
        assert_eq!(&v[0..3], &[15.0, 0.0, 0.0], "range clamped, then padding");
        assert_eq!(&v[3..6], &[0.5, 0.0, 0.0]);
        assert_eq!(&v[6..9], &[1.0, 0.0, 0.0]);
        assert_eq!(v[9], 3.0, "map size");
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
        // Nearest: (3, 1) at distance 2 (robot frame (0, −2)), then (1, 4) at 3 (robot (3, 0)).
        assert!(
            close(&v[10..14], &[0.0, -2.0, 3.0, 0.0]),
            "{:?}",
            &v[10..14]
        );
        // Rotated covariances: [[1, .5], [.5, 2]] → (2, −0.5, 1); diag(4, 1) → (1, 0, 4).
        assert!(
            close(&v[14..20], &[2.0, -0.5, 1.0, 1.0, 0.0, 4.0]),
            "{:?}",
            &v[14..20]
        );
        assert_eq!(&v[20..22], &[1.0, 1.0]);
    }
}
