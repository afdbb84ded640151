//! `grid_scanmatch_slam` (docs/estimators.md#grid_scanmatch_slam, docs/protocols.md#p4) on the synthetic P4 room: case T
//! (3 m translation), PSO and FA, determinism, objective and configuration checks.

mod mcl_support;

use mcl_support::World;
use std::sync::Arc;
use swarmslam_core::{LidarScan, MotionModel, Pose2, ScanLayout, SensorFrame, stream_rng};
use swarmslam_estimators::grid_slam::{OccupancyGrid, ScanFitness};
use swarmslam_estimators::optim::Fitness;
use swarmslam_estimators::{EstimatorConfig, EstimatorContext, EstimatorError};

/// The P4 room (docs/protocols.md#p4): 10 m × 8 m walls and four boxes.
fn room() -> World {
    let mut w = World::default();
    w.add_box(0.0, 0.0, 10.0, 8.0);
    for (cx, cy, sx, sy) in [
        (2.5, 6.0, 1.0, 0.6),
        (7.0, 6.5, 0.8, 0.8),
        (5.0, 1.0, 1.5, 0.5),
        (8.5, 2.5, 0.6, 0.6),
    ] {
        w.add_box(cx - sx / 2.0, cy - sy / 2.0, cx + sx / 2.0, cy + sy / 2.0);
    }
    w
}

/// The simulated (Gazebo-like) lidar of P4: 360 beams at 1°, [0.03, 30] m.
fn lidar() -> Arc<ScanLayout> {
    Arc::new(ScanLayout {
        angle_min: -std::f64::consts::PI,
        angle_increment: std::f64::consts::TAU / 360.0,
        beams: 360,
        range_min: 0.03,
        range_max: 30.0,
    })
}

/// Case T: from (2, 4, 0) along +x for 3 m at 0.2 m/s. To keep the debug test fast, a scan is
/// processed every 0.2 s (0.04 m apart, inside the ±0.1 m box; 76 scans), the first `scans` of them.
fn case_t(sigma: f64, scans: usize) -> (Vec<SensorFrame>, Vec<Pose2>) {
    let (w, layout) = (room(), lidar());
    let mut rng = stream_rng(9, "room_scans");
    let mut frames = Vec::new();
    let mut truth = Vec::new();
    for k in 0..scans.min(76) as u64 {
        let p = Pose2 {
            x: 2.0 + 0.04 * k as f64,
            y: 4.0,
            theta: 0.0,
        };
        frames.push(SensorFrame {
            step: k,
            t: 0.2 * k as f64,
            dt: 0.2,
            lidar: Some(LidarScan {
                layout: layout.clone(),
                ranges: w.scan(&p, &layout, sigma, &mut rng),
            }),
            ..Default::default()
        });
        truth.push(p);
    }
    (frames, truth)
}

fn context(seed: u64) -> EstimatorContext {
    EstimatorContext {
        lidar_layout: Some(lidar()),
        id: "grid_scanmatch_slam".into(),
        ..EstimatorContext::new(
            Pose2 {
                x: 2.0,
                y: 4.0,
                theta: 0.0,
            },
            MotionModel::Unicycle,
            0.1,
            seed,
        )
    }
}

/// Runs the case; returns the poses, position errors and each step's evaluation count.
fn run(toml_cfg: &str, seed: u64, scans: usize) -> (Vec<Pose2>, Vec<f64>, Vec<u64>) {
    let cfg: EstimatorConfig = toml::from_str(toml_cfg).unwrap();
    let mut est = cfg.build(&context(seed)).unwrap();
    let (frames, truth) = case_t(0.02, scans);
    let mut poses = Vec::new();
    let mut err = Vec::new();
    let mut evals = Vec::new();
    for (f, t) in frames.iter().zip(&truth) {
        est.step(f);
        let p = est.pose().pose;
        err.push((p.x - t.x).hypot(p.y - t.y));
        poses.push(p);
        evals.push(est.diagnostics().evaluations);
    }
    (poses, err, evals)
}

