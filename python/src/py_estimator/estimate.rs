//! What `estimate()` may return, checked: the pose `(x, y, theta)` alone, or an object with a
//! `pose` attribute (`swarmslam.Estimate`) carrying also `covariance` (3×3) and `landmarks`
//! (`(k, 3)` rows `id, x, y`, id −1 when unknown) with optional `landmark_covariances`
//! (`(k, 2, 2)`). Every number must be finite.

use nalgebra::{Matrix2, Matrix3};
use numpy::{
    AllowTypeChange, PyArray1, PyArrayLikeDyn, PyArrayMethods, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate};

/// Why a returned value was refused (the caller adds the estimator and the step).
pub type Refusal = String;

/// A value of `estimate()`: its pose estimate, and the map when asked for.
pub fn parse(
    value: &Bound<'_, PyAny>,
    with_map: bool,
) -> Result<(PoseEstimate, Vec<LandmarkEstimate>), Refusal> {
    let py = value.py();
    // A tuple or an array is a bare pose; ask for `pose` only otherwise (a failed `hasattr`
    // costs an exception).
    let bare = value.is_instance_of::<PyTuple>()
        || value.cast::<PyUntypedArray>().is_ok()
        || !value.hasattr(intern!(py, "pose")).unwrap_or(false);
    if bare {
        return Ok((PoseEstimate::certain(pose(value)?), Vec::new()));
    }
    let attr = |name: &str| {
        value
            .getattr(name)
            .map_err(|e| format!("cannot read `{name}` of the returned estimate: {e}"))
    };
    let mut est = PoseEstimate::certain(pose(&attr("pose")?)?);
    let cov = attr("covariance")?;
    if !cov.is_none() {
        let c = floats(&cov, "covariance", &[3, 3])?;
        est.cov = Matrix3::from_row_slice(&c);
    }
    if !with_map {
        return Ok((est, Vec::new()));
    }
    let lm = attr("landmarks")?;
    if lm.is_none() {
        return Ok((est, Vec::new()));
    }
    let rows = shape_of(&lm, "landmarks")?;
    let k = match rows.as_slice() {
        [k, 3] => *k,
        [0] => 0,
        other => {
            return Err(format!(
                "landmarks has shape {other:?}; expected (k, 3): id, x, y"
            ));
        }
    };
    let values = floats(&lm, "landmarks", &[k, 3])?;
    let covs = attr("landmark_covariances")?;
    let covs = if covs.is_none() {
        vec![0.0; 4 * k]
    } else {
        floats(&covs, "landmark_covariances", &[k, 2, 2])?
    };
    let map = values
        .chunks_exact(3)
        .zip(covs.chunks_exact(4))
        .map(|(row, c)| {
            Ok(LandmarkEstimate {
                id: landmark_id(row[0])?,
                mean: Point2::new(row[1], row[2]),
                cov: Matrix2::new(c[0], c[1], c[2], c[3]),
            })
        })
        .collect::<Result<_, Refusal>>()?;
    Ok((est, map))
}

/// The pose of `value`: a tuple of three numbers (the fast path) or anything NumPy reads as
/// three numbers.
fn pose(value: &Bound<'_, PyAny>) -> Result<Pose2, Refusal> {
    let (x, y, theta) = if let Ok(t) = value.cast::<PyTuple>()
        && let Ok(xyz) = t.extract::<(f64, f64, f64)>()
    {
        xyz
    } else if let Ok(a) = value.cast::<PyArray1<f64>>()
        && let Ok(ro) = a.try_readonly()
        && let Some([x, y, theta]) = ro
            .as_slice()
            .ok()
            .and_then(|s| <[f64; 3]>::try_from(s).ok())
    {
        (x, y, theta)
    } else {
        let v = floats(value, "the pose", &[3])?;
        (v[0], v[1], v[2])
    };
    if !(x.is_finite() && y.is_finite() && theta.is_finite()) {
        return Err(format!(
            "the pose ({x}, {y}, {theta}) is not finite; (x, y, theta) must be finite numbers"
        ));
    }
    Ok(Pose2::new(x, y, theta))
}

/// The shape NumPy gives `value`.
fn shape_of(value: &Bound<'_, PyAny>, what: &str) -> Result<Vec<usize>, Refusal> {
    let a = value
        .extract::<PyArrayLikeDyn<'_, f64, AllowTypeChange>>()
        .map_err(|e| format!("{what} is not an array of numbers ({e})"))?;
    Ok(a.shape().to_vec())
}

/// The numbers of `value` (row-major) if NumPy reads it as finite float64 of shape `shape`.
fn floats(value: &Bound<'_, PyAny>, what: &str, shape: &[usize]) -> Result<Vec<f64>, Refusal> {
    let a = value
        .extract::<PyArrayLikeDyn<'_, f64, AllowTypeChange>>()
        .map_err(|e| format!("{what} is not an array of numbers ({e})"))?;
    if a.shape() != shape {
        return Err(format!(
            "{what} has shape {:?}; expected {shape:?}",
            a.shape()
        ));
    }
    let v: Vec<f64> = a.as_array().iter().copied().collect();
    if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
        return Err(format!("{what} contains {bad}; every value must be finite"));
    }
    Ok(v)
}

/// A landmark row's id: a whole number ≥ 0, or −1 for none.
fn landmark_id(v: f64) -> Result<Option<u32>, Refusal> {
    if v == -1.0 {
        return Ok(None);
    }
    if v.fract() == 0.0 && (0.0..f64::from(u32::MAX)).contains(&v) {
        // Exact: a whole number in u32's range.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        return Ok(Some(v as u32));
    }
    Err(format!(
        "landmark id {v} is not a whole number ≥ 0 (or −1 for none)"
    ))
}
