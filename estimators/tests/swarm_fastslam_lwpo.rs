//! Low-weight particle optimisation (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam) on hand-made particle sets.

use swarmslam_core::{Pose2, stream_rng, wrap_angle};
use swarmslam_estimators::particle::effective_sample_size;
use swarmslam_estimators::swarm_slam::lwpo;

#[test]
fn lwpo_moves_exactly_the_low_set_onto_segments_towards_the_high_set() {
    let n = 12;
    let mut rng = stream_rng(4, "lwpo-test");
    let (mut order, mut partner) = (Vec::new(), Vec::new());
    for trial in 0..50u32 {
        // Weights with a random spread; headings near ±π to exercise the wrapping.
        let raw: Vec<f64> = (0..n)
            .map(|i| ((i as f64 * 1.7 + trial as f64).sin() * 3.0).exp())
            .collect();
        let sum: f64 = raw.iter().sum();
        let w: Vec<f64> = raw.iter().map(|x| x / sum).collect();
        let neff = effective_sample_size(&w);
        let poses0: Vec<Pose2> = (0..n)
            .map(|i| {
                let t = i as f64 + 0.1 * trial as f64;
                Pose2::new(
                    t.cos() * 5.0,
                    t.sin() * 3.0,
                    wrap_angle(3.0 + 0.3 * t.sin()),
                )
            })
            .collect();
        let mut poses = poses0.clone();
        let n_h = lwpo(&mut poses, &w, neff, &mut rng, &mut order, &mut partner);
        assert_eq!(n_h, (neff.floor() as usize).max(1));
        // H = the n_H largest weights.
        let mut by_weight: Vec<usize> = (0..n).collect();
        by_weight.sort_by(|&a, &b| w[b].total_cmp(&w[a]));
        let high = &by_weight[..n_h];
        let moved: Vec<usize> = (0..n).filter(|i| partner[*i].is_some()).collect();
        assert_eq!(moved.len(), n - n_h);
        for i in 0..n {
            if high.contains(&i) {
                assert_eq!(poses[i], poses0[i], "high particle {i} moved");
                assert!(partner[i].is_none());
                continue;
            }
            let a = partner[i].expect("a low particle has a partner");
            assert!(high.contains(&a));
            // On the segment from the old pose towards the partner, same α for x, y and θ.
            let (p0, pa, p1) = (poses0[i], poses0[a], poses[i]);
            let dx = pa.x - p0.x;
            let alpha = (p1.x - p0.x) / dx;
            assert!((-1e-12..=1.0 + 1e-12).contains(&alpha), "α = {alpha}");
            assert!((p1.y - (p0.y + alpha * (pa.y - p0.y))).abs() < 1e-9);
            let dtheta = wrap_angle(pa.theta - p0.theta);
            assert!(wrap_angle(p1.theta - (p0.theta + alpha * dtheta)).abs() < 1e-9);
            assert!(p1.theta.abs() <= std::f64::consts::PI);
        }
    }
}

#[test]
fn lwpo_keeps_at_least_one_high_particle_and_handles_degenerate_neff() {
    let mut poses = vec![Pose2::new(0.0, 0.0, 0.0); 4];
    poses[2] = Pose2::new(1.0, 1.0, 0.5);
    let w = [0.0, 0.0, 1.0, 0.0];
    let (mut order, mut partner) = (Vec::new(), Vec::new());
    let mut rng = stream_rng(1, "lwpo-test");
    for neff in [0.3, f64::NAN] {
        let n_h = lwpo(
            &mut poses.clone(),
            &w,
            neff,
            &mut rng,
            &mut order,
            &mut partner,
        );
        assert_eq!(n_h, 1);
        assert_eq!(order[0], 2);
        assert!(partner[2].is_none());
        assert!([0, 1, 3].iter().all(|&i| partner[i] == Some(2)));
    }
}
