//! [`StepTeam`]: the sub-environments of a [`super::VecEnv`] and the persistent worker threads
//! that step them.
//!
//! **Why not rayon here.** One batch step of 16 district sub-envs is about 400 µs of work, and on
//! the 2-core VMs this project runs on, handing each batch to rayon's pool cost about 90 µs:
//! waking a sleeping worker, then waking the caller blocked on the result (measured: 16 envs on a
//! 1-thread pool took 31.5 µs per env-step against 25.8 µs stepping the same envs in a plain
//! loop, one run of a throwaway probe while a low-priority job used both cores). Here
//!
//! * the calling thread works too, claiming sub-envs one at a time from a shared ticket
//!   counter, so a worker that is asleep or descheduled only means the caller steps more of
//!   them itself (never slower than a plain loop, apart from the wake-up call);
//! * idle workers spin for [`SPIN`] before they sleep on a condition variable, so a training
//!   loop that steps again within that time pays no wake-up at all;
//! * the caller waits only for sub-envs already claimed by a worker, spinning (then yielding).
//!
//! Which thread steps which sub-env does not matter: each sub-env owns its state and its seed
//! stream, so results are identical for any number of workers. The counters only ever grow (a
//! batch of `n` sub-envs is the tickets `[limit, limit + n)`), so a worker that wakes late can
//! never claim a ticket of a finished batch.

use crate::gym::{Env, EnvError};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long an idle worker spins for the next batch before it sleeps.
pub const SPIN: Duration = Duration::from_micros(200);

/// What a sub-env does in the next batch.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Command {
    /// Nothing (the state between batches).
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
    /// Its episode ended on the previous step (autoreset due).
    pub needs_reset: bool,
    /// What the next batch does with it.
    pub command: Command,
    /// Its observation after the last batch.
    pub obs: Vec<f32>,
    /// Reward of the last step (0 after a reset).
    pub reward: f64,
    /// `terminated` of the last step.
    pub terminated: bool,
    /// `truncated` of the last step.
    pub truncated: bool,
    /// The outcome of the last batch.
    pub result: Result<(), EnvError>,
}

impl Slot {
    /// A sub-env with nothing to do.
    pub(crate) fn new(env: Env) -> Self {
        let obs = vec![0.0; env.obs_spec().flat_len()];
        Slot {
            env,
            needs_reset: false,
            command: Command::Idle,
            obs,
            reward: 0.0,
            terminated: false,
            truncated: false,
            result: Ok(()),
        }
    }

    /// Carries out the command (then idle), recording the outputs.
    fn run(&mut self) {
        let command = std::mem::replace(&mut self.command, Command::Idle);
        self.result = match command {
            Command::Idle => Ok(()),
            Command::Reset(seed) => self.reset(seed),
            Command::Step(_) if self.needs_reset => self.reset(None),
            Command::Step(a) => self.env.step(a).map(|out| {
                self.reward = out.reward;
                self.terminated = out.terminated;
                self.truncated = out.truncated;
                self.needs_reset = out.terminated || out.truncated;
            }),
        };
        if self.result.is_ok() && !matches!(command, Command::Idle) {
            self.env.write_obs(&mut self.obs);
        }
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        self.env.reset(seed)?;
        self.needs_reset = false;
        self.reward = 0.0;
        self.terminated = false;
        self.truncated = false;
        Ok(())
    }
}

/// State shared by the caller and the workers.
struct Shared {
    slots: Box<[Mutex<Slot>]>,
    /// Tickets claimed so far (ticket `t` is sub-env `t % n`).
    claimed: AtomicU64,
    /// Tickets published so far.
    limit: AtomicU64,
    /// Tickets carried out so far.
    finished: AtomicU64,
    /// Workers asleep (or about to be) on `wake`.
    sleepers: AtomicUsize,
    quit: AtomicBool,
    lock: Mutex<()>,
    wake: Condvar,
}

impl Shared {
    /// Whether a ticket is open.
    fn has_work(&self) -> bool {
        self.claimed.load(Ordering::Acquire) < self.limit.load(Ordering::Acquire)
    }

