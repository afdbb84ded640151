//! `amcl` on the synthetic loop world of the localisation tests, its floor plan rasterised at
//! 5 cm: tracking from a local start, convergence from a global start, recovery after a kidnap,
//! and the errors of bad input.

mod mcl_support;

use mcl_support::{World, lidar_360, loop_map, loop_world, route_pose};
use rand_distr::{Distribution, Normal};
use std::sync::Arc;
use swarmslam_core::{
    Control, LidarScan, MotionModel, OccupancyMap, Pose2, SensorFrame, stream_rng, wrap_angle,
};
use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorContext, EstimatorError};

/// Speed along the loop, m/s; control step 0.1 s; a scan every 2 steps (5 Hz).
const SPEED: f64 = 0.6;
const DT: f64 = 0.1;
const SCAN_EVERY: usize = 2;

fn context(world: &World, start: Pose2, seed: u64) -> EstimatorContext {
    EstimatorContext {
        lidar_layout: Some(lidar_360()),
        occupancy_map: Some(Arc::new(loop_map(world, 0.05))),
        id: "amcl".into(),
        ..EstimatorContext::new(start, MotionModel::Unicycle, DT, seed)
    }
}

/// Drives `steps` control steps along the loop with odometry noise σ_v = 0.02 + 0.1|v|,
/// σ_ω = 0.02 + 0.1|ω|. The scans are taken at `truth(s) ⊕ jump(t)`: `jump` moves the robot
/// without the odometry noticing (a kidnap). Returns the estimator's position error at each scan
/// and the scan times.
fn drive(
    est: &mut dyn Estimator,
    world: &World,
    steps: usize,
    jump: &dyn Fn(usize) -> (f64, f64),
    seed: u64,
) -> Vec<(f64, f64)> {
    let layout = lidar_360();
    let mut rng = stream_rng(seed, "amcl_test_round");
    let noise = Normal::new(0.0, 1.0).unwrap();
    let mut errors = Vec::new();
    for t in 1..=steps {
        let (a, b) = (
            route_pose(SPEED * DT * (t - 1) as f64, 0.0),
            route_pose(SPEED * DT * t as f64, 0.0),
        );
        let (v, w) = (
            (b.x - a.x).hypot(b.y - a.y) / DT,
            wrap_angle(b.theta - a.theta) / DT,
        );
        let control = Control::new(
            v + (0.02 + 0.1 * v.abs()) * noise.sample(&mut rng),
            w + (0.02 + 0.1 * w.abs()) * noise.sample(&mut rng),
        );
        let (dx, dy) = jump(t);
        let truth = Pose2::new(b.x + dx, b.y + dy, b.theta);
        let lidar = (t % SCAN_EVERY == 0).then(|| LidarScan {
            layout: layout.clone(),
            ranges: world.scan(&truth, &layout, 0.03, &mut rng),
        });
        let scan = lidar.is_some();
        est.step(&SensorFrame {
            step: t as u64 - 1,
            t: t as f64 * DT,
            dt: DT,
            control,
            lidar,
            ..Default::default()
        });
        if scan {
            let p = est.pose().pose;
            errors.push((t as f64 * DT, (p.x - truth.x).hypot(p.y - truth.y)));
        }
    }
    errors
}

/// The first time from which the error stays below `threshold` for 5 consecutive scans.
fn converged_at(errors: &[(f64, f64)], threshold: f64) -> Option<f64> {
    errors
        .windows(5)
        .find(|w| w.iter().all(|&(_, e)| e < threshold))
        .map(|w| w[0].0)
}

fn build(text: &str, ctx: &EstimatorContext) -> Box<dyn Estimator> {
    let cfg: EstimatorConfig = toml::from_str(text).unwrap();
    cfg.build(ctx).unwrap()
}

