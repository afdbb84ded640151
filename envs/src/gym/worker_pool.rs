//! The process-wide worker threads that every [`super::VecEnv`] of the process shares.
//!
//! A vector env hands each batch to these workers (see `step_team` for how a batch is split and
//! why the workers spin briefly instead of sleeping at once). Sharing them means that several
//! vector envs in one process (an evaluation env beside a training env, say) do not each start a
//! full set of threads that spin against each other on a small machine: there is one set, sized
//! for the largest team that asked for it, and it serves whichever team has a batch open.
//!
//! The threads start with the first team that needs workers and are joined when the last such
//! team is closed or dropped ([`PoolLease`]), so a process with no open vector env runs no
//! swarmslam thread.

use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, OnceLock};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long an idle worker spins for the next batch before it sleeps.
pub(crate) const SPIN: Duration = Duration::from_micros(200);

/// A batch the workers can help with.
pub(crate) trait Job: Send + Sync {
    /// Whether part of the batch is still unclaimed.
    fn has_work(&self) -> bool;
    /// Claims and carries out parts of the batch until none is left.
    fn work(&self);
}

/// What the workers and the teams share.
struct Pool {
    /// The batches in progress.
    jobs: Mutex<Vec<Arc<dyn Job>>>,
    /// Bumped whenever a batch is published.
    posted: AtomicU64,
    /// Workers asleep (or about to be) on `wake`.
    sleepers: AtomicUsize,
    quit: AtomicBool,
    lock: Mutex<()>,
    wake: Condvar,
}

/// The running workers and how many teams hold a lease on them.
struct Running {
    pool: Arc<Pool>,
    workers: Vec<JoinHandle<()>>,
    leases: usize,
}

/// The one set of workers of the process (`None` while no team holds a lease).
fn running() -> MutexGuard<'static, Option<Running>> {
    static RUNNING: OnceLock<Mutex<Option<Running>>> = OnceLock::new();
    lock(RUNNING.get_or_init(|| Mutex::new(None)))
}

/// A team's share of the workers: publishing batches, and keeping the threads alive until the
/// last lease is released.
pub(crate) struct PoolLease {
    pool: Arc<Pool>,
    released: bool,
}

impl PoolLease {
    /// A lease on at least `workers` threads (more if another team asked for more); starts the
    /// threads if none run. A thread that cannot be spawned is left out: callers work on their
    /// batches too, so fewer workers only make batches slower.
    pub(crate) fn acquire(workers: usize) -> Self {
        let mut guard = running();
        let run = guard.get_or_insert_with(|| Running {
            pool: Arc::new(Pool {
                jobs: Mutex::new(Vec::new()),
                posted: AtomicU64::new(0),
                sleepers: AtomicUsize::new(0),
                quit: AtomicBool::new(false),
                lock: Mutex::new(()),
                wake: Condvar::new(),
            }),
            workers: Vec::new(),
            leases: 0,
        });
        for k in run.workers.len()..workers {
            let pool = Arc::clone(&run.pool);
            if let Ok(handle) = std::thread::Builder::new()
                .name(format!("swarmslam-vec-{k}"))
                .spawn(move || pool.worker_loop())
            {
                run.workers.push(handle);
            }
        }
        run.leases += 1;
        PoolLease {
            pool: Arc::clone(&run.pool),
            released: false,
        }
    }

    /// Offers `job` to the workers until [`Self::withdraw`].
    pub(crate) fn publish(&self, job: &Arc<dyn Job>) {
        lock(&self.pool.jobs).push(Arc::clone(job));
        self.pool.posted.fetch_add(1, Ordering::SeqCst);
        self.pool.notify();
    }

    /// Takes `job` off the list (its batch is done).
    pub(crate) fn withdraw(&self, job: &Arc<dyn Job>) {
        lock(&self.pool.jobs).retain(|j| !Arc::ptr_eq(j, job));
    }