    /// Claims and carries out open tickets until none is left.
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

    /// A worker's life: work, spin for more, sleep, until `quit`.
    fn worker_loop(&self) {
        while !self.quit.load(Ordering::Acquire) {
            self.work();
            let idle_since = Instant::now();
            let mut spins = 0u32;
            while !self.has_work() && !self.quit.load(Ordering::Acquire) {
                std::hint::spin_loop();
                spins = spins.wrapping_add(1);
                if spins.is_multiple_of(64) && idle_since.elapsed() >= SPIN {
                    self.sleep();
                    break;
                }
            }
        }
    }

    /// Sleeps until a ticket is open or `quit` is set (see [`StepTeam::run`] for the handshake).
    fn sleep(&self) {
        self.sleepers.fetch_add(1, Ordering::SeqCst);
        let mut guard = lock(&self.lock);
        while !self.has_work_seq_cst() && !self.quit.load(Ordering::SeqCst) {
            guard = self.wake.wait(guard).unwrap_or_else(|p| p.into_inner());
        }
        drop(guard);
        self.sleepers.fetch_sub(1, Ordering::SeqCst);
    }

    fn has_work_seq_cst(&self) -> bool {
        self.claimed.load(Ordering::SeqCst) < self.limit.load(Ordering::SeqCst)
    }

    /// Wakes sleeping workers. The worker raises `sleepers` before it checks for work under
    /// `lock`, and the caller publishes work before it reads `sleepers` (all `SeqCst`): either the
    /// worker sees the work, or the caller sees the sleeper and notifies under the lock.
    fn notify(&self) {
        if self.sleepers.load(Ordering::SeqCst) > 0 {
            let _guard = lock(&self.lock);
            self.wake.notify_all();
        }
    }
}

/// The sub-envs of a vector env and `workers` threads that step them with the caller.
pub(crate) struct StepTeam {
    shared: Arc<Shared>,
    workers: Vec<JoinHandle<()>>,
}

impl StepTeam {
    /// A team over `slots` with `workers` extra threads (0: the caller does everything).
    ///
    /// A worker that cannot be spawned is left out: the caller then steps more sub-envs itself.
    pub(crate) fn new(slots: Vec<Slot>, workers: usize) -> Self {
        let shared = Arc::new(Shared {
            slots: slots.into_iter().map(Mutex::new).collect(),
            claimed: AtomicU64::new(0),
            limit: AtomicU64::new(0),
            finished: AtomicU64::new(0),
            sleepers: AtomicUsize::new(0),
            quit: AtomicBool::new(false),
            lock: Mutex::new(()),
            wake: Condvar::new(),
        });
        let workers = (0..workers)
            .filter_map(|k| {
                let s = Arc::clone(&shared);
                std::thread::Builder::new()
                    .name(format!("swarmslam-vec-{k}"))
                    .spawn(move || s.worker_loop())
                    .ok()
            })
            .collect();
        StepTeam { shared, workers }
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

    /// Carries out every sub-env's command, on the caller and the workers, and returns when all
    /// are done.
    pub(crate) fn run(&mut self) {
        let s = &*self.shared;
        let end = s.limit.fetch_add(s.slots.len() as u64, Ordering::SeqCst) + s.slots.len() as u64;
        s.notify();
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
    }
}

impl Drop for StepTeam {
    fn drop(&mut self) {
        self.shared.quit.store(true, Ordering::SeqCst);
        {
            let _guard = lock(&self.shared.lock);
            self.shared.wake.notify_all();
        }
        for w in self.workers.drain(..) {
            // A worker never panics (sub-env panics are caught); nothing to report if it did.
            let _ = w.join();
        }
    }
}

/// Locks a mutex, recovering from poisoning (a sub-env panic is caught before its guard drops,
/// so poisoning would only follow a panic in this module).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

fn panic_message(panic: &Box<dyn std::any::Any + Send>) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a sub-env panicked".to_owned())
}
