//! Recorded rounds and their replay (P3's protocol, docs/protocols.md#p3): on 60 s of the P3
//! building loop, a replay starts at the truth before its first frame, wraps round the cycle,
//! is bit-for-bit repeatable, and P3's kidnap shows as an error jump of the skipped distance.

use std::sync::Arc;
use swarmslam_envs::rounds::{Cycle, Kidnap, Round, replay};
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::EstimatorConfig;

const KIDNAP: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../scenarios/district_kidnap.toml"
);

/// The P3 scenario cut to `seconds`, without its scripted kidnap.
fn round(seconds: f64, seed: u64) -> Round {
    let mut file = Scenario::load(KIDNAP).unwrap().into_file();
    file.timing.max_time = seconds;
    file.events.clear();
    let s = Scenario::from_file(file, KIDNAP).unwrap();
    Round::record(&s.sim_config(), seed).unwrap()
}

fn entry(text: &str) -> EstimatorConfig {
    toml::from_str(text).unwrap()
}

#[test]
fn a_round_records_every_frame_and_its_scans() {
    let r = round(20.0, 7);
    assert_eq!(r.frames().len(), r.truth().len());
    assert_eq!(r.frames().len(), 200, "20 s at 10 Hz");
    assert_eq!(r.scans().len(), 20, "a scan a second");
    assert!(r.scans().iter().all(|&i| r.frames()[i].lidar.is_some()));
    let db = r.reference_db().unwrap().expect("the scenario has a lidar");
    assert_eq!(db.len(), 20);
}

#[test]
fn replays_start_at_the_truth_wrap_round_and_repeat_bit_for_bit() {
    let r = round(60.0, 7);
    let cycle = Cycle::of(&r).unwrap();
    let k = cycle.len();
    // 60 s along the first straight is no loop: the cycle starts after the scan of the first
    // six nearest the last one (the sixth), so 54 scans remain.
    assert!(
        (54..=59).contains(&k),
        "the cycle keeps nearly all scans, got {k}"
    );
    let dr = entry("kind = \"dead_reckoning\"\nid = \"dr\"");
    for start in [0, 17, k - 1] {
        let run = replay(&r, &cycle, &dr, start, None, 3, None).unwrap();
        assert_eq!(run.errors.len(), k);
        assert!(
            run.errors[0] < 0.5,
            "start {start}: dead reckoning starts at the truth, first error {}",
            run.errors[0]
        );
        assert!(run.step_time_s > 0.0);
    }
    let mcl = entry("kind = \"mcl\"\nid = \"pf\"\nn_particles = 50");
    let train = round(60.0, 8);
    let db = Arc::new(train.reference_db().unwrap().unwrap());
    let a = replay(&r, &cycle, &mcl, 10, None, 5, Some(db.clone())).unwrap();
    let b = replay(&r, &cycle, &mcl, 10, None, 5, Some(db.clone())).unwrap();
    assert_eq!(
        (&a.errors, a.evaluations),
        (&b.errors, b.evaluations),
        "same round, start and seed: the same run (only the timing differs)"
    );
    assert!(a.evaluations > 0);
    let c = replay(&r, &cycle, &mcl, 10, None, 6, Some(db)).unwrap();
    assert_ne!(a.errors, c.errors, "another seed draws other particles");
    assert!(
        replay(&r, &cycle, &mcl, 0, None, 5, None).is_err(),
        "mcl without a training round is refused, not a panic"
    );
}

#[test]
fn the_kidnap_jumps_half_a_loop_without_telling_the_estimator() {
    let r = round(60.0, 7);
    let cycle = Cycle::of(&r).unwrap();
    let k = cycle.len();
    let kidnap = Kidnap::half_way(k);
    let dr = entry("kind = \"dead_reckoning\"\nid = \"dr\"");
    let run = replay(&r, &cycle, &dr, 0, Some(kidnap), 3, None).unwrap();
    let before = run.errors[kidnap.after - 1];
    let after = run.errors[kidnap.after];
    // Half of ~54 scans at 0.6 m/s along the straight: about 16 m skipped.
    assert!(
        after - before > 10.0,
        "the error jumps by the skipped distance: {before:.2} → {after:.2} m"
    );
}
