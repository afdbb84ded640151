//! `VecEnv`: `num_envs` native environments stepped in parallel with the GIL released,
//! writing into batch arrays the caller preallocates (Gymnasium's three autoreset modes).

use crate::errors::{env_err, value_err};
use crate::info::{InfoMasks, batched_info_dict};
use crate::options::EnvArgs;
use crate::reset_options::reset_options_from_py;
use crate::tasks::ObsField;
use numpy::{
    PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArrayDyn, PyReadwriteArray1,
    PyReadwriteArrayDyn, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Mutex;
use swarmslam_envs::gym;

/// A batch of environments (`swarmslam_envs::gym::VecEnv`).
///
/// As for `Env`, the `Mutex` only makes the class `Sync`; access goes through `get_mut`.
#[pyclass(module = "swarmslam._swarmslam")]
pub struct VecEnv {
    inner: Mutex<gym::VecEnv>,
    task: &'static str,
    num_envs: usize,
    flat_len: usize,
    fields: Vec<ObsField>,
    action_meaning: &'static str,
    dt: f64,
    /// The actions of the current step, copied out of the NumPy array (reused).
    actions: Vec<[f64; 2]>,
    frame: Vec<u8>,
    /// The `_key` masks of the batched infos, reused between steps.
    masks: InfoMasks,
}

impl VecEnv {
    fn envs(&mut self) -> &mut gym::VecEnv {
        self.inner.get_mut().unwrap_or_else(|p| p.into_inner())
    }
}

/// The mutable slice of a C-contiguous array of exactly `len` elements.
fn batch_slice<'a, T: numpy::Element>(
    arr: &'a mut PyReadwriteArrayDyn<'_, T>,
    len: usize,
    what: &str,
) -> PyResult<&'a mut [T]> {
    let shape = arr.shape().to_vec();
    let slice = arr
        .as_slice_mut()
        .map_err(|_| value_err(format!("{what} must be a C-contiguous array")))?;
    if slice.len() != len {
        return Err(value_err(format!(
            "{what} must hold {len} elements, got shape {shape:?}"
        )));
    }
    Ok(slice)
}

fn column<'a, T: numpy::Element>(
    arr: &'a mut PyReadwriteArray1<'_, T>,
    len: usize,
    what: &str,
) -> PyResult<&'a mut [T]> {
    crate::env::out_slice(arr, len, what)
}

