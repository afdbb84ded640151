//! `Env`: one native environment. `reset`/`step` return Gymnasium's tuples with fresh NumPy
//! observations; `reset_into`/`step_into` write the flat observation into a caller's array
//! instead. Simulation runs with the GIL released.

use crate::action::action_from_py;
use crate::errors::{env_err, value_err};
use crate::info::info_dict;
use crate::obs::ObsLayout;
use crate::options::EnvArgs;
use crate::reset_options::reset_options_from_py;
use crate::tasks::ObsField;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyReadwriteArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::path::PathBuf;
use std::sync::Mutex;
use swarmslam_envs::gym;

/// One environment (`swarmslam_envs::gym::Env`).
///
/// The `Mutex` only makes the class `Sync` (estimators are `Send`, not `Sync`): every method
/// takes `&mut self`, so PyO3's borrow flag already gives exclusive access and the mutex is
/// reached through `get_mut`, never locked.
#[pyclass(module = "swarmslam._swarmslam")]
pub struct Env {
    inner: Mutex<gym::Env>,
    fields: Vec<ObsField>,
    layout: ObsLayout,
    /// The flat observation of the latest reset/step (reused).
    flat: Vec<f32>,
    frame: Vec<u8>,
}

impl Env {
    fn env(&mut self) -> &mut gym::Env {
        // Never locked, so never poisoned; recover the value either way.
        self.inner.get_mut().unwrap_or_else(|p| p.into_inner())
    }

    /// Runs `f` on the env with the GIL released, then writes the flat observation.
    fn run<T: Send>(
        &mut self,
        py: Python<'_>,
        f: impl FnOnce(&mut gym::Env) -> Result<T, gym::EnvError> + Send,
    ) -> PyResult<T> {
        let Env { inner, flat, .. } = self;
        let env = inner.get_mut().unwrap_or_else(|p| p.into_inner());
        py.detach(|| {
            let out = f(env)?;
            env.write_obs(flat);
            Ok(out)
        })
        .map_err(|e| env_err(py, &e))
    }
}

/// The mutable slice of a contiguous array of exactly `len` elements.
pub fn out_slice<'a, T: numpy::Element>(
    arr: &'a mut PyReadwriteArray1<'_, T>,
    len: usize,
    what: &str,
) -> PyResult<&'a mut [T]> {
    let slice = arr
        .as_slice_mut()
        .map_err(|_| value_err(format!("{what} must be a C-contiguous array")))?;
    if slice.len() != len {
        let got = slice.len();
        return Err(value_err(format!(
            "{what} must hold {len} elements, got {got}"
        )));
    }
    Ok(slice)
}

