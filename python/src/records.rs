//! [`TrialRecord`] ↔ a Python dict of NumPy arrays.
//!
//! The dict is what `swarmslam.run_scenario(..., records=True)` returns per trial and what a Ray
//! task of `swarmslam.sweep(..., backend="ray")` sends back (it pickles cheaply and exactly:
//! float64 arrays round-trip bit for bit). Layout, `n` evaluation steps, `k` control samples:
//!
//! | key | value |
//! |---|---|
//! | `trial`, `seed`, `steps`, `route_complete` | int, int, int, bool |
//! | `eval_t` / `eval_truth` | `(n,)` s / `(n, 3)` x m, y m, θ rad |
//! | `control_t` / `control_truth` | `(k,)` / `(k, 3)` (empty unless control tracks were kept) |
//! | `seen_landmark_ids` / `seen_landmark_positions` | `(S,)` int64 / `(S, 2)` m |
//! | `estimators` | `{id: {...}}` in scenario order, each with `eval_pose (n, 3)`, `eval_cov (n, 3, 3)`, `control (k, 3)`, `landmark_ids (L,)` int64 (−1: no id), `landmark_means (L, 2)`, `landmark_covs (L, 2, 2)`, `step_time_us`, `steps`, `health (h, 7)` (particle filters, one row per evaluation step: particles, N_eff, distinct poses, lineages, resamplings, injected, on a swarm box face; NaN where not reported; `h = 0` otherwise), and the derived `position_error_m (n,)`, `heading_error_deg (n,)` |

use crate::errors::value_err;
use nalgebra::{Matrix2, Matrix3};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate};
use swarmslam_envs::runner::{EstimatorTrack, ParticleHealth, TrialRecord};
use swarmslam_estimators::metrics::SeenLandmark;

/// `record` as a dict; `ids` are the estimator ids in the order of `record.estimators`.
pub fn to_py<'py>(
    py: Python<'py>,
    record: &TrialRecord,
    ids: &[String],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("trial", record.trial)?;
    d.set_item("seed", record.seed)?;
    d.set_item("steps", record.steps)?;
    d.set_item("route_complete", record.route_complete)?;
    d.set_item("eval_t", PyArray1::from_slice(py, &record.eval_t))?;
    d.set_item("eval_truth", poses(py, &record.eval_truth)?)?;
    d.set_item("control_t", PyArray1::from_slice(py, &record.control_t))?;
    d.set_item("control_truth", poses(py, &record.control_truth)?)?;
    let seen_ids: Vec<i64> = record
        .seen_landmarks
        .iter()
        .map(|l| i64::from(l.id))
        .collect();
    let seen_pos: Vec<Point2> = record.seen_landmarks.iter().map(|l| l.position).collect();
    d.set_item("seen_landmark_ids", PyArray1::from_vec(py, seen_ids))?;
    d.set_item("seen_landmark_positions", points(py, &seen_pos)?)?;
    let estimators = PyDict::new(py);
    for (i, (id, track)) in ids.iter().zip(&record.estimators).enumerate() {
        let e = track_to_py(py, track)?;
        e.set_item(
            "position_error_m",
            PyArray1::from_vec(py, record.position_errors(i).collect()),
        )?;
        e.set_item(
            "heading_error_deg",
            PyArray1::from_vec(py, record.heading_errors_deg(i).collect()),
        )?;
        estimators.set_item(id, e)?;
    }
    d.set_item("estimators", estimators)?;
    Ok(d)
}

fn track_to_py<'py>(py: Python<'py>, track: &EstimatorTrack) -> PyResult<Bound<'py, PyDict>> {
    let e = PyDict::new(py);
    let eval_pose: Vec<Pose2> = track.eval.iter().map(|p| p.pose).collect();
    let eval_cov: Vec<f64> = track.eval.iter().flat_map(|p| row_major3(&p.cov)).collect();
    e.set_item("eval_pose", poses(py, &eval_pose)?)?;
    e.set_item("eval_cov", shaped(py, eval_cov, &[track.eval.len(), 3, 3])?)?;
    e.set_item("control", poses(py, &track.control)?)?;
    let ids: Vec<i64> = track
        .landmarks
        .iter()
        .map(|l| l.id.map_or(-1, i64::from))
        .collect();
    let means: Vec<Point2> = track.landmarks.iter().map(|l| l.mean).collect();
    let covs: Vec<f64> = track
        .landmarks
        .iter()
        .flat_map(|l| [l.cov[(0, 0)], l.cov[(0, 1)], l.cov[(1, 0)], l.cov[(1, 1)]])
        .collect();
    e.set_item("landmark_ids", PyArray1::from_vec(py, ids))?;
    e.set_item("landmark_means", points(py, &means)?)?;
    e.set_item(
        "landmark_covs",
        shaped(py, covs, &[track.landmarks.len(), 2, 2])?,
    )?;
    e.set_item("step_time_us", track.step_time_us)?;
    e.set_item("steps", track.steps)?;
    let health: Vec<f64> = track.health.iter().flat_map(health_row).collect();
    e.set_item(
        "health",
        shaped(py, health, &[track.health.len(), HEALTH_COLUMNS])?,
    )?;
    Ok(e)
}

