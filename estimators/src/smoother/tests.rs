//! The smoother on synthetic runs: a known optimum, the fixed start, marginals against a dense
//! inverse.

use super::*;
use crate::{ControlNoise, LandmarkSensorSpec};
use nalgebra::DMatrix;
use rand_distr::{Distribution, Normal};
use swarmslam_core::range_bearing::observe;
use swarmslam_core::{
    Control, LandmarkObservations, MotionModel, Point2, Pose2, RangeBearing, TrueIds,
};

fn context() -> EstimatorContext {
    EstimatorContext {
        control_noise: ControlNoise {
            sigma_v: 0.05,
            sigma_w: 0.02,
            ..ControlNoise::default()
        },
        landmark_sensor: Some(LandmarkSensorSpec {
            max_range: 30.0,
            fov: std::f64::consts::TAU,
            sigma_r: 0.1,
            sigma_b: 0.01,
        }),
        id: "smoother".into(),
        ..EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, 1)
    }
}

/// A circle driven with noisy odometry past four landmarks, observed every 5th step.
fn frames(steps: usize, noisy: bool) -> Vec<SensorFrame> {
    let mut rng = swarmslam_core::stream_rng(3, "smoother-test");
    let landmarks = [
        Point2::new(3.0, 2.0),
        Point2::new(-2.0, 4.0),
        Point2::new(1.0, 8.0),
        Point2::new(5.0, 6.0),
    ];
    let (nv, nw) = (
        Normal::new(0.0, 0.05).unwrap(),
        Normal::new(0.0, 0.02).unwrap(),
    );
    let (nr, nb) = (
        Normal::new(0.0, 0.1).unwrap(),
        Normal::new(0.0, 0.01).unwrap(),
    );
    let mut truth = Pose2::default();
    let mut out = Vec::new();
    for k in 0..steps {
        let u = Control::new(1.0, 0.25);
        truth = MotionModel::Unicycle.predict(&truth, &u, 0.1);
        let odo = if noisy {
            Control::new(u.v + nv.sample(&mut rng), u.w + nw.sample(&mut rng))
        } else {
            u
        };
        let mut frame = SensorFrame {
            t: 0.1 * (k + 1) as f64,
            dt: 0.1,
            control: odo,
            ..SensorFrame::default()
        };
        if k % 5 == 4 {
            let mut obs = LandmarkObservations::default();
            for (id, m) in landmarks.iter().enumerate() {
                let z = observe(&truth, m);
                let z = if noisy {
                    RangeBearing {
                        range: z.range + nr.sample(&mut rng),
                        bearing: z.bearing + nb.sample(&mut rng),
                    }
                } else {
                    z
                };
                obs.z.push(z);
                obs.ids.buffer_mut().push(id as u32);
            }
            // A clutter return, which the graph leaves out.
            obs.z.push(RangeBearing {
                range: 1.0,
                bearing: 0.0,
            });
            obs.ids.buffer_mut().push(TrueIds::CLUTTER);
            frame.landmarks = Some(obs);
        }
        out.push(frame);
    }
    out
}

fn run(frames: &[SensorFrame], config: &SmootherConfig) -> (Smoother, Vec<PoseEstimate>) {
    let mut s = Smoother::new(config, &context()).unwrap();
    for f in frames {
        s.step(f);
    }
    let est = s.finish().unwrap().unwrap();
    (s, est)
}

#[test]
fn noise_free_data_is_solved_to_zero_cost_with_one_node_per_observation_step() {
    let frames = frames(200, false);
    let (s, est) = run(&frames, &SmootherConfig::default());
    let sol = s.solution().unwrap();
    assert_eq!(
        est.len(),
        frames.iter().filter(|f| f.has_observation()).count()
    );
    assert_eq!(s.graph().landmark_ids, vec![0, 1, 2, 3]);
    assert!(sol.final_cost < 1e-12, "{}", sol.final_cost);
    assert!(sol.converged);
    assert_eq!(s.landmarks().len(), 4);
}

#[test]
fn noisy_data_lowers_the_cost_and_beats_dead_reckoning() {
    let noisy = frames(1200, true);
    let (s, est) = run(&noisy, &SmootherConfig::default());
    let sol = s.solution().unwrap();
    assert!(sol.converged, "{} iterations", sol.iterations);
    assert!(
        sol.final_cost < 0.1 * sol.initial_cost,
        "{} → {}",
        sol.initial_cost,
        sol.final_cost
    );
    // Truth at the observation steps, for comparison with dead reckoning.
    let clean = frames(1200, false);
    let mut truth = Pose2::default();
    let mut dr = Pose2::default();
    let (mut err_s, mut err_dr, mut k) = (0.0, 0.0, 0);
    for (noisy, exact) in noisy.iter().zip(&clean) {
        truth = MotionModel::Unicycle.predict(&truth, &exact.control, 0.1);
        dr = MotionModel::Unicycle.predict(&dr, &noisy.control, 0.1);
        if noisy.has_observation() {
            err_s += (est[k].pose.x - truth.x).hypot(est[k].pose.y - truth.y);
            err_dr += (dr.x - truth.x).hypot(dr.y - truth.y);
            k += 1;
        }
    }
    assert!(
        err_s < 0.5 * err_dr,
        "smoother {err_s} vs dead reckoning {err_dr}"
    );
    // A perturbed solution costs more: it is a minimum.
    let mut poses = sol.poses.clone();
    poses[10].x += 1e-3;
    assert!(cost(s.graph(), &s.model, &poses, &sol.landmarks) > sol.final_cost);
}

