//! The observation: [`ObsSpec`] (what each field is, with bounds and units) and the flattened
//! writer.
//!
//! Fields, in this order, each present only when the scenario has what it needs:
//!
//! | name | shape | unit | present when |
//! |---|---|---|---|
//! | `lidar` | `[beams]` | m | the scenario has `[sensors.lidar]` |
//! | `odometry` | `[2]` | m/s, rad/s (rad for a bicycle's steer) | always |
//! | `methane` | `[1]` | mg/m³ | the scenario has `[sensors.methane]` |
//! | `estimate_pose` | `[3]` | m, m, rad | an estimator runs in the loop |
//! | `estimate_cov` | `[3, 3]` | m², m·rad, rad² | an estimator runs in the loop |
//! | `targets` | `[n, 3]` | m, m, 1 | the task has targets (inspection points, waypoints) |
//! | `landmark_*`, `map_*` | see [`crate::gym::obs_slam`] | | the active-SLAM tasks |
//!
//! Every written value is finite and inside its field's `[low, high]`: values beyond the bounds
//! are clamped and a non-finite value (a diverged estimator) is written as 0.

use crate::gym::belief::Belief;
use crate::gym::obs_slam::SlamShape;
use crate::gym::tasks::Target;
use std::ops::Range;
use swarmslam_core::{Control, PoseEstimate};

/// One field of the observation `Dict`.
#[derive(Clone, Debug, PartialEq)]
pub struct ObsField {
    /// Field name: `lidar`, `odometry`, `methane`, `estimate_pose`, `estimate_cov` or `targets`.
    pub name: &'static str,
    /// Shape (row-major); the flattened observation holds `shape.iter().product()` values.
    pub shape: Vec<usize>,
    /// Lower bound of every element.
    pub low: f32,
    /// Upper bound of every element.
    pub high: f32,
    /// Units of the elements.
    pub unit: &'static str,
    /// One-line description.
    pub doc: &'static str,
}

impl ObsField {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    /// True if the field holds no element (a `targets` field of an empty list).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The ordered fields of an observation; the flattened observation concatenates them in order.
#[derive(Clone, Debug, PartialEq)]
pub struct ObsSpec {
    fields: Vec<ObsField>,
    offsets: Vec<usize>,
}

impl ObsSpec {
    /// A spec of `fields`, in order.
    pub fn new(fields: Vec<ObsField>) -> Self {
        let mut offsets = Vec::with_capacity(fields.len() + 1);
        let mut at = 0;
        for f in &fields {
            offsets.push(at);
            at += f.len();
        }
        offsets.push(at);
        Self { fields, offsets }
    }

    /// The fields, in order.
    pub fn fields(&self) -> &[ObsField] {
        &self.fields
    }

    /// Length of the flattened observation.
    pub fn flat_len(&self) -> usize {
        *self.offsets.last().unwrap_or(&0)
    }

    /// The field called `name`.
    pub fn field(&self, name: &str) -> Option<&ObsField> {
        self.fields.iter().find(|f| f.name == name)
    }

    /// Where field `name` sits in the flattened observation.
    pub fn range(&self, name: &str) -> Option<Range<usize>> {
        let i = self.fields.iter().position(|f| f.name == name)?;
        Some(self.offsets[i]..self.offsets[i + 1])
    }

    /// True if `flat` has the right length and every element lies within its field's bounds.
    pub fn contains(&self, flat: &[f32]) -> bool {
        flat.len() == self.flat_len()
            && self
                .fields
                .iter()
                .zip(self.offsets.windows(2))
                .all(|(f, w)| {
                    flat[w[0]..w[1]]
                        .iter()
                        .all(|v| v.is_finite() && *v >= f.low && *v <= f.high)
                })
    }
}

/// Highest methane reading the observation reports, mg/m³: the plume model is singular at the
/// source, and a real sensor saturates (100 000 mg/m³ ≈ 15 % methane by volume, beyond the
/// 5 % lower explosive limit where a catalytic sensor's scale ends).
pub const METHANE_SATURATION: f64 = 1.0e5;

/// Bound on the magnitude of covariance entries, (m or rad)².
pub const COV_BOUND: f64 = 1.0e6;

/// What a scenario provides, fixing the spec and the writer's clamps.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ObsLayout {
    /// The spec built from the rest.
    pub spec: ObsSpec,
    lidar_beams: Option<usize>,
    lidar_max: f64,
    odometry_bound: f64,
    methane: bool,
    estimate: bool,
    pose_bound: (f64, f64),
    targets: usize,
    target_bound: (f64, f64),
    slam: Option<SlamShape>,
}

