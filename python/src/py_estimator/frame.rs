//! [`Frame`]: one control step's measurements as `update(frame)` receives them, fresh NumPy
//! arrays the estimator may keep.

use numpy::PyArray1;
use pyo3::prelude::*;
use swarmslam_core::{SensorFrame, TrueIds};

/// The measurements of one control step (docs/python_estimators.md#frame).
#[pyclass(module = "swarmslam._swarmslam", frozen, get_all)]
pub struct Frame {
    /// Control-step index, from 0.
    pub step: u64,
    /// Time at the end of the step, seconds.
    pub t: f64,
    /// Length of the step, seconds.
    pub dt: f64,
    /// The noisy control / odometry `(v, w)` of the step (m/s; rad or rad/s).
    pub control: (f64, f64),
    /// Landmark ranges, metres (float64, shape `(n,)`), or `None` off observation steps.
    pub landmark_ranges: Option<Py<PyArray1<f64>>>,
    /// Landmark bearings from the sensor's forward axis, radians (float64, `(n,)`), or `None`.
    pub landmark_bearings: Option<Py<PyArray1<f64>>>,
    /// The true landmark ids, for known association (int64, `(n,)`; −1 for clutter), or `None`.
    pub landmark_ids: Option<Py<PyArray1<i64>>>,
    /// Lidar ranges, one per beam, metres, `inf` without a return (float64), or `None`.
    pub lidar_ranges: Option<Py<PyArray1<f64>>>,
    /// Methane concentration, mg/m³, or `None` off sample steps.
    pub methane: Option<f64>,
}

#[pymethods]
impl Frame {
    fn __repr__(&self) -> String {
        format!(
            "Frame(step={}, t={}, landmarks={}, lidar={}, methane={:?})",
            self.step,
            self.t,
            self.landmark_ranges.is_some(),
            self.lidar_ranges.is_some(),
            self.methane
        )
    }
}

impl Frame {
    /// True if `frame` carries a measurement `update` is called with.
    pub fn has_measurement(frame: &SensorFrame) -> bool {
        frame.landmarks.is_some() || frame.lidar.is_some() || frame.methane.is_some()
    }

    /// The frame object of `frame`.
    pub fn new(py: Python<'_>, frame: &SensorFrame) -> Self {
        let (landmark_ranges, landmark_bearings, landmark_ids) = match &frame.landmarks {
            Some(obs) => (
                Some(PyArray1::from_iter(py, obs.z.iter().map(|z| z.range)).unbind()),
                Some(PyArray1::from_iter(py, obs.z.iter().map(|z| z.bearing)).unbind()),
                Some(
                    PyArray1::from_iter(
                        py,
                        obs.ids.for_known_association().iter().map(|&id| {
                            if id == TrueIds::CLUTTER {
                                -1
                            } else {
                                i64::from(id)
                            }
                        }),
                    )
                    .unbind(),
                ),
            ),
            None => (None, None, None),
        };
        Self {
            step: frame.step,
            t: frame.t,
            dt: frame.dt,
            control: (frame.control.v, frame.control.w),
            landmark_ranges,
            landmark_bearings,
            landmark_ids,
            lidar_ranges: frame
                .lidar
                .as_ref()
                .map(|s| PyArray1::from_slice(py, &s.ranges).unbind()),
            methane: frame.methane,
        }
    }
}
