//! [`StepTeam`]: the sub-environments of a [`super::VecEnv`] and how a batch of them is stepped on
//! the calling thread and the process's shared workers (`worker_pool`).
//!
//! **Why not rayon here.** One batch step of 16 district sub-envs is about 400 µs of work, and on
//! the 2-core VMs this project runs on, handing each batch to rayon's pool cost about 90 µs:
//! waking a sleeping worker, then waking the caller blocked on the result (measured: 16 envs on a
//! 1-thread pool took 31.5 µs per env-step against 25.8 µs stepping the same envs in a plain
//! loop, one run of a throwaway probe while a low-priority job used both cores). Here
//!
//! * the calling thread works too, claiming sub-envs one at a time from the front of the batch
//!   while the workers claim from its back, so a worker that is asleep, descheduled or busy with
//!   another team only means the caller steps more of them itself (never slower than a plain
//!   loop, apart from the wake-up);
//! * claiming from the two ends keeps each sub-env on the same thread from batch to batch while
//!   the threads keep pace, so its state can stay in that core's cache. With one ticket counter
//!   the sub-envs wandered between the threads:
//!   `ActiveSLAM-v0` with FastSLAM, 16 sub-envs, stepped 1.22x faster on two threads than on one
//!   (dev build), where dead reckoning gained 1.46x; with the two ends, in the release build,
//!   two threads step 1.5x as fast as one (python/README.md, "Speed");
//! * idle workers spin for `worker_pool::SPIN` before they sleep on a condition variable, so a
//!   training loop that steps again within that time pays no wake-up at all;
//! * the caller waits only for sub-envs already claimed by a worker, spinning (then yielding).
//!
//! Which thread steps which sub-env does not matter for the results: each sub-env owns its state
//! and its seed stream, so results are identical for any number of workers. The unclaimed part of
//! the batch is one word, `front | back << 32`, changed only by compare-and-swap. A worker that
//! wakes late reads the word of the batch now published, and a claim that succeeds against it is
//! a claim in that batch (a finished batch's word has `front == back`, nothing to claim).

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
    /// The unclaimed sub-envs of the current batch, `front..back`, packed as `front | back << 32`.
    open: AtomicU64,
    /// Sub-env commands published so far, over every batch.
    limit: AtomicU64,
    /// Sub-env commands carried out so far, over every batch.
    finished: AtomicU64,
}

/// Which end of the batch a thread claims from.
#[derive(Clone, Copy)]
enum End {
    /// The caller: sub-envs 0, 1, 2, ...
    Front,
    /// The workers: sub-envs n - 1, n - 2, ...
    Back,
}

fn pack(front: u32, back: u32) -> u64 {
    u64::from(front) | (u64::from(back) << 32)
}

fn unpack(word: u64) -> (u32, u32) {
    (word as u32, (word >> 32) as u32)
}

impl Shared {
    /// Claims the next sub-env from `end` of the batch, if any is unclaimed.
    fn claim(&self, end: End) -> Option<usize> {
        let mut word = self.open.load(Ordering::Acquire);
        loop {
            let (front, back) = unpack(word);
            if front >= back {
                return None;
            }
            let (next, index) = match end {
                End::Front => (pack(front + 1, back), front),
                End::Back => (pack(front, back - 1), back - 1),
            };
            match self
                .open
                .compare_exchange_weak(word, next, Ordering::AcqRel, Ordering::Acquire)
            {
                Ok(_) => return Some(index as usize),
                Err(seen) => word = seen,
            }
        }
    }

    /// Steps sub-envs claimed from `end` until the batch has none left.
    fn work_from(&self, end: End) {
        while let Some(i) = self.claim(end) {
            let mut slot = lock(&self.slots[i]);
            if let Err(panic) = catch_unwind(AssertUnwindSafe(|| slot.run())) {
                slot.result = Err(EnvError::Internal(panic_message(&panic)));
                slot.needs_reset = true;
            }
            drop(slot);
            self.finished.fetch_add(1, Ordering::AcqRel);
        }
    }
}

impl Job for Shared {
    fn has_work(&self) -> bool {
        let (front, back) = unpack(self.open.load(Ordering::Acquire));
        front < back
    }

    fn work(&self) {
        self.work_from(End::Back);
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
            open: AtomicU64::new(0),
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
        // `VecEnv` holds at most `MAX_ENVS` (u32::MAX) sub-envs.
        s.open.store(pack(0, n as u32), Ordering::SeqCst);
        if let Some(lease) = &self.lease {
            lease.publish(&self.job);
        }
        s.work_from(End::Front);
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

#[cfg(test)]
mod tests {
    use super::*;

    fn batch(n: u32) -> Shared {
        Shared {
            slots: Box::new([]),
            open: AtomicU64::new(pack(0, n)),
            limit: AtomicU64::new(0),
            finished: AtomicU64::new(0),
        }
    }

    #[test]
    fn the_caller_claims_from_the_front_and_the_workers_from_the_back() {
        let s = batch(5);
        assert_eq!(s.claim(End::Front), Some(0));
        assert_eq!(s.claim(End::Back), Some(4));
        assert_eq!(s.claim(End::Front), Some(1));
        assert_eq!(s.claim(End::Back), Some(3));
        assert!(s.has_work());
        assert_eq!(s.claim(End::Back), Some(2));
        assert!(!s.has_work());
        assert_eq!(s.claim(End::Front), None);
        assert_eq!(s.claim(End::Back), None);
    }

    #[test]
    fn concurrent_claims_from_both_ends_take_every_sub_env_exactly_once() {
        const N: u32 = 10_000;
        let s = batch(N);
        let take = |end: End| {
            let mut got = Vec::new();
            while let Some(i) = s.claim(end) {
                got.push(i);
            }
            got
        };
        let (front, back) = std::thread::scope(|scope| {
            let f = scope.spawn(|| take(End::Front));
            let b = scope.spawn(|| take(End::Back));
            (f.join().unwrap(), b.join().unwrap())
        });
        assert!(
            front.windows(2).all(|w| w[1] == w[0] + 1),
            "front claims run upwards"
        );
        assert!(
            back.windows(2).all(|w| w[1] + 1 == w[0]),
            "back claims run downwards"
        );
        let mut all: Vec<usize> = front.iter().chain(&back).copied().collect();
        all.sort_unstable();
        assert_eq!(all, (0..N as usize).collect::<Vec<_>>());
    }
}
