//! Point-landmark extraction from a lidar scan (docs/models.md#point-landmark-extraction, D9): breakpoint
//! segmentation, size filter, centroid with the circle correction, range–bearing output.
//!
//! **Accuracy (derived, noiseless scan of a circle of radius `ρ` at distance `D`, beam spacing
//! `Δφ`).** Beams uniform in sensor angle hit the visible arc with a density `∝ cos ψ` in the arc
//! angle `ψ`, so the hit centroid lies `π ρ / 4 ≈ 0.785 ρ` in front of the centre (for `D ≫ ρ`),
//! not `2ρ/π`. The docs/models.md#point-landmark-extraction correction adds `w/π ≈ 2ρ/π ≈ 0.637 ρ`, so a bias of about
//! `(π/4 − 2/π) ρ ≈ 0.149 ρ` towards the sensor remains; the extent `w` underestimates `2ρ` by
//! at most about `2 D Δφ` (the edge beams), which shortens the correction by at most `D Δφ`.
//! The recovered centre is therefore within `0.15 ρ + D Δφ` of the true centre (tested). For the
//! P2 objects (ρ ≲ 0.3 m) the bias is ≲ 0.045 m, below the default extraction noise `σ_r = 0.05 m`.
//!
//! The lidar frame is taken as the robot frame (the scenario schema has no lidar mount offset).

use crate::EstimatorError;
use serde::{Deserialize, Serialize};
use swarmslam_core::{LidarScan, RangeBearing, Real};

/// Parameters of the extractor (TOML keys as the field names, every key optional).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ScanLandmarkConfig {
    /// Break distance between consecutive points of one cluster, metres (default 0.2).
    pub d_break: Real,
    /// Minimum number of points of a kept cluster (default 3).
    pub n_min: usize,
    /// Maximum extent `‖p_last − p_first‖` of a kept cluster, metres (default 1.0); wider
    /// clusters are walls.
    pub w_max: Real,
    /// Apply the circle correction `c ← c + (w/π) c/‖c‖` (default true).
    pub radius_correction: bool,
    /// Drop clusters that touch either edge of a scan narrower than a full circle (default
    /// true): the object may go on beyond the field of view, so the centroid lies off the
    /// object's, and a filter maps it as a new landmark.
    pub reject_edge: bool,
    /// Drop clusters whose neighbouring beam on either side returned more than `d_break` nearer
    /// than the cluster's end point, i.e. partly occluded ones (default false: on
    /// `pioneer_line.toml` it removed no ghost and raised the pose RMSE from 0.37 to 0.47 m).
    pub reject_occluded: bool,
}

impl Default for ScanLandmarkConfig {
    fn default() -> Self {
        Self {
            d_break: 0.2,
            n_min: 3,
            w_max: 1.0,
            radius_correction: true,
            reject_edge: true,
            reject_occluded: false,
        }
    }
}

impl ScanLandmarkConfig {
    /// Checks every parameter; `prefix` is prepended to the key names in errors.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for a non-finite or non-positive `d_break` or
    /// `w_max`, or `n_min = 0`.
    pub fn validate(&self, prefix: &str) -> Result<(), EstimatorError> {
        let bad = |k: &str, m: String| EstimatorError::InvalidParameter {
            field: format!("{prefix}{k}"),
            message: m,
        };
        if !(self.d_break.is_finite() && self.d_break > 0.0) {
            return Err(bad(
                "d_break",
                format!("must be finite and > 0, got {}", self.d_break),
            ));
        }
        if !(self.w_max.is_finite() && self.w_max > 0.0) {
            return Err(bad(
                "w_max",
                format!("must be finite and > 0, got {}", self.w_max),
            ));
        }
        if self.n_min == 0 {
            return Err(bad("n_min", "must be at least 1".to_string()));
        }
        Ok(())
    }
}

/// The running sums of the current cluster.
#[derive(Clone, Copy, Debug, Default)]
struct Cluster {
    n: usize,
    sum: [Real; 2],
    first: [Real; 2],
    last: [Real; 2],
    /// Position in segmentation order (0 … beams − 1) of the first and last point.
    k_first: usize,
    k_last: usize,
}