/// A debug-fast budget (30 agents × 60 iterations instead of P4's 100 × 500) with `dilate = 1`:
/// with this small swarm and a binary 2 cm map the PSO often misses the narrow optimum on the first
/// scans (measured: a constant ~9 cm lag without dilation); the 3×3 dilation widens the basin.
const BASE: &str = "kind = \"grid_scanmatch_slam\"\nextent = [-1.0, -1.0, 11.0, 9.0]\nagents = 30\niterations = 60\ndilate = 1\n";

#[test]
fn pso_recovers_the_translation_within_a_few_centimetres() {
    let (poses, err, evals) = run(BASE, 1, 76);
    let worst = err.iter().copied().fold(0.0, f64::max);
    let last = poses.last().unwrap();
    assert!(worst < 0.05, "worst position error {worst:.3} m");
    assert!(
        (last.x - 5.0).abs() < 0.05 && (last.y - 4.0).abs() < 0.05,
        "{last:?}"
    );
    assert!(last.theta.abs() < 0.02, "heading {}", last.theta);
    // Every scan that is matched costs 30 agents × (1 start + 60 iterations); the first scan
    // only builds the map.
    assert!(evals[1..].iter().all(|&e| e == 30 * 61), "{evals:?}");
}

#[test]
fn fa_also_tracks_the_translation() {
    let (_, err, _) = run(&format!("{BASE}optimizer = \"fa\"\n"), 2, 76);
    let worst = err.iter().copied().fold(0.0, f64::max);
    assert!(worst < 0.10, "worst position error {worst:.3} m");
}

#[test]
fn same_seed_gives_identical_paths() {
    let a = run(BASE, 5, 20).0;
    let b = run(BASE, 5, 20).0;
    let c = run(BASE, 6, 20).0;
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn objective_counts_beams_on_empty_cells() {
    let mut grid = OccupancyGrid::new(0.0, 0.0, 2.0, 2.0, 0.02);
    grid.mark(1.5, 1.0, 0);
    grid.mark(1.0, 1.5, 0);
    assert_eq!(grid.occupied_count(), 2);
    let beams = [0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI]
        .map(|phi| ScanFitness::beam_point(0.5, phi));
    let mut f = ScanFitness {
        grid: &grid,
        pose: [1.0, 1.0, 0.0],
        points: &beams,
    };
    assert!((f.eval(&[0.0, 0.0, 0.0]) - 1.0 / 3.0).abs() < 1e-12);
    assert_eq!(f.eval(&[0.3, 0.3, 0.0]), 1.0);
    assert!(!grid.occupied(-1.0, 0.5) && !grid.occupied(5.0, 5.0));
}

#[test]
fn configuration_errors_are_reported() {
    for (bad, key) in [
        ("cell_size = 0.0", "cell_size"),
        ("extent = [1.0, 0.0, 0.0, 1.0]", "extent"),
        ("agents = 0", "agents"),
        ("optimizer = \"fa\"\nfa.gamma = -1.0", "fa"),
    ] {
        let cfg: EstimatorConfig =
            toml::from_str(&format!("kind = \"grid_scanmatch_slam\"\n{bad}")).unwrap();
        let e = cfg.validate().unwrap_err();
        assert!(e.to_string().starts_with(key), "{bad}: {e}");
    }
    assert!(
        toml::from_str::<EstimatorConfig>("kind = \"grid_scanmatch_slam\"\noptimizer = \"woa\"")
            .is_err()
    );
    let cfg: EstimatorConfig = toml::from_str("kind = \"grid_scanmatch_slam\"").unwrap();
    let no_lidar = EstimatorContext {
        lidar_layout: None,
        ..context(1)
    };
    assert!(matches!(
        cfg.build(&no_lidar).err(),
        Some(EstimatorError::MissingSensor { .. })
    ));
}
