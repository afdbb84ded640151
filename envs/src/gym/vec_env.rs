//! [`VecEnv`]: `n` environments stepped in parallel (a `StepTeam`) into preallocated batch buffers,
//! with Gymnasium 1.x's autoreset modes ([`AutoresetMode`]).

use crate::gym::step_team::{Command, Slot, StepTeam};
use crate::gym::{Env, EnvError, EnvOptions, Info, ObsSpec, ResetOptions, TaskKind};
use rayon::prelude::*;

/// What a [`VecEnv`] does with a sub-env whose episode ended (Gymnasium's `AutoresetMode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum AutoresetMode {
    /// The sub-env is reset on the step after the one that ended its episode; that step ignores
    /// its action and returns the reset observation with reward 0 and both flags false.
    #[default]
    NextStep,
    /// The sub-env is reset within the step that ended its episode: the step returns the reset
    /// observation with the step's reward and flags, and [`VecEnv::write_final_obs`] /
    /// [`VecEnv::final_infos`] give the ended episode's last observation and info.
    SameStep,
    /// No autoreset: a sub-env whose episode ended must be reset with [`VecEnv::reset_each`]
    /// (a mask) before it is stepped again, or the step fails with [`EnvError::NotReset`].
    Disabled,
}

impl AutoresetMode {
    /// The mode by Gymnasium's name: `"NEXT_STEP"`, `"SAME_STEP"` or `"DISABLED"`
    /// (case-insensitive).
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] naming the accepted values.
    pub fn from_name(name: &str) -> Result<Self, EnvError> {
        match name.to_ascii_uppercase().as_str() {
            "NEXT_STEP" => Ok(Self::NextStep),
            "SAME_STEP" => Ok(Self::SameStep),
            "DISABLED" => Ok(Self::Disabled),
            _ => Err(EnvError::argument(format!(
                "autoreset_mode must be NEXT_STEP, SAME_STEP or DISABLED, got `{name}`"
            ))),
        }
    }

    /// Gymnasium's name of the mode, e.g. `"NEXT_STEP"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::NextStep => "NEXT_STEP",
            Self::SameStep => "SAME_STEP",
            Self::Disabled => "DISABLED",
        }
    }
}

/// A batch of identical environments stepped together.
///
/// Sub-env `i` is exactly the single [`Env`] seeded `s + i`: `reset(Some(s))` resets it with
/// `s + i`, `reset(None)` continues each sub-env's own seed stream, and an unseeded sub-env starts
/// from the scenario's `seed + i`.
///
/// **Autoreset** ([`AutoresetMode`], `NEXT_STEP` by default). With `NEXT_STEP`, a sub-env whose
/// episode ended on step `k` (its `terminated` or `truncated` flag set, its observation the final
/// one) is reset on step `k + 1` with `reset(None)`: that step ignores its action (which must
/// still be a valid action) and returns the reset observation with reward 0 and both flags false.
/// `SAME_STEP` resets it within step `k`; `DISABLED` leaves it to [`Self::reset_each`].
///
/// **Threads.** Batches run on the calling thread plus up to `rayon::current_num_threads() − 1`
/// persistent workers (so `RAYON_NUM_THREADS` sets the count), which spin briefly between batches
/// instead of paying a thread wake-up per step (see the module `step_team` for the measurement
/// behind this). The workers are shared by every vector env of the process and joined when the
/// last one is closed ([`Self::close`]) or dropped. Results do not depend on the count.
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
    team: StepTeam,
    spec: ObsSpec,
    flat_len: usize,
    autoreset: AutoresetMode,
}

/// The most sub-environments one vector env holds (the batch's claim word packs two `u32`
/// indices).
pub const MAX_ENVS: usize = u32::MAX as usize;

impl VecEnv {
    /// `num_envs` environments of `task` with `opts`, built in parallel, with the `NEXT_STEP`
    /// autoreset.
    ///
    /// # Errors
    /// As [`Env::new`]; [`EnvError::InvalidArgument`] if `num_envs` is 0 or above
    /// [`MAX_ENVS`].
    pub fn new(task: TaskKind, opts: EnvOptions, num_envs: usize) -> Result<VecEnv, EnvError> {
        Self::with_autoreset(task, opts, num_envs, AutoresetMode::NextStep)
    }

