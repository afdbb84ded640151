//! Measurement types: range–bearing observations, true landmark ids (D7) and lidar scans.

use crate::Real;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// One range–bearing observation `z = (r, b)`: range in metres, bearing in radians in the sensor
/// frame, wrapped to [−π, π).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RangeBearing {
    /// Range, metres.
    pub range: Real,
    /// Bearing, radians, counter-clockwise from the sensor's forward axis.
    pub bearing: Real,
}

/// The true landmark ids of a list of observations, in the same order (D7).
///
/// Only the `known` data-association mode may read them; they are a separate type so that an
/// estimator running with unknown association has to go out of its way to touch them.
/// A false detection has id [`TrueIds::CLUTTER`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrueIds(Vec<u32>);

impl TrueIds {
    /// The id reported for a false detection (clutter), which matches no landmark.
    pub const CLUTTER: u32 = u32::MAX;

    /// Wraps a list of ids.
    pub fn new(ids: Vec<u32>) -> Self {
        Self(ids)
    }

    /// The ids, for known data association only.
    pub fn for_known_association(&self) -> &[u32] {
        &self.0
    }

    /// Mutable access for the producer (the simulator), which refills the buffer each scan.
    pub fn buffer_mut(&mut self) -> &mut Vec<u32> {
        &mut self.0
    }
}

/// The landmark observations of one observation step.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LandmarkObservations {
    /// Observations, ordered by increasing true id (Bailey's order; docs/models.md#landmark-detector).
    pub z: Vec<RangeBearing>,
    /// The true ids of `z`, same length and order.
    pub ids: TrueIds,
}

impl LandmarkObservations {
    /// Clears both lists, keeping their allocations.
    pub fn clear(&mut self) {
        self.z.clear();
        self.ids.buffer_mut().clear();
    }
}

/// The beam layout of a lidar: beam `j` points at `angle_min + j·angle_increment` in the sensor frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScanLayout {
    /// Angle of beam 0, radians.
    pub angle_min: Real,
    /// Angle between consecutive beams, radians.
    pub angle_increment: Real,
    /// Number of beams.
    pub beams: usize,
    /// Smallest valid range, metres.
    pub range_min: Real,
    /// Ranges at or beyond this are invalid, metres.
    pub range_max: Real,
}

impl ScanLayout {
    /// The sensor-frame angle of beam `j`.
    #[inline]
    pub fn angle(&self, j: usize) -> Real {
        self.angle_min + j as Real * self.angle_increment
    }
}

/// One lidar scan. Invalid beams (no return, dropout, out of range) are `f64::INFINITY` (D8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LidarScan {
    /// The beam layout, shared by every scan of one sensor.
    pub layout: Arc<ScanLayout>,
    /// One range per beam, metres, or `INFINITY`.
    pub ranges: Vec<Real>,
}
