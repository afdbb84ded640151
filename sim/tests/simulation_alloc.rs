//! After warm-up a control step allocates nothing of its own: robot actuators, route, odometry,
//! lidar, landmarks, methane and the frame's buffers.
//!
//! Counted with a global allocator that counts only on the thread that switched counting on.
//! Rapier 0.36 itself allocates a few small buffers every physics step: `PhysicsPipeline::step`
//! (the island solver's `StageSync` cursors, its broad-phase update list, and in debug builds its
//! solver-graph validators), and `RigidBodySet`'s modified-body list, which the step takes and
//! drops, so the first `&mut` access to the robot's body in the next step (needed to apply any
//! force) re-allocates it. Those are outside this crate and unavoidable through Rapier's public
//! API, so in physics mode each allocation's backtrace is inspected and only allocations with no
//! Rapier frame count.
// The counting allocator must implement the `unsafe` `GlobalAlloc` trait; it only forwards to the
// system allocator and counts. This is test-only code.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;

/// Counts the allocations made by threads that switched counting on.
struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);
thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// Attribute each allocation by its backtrace (allocations made inside Rapier are not counted).
    static ATTRIBUTE: Cell<bool> = const { Cell::new(false) };
    /// Re-entrancy guard: the backtrace capture allocates too.
    static INSIDE: Cell<bool> = const { Cell::new(false) };
}

/// Counts one allocation unless it is attributed to Rapier.
fn record() {
    if !COUNTING.with(Cell::get) || INSIDE.with(Cell::get) {
        return;
    }
    if ATTRIBUTE.with(Cell::get) {
        INSIDE.with(|c| c.set(true));
        let bt = std::backtrace::Backtrace::force_capture().to_string();
        INSIDE.with(|c| c.set(false));
        // A Rapier frame shows as `rapier2d::…` with full debug info and, with the dev profile's
        // line tables only, by its source path in the registry (`…/rapier2d-0.36.1/src/…`).
        if bt.contains("rapier2d::") || bt.contains("/rapier2d-") {
            return;
        }
    }
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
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

#[global_allocator]
static GLOBAL: Counting = Counting;

fn district(truth: &str, robot: &str, route: &str) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        max_time = 100.0
        [start]
        position = [14.0, 10.0]
        heading_deg = 90.0
        [robot]
        {robot}
        [world]
        kind = "pipeline_district"
        [route]
        {route}
        [sensors.lidar]
        [sensors.landmarks]
        max_range = 10.0
        dt = 0.1
        [sensors.methane]
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 5).unwrap()
}

/// Allocations counted during `n` steps after a 50-step warm-up.
fn allocations(s: &mut Simulation, n: usize, attribute: bool) -> u64 {
    for _ in 0..50 {
        s.step(None);
    }
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    ATTRIBUTE.with(|c| c.set(attribute));
    COUNTING.with(|c| c.set(true));
    for _ in 0..n {
        s.step(None);
    }
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

const ROBOTS: [(&str, &str); 2] = [
    (
        "kind = \"quadruped\"",
        "kind = \"circle\"\ncenter = [10.0, 10.0]\nradius = 4.0",
    ),
    (
        "kind = \"diff_drive\"",
        "kind = \"loop\"\nmin = [0.0, 0.0]\nmax = [20.0, 20.0]",
    ),
];

#[test]
fn control_steps_allocate_nothing_after_warm_up() {
    for (robot, route) in ROBOTS {
        let mut s = district("kinematic", robot, route);
        assert_eq!(allocations(&mut s, 200, false), 0, "kinematic {robot}");
        let mut s = district("physics", robot, route);
        assert_eq!(allocations(&mut s, 10, true), 0, "physics {robot}");
    }
}