/// Columns of a track's `health` array: particles, N_eff, distinct poses, lineages, resamplings
/// since the previous row, injected poses, particles on a swarm box face (NaN: not reported).
const HEALTH_COLUMNS: usize = 7;

fn health_row(h: &ParticleHealth) -> [f64; HEALTH_COLUMNS] {
    let opt = |v: Option<u32>| v.map_or(f64::NAN, f64::from);
    [
        opt(h.particles),
        h.neff.unwrap_or(f64::NAN),
        f64::from(h.distinct),
        opt(h.lineages),
        f64::from(h.resamplings),
        opt(h.injected),
        opt(h.on_box_face),
    ]
}

/// The health rows of a track's `health` array (absent in older records: none).
fn health_from_py(e: &Bound<'_, PyDict>) -> PyResult<Vec<ParticleHealth>> {
    let Some(obj) = e.get_item("health")? else {
        return Ok(Vec::new());
    };
    let count = |v: f64, what: &str| -> PyResult<Option<u32>> {
        if v.is_nan() {
            return Ok(None);
        }
        if v >= 0.0 && v <= f64::from(u32::MAX) && v.fract() == 0.0 {
            Ok(Some(v as u32))
        } else {
            Err(value_err(format!(
                "health: {what} must be a count, got {v}"
            )))
        }
    };
    f64s(&obj, &[HEALTH_COLUMNS])?
        .chunks_exact(HEALTH_COLUMNS)
        .map(|c| {
            Ok(ParticleHealth {
                particles: count(c[0], "particles")?,
                neff: (!c[1].is_nan()).then_some(c[1]),
                distinct: count(c[2], "distinct poses")?.unwrap_or(0),
                lineages: count(c[3], "lineages")?,
                resamplings: count(c[4], "resamplings")?.unwrap_or(0),
                injected: count(c[5], "injected")?,
                on_box_face: count(c[6], "on_box_face")?,
            })
        })
        .collect()
}

