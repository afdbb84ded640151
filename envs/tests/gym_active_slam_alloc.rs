//! After warm-up an `ActiveSLAM-v0` step allocates nothing of the Gym core's own: the belief
//! (pose, map, observations), the observation writer and the reward reuse their buffers.
//!
//! Counted with `swarmslam_testkit::alloc` (only this thread's allocations), as in
//! `sim/tests/simulation_alloc.rs`. FastSLAM's own steps allocate one kind of thing by design
//! (estimators/src/slam/fastslam_core.rs, "Allocation"): the landmark-tree nodes a write copies
//! because another particle still shares them. With FastSLAM in the loop each allocation's
//! backtrace is therefore inspected and those made inside `landmark_map` (the persistent tree)
//! are not counted; with dead reckoning or EKF-SLAM every allocation counts.

use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};
use swarmslam_testkit::alloc::{Counting, count_allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Where FastSLAM's landmark-tree node copies are made (function path or source file).
const LANDMARK_TREE: &[&str] = &["landmark_map"];

/// Allocations counted during `n` steps (each followed by `write_obs`) after a warm-up that has
/// mapped the landmarks the drive will see.
fn allocations(estimator: &str, n: usize, attribute: bool) -> u64 {
    let opts = EnvOptions::default().with_estimator(estimator);
    let mut env = Env::new(TaskKind::ActiveSlam, opts).unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    env.reset(Some(5)).unwrap();
    // Circle in place (a 9 m radius): after one lap every landmark in view is mapped.
    let action = [0.5, 0.8];
    for _ in 0..300 {
        env.step(action).unwrap();
        env.write_obs(&mut obs);
    }
    let ignore = if attribute { LANDMARK_TREE } else { &[] };
    count_allocations(ignore, || {
        for _ in 0..n {
            let out = env.step(action).unwrap();
            env.write_obs(&mut obs);
            assert!(!out.terminated && !out.truncated);
        }
    })
    .0
}

#[test]
fn active_slam_steps_allocate_nothing_of_their_own_after_warm_up() {
    assert_eq!(
        allocations("dead_reckoning", 200, false),
        0,
        "dead reckoning"
    );
    assert_eq!(allocations("ekf_slam", 200, false), 0, "EKF-SLAM");
    assert_eq!(allocations("fastslam1", 100, true), 0, "FastSLAM 1.0");
    // The exemption is not vacuous: counted in full, FastSLAM's steps do copy tree nodes.
    assert!(allocations("fastslam1", 100, false) > 0);
}