#[pymethods]
impl Env {
    #[new]
    #[pyo3(signature = (task, *, scenario=None, overrides=None, estimator=None, params=None,
                        render_size=None, max_episode_steps=None, clip_actions=false,
                        reset_options=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        task: &str,
        scenario: Option<PathBuf>,
        overrides: Option<&Bound<'_, PyAny>>,
        estimator: Option<String>,
        params: Option<&Bound<'_, PyAny>>,
        render_size: Option<(i64, i64)>,
        max_episode_steps: Option<u32>,
        clip_actions: bool,
        reset_options: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let args = EnvArgs {
            task,
            scenario,
            overrides,
            estimator,
            params,
            render_size,
            max_episode_steps,
            clip_actions,
            reset_options,
        };
        let env = args.build(py, gym::Env::new)?;
        let spec = env.obs_spec();
        let fields: Vec<ObsField> = spec.fields().iter().map(ObsField::from).collect();
        Ok(Env {
            flat: vec![0.0; spec.flat_len()],
            layout: ObsLayout::new(py, &fields),
            fields,
            inner: Mutex::new(env),
            frame: Vec::new(),
        })
    }

    /// The task name without namespace, e.g. `LandmarkField-v0`.
    #[getter]
    fn task(&mut self) -> &'static str {
        self.env().task().name()
    }

    /// The observation fields, in flat order.
    #[getter]
    fn obs_fields(&self) -> Vec<ObsField> {
        self.fields.clone()
    }

    /// Length of the flat observation.
    #[getter]
    fn flat_len(&self) -> usize {
        self.flat.len()
    }

    /// What the two action components drive.
    #[getter]
    fn action_meaning(&mut self) -> &'static str {
        self.env().action_meaning()
    }

    /// Control steps per second (`1 / dt_controls`), the natural render frame rate.
    #[getter]
    fn render_fps(&mut self) -> f64 {
        1.0 / self.env().dt()
    }

    /// The time limit in control steps.
    #[getter]
    fn max_episode_steps(&mut self) -> u32 {
        self.env().max_episode_steps()
    }

    /// Starts an episode (`seed`: reseed; `None`: continue the stream; `options`: the reset
    /// options dict, `None`: the constructor's); returns `(observation, info)` (flat array when
    /// `flatten`, else dict of arrays).
    #[pyo3(signature = (seed, *, flatten=false, options=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
        flatten: bool,
        options: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        match options {
            Some(o) => {
                let options = reset_options_from_py(py, Some(o))?;
                self.run(py, |env| env.reset_with(seed, &options))?;
            }
            None => self.run(py, |env| env.reset(seed))?,
        }
        let obs = self.layout.to_py(py, &self.flat, flatten)?;
        let info = info_dict(py, &self.env().info())?;
        PyTuple::new(py, [obs, info.into_any()])
    }

    /// Applies `action` (float64/float32 array of shape `(2,)`) for one control step; returns
    /// `(observation, reward, terminated, truncated, info)`.
    #[pyo3(signature = (action, *, flatten=false))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
        flatten: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let a = action_from_py(action)?;
        let out = self.run(py, |env| env.step(a))?;
        let obs = self.layout.to_py(py, &self.flat, flatten)?;
        let info = info_dict(py, &self.env().info())?;
        (obs, out.reward, out.terminated, out.truncated, info).into_pyobject(py)
    }

    /// As `reset`, writing the flat observation into `obs` (length `flat_len`) instead.
    #[pyo3(signature = (seed, obs))]
    fn reset_into(
        &mut self,
        py: Python<'_>,
        seed: Option<u64>,
        mut obs: PyReadwriteArray1<'_, f32>,
    ) -> PyResult<()> {
        let out = out_slice(&mut obs, self.flat.len(), "obs")?;
        self.run(py, |env| env.reset(seed))?;
        out.copy_from_slice(&self.flat);
        Ok(())
    }

    /// As `step`, writing the flat observation into `obs` and returning
    /// `(reward, terminated, truncated)`.
    fn step_into(
        &mut self,
        py: Python<'_>,
        action: &Bound<'_, PyAny>,
        mut obs: PyReadwriteArray1<'_, f32>,
    ) -> PyResult<(f64, bool, bool)> {
        let a = action_from_py(action)?;
        let out = out_slice(&mut obs, self.flat.len(), "obs")?;
        let outcome = self.run(py, |env| env.step(a))?;
        out.copy_from_slice(&self.flat);
        Ok((outcome.reward, outcome.terminated, outcome.truncated))
    }

    /// The seed stream and the current episode, as `(origin, pending, draws, episode_seed,
    /// actions)`: plain values for pickling (`episode_seed` and the `(k, 2)` float64 `actions`
    /// are `None` before the first reset).
    #[allow(clippy::type_complexity)]
    fn snapshot<'py>(
        &mut self,
        py: Python<'py>,
    ) -> PyResult<(
        u64,
        bool,
        u64,
        Option<u64>,
        Option<Bound<'py, PyArray2<f64>>>,
    )> {
        let snap = self.env().snapshot();
        let (seed, actions) = match snap.episode {
            Some((seed, actions)) => {
                let k = actions.len();
                let arr = PyArray1::from_vec(py, actions.into_flattened()).reshape([k, 2])?;
                (Some(seed), Some(arr))
            }
            None => (None, None),
        };
        Ok((
            snap.seeds.origin,
            snap.seeds.pending,
            snap.seeds.draws,
            seed,
            actions,
        ))
    }

    /// Rebuilds the state a `snapshot()` describes (reset with the episode seed, then the
    /// actions replayed, with the GIL released).
    #[pyo3(signature = (origin, pending, draws, episode_seed, actions, options=None))]
    #[allow(clippy::too_many_arguments)]
    fn restore(
        &mut self,
        py: Python<'_>,
        origin: u64,
        pending: bool,
        draws: u64,
        episode_seed: Option<u64>,
        actions: Option<PyReadonlyArray2<'_, f64>>,
        options: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let actions: Vec<[f64; 2]> = match &actions {
            Some(a) => {
                let view = a.as_array();
                if view.ncols() != 2 {
                    return Err(value_err("restore: actions must have shape (k, 2)"));
                }
                view.rows().into_iter().map(|r| [r[0], r[1]]).collect()
            }
            None => Vec::new(),
        };
        let snapshot = gym::EnvSnapshot {
            seeds: gym::SeedState {
                origin,
                pending,
                draws,
            },
            episode: episode_seed.map(|s| (s, actions)),
            options: reset_options_from_py(py, options)?,
        };
        self.run(py, |env| env.restore(&snapshot))
    }

    /// The info dict of the current state (new objects on every call).
    fn info<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        info_dict(py, &self.env().info())
    }

    /// The current episode's true landmark positions as a new `(M, 2)` float64 array (metres,
    /// id order; empty before the first reset). Truth: for analysis, not for a policy.
    fn true_landmarks<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let points = self.env().true_landmarks();
        let flat: Vec<f64> = points.iter().flatten().copied().collect();
        Ok(PyArray1::from_vec(py, flat)
            .reshape([points.len(), 2])?
            .into_any())
    }

    /// The current frame as a new `(height, width, 3)` uint8 array.
    fn render<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut frame = std::mem::take(&mut self.frame);
        let (h, w) = self.env().render_rgb(&mut frame);
        let arr = PyArray1::from_slice(py, &frame).reshape([h, w, 3])?;
        self.frame = frame;
        Ok(arr.into_any())
    }
}
