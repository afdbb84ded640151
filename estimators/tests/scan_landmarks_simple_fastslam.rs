//! `simple_fastslam` (docs/estimators.md#simple_fastslam) end to end on a synthetic straight-line lidar run
//! past circular objects (the P2 set-up, docs/protocols.md#p2, with our own ray casting).

use rand::Rng;
use rand_distr::StandardNormal;
use std::f64::consts::TAU;
use std::sync::Arc;
use swarmslam_core::{
    Control, LidarScan, MotionModel, Point2, Pose2, ScanLayout, SensorFrame, stream_rng,
};
use swarmslam_estimators::{ControlNoise, Estimator, EstimatorConfig, EstimatorContext};

const OBJECTS: [(f64, f64, f64); 7] = [
    (2.0, 2.5, 0.2),
    (4.0, -2.0, 0.15),
    (6.5, 3.0, 0.3),
    (8.0, -3.5, 0.25),
    (10.0, 2.0, 0.1),
    (12.5, -2.5, 0.2),
    (14.0, 3.5, 0.15),
];

fn layout() -> ScanLayout {
    ScanLayout {
        angle_min: -std::f64::consts::PI,
        angle_increment: TAU / 360.0,
        beams: 360,
        range_min: 0.1,
        range_max: 8.0,
    }
}

/// Range of the first circle hit by the beam from `x` at world angle `a`.
fn cast(x: &Pose2, a: f64) -> f64 {
    let d = [a.cos(), a.sin()];
    OBJECTS
        .iter()
        .filter_map(|&(cx, cy, r)| {
            let c = [cx - x.x, cy - x.y];
            let b = d[0] * c[0] + d[1] * c[1];
            let disc = b * b - (c[0] * c[0] + c[1] * c[1] - r * r);
            (disc >= 0.0 && b - disc.sqrt() > 0.0).then(|| b - disc.sqrt())
        })
        .fold(f64::INFINITY, f64::min)
}

/// Runs the estimator; returns it, the truth and the largest position error of the run.
fn run(init: &str, seed: u64) -> (Box<dyn Estimator>, Vec<Pose2>, f64) {
    run_mounted(init, seed, Pose2::default(), Pose2::default())
}

/// [`run`] with the lidar mounted at `mount` on the vehicle, and the estimator told `told`.
fn run_mounted(
    init: &str,
    seed: u64,
    mount: Pose2,
    told: Pose2,
) -> (Box<dyn Estimator>, Vec<Pose2>, f64) {
    let l = Arc::new(layout());
    let (sv, sw) = (0.02, 0.02);
    let ctx = EstimatorContext {
        control_noise: ControlNoise {
            sigma_v: sv,
            sigma_w: sw,
            ..Default::default()
        },
        lidar_layout: Some(l.clone()),
        sensor_offset: told,
        id: "simple_fastslam".into(),
        ..EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, seed)
    };
    let cfg: EstimatorConfig =
        toml::from_str(&format!("kind = \"simple_fastslam\"\ninit = \"{init}\"")).unwrap();
    let mut est = cfg.build(&ctx).unwrap();
    let mut rng = stream_rng(seed, "world");
    let mut x = Pose2::default();
    let mut truth = Vec::new();
    let mut worst: f64 = 0.0;
    for step in 0..300u64 {
        let u = Control::new(0.5, 0.0);
        x = MotionModel::Unicycle.predict(&x, &u, 0.1);
        let e1: f64 = rng.sample(StandardNormal);
        let e2: f64 = rng.sample(StandardNormal);
        let sensor = if mount == Pose2::default() {
            x
        } else {
            x.compose(&mount)
        };
        let lidar = step.is_multiple_of(2).then(|| {
            let ranges = (0..l.beams)
                .map(|j| {
                    let r = cast(&sensor, sensor.theta + l.angle(j));
                    let n: f64 = rng.sample(StandardNormal);
                    if r < l.range_max {
                        r + 0.005 * n
                    } else {
                        f64::INFINITY
                    }
                })
                .collect();
            LidarScan {
                layout: l.clone(),
                ranges,
            }
        });
        est.step(&SensorFrame {
            step,
            t: (step + 1) as f64 * 0.1,
            dt: 0.1,
            control: Control::new(u.v + sv * e1, u.w + sw * e2),
            lidar,
            ..Default::default()
        });
        truth.push(x);
        worst = worst.max(x.distance(&est.pose().pose));
    }
    (est, truth, worst)
}

