//! [`StepTeam`]: the sub-environments of a [`super::VecEnv`] and how a batch of them is stepped on
//! the calling thread and the process's shared workers (`worker_pool`).
//!
//! **Why not rayon here.** One batch step of 16 district sub-envs is about 400 µs of work, and on
//! the 2-core VMs this project runs on, handing each batch to rayon's pool cost about 90 µs:
//! waking a sleeping worker, then waking the caller blocked on the result (measured: 16 envs on a
//! 1-thread pool took 31.5 µs per env-step against 25.8 µs stepping the same envs in a plain
//! loop, one run of a throwaway probe while a low-priority job used both cores). Here
//!
//! * the calling thread works too, claiming sub-envs one at a time from a shared ticket
//!   counter, so a worker that is asleep, descheduled or busy with another team only means the
//!   caller steps more of them itself (never slower than a plain loop, apart from the wake-up);
//! * idle workers spin for `worker_pool::SPIN` before they sleep on a condition variable, so a
//!   training loop that steps again within that time pays no wake-up at all;
//! * the caller waits only for sub-envs already claimed by a worker, spinning (then yielding).
//!
//! Which thread steps which sub-env does not matter: each sub-env owns its state and its seed
//! stream, so results are identical for any number of workers. The counters only ever grow (a
//! batch of `n` sub-envs is the tickets `[limit, limit + n)`), so a worker that wakes late can
//! never claim a ticket of a finished batch.

use crate::gym::worker_pool::{Job, PoolLease, lock};
use crate::gym::{AutoresetMode, Env, EnvError, Info, ResetOptions};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// What a sub-env does in the next batch.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Command {
    /// Nothing (the state between batches, and sub-envs left out of a masked reset).
    Idle,
    /// A step with this action, or the `NEXT_STEP` autoreset if the last step ended an episode.
    Step([f64; 2]),
    /// `Env::reset` with this seed (`None`: continue the sub-env's stream).
    Reset(Option<u64>),
}

/// One sub-environment, its command, and the outputs of its last batch.
pub(crate) struct Slot {
    /// The environment.
    pub env: Env,
    /// How an ended episode is followed up.
    pub autoreset: AutoresetMode,
    /// Its episode ended on the previous step (the `NEXT_STEP` autoreset is due).
    pub needs_reset: bool,
    /// What the next batch does with it.
    pub command: Command,
    /// The options of the next [`Command::Reset`] (`None`: the env's default options).
    pub options: Option<ResetOptions>,
    /// Its observation after the last batch.
    pub obs: Vec<f32>,
    /// Reward of the last step (0 after a reset).
    pub reward: f64,
    /// `terminated` of the last step.
    pub terminated: bool,
    /// `truncated` of the last step.
    pub truncated: bool,
    /// `SAME_STEP`: the last step ended an episode and reset the sub-env; [`Self::final_obs`] and
    /// [`Self::final_info`] hold the ended episode's last observation and info.
    pub ended: bool,
    /// The last observation of the episode that ended on the last step (`SAME_STEP`).
    pub final_obs: Vec<f32>,
    /// The info of the episode that ended on the last step (`SAME_STEP`).
    pub final_info: Info,
    /// The outcome of the last batch.
    pub result: Result<(), EnvError>,
}

impl Slot {
    /// A sub-env with nothing to do.
    pub(crate) fn new(env: Env, autoreset: AutoresetMode) -> Self {
        let obs = vec![0.0; env.obs_spec().flat_len()];
        Slot {
            env,
            autoreset,
            needs_reset: false,
            command: Command::Idle,
            options: None,
            final_obs: obs.clone(),
            obs,
            reward: 0.0,
            terminated: false,
            truncated: false,
            ended: false,
            final_info: Info::default(),
            result: Ok(()),
        }
    }

    /// Carries out the command (then idle), recording the outputs.
    fn run(&mut self) {
        let command = std::mem::replace(&mut self.command, Command::Idle);
        if matches!(command, Command::Idle) {
            return;
        }
        self.ended = false;
        self.result = match command {
            Command::Idle => Ok(()),
            Command::Reset(seed) => match self.options.take() {
                Some(options) => self.reset_with(seed, &options),
                None => self.reset(seed),
            },
            Command::Step(_) if self.needs_reset => self.reset(None),
            Command::Step(a) => self.step(a),
        };
        if self.result.is_ok() {
            self.env.write_obs(&mut self.obs);
        }
    }

