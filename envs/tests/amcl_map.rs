//! `amcl`'s floor plan against the simulator's lidar: on the P3 building loop
//! (`district_kidnap.toml`), the likelihood field of the rasterised map must score a real scan
//! best at the true pose, not at a pose a little rotated or shifted. This ties the map (sim's
//! rasteriser), the field (estimators) and the lidar (sim's ray caster) together.

use swarmslam_core::{Pose2, SensorFrame};
use swarmslam_envs::scenario::Scenario;
use swarmslam_envs::trial_setup::OccupancyMaps;
use swarmslam_estimators::localisation::amcl::LikelihoodField;
use swarmslam_sim::Simulation;

const KIDNAP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../scenarios/district_kidnap.toml"
);

/// ROS's likelihood-field score `1 + Σ p_z³` of `scan` (every finite beam) at `pose`.
fn score(field: &LikelihoodField, frame: &SensorFrame, pose: &Pose2) -> f64 {
    let scan = frame.lidar.as_ref().unwrap();
    let (s, c) = pose.theta.sin_cos();
    1.0 + scan
        .ranges
        .iter()
        .enumerate()
        .filter(|(_, r)| r.is_finite())
        .map(|(j, r)| {
            let a = scan.layout.angle(j);
            let (ex, ey) = (r * a.cos(), r * a.sin());
            let pz = f64::from(field.score(pose.x + c * ex - s * ey, pose.y + s * ex + c * ey));
            pz * pz * pz
        })
        .sum::<f64>()
}

#[test]
fn the_true_pose_scores_best_on_the_rasterised_map() {
    let scenario = Scenario::load(std::path::Path::new(KIDNAP)).unwrap();
    let mut sim = Simulation::new(&scenario.sim_config(), 7).unwrap();
    let map = OccupancyMaps::default()
        .get(&sim.world().layout, 0.05, "amcl")
        .unwrap();
    let field = LikelihoodField::new(&map, 2.0, 0.95, 0.05, 0.2, 30.0).unwrap();
    let mut checked = 0;
    while checked < 20 && !sim.is_done() {
        sim.step(None);
        if sim.frame().lidar.is_none() {
            continue;
        }
        let truth = sim.sensor_pose();
        let at_truth = score(&field, sim.frame(), &truth);
        for (dx, dy, dth) in [
            (0.3, 0.0, 0.0),
            (-0.3, 0.0, 0.0),
            (0.0, 0.3, 0.0),
            (0.0, -0.3, 0.0),
            (0.0, 0.0, 0.03),
            (0.0, 0.0, -0.03),
        ] {
            let p = Pose2::new(truth.x + dx, truth.y + dy, truth.theta + dth);
            let off = score(&field, sim.frame(), &p);
            assert!(
                at_truth > off,
                "t = {}: score {at_truth:.2} at the truth, {off:.2} at ({dx}, {dy}, {dth})",
                sim.time()
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 20);
}