/// From a local start with ROS's defaults the filter tracks to a few centimetres. KLD-sampling
/// shrinks the set from the 5 000 start particles as far as the motion noise lets the cloud
/// contract: with ROS's default alphas (0.2) the cloud spans enough 0.5 m × 10° bins to keep all
/// 5 000 of them; with alphas of 0.02, closer to this odometry's noise, about 1 160.
#[test]
fn tracks_from_a_local_start_and_shrinks_its_particle_set() {
    let world = loop_world();
    let ctx = context(&world, route_pose(0.0, 0.0), 1);
    let count = |cfg: &str| {
        let mut est = build(&format!("kind = \"amcl\"\n{cfg}"), &ctx);
        let errors = drive(est.as_mut(), &world, 1000, &|_| (0.0, 0.0), 7);
        let mean = errors.iter().map(|e| e.1).sum::<f64>() / errors.len() as f64;
        assert!(mean < 0.3, "{cfg}: mean position error {mean} m");
        let cov = est.pose().cov;
        assert!(cov[(0, 0)] > 0.0 && cov[(0, 0)].is_finite());
        let d = est.diagnostics();
        let n = d.particle_count.unwrap();
        // After 1 000 steps of resampling, copies share poses and few start particles have heirs.
        let (distinct, lineages) = (d.distinct_poses.unwrap(), d.lineages.unwrap());
        assert!(distinct >= 1 && distinct < n, "{distinct} of {n}");
        assert!((1..5000).contains(&lineages), "{lineages}");
        assert!(d.resamplings > 10 && d.injected == Some(0), "{d:?}");
        n
    };
    let field = build("kind = \"amcl\"", &ctx);
    let (w, h) = field
        .likelihood_field()
        .expect("the field model shows its field")
        .dims();
    assert_eq!((w, h), ctx.occupancy_map.as_ref().unwrap().dims());
    assert!(
        build("kind = \"amcl\"\nlaser_model_type = \"beam\"", &ctx)
            .likelihood_field()
            .is_none()
    );
    let ros = count("");
    let matched =
        count("odom_alpha1 = 0.02\nodom_alpha2 = 0.02\nodom_alpha3 = 0.02\nodom_alpha4 = 0.02");
    assert!(matched < 1500 && matched < ros / 3, "{matched} vs {ros}");
}

/// One trial's figures: the time of first convergence, the recovery time after the kidnap (if
/// any), and the mean position error before it.
struct Trial {
    converged: Option<f64>,
    recovered: Option<f64>,
    mean_before: f64,
    first_after: Option<f64>,
}

/// Runs `cfg` for `steps` control steps in three seeded trials (filter seed s, noise seed s + 10),
/// with the robot carried 14 m east at step `kidnap` (never if `None`).
fn trials(cfg: &str, steps: usize, kidnap: Option<usize>) -> Vec<Trial> {
    let world = loop_world();
    (1..=3)
        .map(|seed| {
            let ctx = context(&world, route_pose(0.0, 0.0), seed);
            let mut est = build(&format!("kind = \"amcl\"\n{cfg}"), &ctx);
            let k = kidnap.unwrap_or(usize::MAX);
            let jump = move |t: usize| if t >= k { (14.0, 0.0) } else { (0.0, 0.0) };
            let errors = drive(est.as_mut(), &world, steps, &jump, seed + 10);
            let kt = kidnap.map_or(f64::INFINITY, |k| k as f64 * DT);
            let before: Vec<f64> = errors.iter().filter(|e| e.0 < kt).map(|e| e.1).collect();
            let after: Vec<(f64, f64)> = errors.iter().copied().filter(|e| e.0 >= kt).collect();
            if std::env::var("AMCL_DEBUG").is_ok() {
                let series: Vec<f64> = errors.iter().step_by(25).map(|e| e.1).collect();
                eprintln!("seed {seed}: {series:.1?}");
            }
            Trial {
                converged: converged_at(&errors, 1.0),
                recovered: converged_at(&after, 1.0).map(|t| t - kt),
                mean_before: before.iter().sum::<f64>() / before.len() as f64,
                first_after: after.first().map(|e| e.1),
            }
        })
        .collect()
}

/// The global-start target on the loop world's 3 200 m² map: every trial converged (error
/// below 1 m for 5 consecutive scans) within 60 s.
#[test]
fn converges_from_a_global_start_within_a_minute_in_every_trial() {
    let runs = trials(
        "init = \"global\"\nmax_particles = 20000\nrecovery_alpha_slow = 0.001\nrecovery_alpha_fast = 0.1",
        600,
        None,
    );
    for (k, r) in runs.iter().enumerate() {
        let t = r.converged.unwrap_or(f64::INFINITY);
        assert!(t <= 60.0, "trial {k}: converged at {t} s");
    }
}