fn nearest(p: Point2) -> f64 {
    OBJECTS
        .iter()
        .map(|&(x, y, _)| (p - Point2::new(x, y)).norm())
        .fold(f64::INFINITY, f64::min)
}

/// Exact start: one landmark per object, each within the extraction accuracy (bias ≤ 0.15 ρ ≤
/// 0.045 m, module docs of the extractor) plus three extraction σ_r (0.15 m) plus the largest
/// pose error of the run (without a loop the map inherits the odometric drift at the time an
/// object is seen), and the pose error stays small.
#[test]
fn simple_fastslam_maps_every_object_once_from_an_exact_start() {
    let (est, truth, worst) = run("exact", 3);
    assert!(worst < 0.5, "largest position error {worst} m");
    let tol = 0.045 + 0.15 + worst;
    let lms = est.landmarks();
    assert_eq!(lms.len(), OBJECTS.len(), "{lms:?}");
    for l in &lms {
        assert!(l.id.is_none());
        let e = nearest(Point2::new(l.mean.x, l.mean.y));
        assert!(
            e < tol,
            "landmark at {:?}: {e} m from the nearest object",
            l.mean
        );
    }
    for &(x, y, _) in &OBJECTS {
        let d = lms
            .iter()
            .map(|l| (l.mean - nalgebra::Vector2::new(x, y)).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(d < tol, "object ({x}, {y}) unmapped ({d} m)");
    }
    let err = truth.last().unwrap().distance(&est.pose().pose);
    assert!(err <= worst);
}

/// `uniform_box` start (P2's scattered particles): still one landmark per object, no duplicates;
/// the map keeps the surviving particle's start offset (≤ 0.5 m per axis, docs/estimators.md#simple_fastslam).
#[test]
fn simple_fastslam_from_a_scattered_start_has_no_duplicates() {
    let (est, _, _) = run("uniform_box", 5);
    let lms = est.landmarks();
    assert_eq!(lms.len(), OBJECTS.len(), "{lms:?}");
    for l in &lms {
        let e = nearest(Point2::new(l.mean.x, l.mean.y));
        assert!(e < 0.5 * 2f64.sqrt() + 0.15, "{e}");
    }
    let mut buf = Vec::new();
    est.particles(&mut buf);
    assert_eq!(buf.len(), 20);
    assert!(
        buf.iter().all(|(_, w)| (*w - 0.05).abs() < 1e-12),
        "resampled every update"
    );
}

#[test]
fn simple_fastslam_needs_a_lidar_and_checks_its_keys() {
    let ctx = EstimatorContext::new(Pose2::default(), MotionModel::Unicycle, 0.1, 1);
    let cfg: EstimatorConfig = toml::from_str("kind = \"simple_fastslam\"").unwrap();
    assert!(cfg.build(&ctx).is_err());
    let bad: EstimatorConfig =
        toml::from_str("kind = \"simple_fastslam\"\nscan = { w_max = -1.0 }").unwrap();
    assert!(
        bad.validate()
            .unwrap_err()
            .to_string()
            .contains("scan.w_max")
    );
    assert!(
        toml::from_str::<EstimatorConfig>("kind = \"simple_fastslam\"\nda = \"known\"").is_err()
    );
}

/// A lidar mounted off the vehicle origin (docs/models.md#frames-poses-and-angles): told the mount, the map is as good
/// as with a centred lidar; told a zero mount, the objects are mapped metres off (the wiring of
/// `sensor_offset` into the landmark model matters).
#[test]
fn simple_fastslam_composes_the_lidar_mount() {
    let mount = Pose2::new(0.3, 0.2, 0.4);
    let (est, _, worst) = run_mounted("exact", 3, mount, mount);
    assert!(worst < 0.5, "largest position error {worst} m");
    let tol = 0.045 + 0.15 + worst;
    let lms = est.landmarks();
    assert_eq!(lms.len(), OBJECTS.len(), "{lms:?}");
    for l in &lms {
        let e = nearest(Point2::new(l.mean.x, l.mean.y));
        assert!(e < tol, "landmark at {:?}: {e} m off", l.mean);
    }
    let (est, _, _) = run_mounted("exact", 3, mount, Pose2::default());
    let off = est
        .landmarks()
        .iter()
        .map(|l| nearest(Point2::new(l.mean.x, l.mean.y)))
        .fold(0.0, f64::max);
    assert!(off > 1.0, "zero mount: worst landmark only {off} m off");
}
