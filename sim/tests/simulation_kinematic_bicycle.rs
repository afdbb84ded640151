//! Kinematic-truth bicycle: the truth is exactly `MotionModel::Bicycle::predict` with the true
//! controls, so an estimator fed noiseless odometry reproduces the path bit for bit.

use swarmslam_core::{Control, MotionModel};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Simulation, StepStatus};

fn bailey_config(sigma: f64) -> SimConfig {
    toml::from_str(&format!(
        r#"
        truth = "kinematic"
        [timing]
        dt_controls = 0.025
        max_time = 400.0
        [robot]
        kind = "bicycle"
        [world]
        kind = "landmark_field"
        landmarks = [[30.0, 20.0], [60.0, -15.0], [90.0, 40.0]]
        [route]
        kind = "waypoints"
        points = [[0.0, 0.0], [30.0, -5.0], [60.0, -10.0], [90.0, -5.0], [115.0, 10.0],
                  [125.0, 35.0], [120.0, 60.0], [100.0, 80.0], [70.0, 90.0], [40.0, 88.0],
                  [10.0, 80.0], [-15.0, 65.0], [-30.0, 40.0], [-30.0, 15.0], [-15.0, 3.0],
                  [0.0, 0.0]]
        at_waypoint = 1.0
        loops = 1
        [sensors.odometry]
        sigma_v = {sigma}
        sigma_w = {sigma}
        [sensors.landmarks]
        dt = 0.2
        "#
    ))
    .unwrap()
}

#[test]
fn kinematic_bicycle_truth_equals_motion_model_predict_with_the_true_controls() {
    let mut sim = Simulation::new(&bailey_config(0.0), 1).unwrap();
    let model = sim.motion_model();
    assert_eq!(model, MotionModel::Bicycle { wheelbase: 4.0 });
    let mut pose = sim.initial_pose();
    let mut steps = 0;
    let mut max_steer: f64 = 0.0;
    loop {
        let status = sim.step(None);
        let f = sim.frame();
        pose = model.predict(&pose, &f.control, f.dt);
        assert_eq!(pose, sim.truth(), "step {}", f.step);
        max_steer = max_steer.max(f.control.w.abs());
        steps += 1;
        if status != StepStatus::Running {
            assert_eq!(status, StepStatus::RouteComplete);
            break;
        }
    }
    // One loop of the ~412 m P0 loop at 3 m/s, steering up to the limit in the corners.
    let t = steps as f64 * 0.025;
    assert!((120.0..180.0).contains(&t), "{t}");
    assert!(max_steer > 0.3 && max_steer <= 30f64.to_radians() + 1e-12);
}

#[test]
fn control_noise_reaches_the_odometry_but_not_the_truth() {
    let mut quiet = Simulation::new(&bailey_config(0.0), 5).unwrap();
    let mut noisy = Simulation::new(&bailey_config(0.3), 5).unwrap();
    let mut differ = 0;
    for _ in 0..2000 {
        quiet.step(None);
        noisy.step(None);
        assert_eq!(quiet.truth(), noisy.truth());
        let (a, b): (Control, Control) = (quiet.frame().control, noisy.frame().control);
        assert_eq!(a.v, 3.0);
        if a != b {
            differ += 1;
        }
    }
    assert_eq!(differ, 2000);
}
