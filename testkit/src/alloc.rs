//! A counting global allocator for the "allocates nothing after warm-up" tests.
//!
//! A test binary installs it with
//!
//! ```ignore
//! #[global_allocator]
//! static GLOBAL: swarmslam_testkit::alloc::Counting = swarmslam_testkit::alloc::Counting;
//! ```
//!
//! and measures a closure with [`count_allocations`]. Only allocations (and reallocations) made
//! by the thread that runs the closure count: the harness's own threads (its timer, output
//! capture) allocate now and then, which made a process-wide count fail under load. Allocations
//! whose backtrace contains one of the closure's `ignore` strings are not counted: for code
//! outside the tested crate that allocates by design (Rapier's per-step buffers, FastSLAM's
//! landmark-tree node copies); with an empty list no backtrace is taken.
// The allocator must implement the `unsafe` `GlobalAlloc` trait; it only forwards to the system
// allocator and counts. Test-only code (the crate is a dev-dependency only).
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};

/// The counting allocator: forwards to [`System`] and counts, see the module documentation.
pub struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// Whether allocations on this thread are counted (`const` initialisers: no allocation).
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// Backtrace substrings that exempt an allocation (empty: no backtrace is taken).
    static IGNORE: Cell<&'static [&'static str]> = const { Cell::new(&[]) };
    /// Re-entrancy guard: the backtrace capture allocates too.
    static INSIDE: Cell<bool> = const { Cell::new(false) };
}

/// Counts one allocation of the current thread, unless it is exempt.
fn record() {
    if !COUNTING.try_with(Cell::get).unwrap_or(false) || INSIDE.with(Cell::get) {
        return;
    }
    let ignore = IGNORE.with(Cell::get);
    if !ignore.is_empty() {
        INSIDE.with(|c| c.set(true));
        let bt = std::backtrace::Backtrace::force_capture().to_string();
        INSIDE.with(|c| c.set(false));
        if ignore.iter().any(|s| bt.contains(s)) {
            return;
        }
    }
    ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
}

// SAFETY: forwards every call unchanged to `System`, which upholds the `GlobalAlloc` contract.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        record();
        // SAFETY: same layout as given to us.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        record();
        // SAFETY: forwarded unchanged.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Runs `f` on this thread and returns the allocations it made that no string of `ignore`
/// exempts, with `f`'s result. Meaningful only in a binary that installs [`Counting`] as its
/// global allocator (otherwise the count is always 0).
pub fn count_allocations<R>(ignore: &'static [&'static str], f: impl FnOnce() -> R) -> (u64, R) {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    IGNORE.with(|c| c.set(ignore));
    COUNTING.with(|c| c.set(true));
    let out = f();
    COUNTING.with(|c| c.set(false));
    IGNORE.with(|c| c.set(&[]));
    (ALLOCATIONS.load(Ordering::SeqCst) - before, out)
}
