//! Bailey's `compute_steering` on his example map and on the P0 loop: waypoints in order, loops,
//! the first-waypoint-is-the-start rule, and the return to the start.

use std::path::PathBuf;
use swarmslam_core::Point2;
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Route, Simulation, StepStatus};

fn webmap() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/data/bailey_example_webmap.toml")
}

/// The webmap's waypoints as an inline `points = [...]` line: the simulator reads no file (the
/// scenario loader resolves `route.file`), so the test inlines them itself.
fn webmap_points() -> String {
    let text = std::fs::read_to_string(webmap()).unwrap();
    let v: toml::Value = toml::from_str(&text).unwrap();
    format!("points = {}", v["waypoints"])
}

fn config(route: &str) -> SimConfig {
    toml::from_str(&format!(
        r#"
        truth = "kinematic"
        [timing]
        dt_controls = 0.025
        max_time = 2000.0
        [robot]
        kind = "bicycle"
        [world]
        kind = "landmark_field"
        [route]
        kind = "waypoints"
        at_waypoint = 1.0
        {route}
        "#
    ))
    .unwrap()
}

/// Runs to the end; returns, per step, the pose and the route's switch count.
fn run(sim: &mut Simulation) -> (Vec<Point2>, Vec<u64>, StepStatus) {
    let (mut path, mut reached) = (vec![], vec![]);
    loop {
        let status = sim.step(None);
        path.push(sim.truth().position());
        let Route::Waypoints(w) = sim.route() else {
            panic!("a waypoint route")
        };
        reached.push(w.reached());
        if status.is_terminal() {
            return (path, reached, status);
        }
    }
}

#[test]
fn compute_steering_drives_two_loops_of_baileys_example_map_in_order() {
    let cfg = config(&format!("{}\nloops = 2", webmap_points()));
    let mut sim = Simulation::new(&cfg, 3).unwrap();
    let wps = sim.route().waypoints().to_vec();
    assert_eq!(wps.len(), 17);
    let (path, reached, status) = run(&mut sim);
    assert_eq!(status, StepStatus::RouteComplete);
    assert_eq!(*reached.last().unwrap(), 34, "17 waypoints, twice");

    // Waypoint j of loop l is reached at the step where the switch count becomes 17 l + j + 1,
    // within 1 m of it (Bailey's AT_WAYPOINT) and in order.
    let mut last_step = 0;
    for n in 1..=34u64 {
        let k = reached.iter().position(|&r| r == n).unwrap();
        assert!(k > last_step || n == 1);
        last_step = k;
        let wp = wps[((n - 1) % 17) as usize];
        // The switch is decided on the pose before step k.
        let before = if k == 0 { Point2::zeros() } else { path[k - 1] };
        assert!(
            (before - wp).norm() < 1.0,
            "waypoint {n}: {}",
            (before - wp).norm()
        );
    }
    // The second loop retraces the first: once it has settled onto the loop (from its second
    // waypoint on; it enters the first from another direction) every point of loop 2 lies within
    // 0.5 m of loop 1's path.
    let start2 = reached.iter().position(|&r| r == 19).unwrap();
    let end1 = reached.iter().position(|&r| r == 17).unwrap();
    let loop1 = &path[..=end1];
    for p in &path[start2..] {
        let d = loop1
            .iter()
            .map(|q| (p - q).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(d < 0.5, "{d}");
    }
    // Closing the loop: the route ends at the last waypoint and the next loop started from it.
    assert!((path.last().unwrap() - wps[16]).norm() < 1.1);
}

#[test]
fn p0_loop_skips_the_start_waypoint_and_returns_to_the_start_twice() {
    let cfg = config(
        "points = [[0.0, 0.0], [30.0, -5.0], [60.0, -10.0], [90.0, -5.0], [115.0, 10.0],
                   [125.0, 35.0], [120.0, 60.0], [100.0, 80.0], [70.0, 90.0], [40.0, 88.0],
                   [10.0, 80.0], [-15.0, 65.0], [-30.0, 40.0], [-30.0, 15.0], [-15.0, 3.0],
                   [0.0, 0.0]]
        loops = 2",
    );
    let mut sim = Simulation::new(&cfg, 3).unwrap();
    sim.step(None);
    let Route::Waypoints(w) = sim.route() else {
        panic!()
    };
    assert_eq!(
        (w.index(), w.reached()),
        (1, 1),
        "the start is skipped on step 1"
    );
    // On step 1 the vehicle already steers toward (30, −5): G moved by the rate limit.
    let g = sim.robot().last_command().w;
    assert!((g + 20f64.to_radians() * 0.025).abs() < 1e-12, "{g}");

    let (path, reached, status) = run(&mut sim);
    assert_eq!(status, StepStatus::RouteComplete);
    // Loop 1: 16 switches (the start, 14 waypoints, the start again); loop 2 the same.
    assert_eq!(*reached.last().unwrap(), 32);
    let back = reached.iter().position(|&r| r == 16).unwrap();
    assert!(path[back].norm() < 1.2, "{}", path[back].norm());
    assert!(path.last().unwrap().norm() < 1.2);
    // About 2 × 412 m at 3 m/s.
    let t = sim.time();
    assert!((250.0..330.0).contains(&t), "{t}");
}
