//! P2's lidar landmark extractor, judged by the map `simple_fastslam` builds from it on
//! `pioneer_line.toml` (8 objects, 20 trials, the file's seed): about one landmark per object, and
//! no object mapped twice. Cut clusters at the edge of the 180° field of view used to leave ghosts
//! beside the objects (11.85 landmarks per trial, docs/models.md#point-landmark-extraction).

use swarmslam_envs::runner::{RunOptions, run_scenario};
use swarmslam_envs::scenario::Scenario;

const PIONEER_LINE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../scenarios/pioneer_line.toml"
);

/// P2's duplicate criterion: two estimates within this distance of one object, metres.
const DUPLICATE_RADIUS: f64 = 0.5;

#[test]
fn the_pioneer_line_map_has_one_landmark_per_object() {
    let scenario = Scenario::load(std::path::Path::new(PIONEER_LINE)).unwrap();
    let result = run_scenario(&scenario, RunOptions::default()).unwrap();
    let i = result
        .estimator_ids
        .iter()
        .position(|id| id == "simple_fastslam")
        .unwrap();
    let objects: Vec<_> = result.world.landmarks.iter().map(|l| l.position).collect();
    assert_eq!(objects.len(), 8);
    assert_eq!(result.trials.len(), 20);
    let m = result.trials.len() as f64;
    let size: f64 = result
        .trials
        .iter()
        .map(|t| t.estimators[i].landmarks.len() as f64)
        .sum::<f64>()
        / m;
    let duplicates: f64 = result
        .trials
        .iter()
        .map(|t| {
            objects
                .iter()
                .filter(|o| {
                    t.estimators[i]
                        .landmarks
                        .iter()
                        .filter(|l| (l.mean - **o).norm() <= DUPLICATE_RADIUS)
                        .count()
                        >= 2
                })
                .count() as f64
        })
        .sum::<f64>()
        / m;
    assert!((7.0..=9.0).contains(&size), "mean map size {size}");
    assert!(duplicates <= 0.5, "mean duplicates per trial {duplicates}");
}
