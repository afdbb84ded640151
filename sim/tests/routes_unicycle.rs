//! Routes of unicycle-type robots: the docs/models.md#unicycle-and-differential-drive (D4) waypoint controller on the P1 non-circular
//! route, the generated comb loop and a lawnmower sweep, and the constant-command circle.

use swarmslam_core::Point2;
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::geometry::point_segment_distance;
use swarmslam_sim::{Route, Simulation, StepStatus};

fn sim(truth: &str, robot: &str, start: &str, route: &str, max_time: f64) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        max_time = {max_time}
        [start]
        {start}
        [robot]
        {robot}
        [world]
        kind = "pipeline_district"
        layout = "open"
        [route]
        {route}
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 8).unwrap()
}

/// Runs to the end; returns the truth path and the final status.
fn run(s: &mut Simulation) -> (Vec<Point2>, StepStatus) {
    let mut path = vec![s.truth().position()];
    loop {
        let status = s.step(None);
        path.push(s.truth().position());
        if status.is_terminal() {
            return (path, status);
        }
    }
}

/// Largest distance from a path point to the polyline `wps`.
fn max_deviation(path: &[Point2], wps: &[Point2]) -> f64 {
    path.iter()
        .map(|p| {
            wps.windows(2)
                .map(|w| point_segment_distance(p, &w[0], &w[1]))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

fn switches(s: &Simulation) -> u64 {
    match s.route() {
        Route::Waypoints(w) => w.reached(),
        _ => panic!("a waypoint route"),
    }
}

#[test]
fn physical_quadruped_follows_the_p1_non_circular_route_to_its_end() {
    let route = "kind = \"waypoints\"\nat_waypoint = 0.3\npoints = [[2.0, 2.0], [18.0, 2.0], \
                 [18.0, 6.0], [6.0, 6.0], [6.0, 10.0], [18.0, 10.0], [18.0, 18.0], [10.0, 18.0], \
                 [10.0, 14.0], [2.0, 14.0], [2.0, 2.0]]";
    let mut s = sim(
        "physics",
        "kind = \"quadruped\"",
        "position = [2.0, 2.0]",
        route,
        400.0,
    );
    let wps = s.route().waypoints().to_vec();
    let (path, status) = run(&mut s);
    assert_eq!(status, StepStatus::RouteComplete);
    assert_eq!(switches(&s), 11);
    // 88 m at 0.5 m/s, slowed in the ten 90° turns.
    assert!((176.0..230.0).contains(&s.time()), "{}", s.time());
    // The controller cuts corners a little but keeps to the corridors (posts are 1 m away).
    let dev = max_deviation(&path, &wps);
    assert!(dev < 0.6, "{dev}");
    assert!((path.last().unwrap() - Point2::new(2.0, 2.0)).norm() < 0.4);
}

#[test]
fn generated_comb_loop_is_followed_twice_back_to_the_start() {
    let mut s = sim(
        "kinematic",
        "kind = \"diff_drive\"\nspeed = 0.5",
        "position = [1.0, 1.0]",
        "kind = \"loop\"\nmin = [0.0, 0.0]\nmax = [20.0, 20.0]\nloops = 2",
        1000.0,
    );
    let wps = s.route().waypoints().to_vec();
    assert_eq!(wps.first(), wps.last());
    let (path, status) = run(&mut s);
    assert_eq!(status, StepStatus::RouteComplete);
    assert_eq!(switches(&s), 2 * wps.len() as u64);
    let dev = max_deviation(&path, &wps);
    assert!(dev < 0.6, "{dev}");
    assert!((path.last().unwrap() - wps[0]).norm() < 0.35);
}

#[test]
fn lawnmower_sweep_ends_at_the_last_row() {
    let mut s = sim(
        "kinematic",
        "kind = \"diff_drive\"\npreset = \"roomba\"",
        "position = [2.0, 2.0]",
        "kind = \"lawnmower\"\nmin = [2.0, 2.0]\nmax = [18.0, 8.0]\nspacing = 2.0",
        1000.0,
    );
    let wps = s.route().waypoints().to_vec();
    assert_eq!(wps.len(), 8);
    let (path, status) = run(&mut s);
    assert_eq!(status, StepStatus::RouteComplete);
    assert!((path.last().unwrap() - Point2::new(2.0, 8.0)).norm() < 0.35);
    assert!(max_deviation(&path, &wps) < 1.0);
}

/// P1's circle: centre (10, 10), r = 7 m, from (17, 10, π/2), v = 0.5 m/s, ω = v/7, 2 loops.
#[test]
fn circle_route_holds_constant_commands_for_two_loops() {
    let mut s = sim(
        "kinematic",
        "kind = \"quadruped\"",
        "position = [17.0, 10.0]\nheading_deg = 90.0",
        "kind = \"circle\"\ncenter = [10.0, 10.0]\nradius = 7.0\nloops = 2",
        1000.0,
    );
    let Route::Circle(c) = s.route().clone() else {
        panic!()
    };
    assert_eq!(c.total_steps, 1759, "2 · 2π · 7 / (0.5 · 0.1)");
    assert!((c.command.w - 0.5 / 7.0).abs() < 1e-15 && c.command.v == 0.5);
    let (path, status) = run(&mut s);
    assert_eq!(status, StepStatus::RouteComplete);
    assert_eq!(s.step_index(), 1759);
    // The slip model makes the truth wander off the ideal circle, but by decimetres, not metres.
    let centre = Point2::new(10.0, 10.0);
    let worst = path
        .iter()
        .map(|p| ((p - centre).norm() - 7.0).abs())
        .fold(0.0, f64::max);
    assert!(worst < 2.0, "{worst}");
    assert!(s.robot().last_command() == c.command);
}

#[test]
fn noiseless_circle_closes_on_itself() {
    let mut s = sim(
        "kinematic",
        "kind = \"diff_drive\"\nspeed = 0.5",
        "position = [17.0, 10.0]\nheading_deg = 90.0",
        "kind = \"circle\"\ncenter = [10.0, 10.0]\nradius = 7.0\nloops = 2",
        1000.0,
    );
    let (path, _) = run(&mut s);
    let centre = Point2::new(10.0, 10.0);
    for p in &path {
        assert!(((p - centre).norm() - 7.0).abs() < 1e-3);
    }
    assert!((path.last().unwrap() - path[0]).norm() < 0.05);
}