/// The record of dict `d` (as written by [`to_py`]); `ids` are the run's estimator ids.
///
/// # Errors
/// `ValueError` for a missing key, an unknown or missing estimator id, or a wrong shape;
/// `TypeError` for a value of the wrong type.
pub fn from_py(d: &Bound<'_, PyAny>, ids: &[String]) -> PyResult<TrialRecord> {
    let d = d.cast::<PyDict>()?;
    let eval_t = f64s(&item(d, "eval_t")?, &[])?;
    let control_t = f64s(&item(d, "control_t")?, &[])?;
    let seen_ids = i64s(&item(d, "seen_landmark_ids")?)?;
    let seen_pos = to_points(&item(d, "seen_landmark_positions")?)?;
    if seen_ids.len() != seen_pos.len() {
        return Err(value_err(
            "seen_landmark_ids and seen_landmark_positions differ in length",
        ));
    }
    let seen_landmarks = seen_ids
        .into_iter()
        .zip(seen_pos)
        .map(|(id, position)| {
            let id = u32::try_from(id).map_err(|_| value_err(format!("bad landmark id {id}")))?;
            Ok(SeenLandmark { id, position })
        })
        .collect::<PyResult<Vec<_>>>()?;
    let estimators_py = item(d, "estimators")?;
    let estimators_py = estimators_py.cast::<PyDict>()?;
    if estimators_py.len() != ids.len() {
        return Err(value_err(format!(
            "the record has {} estimators, the run {}",
            estimators_py.len(),
            ids.len()
        )));
    }
    let estimators = ids
        .iter()
        .map(|id| {
            let e = estimators_py
                .get_item(id)?
                .ok_or_else(|| value_err(format!("the record has no estimator `{id}`")))?;
            track_from_py(e.cast::<PyDict>()?)
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(TrialRecord {
        trial: item(d, "trial")?.extract()?,
        seed: item(d, "seed")?.extract()?,
        eval_truth: to_poses(&item(d, "eval_truth")?)?,
        eval_t,
        control_truth: to_poses(&item(d, "control_truth")?)?,
        control_t,
        estimators,
        seen_landmarks,
        steps: item(d, "steps")?.extract()?,
        route_complete: item(d, "route_complete")?.extract()?,
        ..TrialRecord::default()
    })
}

fn track_from_py(e: &Bound<'_, PyDict>) -> PyResult<EstimatorTrack> {
    let pose = to_poses(&item(e, "eval_pose")?)?;
    let cov = f64s(&item(e, "eval_cov")?, &[3, 3])?;
    if cov.len() != 9 * pose.len() {
        return Err(value_err("eval_pose and eval_cov differ in length"));
    }
    let eval = pose
        .into_iter()
        .zip(cov.chunks_exact(9))
        .map(|(pose, c)| PoseEstimate {
            pose,
            cov: Matrix3::from_row_slice(c),
        })
        .collect();
    let ids = i64s(&item(e, "landmark_ids")?)?;
    let means = to_points(&item(e, "landmark_means")?)?;
    let covs = f64s(&item(e, "landmark_covs")?, &[2, 2])?;
    if ids.len() != means.len() || covs.len() != 4 * means.len() {
        return Err(value_err(
            "landmark_ids, landmark_means and landmark_covs differ in length",
        ));
    }
    let landmarks = ids
        .into_iter()
        .zip(means)
        .zip(covs.chunks_exact(4))
        .map(|((id, mean), c)| {
            let id = if id < 0 {
                None
            } else {
                Some(u32::try_from(id).map_err(|_| value_err(format!("bad landmark id {id}")))?)
            };
            Ok(LandmarkEstimate {
                id,
                mean,
                cov: Matrix2::from_row_slice(c),
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(EstimatorTrack {
        eval,
        control: to_poses(&item(e, "control")?)?,
        landmarks,
        step_time_us: item(e, "step_time_us")?.extract()?,
        steps: item(e, "steps")?.extract()?,
        health: health_from_py(e)?,
        ..EstimatorTrack::default()
    })
}

fn row_major3(m: &Matrix3<f64>) -> [f64; 9] {
    std::array::from_fn(|k| m[(k / 3, k % 3)])
}

fn shaped<'py>(py: Python<'py>, data: Vec<f64>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, data).reshape(shape)?.into_any())
}

fn poses<'py>(py: Python<'py>, poses: &[Pose2]) -> PyResult<Bound<'py, PyAny>> {
    let data = poses.iter().flat_map(|p| [p.x, p.y, p.theta]).collect();
    shaped(py, data, &[poses.len(), 3])
}

fn points<'py>(py: Python<'py>, points: &[Point2]) -> PyResult<Bound<'py, PyAny>> {
    let data = points.iter().flat_map(|p| [p.x, p.y]).collect();
    shaped(py, data, &[points.len(), 2])
}

fn item<'py>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Bound<'py, PyAny>> {
    d.get_item(key)?
        .ok_or_else(|| value_err(format!("the trial record has no `{key}`")))
}

/// The values of a float64 array whose shape is `(any, *inner)`, in C order.
fn f64s(obj: &Bound<'_, PyAny>, inner: &[usize]) -> PyResult<Vec<f64>> {
    let arr = obj.cast::<PyArrayDyn<f64>>()?;
    let shape = arr.shape();
    if shape.is_empty() || shape[1..] != *inner {
        return Err(value_err(format!(
            "expected an array of shape (n, {inner:?}), got {shape:?}"
        )));
    }
    arr.to_vec().map_err(|e| value_err(e.to_string()))
}

fn i64s(obj: &Bound<'_, PyAny>) -> PyResult<Vec<i64>> {
    let arr = obj.cast::<PyArrayDyn<i64>>()?;
    if arr.ndim() != 1 {
        return Err(value_err(format!(
            "expected a 1-D id array, got shape {:?}",
            arr.shape()
        )));
    }
    arr.to_vec().map_err(|e| value_err(e.to_string()))
}

fn to_poses(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Pose2>> {
    Ok(f64s(obj, &[3])?
        .chunks_exact(3)
        .map(|c| Pose2 {
            x: c[0],
            y: c[1],
            theta: c[2],
        })
        .collect())
}

fn to_points(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Point2>> {
    Ok(f64s(obj, &[2])?
        .chunks_exact(2)
        .map(|c| Point2::new(c[0], c[1]))
        .collect())
}
