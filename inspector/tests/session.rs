//! The session without a window: the optimiser swarm and the occupancy grid reach the history,
//! and the recording is exactly what the estimators reported.

use swarmslam_envs::scenario::Scenario;
use swarmslam_inspector::session::Session;

const FIELD: &str = r#"
    schema_version = 1
    seed = 5
    truth = "kinematic"
    [timing]
    max_time = 3.0
    [world]
    kind = "landmark_field"
    landmarks = [[5.0, 3.0], [10.0, -3.0], [8.0, 4.0]]
    objects = [
      { shape = "box", center = [6.0, -3.0], size = [4.0, 0.5], yaw_deg = 0.0 },
      { shape = "circle", center = [4.0, 2.5], radius = 0.4 },
      { shape = "box", center = [9.0, 3.0], size = [3.0, 0.4], yaw_deg = 20.0 },
    ]
    [robot]
    kind = "bicycle"
    [route]
    kind = "waypoints"
    points = [[0.0, 0.0], [25.0, 0.0]]
    [sensors.landmarks]
    max_range = 15.0
    fov_deg = 360.0
    dt = 0.1
    [sensors.lidar]
    preset = "generic360"
    beams = 90
    dt = 0.1
    [[estimators]]
    kind = "pso_fastslam"
    filter = { particles = 8 }
    swarm = { iterations = 4 }
    [[estimators]]
    kind = "grid_scanmatch_slam"
    cell_size = 0.1
    extent = [-5.0, -10.0, 30.0, 10.0]
    agents = 10
    iterations = 5
"#;

#[test]
fn swarm_and_grid_are_recorded_per_step() {
    let s = Scenario::from_str(FIELD, "field.toml").unwrap();
    let mut session = Session::new(s).unwrap();
    for _ in 0..10 {
        assert!(session.step().unwrap());
    }
    let h = session.history();
    assert_eq!(h.len(), 11);
    // Observation steps ran the PSO swarm: 8 agents, start + up to 4 iterations.
    let swarm_steps: Vec<_> = h
        .iter()
        .map(|s| &s.estimators[0])
        .filter(|e| e.swarm_agents > 0)
        .collect();
    assert!(!swarm_steps.is_empty(), "the swarm never ran");
    for e in &swarm_steps {
        assert_eq!(e.swarm_agents, 8);
        let blocks = e.swarm.len() / 8;
        assert_eq!(e.swarm.len() % 8, 0);
        assert!((2..=5).contains(&blocks), "{blocks} iteration blocks");
        // The swarm searches around the particles: every individual within a few metres.
        for p in &e.swarm {
            assert!((p.position() - e.pose.pose.position()).norm() < 3.0);
        }
    }
    // The grid grows with the scans and an earlier step shows fewer cells.
    let grid = session.grid(1).expect("grid SLAM exposes its grid");
    assert!(session.grid(0).is_none());
    let (early, late) = (grid.count_at(1), grid.count_at(10));
    assert!(late > 0 && early > 0 && early <= late, "{early} / {late}");
    assert_eq!(grid.marked(), late);
    // Scrubbing back to step 3 shows step 3's record.
    let at3 = h[3].clone();
    session.set_cursor(3);
    assert_eq!(session.current(), &at3);
    assert!(session.recent_scan().is_some());
}

/// `district_kidnap.toml` runs `mcl` and `dpso_tracker`, which localise against the reference-scan
/// database of the trial's training round: the session gets it from the same trial assembly as
/// `swarmslam run`, opens the shipped file and steps past the first scans.
#[test]
fn the_kidnap_scenario_opens_and_steps() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/district_kidnap.toml"
    );
    let s = Scenario::load(path).unwrap();
    let ids: Vec<&str> = s.estimators().iter().map(|e| e.id()).collect();
    assert!(
        ids.contains(&"mcl") && ids.contains(&"dpso_tracker"),
        "{ids:?}"
    );
    let mut session = Session::new(s).unwrap_or_else(|e| panic!("{e}"));
    // The lidar scans at 1 Hz: 25 control steps of 0.1 s hold two scans after t = 0.
    for _ in 0..25 {
        assert!(session.step().unwrap());
    }
    let last = session.current();
    assert_eq!(last.step, 25);
    for (id, e) in session.estimator_ids().iter().zip(&last.estimators) {
        let p = e.pose.pose;
        assert!(
            p.x.is_finite() && p.y.is_finite() && p.theta.is_finite(),
            "{id}: {p:?}"
        );
    }
    let mcl = ids_index(&session, "mcl");
    assert!(
        !last.estimators[mcl].particles.is_empty(),
        "mcl shows its particles"
    );
}

fn ids_index(session: &Session, id: &str) -> usize {
    session
        .estimator_ids()
        .iter()
        .position(|e| e == id)
        .unwrap()
}
