//! [`Context`]: what a Python estimator's `reset(context)` is told about the trial, the fields of
//! [`EstimatorContext`] (never the truth beyond the shared initial pose).

use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmslam_core::{MotionModel, Pose2};
use swarmslam_estimators::EstimatorContext;

/// The trial as an estimator sees it at its start (docs/python_estimators.md#context).
#[pyclass(module = "swarmslam._swarmslam", frozen, get_all)]
pub struct Context {
    /// The estimator's id.
    pub id: String,
    /// Trial index m.
    pub trial: u32,
    /// The trial seed `s_m` (base seed + m), for the estimator's own random stream.
    pub seed: u64,
    /// The shared initial pose `(x, y, theta)`, metres and radians.
    pub initial_pose: (f64, f64, f64),
    /// Control step Δt, seconds.
    pub dt: f64,
    /// The motion model: `"bicycle"` or `"unicycle"`.
    pub motion_model: String,
    /// The bicycle's wheelbase, metres (`None` for the unicycle).
    pub wheelbase: Option<f64>,
    /// The odometry noise `{"sigma_v", "k_v", "sigma_w", "k_w", "k_wv"}`.
    pub control_noise: Py<PyDict>,
    /// The landmark detector `{"max_range", "fov", "sigma_r", "sigma_b"}` (metres, radians), or
    /// `None` without one.
    pub landmark_sensor: Option<Py<PyDict>>,
    /// The lidar's beam layout `{"angle_min", "angle_increment", "beams", "range_min",
    /// "range_max"}` (radians, metres), or `None` without one.
    pub lidar: Option<Py<PyDict>>,
    /// The sensor mount `(x, y, theta)` in the robot frame, metres and radians.
    pub sensor_offset: (f64, f64, f64),
}

#[pymethods]
impl Context {
    fn __repr__(&self) -> String {
        format!(
            "Context(id={:?}, trial={}, seed={}, initial_pose={:?}, dt={}, motion_model={:?})",
            self.id, self.trial, self.seed, self.initial_pose, self.dt, self.motion_model
        )
    }
}

/// A new dict of `items`.
fn floats(py: Python<'_>, items: &[(&str, f64)]) -> PyResult<Py<PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in items {
        d.set_item(k, v)?;
    }
    Ok(d.unbind())
}

fn triple(p: Pose2) -> (f64, f64, f64) {
    (p.x, p.y, p.theta)
}

impl Context {
    /// The context of trial `trial` from the one the built-in estimators get.
    pub fn new(py: Python<'_>, ctx: &EstimatorContext, trial: u32) -> PyResult<Self> {
        let (motion_model, wheelbase) = match ctx.motion {
            MotionModel::Bicycle { wheelbase } => ("bicycle", Some(wheelbase)),
            MotionModel::Unicycle => ("unicycle", None),
        };
        let n = ctx.control_noise;
        let control_noise = floats(
            py,
            &[
                ("sigma_v", n.sigma_v),
                ("k_v", n.k_v),
                ("sigma_w", n.sigma_w),
                ("k_w", n.k_w),
                ("k_wv", n.k_wv),
            ],
        )?;
        let landmark_sensor = ctx
            .landmark_sensor
            .map(|s| {
                floats(
                    py,
                    &[
                        ("max_range", s.max_range),
                        ("fov", s.fov),
                        ("sigma_r", s.sigma_r),
                        ("sigma_b", s.sigma_b),
                    ],
                )
            })
            .transpose()?;
        let lidar = ctx
            .lidar_layout
            .as_ref()
            .map(|l| {
                let d = floats(
                    py,
                    &[
                        ("angle_min", l.angle_min),
                        ("angle_increment", l.angle_increment),
                        ("range_min", l.range_min),
                        ("range_max", l.range_max),
                    ],
                )?;
                d.bind(py).set_item("beams", l.beams)?;
                Ok::<_, PyErr>(d)
            })
            .transpose()?;
        Ok(Self {
            id: ctx.id.clone(),
            trial,
            seed: ctx.trial_seed,
            initial_pose: triple(ctx.initial_pose),
            dt: ctx.dt_controls,
            motion_model: motion_model.to_owned(),
            wheelbase,
            control_noise,
            landmark_sensor,
            lidar,
            sensor_offset: triple(ctx.sensor_offset),
        })
    }
}
