//! Gym `Info` → Python: one dict per env, or Gymnasium's batched form for the vector env.
//!
//! Single env keys: `true_pose` (array `[x m, y m, θ rad]`), `estimate` (same, or `None`
//! without an estimator), `position_error` (m or `None`), `heading_error` (rad or `None`),
//! `collisions`, `collisions_step`, `steps`, `t` (s), `episode_seed`, `success`,
//! `episode_return`. The vector env returns one array per key, with Gymnasium's `_key` boolean
//! mask beside it (false where a sub-env has no value; missing values are NaN).

use numpy::{PyArray1, PyArrayMethods};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmslam_core::Pose2;
use swarmslam_envs::gym::Info;

fn pose_array<'py>(py: Python<'py>, p: &Pose2) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[p.x, p.y, p.theta])
}

/// The info dict of one env.
pub fn info_dict<'py>(py: Python<'py>, info: &Info) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(intern!(py, "true_pose"), pose_array(py, &info.true_pose))?;
    d.set_item(
        intern!(py, "estimate"),
        info.estimate.map(|e| pose_array(py, &e)),
    )?;
    d.set_item(intern!(py, "position_error"), info.position_error)?;
    d.set_item(intern!(py, "heading_error"), info.heading_error)?;
    d.set_item(intern!(py, "collisions"), info.collisions)?;
    d.set_item(intern!(py, "collisions_step"), info.collisions_step)?;
    d.set_item(intern!(py, "steps"), info.steps)?;
    d.set_item(intern!(py, "t"), info.t)?;
    d.set_item(intern!(py, "episode_seed"), info.episode_seed)?;
    d.set_item(intern!(py, "success"), info.success)?;
    d.set_item(intern!(py, "episode_return"), info.episode_return)?;
    Ok(d)
}

/// Gymnasium's batched info dict of `infos` (sub-env order).
pub fn batched_info_dict<'py>(py: Python<'py>, infos: &[Info]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let all = vec![true; infos.len()];
    let put = |key: &str, value: Bound<'py, PyAny>, mask: Vec<bool>| -> PyResult<()> {
        d.set_item(key, value)?;
        d.set_item(format!("_{key}"), PyArray1::from_vec(py, mask))
    };
    let optional = |get: fn(&Info) -> Option<f64>| {
        let values = PyArray1::from_iter(py, infos.iter().map(|i| get(i).unwrap_or(f64::NAN)));
        (
            values.into_any(),
            infos.iter().map(|i| get(i).is_some()).collect(),
        )
    };
    put(
        "true_pose",
        poses(py, infos, |i| Some(i.true_pose))?,
        all.clone(),
    )?;
    let estimate_mask = infos.iter().map(|i| i.estimate.is_some()).collect();
    put("estimate", poses(py, infos, |i| i.estimate)?, estimate_mask)?;
    let (values, mask) = optional(|i| i.position_error);
    put("position_error", values, mask)?;
    let (values, mask) = optional(|i| i.heading_error);
    put("heading_error", values, mask)?;
    let ints = |get: fn(&Info) -> i64| PyArray1::from_iter(py, infos.iter().map(get)).into_any();
    put("collisions", ints(|i| i64::from(i.collisions)), all.clone())?;
    put(
        "collisions_step",
        ints(|i| i64::from(i.collisions_step)),
        all.clone(),
    )?;
    put("steps", ints(|i| i64::from(i.steps)), all.clone())?;
    let floats = |get: fn(&Info) -> f64| PyArray1::from_iter(py, infos.iter().map(get)).into_any();
    put("t", floats(|i| i.t), all.clone())?;
    put("episode_return", floats(|i| i.episode_return), all.clone())?;
    let seeds = PyArray1::from_iter(py, infos.iter().map(|i| i.episode_seed));
    put("episode_seed", seeds.into_any(), all.clone())?;
    let success = PyArray1::from_iter(py, infos.iter().map(|i| i.success));
    put("success", success.into_any(), all)?;
    Ok(d)
}

/// `(n, 3)` poses (`[x, y, θ]` rows; NaN rows where `get` gives `None`).
fn poses<'py>(
    py: Python<'py>,
    infos: &[Info],
    get: fn(&Info) -> Option<Pose2>,
) -> PyResult<Bound<'py, PyAny>> {
    let data = infos
        .iter()
        .flat_map(|i| get(i).map_or([f64::NAN; 3], |p| [p.x, p.y, p.theta]))
        .collect();
    Ok(PyArray1::from_vec(py, data)
        .reshape([infos.len(), 3])?
        .into_any())
}
