//! [`VecEnv`]: `n` environments stepped in parallel (rayon) into preallocated batch buffers,
//! with Gymnasium 1.x's `NEXT_STEP` autoreset.

use crate::gym::{Env, EnvError, EnvOptions, Info, ObsSpec, TaskKind};
use rayon::prelude::*;

/// One sub-environment and whether it ended on the previous step.
struct Slot {
    env: Env,
    needs_reset: bool,
}

/// A batch of identical environments stepped together.
///
/// Sub-env `i` is exactly the single [`Env`] seeded `s + i`: `reset(Some(s))` resets it with
/// `s + i`, `reset(None)` continues each sub-env's own seed stream, and an unseeded sub-env starts
/// from the scenario's `seed + i`.
///
/// **Autoreset (`NEXT_STEP`).** A sub-env whose episode ended on step `k` (its `terminated` or
/// `truncated` flag set, its observation the final one) is reset on step `k + 1` with
/// `reset(None)`: that step ignores its action (which must still be a valid action) and returns
/// the reset observation with reward 0 and both flags false.
///
/// ```no_run
/// use swarmslam_envs::gym::{EnvOptions, TaskKind, VecEnv};
/// let mut envs = VecEnv::new(TaskKind::TransformerTank, EnvOptions::default(), 4)?;
/// let n = envs.num_envs();
/// let mut obs = vec![0.0f32; n * envs.obs_spec().flat_len()];
/// let (mut rew, mut term, mut trunc) = (vec![0.0; n], vec![false; n], vec![false; n]);
/// envs.reset(Some(0))?;
/// envs.write_obs(&mut obs)?;
/// envs.step(&vec![[0.5, 0.1]; n], &mut obs, &mut rew, &mut term, &mut trunc)?;
/// # Ok::<(), swarmslam_envs::gym::EnvError>(())
/// ```
pub struct VecEnv {
    slots: Vec<Slot>,
    flat_len: usize,
}

impl VecEnv {
    /// `num_envs` environments of `task` with `opts`, built in parallel.
    ///
    /// # Errors
    /// As [`Env::new`]; [`EnvError::InvalidArgument`] if `num_envs` is 0.
    pub fn new(task: TaskKind, opts: EnvOptions, num_envs: usize) -> Result<VecEnv, EnvError> {
        if num_envs == 0 {
            return Err(EnvError::argument("num_envs must be at least 1"));
        }
        let slots = (0..num_envs)
            .into_par_iter()
            .map(|i| {
                Env::with_seed_offset(task, &opts, i as u64).map(|env| Slot {
                    env,
                    needs_reset: false,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let flat_len = slots[0].env.obs_spec().flat_len();
        Ok(VecEnv { slots, flat_len })
    }

    /// Number of sub-environments.
    pub fn num_envs(&self) -> usize {
        self.slots.len()
    }

    /// The observation spec of one sub-environment (all share it).
    pub fn obs_spec(&self) -> &ObsSpec {
        self.slots[0].env.obs_spec()
    }

    /// Resets every sub-env: sub-env `i` with `seed + i` (wrapping), or each continuing its own
    /// stream when `seed` is `None`.
    ///
    /// # Errors
    /// As [`Env::reset`].
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        self.slots
            .par_iter_mut()
            .enumerate()
            .try_for_each(|(i, slot)| {
                slot.needs_reset = false;
                slot.env.reset(seed.map(|s| s.wrapping_add(i as u64)))
            })
    }

    /// Writes every sub-env's current observation into the batch `out`
    /// (`num_envs × flat_len`, row `i` = sub-env `i`).
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if `out` has the wrong length.
    pub fn write_obs(&self, out: &mut [f32]) -> Result<(), EnvError> {
        self.check_len("obs", out.len(), self.slots.len() * self.flat_len)?;
        for (slot, row) in self.slots.iter().zip(out.chunks_exact_mut(self.flat_len)) {
            slot.env.write_obs(row);
        }
        Ok(())
    }

    /// Steps every sub-env with its action, in parallel, writing the batch outputs.
    ///
    /// Nothing is stepped when an argument is wrong: the lengths, every action and every
    /// sub-env's state are checked first.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] for a buffer of the wrong length, [`EnvError::InvalidAction`]
    /// naming the sub-env with a bad action, [`EnvError::NotReset`] if a sub-env was never reset.
    pub fn step(
        &mut self,
        actions: &[[f64; 2]],
        obs: &mut [f32],
        rewards: &mut [f64],
        terminated: &mut [bool],
        truncated: &mut [bool],
    ) -> Result<(), EnvError> {
        let n = self.slots.len();
        self.check_len("actions", actions.len(), n)?;
        self.check_len("obs", obs.len(), n * self.flat_len)?;
        self.check_len("rewards", rewards.len(), n)?;
        self.check_len("terminated", terminated.len(), n)?;
        self.check_len("truncated", truncated.len(), n)?;
        for (i, (slot, a)) in self.slots.iter().zip(actions).enumerate() {
            if !slot.needs_reset && !slot.env.is_running() {
                return Err(EnvError::NotReset);
            }
            if let Err(EnvError::InvalidAction(why)) = slot.env.check_action(a) {
                return Err(EnvError::InvalidAction(format!("sub-env {i}: {why}")));
            }
        }
        let flat = self.flat_len;
        self.slots
            .par_iter_mut()
            .zip(actions.par_iter())
            .zip(obs.par_chunks_mut(flat))
            .zip(rewards.par_iter_mut())
            .zip(terminated.par_iter_mut().zip(truncated.par_iter_mut()))
            .try_for_each(|((((slot, a), row), r), (term, trunc))| {
                if slot.needs_reset {
                    slot.env.reset(None)?;
                    slot.needs_reset = false;
                    *r = 0.0;
                    *term = false;
                    *trunc = false;
                } else {
                    let out = slot.env.step(*a)?;
                    *r = out.reward;
                    *term = out.terminated;
                    *trunc = out.truncated;
                    slot.needs_reset = out.terminated || out.truncated;
                }
                slot.env.write_obs(row);
                Ok(())
            })
    }

    /// Sub-env `i`.
    pub fn env(&self, i: usize) -> Option<&Env> {
        self.slots.get(i).map(|s| &s.env)
    }

    /// Every sub-env's [`Info`], in order.
    pub fn infos(&self) -> Vec<Info> {
        self.slots.iter().map(|s| s.env.info()).collect()
    }

    fn check_len(&self, what: &str, got: usize, want: usize) -> Result<(), EnvError> {
        if got == want {
            Ok(())
        } else {
            Err(EnvError::argument(format!(
                "{what}: expected {want} elements for {} sub-envs, got {got}",
                self.slots.len()
            )))
        }
    }
}
