//! Gym `Info` → Python: one dict per env, or Gymnasium's batched form for the vector env.
//!
//! Single env keys: `true_pose` (array `[x m, y m, θ rad]`), `estimate` (same, or `None`
//! without an estimator), `position_error` (m or `None`), `heading_error` (rad or `None`),
//! `collisions`, `collisions_step`, `steps`, `t` (s), `episode_seed`, `success` (and the same
//! value as `is_success`, the key Stable-Baselines3's callbacks read), `episode_return`. The vector env returns one array per key, with Gymnasium's `_key` boolean
//! mask beside it (false where a sub-env has no value; missing values are NaN; the masks are
//! read-only and shared between steps).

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
    d.set_item(intern!(py, "is_success"), info.success)?;
    d.set_item(intern!(py, "episode_return"), info.episode_return)?;
    Ok(d)
}

/// The `_key` masks of the batched infos, kept between steps: every mask is a read-only array
/// (so that one object can be handed out on every step), rebuilt only when its pattern changes
/// (in practice never: whether a sub-env has an estimate is fixed by its configuration).
#[derive(Default)]
pub struct InfoMasks {
    all: MaskCache,
    optional: [MaskCache; 3],
}

/// A mask pattern and its read-only array.
type MaskCache = Option<(Vec<bool>, Py<PyArray1<bool>>)>;

/// A read-only mask array for `pattern`, reusing `cache` when the pattern is unchanged.
fn cached_mask<'py>(
    py: Python<'py>,
    cache: &mut MaskCache,
    pattern: impl Iterator<Item = bool>,
) -> PyResult<Bound<'py, PyAny>> {
    let pattern: Vec<bool> = pattern.collect();
    if let Some((p, arr)) = cache
        && *p == pattern
    {
        return Ok(arr.bind(py).clone().into_any());
    }
    let arr = PyArray1::from_slice(py, &pattern);
    arr.getattr(intern!(py, "flags"))?
        .setattr(intern!(py, "writeable"), false)?;
    *cache = Some((pattern, arr.clone().unbind()));
    Ok(arr.into_any())
}

/// Gymnasium's batched info dict of `infos` (sub-env order): one fresh array per key and a
/// read-only `_key` mask beside it (see [`InfoMasks`]).
pub fn batched_info_dict<'py>(
    py: Python<'py>,
    infos: &[Info],
    masks: &mut InfoMasks,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let all = cached_mask(py, &mut masks.all, infos.iter().map(|_| true))?;
    let floats = |get: &dyn Fn(&Info) -> f64| PyArray1::from_iter(py, infos.iter().map(get));
    let ints = |get: fn(&Info) -> i64| PyArray1::from_iter(py, infos.iter().map(get));
    d.set_item(
        intern!(py, "true_pose"),
        poses(py, infos, |i| Some(i.true_pose))?,
    )?;
    d.set_item(intern!(py, "_true_pose"), &all)?;
    let [m_est, m_pos, m_head] = &mut masks.optional;
    d.set_item(intern!(py, "estimate"), poses(py, infos, |i| i.estimate)?)?;
    d.set_item(
        intern!(py, "_estimate"),
        cached_mask(py, m_est, infos.iter().map(|i| i.estimate.is_some()))?,
    )?;
    let optional = [
        (
            intern!(py, "position_error"),
            intern!(py, "_position_error"),
            m_pos,
            (|i: &Info| i.position_error) as fn(&Info) -> Option<f64>,
        ),
        (
            intern!(py, "heading_error"),
            intern!(py, "_heading_error"),
            m_head,
            |i: &Info| i.heading_error,
        ),
    ];
    for (key, mask_key, cache, get) in optional {
        d.set_item(key, floats(&|i| get(i).unwrap_or(f64::NAN)))?;
        d.set_item(
            mask_key,
            cached_mask(py, cache, infos.iter().map(|i| get(i).is_some()))?,
        )?;
    }
    let keyed = [
        (
            intern!(py, "collisions"),
            intern!(py, "_collisions"),
            ints(|i| i64::from(i.collisions)).into_any(),
        ),
        (
            intern!(py, "collisions_step"),
            intern!(py, "_collisions_step"),
            ints(|i| i64::from(i.collisions_step)).into_any(),
        ),
        (
            intern!(py, "steps"),
            intern!(py, "_steps"),
            ints(|i| i64::from(i.steps)).into_any(),
        ),
        (
            intern!(py, "t"),
            intern!(py, "_t"),
            floats(&|i| i.t).into_any(),
        ),
        (
            intern!(py, "episode_return"),
            intern!(py, "_episode_return"),
            floats(&|i| i.episode_return).into_any(),
        ),
        (
            intern!(py, "episode_seed"),
            intern!(py, "_episode_seed"),
            PyArray1::from_iter(py, infos.iter().map(|i| i.episode_seed)).into_any(),
        ),
        (
            intern!(py, "success"),
            intern!(py, "_success"),
            PyArray1::from_iter(py, infos.iter().map(|i| i.success)).into_any(),
        ),
        (
            intern!(py, "is_success"),
            intern!(py, "_is_success"),
            PyArray1::from_iter(py, infos.iter().map(|i| i.success)).into_any(),
        ),
    ];
    for (key, mask_key, value) in keyed {
        d.set_item(key, value)?;
        d.set_item(mask_key, &all)?;
    }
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
