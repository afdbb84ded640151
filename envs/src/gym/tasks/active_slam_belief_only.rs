//! A real FastSLAM episode's rewards are a function of its belief trajectory and contacts only:
//! replaying the recorded beliefs through a fresh task state, with a made-up truth, gives the
//! same rewards bit for bit.

use super::{StepContext, TaskState};
use crate::gym::belief::Belief;
use crate::gym::episode::{Episode, EpisodeConfig};
use crate::gym::registry::TaskParams;
use crate::gym::{EnvOptions, TaskKind};
use crate::scenario::Scenario;
use std::path::PathBuf;
use swarmslam_core::{Control, Pose2};

#[test]
fn episode_rewards_are_recomputed_from_the_beliefs_alone() {
    let kind = TaskKind::ActiveSlam;
    let info = kind.info();
    let scenario = Scenario::from_str_with(
        info.default_scenario_text(),
        PathBuf::from("scenarios").join(info.default_scenario),
        &EnvOptions::default().overrides,
    )
    .unwrap();
    let sim = scenario.sim_config();
    let estimator = scenario.estimators().first().cloned();
    assert_eq!(estimator.as_ref().map(|e| e.id()), Some("fastslam1"));
    let params = TaskParams::resolve(kind, info.params, &[]).unwrap();
    let cfg = EpisodeConfig {
        kind,
        params: &params,
        sim: &sim,
        estimator: estimator.as_ref(),
        trail_capacity: 400,
    };
    let mut ep = Episode::new(&cfg, 9, None).unwrap();
    let start: Belief = ep.belief.clone().unwrap();
    let mut log = Vec::new();
    for k in 0..400 {
        let turn = if (k / 60) % 2 == 0 { 0.4 } else { -0.3 };
        let (verdict, _) = ep.step(Control::new(3.0, turn));
        log.push((verdict, ep.belief.clone().unwrap(), ep.collisions_step));
    }
    let mapped = log.last().unwrap().1.map.len();
    assert!(mapped >= 5, "the drive maps landmarks: {mapped}");
    assert!(
        log.iter().any(|(v, ..)| v.reward > 0.5),
        "new-landmark bonuses paid"
    );

    // A second episode's simulation supplies the setup; its truth differs from the first's.
    let other = Episode::new(&cfg, 10, None).unwrap();
    let mut replay = TaskState::new(
        kind,
        &params,
        &super::TaskSetup {
            sim: &other.sim,
            config: &sim,
            has_estimator: true,
            methane: 0.0,
            belief: Some(&start),
        },
    )
    .unwrap();
    for (k, (verdict, belief, contacts)) in log.iter().enumerate() {
        let again = replay.step(&StepContext {
            truth: Pose2::new(-50.0 + k as f64, 20.0, 1.0),
            estimate: Some(&belief.pose),
            collisions: *contacts,
            methane: 0.0,
            belief: Some(belief),
        });
        assert_eq!(again, *verdict, "step {k}");
    }
}
