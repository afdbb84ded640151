//! Same configuration and seed ⇒ bit-identical truths and frames; another seed ⇒ other noise.

use swarmslam_core::{Pose2, SensorFrame};
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;

/// The P1 quadruped on the full pipeline district with every sensor and a waypoint route.
fn district(seed: u64) -> Simulation {
    let cfg: SimConfig = toml::from_str(
        r#"
        [timing]
        max_time = 30.0
        [start]
        position = [2.0, 2.0]
        [robot]
        kind = "quadruped"
        [world]
        kind = "pipeline_district"
        layout = "open"
        [route]
        kind = "waypoints"
        points = [[2.0, 2.0], [18.0, 2.0], [18.0, 6.0], [6.0, 6.0], [6.0, 10.0]]
        at_waypoint = 0.3
        [sensors.lidar]
        p_drop = 0.02
        [sensors.landmarks]
        max_range = 10.0
        sigma_r = 0.5
        sigma_b_deg = 5.0
        dt = 0.1
        [sensors.methane]
        "#,
    )
    .unwrap();
    Simulation::new(&cfg, seed).unwrap()
}

fn run(seed: u64) -> Vec<(Pose2, SensorFrame, u32)> {
    let mut s = district(seed);
    let mut out = vec![];
    loop {
        let done = s.step(None).is_terminal();
        out.push((s.truth(), s.frame().clone(), s.collisions_this_step()));
        if done {
            return out;
        }
    }
}

fn same_bits(a: &SensorFrame, b: &SensorFrame) -> bool {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    a.step == b.step
        && a.t.to_bits() == b.t.to_bits()
        && a.control.v.to_bits() == b.control.v.to_bits()
        && a.control.w.to_bits() == b.control.w.to_bits()
        && a.landmarks == b.landmarks
        && a.lidar.as_ref().map(|s| bits(&s.ranges)) == b.lidar.as_ref().map(|s| bits(&s.ranges))
        && a.methane.map(f64::to_bits) == b.methane.map(f64::to_bits)
}

/// Trials run on worker threads (the runner uses rayon across trials).
#[test]
fn simulations_can_move_between_threads() {
    fn send<T: Send>() {}
    send::<Simulation>();
    let handle = std::thread::Builder::new()
        .name("trial".into())
        .spawn(|| run(21).last().map(|(p, _, _)| *p))
        .unwrap();
    assert_eq!(handle.join().unwrap(), run(21).last().map(|(p, _, _)| *p));
}

#[test]
fn same_seed_twice_gives_bit_identical_trajectories_and_frames() {
    let (a, b) = (run(21), run(21));
    assert_eq!(a.len(), 300);
    assert_eq!(a.len(), b.len());
    let mut scans = 0;
    for ((pa, fa, ca), (pb, fb, cb)) in a.iter().zip(&b) {
        assert_eq!(
            (pa.x.to_bits(), pa.y.to_bits(), pa.theta.to_bits()),
            (pb.x.to_bits(), pb.y.to_bits(), pb.theta.to_bits())
        );
        assert!(same_bits(fa, fb), "step {}", fa.step);
        assert_eq!(ca, cb);
        scans += usize::from(fa.lidar.is_some());
        // Landmarks every 0.1 s step, methane every 0.5 s (the default period).
        assert!(fa.landmarks.is_some());
        assert_eq!(fa.methane.is_some(), fa.step % 5 == 4);
    }
    assert_eq!(scans, 300);
    // The robot really went somewhere, seeing things.
    assert!((a[299].0.position() - a[0].0.position()).norm() > 5.0);
    assert!(
        a.iter()
            .any(|(_, f, _)| !f.landmarks.as_ref().unwrap().z.is_empty())
    );

    let c = run(22);
    let differ = a
        .iter()
        .zip(&c)
        .filter(|((pa, _, _), (pc, _, _))| pa != pc)
        .count();
    assert!(differ > 250, "another seed, other stride noise: {differ}");
}
