//! After warm-up a control step allocates nothing of its own: robot actuators, route, odometry,
//! lidar, landmarks, methane, the meandering plume and the frame's buffers.
//!
//! Counted with a global allocator that counts only on the thread that switched counting on.
//! Rapier 0.36 itself allocates a few small buffers every physics step: `PhysicsPipeline::step`
//! (the island solver's `StageSync` cursors, its broad-phase update list, and in debug builds its
//! solver-graph validators), and `RigidBodySet`'s modified-body list, which the step takes and
//! drops, so the first `&mut` access to the robot's body in the next step (needed to apply any
//! force) re-allocates it. Those are outside this crate and unavoidable through Rapier's public
//! API, so in physics mode each allocation's backtrace is inspected and only allocations with no
//! Rapier frame count.

use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;
use swarmslam_testkit::alloc::{Counting, count_allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A Rapier frame shows as `rapier2d::…` with full debug info and, with the dev profile's line
/// tables only, by its source path in the registry (`…/rapier2d-0.36.1/src/…`).
const RAPIER: &[&str] = &["rapier2d::", "/rapier2d-"];

fn district(truth: &str, robot: &str, route: &str, plume: &str) -> Simulation {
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
        [world.leak.plume]
        model = "{plume}"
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

/// Allocations counted during `n` steps after a 50-step warm-up (Rapier's own not counted when
/// `attribute`).
fn allocations(s: &mut Simulation, n: usize, attribute: bool) -> u64 {
    for _ in 0..50 {
        s.step(None);
    }
    let ignore = if attribute { RAPIER } else { &[] };
    count_allocations(ignore, || {
        for _ in 0..n {
            s.step(None);
        }
    })
    .0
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
        for plume in ["steady", "meandering"] {
            let mut s = district("kinematic", robot, route, plume);
            let n = allocations(&mut s, 200, false);
            assert_eq!(n, 0, "kinematic {robot}, {plume} plume");
            let mut s = district("physics", robot, route, plume);
            let n = allocations(&mut s, 10, true);
            assert_eq!(n, 0, "physics {robot}, {plume} plume");
        }
    }
}
