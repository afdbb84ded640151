//! Kidnapping: the robot is teleported (velocity zeroed); odometry does not see it.

use swarmslam_core::{Control, Pose2};
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;

fn sim(truth: &str) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        max_time = 6.0
        [robot]
        kind = "diff_drive"
        speed = 0.5
        [world]
        kind = "landmark_field"
        bounds = [[-10.0, -10.0], [20.0, 20.0]]
        [route]
        kind = "script"
        segments = [{{ duration = 10.0, v = 0.5, w = 0.0 }}]
        [sensors.odometry]
        sigma_v = 0.0
        sigma_w = 0.0
        [[events]]
        kind = "kidnap"
        t = 2.0
        to = [5.0, 7.0]
        heading_deg = 90.0
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 1).unwrap()
}

#[test]
fn kidnap_event_teleports_the_robot_at_its_time_and_odometry_does_not_notice() {
    for truth in ["kinematic", "physics"] {
        let mut s = sim(truth);
        let mut before = Pose2::default();
        for k in 0..40 {
            s.step(None);
            let p = s.truth();
            let f = s.frame();
            // The wheels never stop: odometry reads the commanded 0.5 m/s throughout.
            if k >= 5 {
                assert!(
                    (f.control.v - 0.5).abs() < 1e-9,
                    "{truth} step {k}: {:?}",
                    f.control
                );
            }
            if k == 19 {
                // t = 2.0 s is the end of step 19: the robot is at the destination.
                assert!(
                    before.x > 0.8 && before.y.abs() < 1e-3,
                    "{truth}: {before:?}"
                );
                assert!(
                    (p.x - 5.0).abs() < 1e-5 && (p.y - 7.0).abs() < 1e-5,
                    "{p:?}"
                );
                assert!((p.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
            }
            if k == 20 && truth == "physics" {
                // Restarted from rest: one step covers less than the cruise 5 cm.
                let d = (p.position() - before.position()).norm();
                assert!(d < 0.045, "{d}");
            }
            if k > 25 {
                // And it carries on from there, heading north.
                assert!(p.y > 7.0 && (p.x - 5.0).abs() < 1e-3, "{truth}: {p:?}");
            }
            before = p;
        }
    }
}

#[test]
fn kidnap_method_moves_the_truth_at_once() {
    let mut s = sim("physics");
    s.step(Some(Control::new(0.5, 0.0)));
    s.kidnap(Pose2::new(-3.0, 4.0, 1.0));
    let p = s.truth();
    assert!((p.x + 3.0).abs() < 1e-5 && (p.y - 4.0).abs() < 1e-5 && (p.theta - 1.0).abs() < 1e-6);
    s.step(Some(Control::new(0.5, 0.0)));
    let q = s.truth();
    assert!((q.position() - p.position()).norm() < 0.05);
}