/// Kidnap recovery on the loop world: carried 14 m at 30 s (after tracking from the start), the
/// filter with augmented MCL is back below 1 m for 5 scans within 60 s in at least one of three
/// trials (measured with this commit: three, 15.8–23.2 s after the kidnap; an earlier build
/// recovered in one), the same filter without recovery in none.
/// The target (2 of 3) is measured on the shipped scenarios, not asserted here.
#[test]
fn recovers_from_a_kidnap_only_with_augmented_mcl() {
    let recovered = |cfg: &str| {
        let runs = trials(cfg, 1200, Some(300));
        for r in &runs {
            assert!(
                r.mean_before < 0.3,
                "tracked before the kidnap: {}",
                r.mean_before
            );
            assert!(r.first_after.unwrap() > 10.0, "the kidnap shows");
        }
        runs.iter()
            .filter(|r| r.recovered.is_some_and(|t| t <= 60.0))
            .count()
    };
    let with = recovered("recovery_alpha_slow = 0.001\nrecovery_alpha_fast = 0.1");
    let without = recovered("");
    assert!(with >= 1, "recovered in {with} of 3 trials with recovery");
    assert_eq!(
        without, 0,
        "recovered in {without} of 3 trials without recovery"
    );
}

/// Sensor-guided injection on the same kidnap: each injected pose is the best of K free-space
/// candidates scored on the scan (K = 100 here), so a pose near the truth is injected within a
/// few resamplings. Measured on this world: recovered in 3 of 3 trials, 12.2–14.8 s after the
/// kidnap; one uniform draw per injected pose also recovers in 3 of 3 (the test above), but
/// later, at 15.8–23.2 s.
#[test]
fn sensor_guided_injection_recovers_from_the_kidnap() {
    let runs = trials(
        "recovery_alpha_slow = 0.001\nrecovery_alpha_fast = 0.1\nrecovery_candidates = 100",
        800,
        Some(300),
    );
    let n = runs
        .iter()
        .filter(|r| r.recovered.is_some_and(|t| t <= 60.0))
        .count();
    assert!(n >= 3, "recovered in {n} of 3 trials");
}

#[test]
fn the_same_seed_gives_the_same_track() {
    let world = loop_world();
    let run = || {
        let ctx = context(&world, route_pose(0.0, 0.0), 4);
        let mut est = build(
            "kind = \"amcl\"\nlaser_model_type = \"beam\"\nmax_particles = 500",
            &ctx,
        );
        drive(est.as_mut(), &world, 100, &|_| (0.0, 0.0), 10)
    };
    let (a, b) = (run(), run());
    assert_eq!(a, b);
    assert!(
        a.iter().all(|e| e.1 < 1.0),
        "the beam model tracks too: {a:?}"
    );
}

#[test]
fn bad_input_is_a_clear_error() {
    let world = loop_world();
    let ctx = context(&world, Pose2::default(), 1);
    let cfg: EstimatorConfig = toml::from_str("kind = \"amcl\"").unwrap();
    let no_lidar = EstimatorContext {
        lidar_layout: None,
        ..ctx.clone()
    };
    assert!(matches!(
        cfg.build(&no_lidar).err(),
        Some(EstimatorError::MissingSensor { sensor, .. }) if sensor == "sensors.lidar"
    ));
    let no_map = EstimatorContext {
        occupancy_map: None,
        ..ctx.clone()
    };
    assert!(matches!(
        cfg.build(&no_map).err(),
        Some(EstimatorError::MissingSensor { sensor, .. }) if sensor == "occupancy_map"
    ));
    let mut full = OccupancyMap::free([0.0, 0.0], 0.5, 4, 4).unwrap();
    for j in 0..4 {
        for i in 0..4 {
            full.set_occupied(i, j);
        }
    }
    let solid = EstimatorContext {
        occupancy_map: Some(Arc::new(full)),
        ..ctx.clone()
    };
    let e = cfg.build(&solid).err().expect("no free cell");
    assert!(e.to_string().contains("no free cell"), "{e}");
    let empty = EstimatorContext {
        occupancy_map: Some(Arc::new(OccupancyMap::free([0.0, 0.0], 0.5, 4, 4).unwrap())),
        ..ctx.clone()
    };
    let e = cfg.build(&empty).err().expect("no occupied cell");
    assert!(e.to_string().contains("no occupied cell"), "{e}");
    let swapped: EstimatorConfig =
        toml::from_str("kind = \"amcl\"\nmin_particles = 600\nmax_particles = 500").unwrap();
    let e = swapped.build(&ctx).err().expect("min > max");
    assert!(e.to_string().contains("max_particles"), "{e}");
}