/// The docs/models.md#point-landmark-extraction extractor. Allocation-free per scan (it writes into the caller's buffer).
///
/// Segmentation runs over the beams in order; for a full-circle scan (`beams · Δφ ≥ 2π − Δφ/2`)
/// it starts after the first break, so that an object straddling beam 0 is one cluster.
///
/// ```
/// use std::sync::Arc;
/// use swarmslam_core::{LidarScan, ScanLayout};
/// use swarmslam_estimators::features::{ScanLandmarkConfig, ScanLandmarkExtractor};
/// let layout = ScanLayout { angle_min: -0.12, angle_increment: 0.01, beams: 25,
///                           range_min: 0.1, range_max: 10.0 };
/// // A flat patch 0.2 m wide at 2 m, open space either side: one landmark straight ahead.
/// let ranges = (0..25)
///     .map(|j| {
///         let a = -0.12 + 0.01 * j as f64;
///         if a.abs() <= 0.1 + 1e-9 { 2.0 / a.cos() } else { f64::INFINITY }
///     })
///     .collect();
/// let scan = LidarScan { layout: Arc::new(layout), ranges };
/// let mut out = Vec::new();
/// ScanLandmarkExtractor::new(ScanLandmarkConfig::default()).extract(&scan, &mut out);
/// assert_eq!(out.len(), 1);
/// assert!(out[0].bearing.abs() < 1e-9);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ScanLandmarkExtractor {
    cfg: ScanLandmarkConfig,
}

impl ScanLandmarkExtractor {
    /// An extractor with these (validated) parameters.
    pub fn new(cfg: ScanLandmarkConfig) -> Self {
        Self { cfg }
    }

    /// The parameters.
    pub fn config(&self) -> &ScanLandmarkConfig {
        &self.cfg
    }

    /// Clears `out` and appends one observation per kept cluster, in beam order.
    pub fn extract(&self, scan: &LidarScan, out: &mut Vec<RangeBearing>) {
        out.clear();
        let l = &scan.layout;
        let n = scan.ranges.len().min(l.beams);
        if n == 0 {
            return;
        }
        let point = |j: usize| -> Option<[Real; 2]> {
            let r = scan.ranges[j];
            (r.is_finite() && r >= l.range_min && r < l.range_max).then(|| {
                let (s, c) = l.angle(j).sin_cos();
                [r * c, r * s]
            })
        };
        let d2 = self.cfg.d_break * self.cfg.d_break;
        let joined = |a: Option<[Real; 2]>, b: Option<[Real; 2]>| match (a, b) {
            (Some(a), Some(b)) => dist2(a, b) <= d2,
            _ => false,
        };
        let full_circle = l.angle_increment.abs() * n as Real
            >= std::f64::consts::TAU - 0.5 * l.angle_increment.abs();
        // Start index: after the first break (full circle), else beam 0.
        let start = if full_circle {
            match (0..n).find(|&j| !joined(point((j + n - 1) % n), point(j))) {
                Some(s) => s,
                None => return, // one closed ring around the sensor: a wall
            }
        } else {
            0
        };
        let at = |k: usize| (start + k) % n;
        // Whether the cluster may be cut short: at a scan edge, or beside a nearer return.
        let partial = |c: &Cluster| -> bool {
            if self.cfg.reject_edge && !full_circle && (c.k_first == 0 || c.k_last + 1 >= n) {
                return true;
            }
            if !self.cfg.reject_occluded {
                return false;
            }
            let nearer = |k: usize, end: [Real; 2]| {
                let r = scan.ranges[at(k)];
                r.is_finite()
                    && r >= l.range_min
                    && r < l.range_max
                    && r < end[0].hypot(end[1]) - self.cfg.d_break
            };
            nearer((c.k_first + n - 1) % n, c.first) || nearer((c.k_last + 1) % n, c.last)
        };
        let mut c = Cluster::default();
        let mut prev: Option<[Real; 2]> = None;
        for k in 0..n {
            let p = point(at(k));
            if !joined(prev, p) {
                if !partial(&c) {
                    self.flush(&c, out);
                }
                c = Cluster::default();
            }
            if let Some(p) = p {
                if c.n == 0 {
                    c.first = p;
                    c.k_first = k;
                }
                c.n += 1;
                c.sum[0] += p[0];
                c.sum[1] += p[1];
                c.last = p;
                c.k_last = k;
            }
            prev = p;
        }
        if !partial(&c) {
            self.flush(&c, out);
        }
    }

    /// Emits a cluster if it passes the size filter (docs/models.md#point-landmark-extraction steps 3–5).
    fn flush(&self, c: &Cluster, out: &mut Vec<RangeBearing>) {
        if c.n < self.cfg.n_min.max(1) {
            return;
        }
        let w = dist2(c.first, c.last).sqrt();
        if w > self.cfg.w_max {
            return;
        }
        let mut x = c.sum[0] / c.n as Real;
        let mut y = c.sum[1] / c.n as Real;
        let norm = x.hypot(y);
        if norm <= 0.0 {
            return;
        }
        if self.cfg.radius_correction {
            let k = 1.0 + w / (std::f64::consts::PI * norm);
            x *= k;
            y *= k;
        }
        out.push(RangeBearing {
            range: x.hypot(y),
            bearing: y.atan2(x),
        });
    }
}

fn dist2(a: [Real; 2], b: [Real; 2]) -> Real {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}