    fn step(&mut self, action: [f64; 2]) -> Result<(), EnvError> {
        let out = self.env.step(action)?;
        self.reward = out.reward;
        self.terminated = out.terminated;
        self.truncated = out.truncated;
        let done = out.terminated || out.truncated;
        match self.autoreset {
            AutoresetMode::NextStep => self.needs_reset = done,
            AutoresetMode::SameStep if done => {
                self.env.write_obs(&mut self.final_obs);
                self.final_info = self.env.info();
                self.ended = true;
                self.env.reset(None)?;
            }
            AutoresetMode::SameStep | AutoresetMode::Disabled => {}
        }
        Ok(())
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        self.env.reset(seed)?;
        self.after_reset();
        Ok(())
    }

    fn reset_with(&mut self, seed: Option<u64>, options: &ResetOptions) -> Result<(), EnvError> {
        self.env.reset_with(seed, options)?;
        self.after_reset();
        Ok(())
    }

    fn after_reset(&mut self) {
        self.needs_reset = false;
        self.reward = 0.0;
        self.terminated = false;
        self.truncated = false;
    }
}

/// A team's batch as the workers see it.
struct Shared {
    slots: Box<[Mutex<Slot>]>,
    /// Tickets claimed so far (ticket `t` is sub-env `t % n`).
    claimed: AtomicU64,
    /// Tickets published so far.
    limit: AtomicU64,
    /// Tickets carried out so far.
    finished: AtomicU64,
}

impl Job for Shared {
    fn has_work(&self) -> bool {
        self.claimed.load(Ordering::Acquire) < self.limit.load(Ordering::Acquire)
    }

    fn work(&self) {
        let n = self.slots.len() as u64;
        loop {
            let t = self.claimed.load(Ordering::Acquire);
            if t >= self.limit.load(Ordering::Acquire) {
                return;
            }
            if self
                .claimed
                .compare_exchange_weak(t, t + 1, Ordering::AcqRel, Ordering::Acquire)
                .is_err()
            {
                continue;
            }
            let mut slot = lock(&self.slots[(t % n) as usize]);
            if let Err(panic) = catch_unwind(AssertUnwindSafe(|| slot.run())) {
                slot.result = Err(EnvError::Internal(panic_message(&panic)));
                slot.needs_reset = true;
            }
            drop(slot);
            self.finished.fetch_add(1, Ordering::AcqRel);
        }
    }
}

/// The sub-envs of a vector env, stepped by the caller with the process's shared workers.
pub(crate) struct StepTeam {
    shared: Arc<Shared>,
    /// The same object as `shared`, as the workers' job.
    job: Arc<dyn Job>,
    /// The lease on the shared workers (`None`: the caller steps every sub-env itself).
    lease: Option<PoolLease>,
}

impl StepTeam {
    /// A team over `slots` helped by `workers` shared threads (0: the caller does everything).
    pub(crate) fn new(slots: Vec<Slot>, workers: usize) -> Self {
        let shared = Arc::new(Shared {
            slots: slots.into_iter().map(Mutex::new).collect(),
            claimed: AtomicU64::new(0),
            limit: AtomicU64::new(0),
            finished: AtomicU64::new(0),
        });
        let job: Arc<dyn Job> = shared.clone();
        StepTeam {
            shared,
            job,
            lease: (workers > 0).then(|| PoolLease::acquire(workers)),
        }
    }

    /// Number of sub-envs.
    pub(crate) fn len(&self) -> usize {
        self.shared.slots.len()
    }

    /// Sub-env `i` (panics if `i >= len()`; callers check).
    pub(crate) fn slot(&self, i: usize) -> MutexGuard<'_, Slot> {
        lock(&self.shared.slots[i])
    }

    /// Every sub-env, in order.
    pub(crate) fn slots(&self) -> impl Iterator<Item = MutexGuard<'_, Slot>> {
        self.shared.slots.iter().map(lock)
    }

    /// Gives the shared workers back (the last team to do so joins them); the caller then steps
    /// every sub-env itself. Idempotent.
    pub(crate) fn release_workers(&mut self) {
        if let Some(mut lease) = self.lease.take() {
            lease.release();
        }
    }

    /// Carries out every sub-env's command, on the caller and the workers, and returns when all
    /// are done.
    pub(crate) fn run(&mut self) {
        let s = &*self.shared;
        let n = s.slots.len() as u64;
        let end = s.limit.fetch_add(n, Ordering::SeqCst) + n;
        if let Some(lease) = &self.lease {
            lease.publish(&self.job);
        }
        s.work();
        let mut spins = 0u32;
        while s.finished.load(Ordering::Acquire) < end {
            if spins < 4096 {
                std::hint::spin_loop();
                spins += 1;
            } else {
                std::thread::yield_now();
            }
        }
        if let Some(lease) = &self.lease {
            lease.withdraw(&self.job);
        }
    }
}

fn panic_message(panic: &Box<dyn std::any::Any + Send>) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a sub-env panicked".to_owned())
}