/// The inputs of one flattened observation.
pub(crate) struct ObsInput<'a> {
    /// Ranges of the latest scan (metres, `INFINITY` for invalid beams).
    pub lidar: &'a [f64],
    /// Latest odometry `(v, w)`.
    pub odometry: Control,
    /// Latest methane reading, mg/m³.
    pub methane: f64,
    /// The estimator's current estimate, when one runs.
    pub estimate: Option<&'a PoseEstimate>,
    /// The task's targets.
    pub targets: &'a [Target],
    /// The estimator's belief, in the active-SLAM tasks.
    pub belief: Option<&'a Belief>,
}

/// What [`ObsLayout::new`] needs to know about the scenario.
pub(crate) struct ObsShape {
    /// `(beams, range_max)` of the lidar, if any.
    pub lidar: Option<(usize, f64)>,
    /// Magnitude bound of the odometry components.
    pub odometry_bound: f64,
    /// Whether a methane sensor is fitted.
    pub methane: bool,
    /// Whether an estimator runs.
    pub estimate: bool,
    /// World bounds `(min corner, max corner)`, metres.
    pub world_bounds: ([f64; 2], [f64; 2]),
    /// Number of task targets (0: no `targets` field).
    pub targets: usize,
    /// The sizes of the active-SLAM fields (`None`: no such fields). Its `map_bound` is
    /// replaced by the layout's own bound.
    pub slam: Option<SlamShape>,
}

impl ObsLayout {
    /// The spec and writer for a scenario of `shape`.
    ///
    /// The estimate's position may leave the world (a drifting estimator): its bounds are the
    /// world's bounds grown by the world's larger extent on every side.
    pub(crate) fn new(shape: &ObsShape) -> Self {
        let (lo, hi) = shape.world_bounds;
        let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let pose_bound = (
            (lo[0].min(lo[1]) - extent).min(-std::f64::consts::PI),
            (hi[0].max(hi[1]) + extent).max(std::f64::consts::PI),
        );
        let target_bound = (lo[0].min(lo[1]).min(0.0), hi[0].max(hi[1]).max(1.0));
        let mut fields = Vec::new();
        if let Some((beams, range_max)) = shape.lidar {
            fields.push(ObsField {
                name: "lidar",
                shape: vec![beams],
                low: 0.0,
                high: range_max as f32,
                unit: "m",
                doc: "latest scan's ranges, beam 0 first; invalid beams read range_max",
            });
        }
        fields.push(ObsField {
            name: "odometry",
            shape: vec![2],
            low: -(shape.odometry_bound as f32),
            high: shape.odometry_bound as f32,
            unit: "m/s, rad/s (rad: a bicycle's steering angle)",
            doc: "noisy odometry (v, w) of the last control step",
        });
        if shape.methane {
            fields.push(ObsField {
                name: "methane",
                shape: vec![1],
                low: 0.0,
                high: METHANE_SATURATION as f32,
                unit: "mg/m^3",
                doc: "latest methane reading (0 below the detection floor)",
            });
        }
        if shape.estimate {
            fields.push(ObsField {
                name: "estimate_pose",
                shape: vec![3],
                low: pose_bound.0 as f32,
                high: pose_bound.1 as f32,
                unit: "m, m, rad",
                doc: "estimator's pose mean (x, y, theta)",
            });
            fields.push(ObsField {
                name: "estimate_cov",
                shape: vec![3, 3],
                low: -(COV_BOUND as f32),
                high: COV_BOUND as f32,
                unit: "m^2, m rad, rad^2",
                doc: "estimator's 3x3 covariance of (x, y, theta), row-major",
            });
        }
        if shape.targets > 0 {
            fields.push(ObsField {
                name: "targets",
                shape: vec![shape.targets, 3],
                low: target_bound.0 as f32,
                high: target_bound.1 as f32,
                unit: "m, m, 1",
                doc: "task targets in the world frame: (x, y, visited 0/1) per row",
            });
        }
        // A robot-frame map coordinate is a difference of two positions within the pose bounds.
        let slam = shape.slam.map(|s| SlamShape {
            map_bound: 2.0 * (pose_bound.1 - pose_bound.0),
            ..s
        });
        if let Some(s) = &slam {
            fields.extend(s.fields());
        }
        Self {
            spec: ObsSpec::new(fields),
            lidar_beams: shape.lidar.map(|(b, _)| b),
            lidar_max: shape.lidar.map_or(0.0, |(_, r)| r),
            odometry_bound: shape.odometry_bound,
            methane: shape.methane,
            estimate: shape.estimate,
            pose_bound,
            targets: shape.targets,
            target_bound,
            slam,
        }
    }