    /// As [`Self::new`], with the autoreset mode `autoreset`.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_autoreset(
        task: TaskKind,
        opts: EnvOptions,
        num_envs: usize,
        autoreset: AutoresetMode,
    ) -> Result<VecEnv, EnvError> {
        if num_envs == 0 {
            return Err(EnvError::argument("num_envs must be at least 1"));
        }
        if num_envs > MAX_ENVS {
            return Err(EnvError::argument(format!(
                "num_envs must be at most {MAX_ENVS}, got {num_envs}"
            )));
        }
        let slots = (0..num_envs)
            .into_par_iter()
            .map(|i| Env::with_seed_offset(task, &opts, i as u64).map(|e| Slot::new(e, autoreset)))
            .collect::<Result<Vec<_>, _>>()?;
        let spec = slots[0].env.obs_spec().clone();
        let flat_len = spec.flat_len();
        let workers = rayon::current_num_threads().min(num_envs).saturating_sub(1);
        Ok(VecEnv {
            team: StepTeam::new(slots, workers),
            spec,
            flat_len,
            autoreset,
        })
    }

    /// The autoreset mode.
    pub fn autoreset_mode(&self) -> AutoresetMode {
        self.autoreset
    }

    /// Gives back the shared worker threads (the last vector env of the process to do so joins
    /// them). The env stays usable: the calling thread then steps every sub-env itself.
    /// Idempotent; dropping the env does the same.
    pub fn close(&mut self) {
        self.team.release_workers();
    }

    /// Number of sub-environments.
    pub fn num_envs(&self) -> usize {
        self.team.len()
    }

    /// The observation spec of one sub-environment (all share it).
    pub fn obs_spec(&self) -> &ObsSpec {
        &self.spec
    }

    /// Resets every sub-env: sub-env `i` with `seed + i` (wrapping), or each continuing its own
    /// stream when `seed` is `None`.
    ///
    /// # Errors
    /// As [`Env::reset`] (the first failing sub-env's error).
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        for (i, mut slot) in self.team.slots().enumerate() {
            slot.command = Command::Reset(seed.map(|s| s.wrapping_add(i as u64)));
        }
        self.team.run();
        self.first_error()
    }

    /// Resets sub-env `i` with `seeds[i]` (`None`: continue its stream) where `mask` is `None` or
    /// `mask[i]` is true; the others are left as they are. Seeds may be any values. `options`
    /// replace the default reset options for this reset (each sub-env applies them with its own
    /// seed, so `randomize` gives each a different draw); autoresets use the defaults.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if `seeds` or `mask` does not have `num_envs` elements or the
    /// mask selects no sub-env; otherwise as [`Env::reset`].
    pub fn reset_each(
        &mut self,
        seeds: &[Option<u64>],
        mask: Option<&[bool]>,
        options: Option<&ResetOptions>,
    ) -> Result<(), EnvError> {
        let n = self.num_envs();
        self.check_len("seeds", seeds.len(), n)?;
        if let Some(mask) = mask {
            self.check_len("reset_mask", mask.len(), n)?;
            if !mask.contains(&true) {
                return Err(EnvError::argument(
                    "reset_mask must select at least one sub-env",
                ));
            }
        }
        for (i, (mut slot, seed)) in self.team.slots().zip(seeds).enumerate() {
            if mask.is_none_or(|m| m[i]) {
                slot.command = Command::Reset(*seed);
                slot.options = options.cloned();
            }
        }
        self.team.run();
        self.first_error()
    }

    /// Writes every sub-env's current observation into the batch `out`
    /// (`num_envs × flat_len`, row `i` = sub-env `i`).
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if `out` has the wrong length.
    pub fn write_obs(&self, out: &mut [f32]) -> Result<(), EnvError> {
        self.check_len("obs", out.len(), self.num_envs() * self.flat_len)?;
        for (slot, row) in self.team.slots().zip(out.chunks_exact_mut(self.flat_len)) {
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
    /// naming the sub-env with a bad action, [`EnvError::NotReset`] if a sub-env was never reset;
    /// otherwise the first failing sub-env's error (the batch outputs are then unspecified).
    pub fn step(
        &mut self,
        actions: &[[f64; 2]],
        obs: &mut [f32],
        rewards: &mut [f64],
        terminated: &mut [bool],
        truncated: &mut [bool],
    ) -> Result<(), EnvError> {
        let n = self.num_envs();
        self.check_len("actions", actions.len(), n)?;
        self.check_len("obs", obs.len(), n * self.flat_len)?;
        self.check_len("rewards", rewards.len(), n)?;
        self.check_len("terminated", terminated.len(), n)?;
        self.check_len("truncated", truncated.len(), n)?;
        for (i, (slot, a)) in self.team.slots().zip(actions).enumerate() {
            if !slot.needs_reset && !slot.env.is_running() {
                return Err(EnvError::NotReset);
            }
            if let Err(EnvError::InvalidAction(why)) = slot.env.check_action(a) {
                return Err(EnvError::InvalidAction(format!("sub-env {i}: {why}")));
            }
        }
        for (mut slot, a) in self.team.slots().zip(actions) {
            slot.command = Command::Step(*a);
        }
        self.team.run();
        self.first_error()?;
        let rows = obs.chunks_exact_mut(self.flat_len);
        let flags = terminated.iter_mut().zip(truncated.iter_mut());
        for (((slot, row), r), (term, trunc)) in self.team.slots().zip(rows).zip(rewards).zip(flags)
        {
            row.copy_from_slice(&slot.obs);
            *r = slot.reward;
            *term = slot.terminated;
            *trunc = slot.truncated;
        }
        Ok(())
    }

    /// `SAME_STEP`: which sub-envs ended an episode on the last step (and were reset in it).
    /// All false in the other modes.
    pub fn ended(&self) -> Vec<bool> {
        self.team.slots().map(|s| s.ended).collect()
    }

    /// `SAME_STEP`: writes the last observation of each episode that ended on the last step into
    /// its row of `out` (`num_envs × flat_len`); the rows of the other sub-envs are left as they
    /// are.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] if `out` has the wrong length.
    pub fn write_final_obs(&self, out: &mut [f32]) -> Result<(), EnvError> {
        self.check_len("final_obs", out.len(), self.num_envs() * self.flat_len)?;
        for (slot, row) in self.team.slots().zip(out.chunks_exact_mut(self.flat_len)) {
            if slot.ended {
                row.copy_from_slice(&slot.final_obs);
            }
        }
        Ok(())
    }

    /// `SAME_STEP`: the [`Info`] each episode that ended on the last step had at its end
    /// (`None` for the sub-envs whose episode did not end).
    pub fn final_infos(&self) -> Vec<Option<Info>> {
        self.team
            .slots()
            .map(|s| s.ended.then_some(s.final_info))
            .collect()
    }

    /// Calls `f` with sub-env `i`; `None` if `i >= num_envs()`.
    pub fn with_env<R>(&self, i: usize, f: impl FnOnce(&Env) -> R) -> Option<R> {
        (i < self.num_envs()).then(|| f(&self.team.slot(i).env))
    }

    /// Every sub-env's [`Info`], in order.
    pub fn infos(&self) -> Vec<Info> {
        self.team.slots().map(|s| s.env.info()).collect()
    }

    /// The first sub-env error of the last batch (taken out of its slot).
    fn first_error(&self) -> Result<(), EnvError> {
        for (i, mut slot) in self.team.slots().enumerate() {
            match std::mem::replace(&mut slot.result, Ok(())) {
                Ok(()) => {}
                Err(EnvError::Internal(why)) => {
                    return Err(EnvError::Internal(format!("sub-env {i}: {why}")));
                }
                Err(e) => return Err(e),
            }
        }
        Ok(())
    }

    fn check_len(&self, what: &str, got: usize, want: usize) -> Result<(), EnvError> {
        if got == want {
            Ok(())
        } else {
            Err(EnvError::argument(format!(
                "{what}: expected {want} elements for {} sub-envs, got {got}",
                self.num_envs()
            )))
        }
    }
}