#[pymethods]
impl VecEnv {
    #[new]
    #[pyo3(signature = (task, num_envs, *, scenario=None, overrides=None, estimator=None,
                        params=None, render_size=None, max_episode_steps=None,
                        clip_actions=false, autoreset_mode="NEXT_STEP", reset_options=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        task: &str,
        num_envs: usize,
        scenario: Option<PathBuf>,
        overrides: Option<&Bound<'_, PyAny>>,
        estimator: Option<String>,
        params: Option<&Bound<'_, PyAny>>,
        render_size: Option<(i64, i64)>,
        max_episode_steps: Option<u32>,
        clip_actions: bool,
        autoreset_mode: &str,
        reset_options: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mode = gym::AutoresetMode::from_name(autoreset_mode).map_err(|e| env_err(py, &e))?;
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
        let envs = args.build(py, |kind, opts| {
            gym::VecEnv::with_autoreset(kind, opts, num_envs, mode)
        })?;
        let spec = envs.obs_spec();
        let (task, action_meaning, dt) = envs
            .with_env(0, |e| (e.task().name(), e.action_meaning(), e.dt()))
            .ok_or_else(|| value_err("num_envs must be at least 1"))?;
        Ok(VecEnv {
            task,
            num_envs: envs.num_envs(),
            flat_len: spec.flat_len(),
            fields: spec.fields().iter().map(ObsField::from).collect(),
            action_meaning,
            dt,
            actions: vec![[0.0; 2]; envs.num_envs()],
            frame: Vec::new(),
            masks: InfoMasks::default(),
            inner: Mutex::new(envs),
        })
    }

    /// The task name without namespace.
    #[getter]
    fn task(&self) -> &'static str {
        self.task
    }

    /// Number of sub-environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.num_envs
    }

    /// The observation fields of one sub-env, in flat order.
    #[getter]
    fn obs_fields(&self) -> Vec<ObsField> {
        self.fields.clone()
    }

    /// Length of one sub-env's flat observation.
    #[getter]
    fn flat_len(&self) -> usize {
        self.flat_len
    }

    /// What the two action components drive.
    #[getter]
    fn action_meaning(&self) -> &'static str {
        self.action_meaning
    }

    /// Control steps per second, the natural render frame rate.
    #[getter]
    fn render_fps(&self) -> f64 {
        1.0 / self.dt
    }

    /// Resets sub-env `i` with `seeds[i]` (`None`: it continues its stream), only where
    /// `mask[i]` when a mask is given, with the reset `options` dict (`None`: the constructor's),
    /// and writes the `(num_envs, flat_len)` observations into
    /// `obs` (the rows of sub-envs left out hold their current observation).
    #[pyo3(signature = (seeds, obs, mask=None, options=None))]
    fn reset(
        &mut self,
        py: Python<'_>,
        seeds: Vec<Option<u64>>,
        mut obs: PyReadwriteArrayDyn<'_, f32>,
        mask: Option<PyReadonlyArray1<'_, bool>>,
        options: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let options = match options {
            Some(o) => Some(reset_options_from_py(py, Some(o))?),
            None => None,
        };
        let out = batch_slice(&mut obs, self.num_envs * self.flat_len, "obs")?;
        let mask = match &mask {
            Some(m) => Some(
                m.as_slice()
                    .map_err(|_| value_err("reset_mask must be a C-contiguous array"))?,
            ),
            None => None,
        };
        let envs = self.envs();
        py.detach(|| {
            envs.reset_each(&seeds, mask, options.as_ref())?;
            envs.write_obs(out)
        })
        .map_err(|e| env_err(py, &e))
    }

    /// The autoreset mode's Gymnasium name (`"NEXT_STEP"`, `"SAME_STEP"` or `"DISABLED"`).
    #[getter]
    fn autoreset_mode(&mut self) -> &'static str {
        self.envs().autoreset_mode().name()
    }

    /// `SAME_STEP`: a new bool array, true for the sub-envs whose episode ended on the last step.
    fn ended<'py>(&mut self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_vec(py, self.envs().ended())
    }

    /// `SAME_STEP`: writes the ended episodes' last observations into their rows of `out`.
    fn final_obs(&mut self, py: Python<'_>, mut out: PyReadwriteArrayDyn<'_, f32>) -> PyResult<()> {
        let out = batch_slice(&mut out, self.num_envs * self.flat_len, "final_obs")?;
        self.envs()
            .write_final_obs(out)
            .map_err(|e| env_err(py, &e))
    }

    /// `SAME_STEP`: the ended episodes' final infos in the batched form (rows of sub-envs whose
    /// episode did not end hold default values; the caller masks them).
    fn final_infos<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let infos: Vec<gym::Info> = self
            .envs()
            .final_infos()
            .into_iter()
            .map(Option::unwrap_or_default)
            .collect();
        batched_info_dict(py, &infos, &mut InfoMasks::default())
    }

    /// Gives back the shared worker threads (joined when no vector env holds them any more).
    fn close(&mut self) {
        self.envs().close();
    }

    /// Steps every sub-env with its row of `actions` (`(num_envs, 2)` float64), writing the
    /// observations, rewards and flags into the given arrays.
    fn step(
        &mut self,
        py: Python<'_>,
        actions: PyReadonlyArrayDyn<'_, f64>,
        mut obs: PyReadwriteArrayDyn<'_, f32>,
        mut rewards: PyReadwriteArray1<'_, f64>,
        mut terminated: PyReadwriteArray1<'_, bool>,
        mut truncated: PyReadwriteArray1<'_, bool>,
    ) -> PyResult<()> {
        let n = self.num_envs;
        if actions.shape() != [n, 2] {
            return Err(value_err(format!(
                "actions must have shape ({n}, 2), got {:?}",
                actions.shape()
            )));
        }
        let flat = actions
            .as_slice()
            .map_err(|_| value_err("actions must be a C-contiguous array"))?;
        for (dst, src) in self.actions.iter_mut().zip(flat.chunks_exact(2)) {
            *dst = [src[0], src[1]];
        }
        let obs = batch_slice(&mut obs, n * self.flat_len, "obs")?;
        let rewards = column(&mut rewards, n, "rewards")?;
        let terminated = column(&mut terminated, n, "terminated")?;
        let truncated = column(&mut truncated, n, "truncated")?;
        let VecEnv { inner, actions, .. } = self;
        let envs = inner.get_mut().unwrap_or_else(|p| p.into_inner());
        py.detach(|| envs.step(actions, obs, rewards, terminated, truncated))
            .map_err(|e| env_err(py, &e))
    }

    /// Batched infos (Gymnasium's vector form: one array per key plus its `_key` mask).
    fn infos<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let infos = self.envs().infos();
        batched_info_dict(py, &infos, &mut self.masks)
    }

    /// Sub-env `index`'s current frame as a new `(height, width, 3)` uint8 array.
    fn render<'py>(&mut self, py: Python<'py>, index: usize) -> PyResult<Bound<'py, PyAny>> {
        let n = self.num_envs;
        let mut frame = std::mem::take(&mut self.frame);
        let Some((h, w)) = self
            .envs()
            .with_env(index, |env| env.render_rgb(&mut frame))
        else {
            self.frame = frame;
            return Err(value_err(format!(
                "index must be below num_envs = {n}, got {index}"
            )));
        };
        let arr = PyArray1::from_slice(py, &frame).reshape([h, w, 3])?;
        self.frame = frame;
        Ok(arr.into_any())
    }
}