    /// Gives the lease back; the last one stops and joins the workers. Idempotent (also run on
    /// drop).
    pub(crate) fn release(&mut self) {
        if std::mem::replace(&mut self.released, true) {
            return;
        }
        let mut guard = running();
        let last = guard.as_mut().is_some_and(|run| {
            run.leases -= 1;
            run.leases == 0
        });
        if !last {
            return;
        }
        if let Some(run) = guard.take() {
            run.pool.quit.store(true, Ordering::SeqCst);
            {
                let _guard = lock(&run.pool.lock);
                run.pool.wake.notify_all();
            }
            for w in run.workers {
                // A worker never panics (sub-env panics are caught); nothing to report if it did.
                let _ = w.join();
            }
        }
    }
}

impl Drop for PoolLease {
    fn drop(&mut self) {
        self.release();
    }
}

impl Pool {
    /// A published job with open work, if any.
    fn open_job(&self) -> Option<Arc<dyn Job>> {
        lock(&self.jobs).iter().find(|j| j.has_work()).cloned()
    }

    /// A worker's life: work on open jobs, spin for more, sleep, until `quit`.
    fn worker_loop(&self) {
        while !self.quit.load(Ordering::Acquire) {
            let seen = self.posted.load(Ordering::SeqCst);
            if let Some(job) = self.open_job() {
                job.work();
                continue;
            }
            let idle_since = Instant::now();
            let mut spins = 0u32;
            while self.posted.load(Ordering::Acquire) == seen && !self.quit.load(Ordering::Acquire)
            {
                std::hint::spin_loop();
                spins = spins.wrapping_add(1);
                if spins.is_multiple_of(64) && idle_since.elapsed() >= SPIN {
                    self.sleep(seen);
                    break;
                }
            }
        }
    }

    /// Sleeps until a batch is published after `seen` or `quit` is set. The worker raises
    /// `sleepers` before it checks `posted` under `lock`, and a team bumps `posted` before it
    /// reads `sleepers` (all `SeqCst`): either the worker sees the new batch, or the team sees the
    /// sleeper and notifies under the lock.
    fn sleep(&self, seen: u64) {
        self.sleepers.fetch_add(1, Ordering::SeqCst);
        let mut guard = lock(&self.lock);
        while self.posted.load(Ordering::SeqCst) == seen && !self.quit.load(Ordering::SeqCst) {
            guard = self.wake.wait(guard).unwrap_or_else(|p| p.into_inner());
        }
        drop(guard);
        self.sleepers.fetch_sub(1, Ordering::SeqCst);
    }

    /// Wakes sleeping workers (see [`Self::sleep`] for the handshake).
    fn notify(&self) {
        if self.sleepers.load(Ordering::SeqCst) > 0 {
            let _guard = lock(&self.lock);
            self.wake.notify_all();
        }
    }
}

/// Locks a mutex, recovering from poisoning (nothing panics while these locks are held).
pub(crate) fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// How many of this process's threads belong to the pool (Linux only; 0 elsewhere).
#[cfg(test)]
pub(crate) fn pool_threads() -> usize {
    std::fs::read_dir("/proc/self/task")
        .map(|dir| {
            dir.filter_map(Result::ok)
                .filter_map(|t| std::fs::read_to_string(t.path().join("comm")).ok())
                .filter(|name| name.starts_with("swarmslam-vec"))
                .count()
        })
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leases_share_one_set_of_threads_and_the_last_release_joins_them() {
        let mut a = PoolLease::acquire(2);
        let mut b = PoolLease::acquire(1);
        let mut c = PoolLease::acquire(2);
        assert!(Arc::ptr_eq(&a.pool, &b.pool) && Arc::ptr_eq(&b.pool, &c.pool));
        if cfg!(target_os = "linux") {
            // A new thread names itself once it runs: wait for both (or fail after 10 s).
            let start = std::time::Instant::now();
            while pool_threads() < 2 && start.elapsed() < std::time::Duration::from_secs(10) {
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            assert_eq!(pool_threads(), 2, "three leases, one set of two workers");
        }
        a.release();
        a.release();
        b.release();
        if cfg!(target_os = "linux") {
            assert_eq!(pool_threads(), 2, "a lease is still held");
        }
        c.release();
        assert!(running().is_none());
        if cfg!(target_os = "linux") {
            assert_eq!(pool_threads(), 0, "the last release joins the workers");
        }
    }
}