    /// Writes the flattened observation of `input` into `out`.
    ///
    /// # Panics
    /// If `out.len()` differs from [`ObsSpec::flat_len`] (a caller bug; the public entry points
    /// check the length first).
    pub(crate) fn write(&self, input: &ObsInput<'_>, out: &mut [f32]) {
        assert_eq!(out.len(), self.spec.flat_len(), "observation buffer length");
        let mut at = 0;
        if let Some(beams) = self.lidar_beams {
            // Invalid beams (+inf) read range_max, as documented; rounding to f32 is monotone,
            // so a range below range_max stays at or below its f32 bound.
            let max = self.lidar_max;
            for (j, o) in out[..beams].iter_mut().enumerate() {
                let r = input.lidar.get(j).copied().unwrap_or(f64::INFINITY);
                *o = if r < max {
                    r.max(0.0) as f32
                } else {
                    max as f32
                };
            }
            at = beams;
        }
        // Bounds past f32's range (e.g. from absurd but valid noise, 1e224 m/s) would cast to
        // ±inf: every value is also saturated at ±f32::MAX, so an observation is always finite.
        let f32_max = f64::from(f32::MAX);
        let mut put = |v: f64, lo: f64, hi: f64| {
            out[at] = if v.is_finite() {
                v.clamp(lo, hi).clamp(-f32_max, f32_max) as f32
            } else {
                0.0
            };
            at += 1;
        };
        let b = self.odometry_bound;
        put(input.odometry.v, -b, b);
        put(input.odometry.w, -b, b);
        if self.methane {
            put(input.methane, 0.0, METHANE_SATURATION);
        }
        if self.estimate {
            let (lo, hi) = self.pose_bound;
            match input.estimate {
                Some(e) => {
                    put(e.pose.x, lo, hi);
                    put(e.pose.y, lo, hi);
                    put(e.pose.theta, lo, hi);
                    for r in 0..3 {
                        for c in 0..3 {
                            put(e.cov[(r, c)], -COV_BOUND, COV_BOUND);
                        }
                    }
                }
                None => (0..12).for_each(|_| put(0.0, lo, hi)),
            }
        }
        let (lo, hi) = self.target_bound;
        for k in 0..self.targets {
            match input.targets.get(k) {
                Some(t) => {
                    put(t.position.x, lo, hi);
                    put(t.position.y, lo, hi);
                    put(if t.visited { 1.0 } else { 0.0 }, lo, hi);
                }
                None => (0..3).for_each(|_| put(0.0, lo, hi)),
            }
        }
        if let Some(s) = &self.slam {
            s.write(input.belief, &mut put);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;
    use swarmslam_core::{Point2, Pose2};

    fn layout() -> ObsLayout {
        ObsLayout::new(&ObsShape {
            lidar: Some((4, 10.0)),
            odometry_bound: 2.0,
            methane: true,
            estimate: true,
            world_bounds: ([0.0, 0.0], [20.0, 20.0]),
            targets: 2,
            slam: None,
        })
    }

    #[test]
    fn fields_are_ordered_with_offsets_and_values_clamped() {
        let l = layout();
        let names: Vec<_> = l.spec.fields().iter().map(|f| f.name).collect();
        assert_eq!(
            names,
            [
                "lidar",
                "odometry",
                "methane",
                "estimate_pose",
                "estimate_cov",
                "targets"
            ]
        );
        assert_eq!(l.spec.flat_len(), 4 + 2 + 1 + 3 + 9 + 6);
        assert_eq!(l.spec.range("methane"), Some(6..7));
        let est = PoseEstimate {
            pose: Pose2::new(1.0, -2.0, 0.5),
            cov: Matrix3::from_diagonal_element(f64::NAN),
        };
        let targets = [Target {
            position: Point2::new(3.0, 4.0),
            visited: true,
        }];
        let mut out = vec![-7.0f32; l.spec.flat_len()];
        l.write(
            &ObsInput {
                lidar: &[1.5, f64::INFINITY, 50.0],
                odometry: Control::new(0.5, -9.0),
                methane: 1e9,
                estimate: Some(&est),
                targets: &targets,
                belief: None,
            },
            &mut out,
        );
        assert_eq!(&out[..4], &[1.5, 10.0, 10.0, 10.0]);
        assert_eq!(&out[4..6], &[0.5, -2.0]);
        assert_eq!(out[6], METHANE_SATURATION as f32);
        assert_eq!(&out[7..10], &[1.0, -2.0, 0.5]);
        assert_eq!(out[10], 0.0, "NaN covariance written as 0");
        assert_eq!(&out[19..25], &[3.0, 4.0, 1.0, 0.0, 0.0, 0.0]);
        assert!(l.spec.contains(&out));
        out[0] = 11.0;
        assert!(!l.spec.contains(&out));
        assert!(!l.spec.contains(&out[1..]));
    }
}
