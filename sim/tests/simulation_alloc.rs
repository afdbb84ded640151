//! After warm-up a control step allocates nothing of its own: robot actuators, route, odometry,
//! lidar, landmarks, methane, the meandering plume and the frame's buffers; and so does a control
//! step of two robots sharing one world (`step_robots`), each casting its lidar past the other.
//!
//! Counted with a global allocator that counts only on the thread that switched counting on.
//! Rapier 0.36 itself allocates a few small buffers every physics step: `PhysicsPipeline::step`
//! (the island solver's `StageSync` cursors, its broad-phase update list, and in debug builds its
//! solver-graph validators), and `RigidBodySet`'s modified-body list, which the step takes and
//! drops, so the first `&mut` access to the robot's body in the next step (needed to apply any
//! force) re-allocates it. Those are outside this crate and unavoidable through Rapier's public
//! API, so in physics mode each allocation's backtrace is inspected and only allocations with no
//! Rapier frame count.

use swarmslam_core::{Control, Pose2, stream_rng};
use swarmslam_sim::config::{LidarConfig, RobotConfig, SimConfig, TruthMode, WorldConfig};
use swarmslam_sim::{Drive, Lidar, LidarSpec, Robot, Simulation, World, build_layout, step_robots};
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

#[test]
fn two_robots_in_one_world_allocate_nothing_after_warm_up() {
    let layout = build_layout(&WorldConfig::PipelineDistrict(Default::default())).unwrap();
    let mut world = World::new(layout, 100.0);
    let mut robot = |x: f64, name: &str| {
        let start = Pose2::new(x, 2.5, 0.0);
        assert!(world.is_free(start.position(), 1.0), "{start:?}");
        let drive = Drive::from_config(&RobotConfig::default(), None);
        Robot::new(
            drive,
            TruthMode::Physics,
            &mut world,
            &start,
            0.1,
            stream_rng(5, name),
        )
    };
    let (mut a, mut b) = (robot(2.5, "a"), robot(8.0, "b"));
    let mut lidar = Lidar::new(LidarSpec::from_config(&LidarConfig::default(), 0.1), &world);
    let mut ranges = vec![0.0; lidar.beams()];
    let u = [a.limit_command(Control::new(0.4, 0.0)); 2];
    let mut step = |world: &mut World, a: &mut Robot, b: &mut Robot| {
        step_robots(world, &mut [&mut *a, &mut *b], &u, 10);
        for me in [&*a, &*b] {
            lidar.cast_sweep(world, &me.sensor_pose(world), me.body_handle(), &mut ranges);
            assert!(
                ranges.iter().any(|r| r.is_finite()),
                "the street's walls are in range"
            );
        }
    };
    for _ in 0..50 {
        step(&mut world, &mut a, &mut b);
    }
    let (n, ()) = count_allocations(RAPIER, || {
        for _ in 0..10 {
            step(&mut world, &mut a, &mut b);
        }
    });
    assert_eq!(n, 0);
    assert_eq!(world.steps, 600);
}