#[test]
fn marginals_match_the_dense_inverse_of_the_information_matrix() {
    let frames = frames(60, true);
    let (s, est) = run(&frames, &SmootherConfig::default());
    let sol = s.solution().unwrap();
    let graph = s.graph();
    // Dense JᵀΩJ at the solution by finite differences of the gradient is overkill: rebuild it
    // from the layout's sparse values instead, and invert it densely.
    let layout = layout::Layout::new(graph);
    let mut normal = solve::Normal {
        h: vec![0.0; layout.pattern.nnz()],
        g: nalgebra::DVector::zeros(layout.dim),
        cost: 0.0,
    };
    solve::build_normal(
        graph,
        &s.model,
        &layout,
        &sol.poses,
        &sol.landmarks,
        &mut normal,
    );
    let csc =
        nalgebra_sparse::CscMatrix::try_from_pattern_and_values(layout.pattern.clone(), normal.h)
            .unwrap();
    let dense: DMatrix<Real> = DMatrix::from(&csc);
    let inv = dense.try_inverse().unwrap();
    for (i, e) in est.iter().enumerate() {
        let s0 = layout.pose_start[i + 1];
        for r in 0..3 {
            for c in 0..3 {
                let want = inv[(s0 + r, s0 + c)];
                assert!(
                    (e.cov[(r, c)] - want).abs() <= 1e-9 * want.abs().max(1e-6),
                    "pose {i} ({r},{c}): {} vs {want}",
                    e.cov[(r, c)]
                );
            }
        }
    }
    for (l, lm) in s.landmarks().iter().enumerate() {
        let s0 = layout.landmark_start[l];
        assert!((lm.cov[(0, 0)] - inv[(s0, s0)]).abs() <= 1e-9 * inv[(s0, s0)]);
    }
}

#[test]
fn a_run_without_observations_keeps_dead_reckoning_and_bad_settings_are_refused() {
    let mut s = Smoother::new(&SmootherConfig::default(), &context()).unwrap();
    let f = SensorFrame {
        dt: 0.1,
        control: Control::new(1.0, 0.0),
        ..SensorFrame::default()
    };
    s.step(&f);
    assert_eq!(s.finish().unwrap(), Some(Vec::new()));
    let bad = SmootherConfig {
        max_iterations: 0,
        ..SmootherConfig::default()
    };
    assert!(matches!(
        Smoother::new(&bad, &context()),
        Err(EstimatorError::InvalidParameter { field, .. }) if field == "max_iterations"
    ));
    let mut noise_free = context();
    if let Some(sensor) = noise_free.landmark_sensor.as_mut() {
        sensor.sigma_b = 0.0;
    }
    assert!(matches!(
        Smoother::new(&SmootherConfig::default(), &noise_free),
        Err(EstimatorError::InvalidParameter { field, .. }) if field == "sensors.landmarks.sigma_b"
    ));
    let no_sensor = EstimatorContext {
        landmark_sensor: None,
        ..context()
    };
    assert!(matches!(
        Smoother::new(&SmootherConfig::default(), &no_sensor),
        Err(EstimatorError::MissingSensor { .. })
    ));
}

#[test]
fn q_sigma_overrides_reweight_the_odometry_factors_and_bad_ones_are_refused() {
    let frames = frames(200, true);
    let (plain, _) = run(&frames, &SmootherConfig::default());
    let sigma = plain.graph().odometry[0].cov[(0, 0)].sqrt();
    let config = SmootherConfig {
        q_sigma_v: Some(0.5),
        q_sigma_w: Some(0.4),
        ..SmootherConfig::default()
    };
    let (wide, _) = run(&frames, &config);
    // Same increments, looser covariances: the along-track σ of a factor scales with σ_v.
    for (a, b) in plain.graph().odometry.iter().zip(&wide.graph().odometry) {
        assert_eq!(a.delta, b.delta);
        assert!(b.cov[(0, 0)] > a.cov[(0, 0)] && b.cov[(2, 2)] > a.cov[(2, 2)]);
    }
    assert!(wide.graph().odometry[0].cov[(0, 0)].sqrt() > 2.0 * sigma);
    for (field, bad) in [
        ("q_sigma_v", -1.0),
        ("q_sigma_w", f64::NAN),
        ("q_sigma_v", 0.0),
    ] {
        let mut c = SmootherConfig::default();
        if field == "q_sigma_v" {
            c.q_sigma_v = Some(bad);
        } else {
            c.q_sigma_w = Some(bad);
        }
        assert!(matches!(
            Smoother::new(&c, &context()),
            Err(EstimatorError::InvalidParameter { field: f, .. }) if f == field
        ));
    }
}

#[test]
fn a_solve_stopped_by_max_iterations_is_an_error_not_a_reference() {
    let noisy = frames(1200, true);
    let config = SmootherConfig {
        max_iterations: 1,
        ..SmootherConfig::default()
    };
    let mut s = Smoother::new(&config, &context()).unwrap();
    for f in &noisy {
        s.step(f);
    }
    let e = s.finish().unwrap_err().to_string();
    assert!(e.contains("did not converge in max_iterations = 1"), "{e}");
    assert!(e.contains("raise max_iterations"), "{e}");
    // The default limit converges on the same data.
    assert!(
        run(&noisy, &SmootherConfig::default())
            .0
            .solution()
            .unwrap()
            .converged
    );
}
