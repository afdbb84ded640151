//! Scan similarity and reference database (docs/estimators.md#reference-scans-and-similarity, docs/estimators.md#numerics-truth-separation-and-timing).

mod mcl_support;

use mcl_support::{database, lidar_360, loop_world, route_pose};
use swarmslam_core::{Pose2, stream_rng};
use swarmslam_estimators::EstimatorError;
use swarmslam_estimators::localisation::{ReferenceDb, SimilarityCache};

#[test]
fn self_similarity_is_one_and_rotations_are_recovered_exactly() {
    let world = loop_world();
    let layout = lidar_360();
    let mut rng = stream_rng(1, "sim");
    let scan = world.scan(&route_pose(13.0, 0.0), &layout, 0.03, &mut rng);
    let db = ReferenceDb::new(layout.clone(), vec![(Pose2::default(), scan.clone())]).unwrap();
    let k_psi = db.matcher().k_psi();
    assert_eq!(k_psi, 10);
    let s = db.similarity(0, &scan);
    assert_eq!((s.m, s.shift), (1.0, 0));
    // Current beam j sees what reference beam j + k saw: s_j = S_{j+k}.
    for k in -k_psi..=k_psi {
        let rotated: Vec<f64> = (0..360i32)
            .map(|j| scan[(j + k).rem_euclid(360) as usize])
            .collect();
        let s = db.similarity(0, &rotated);
        assert_eq!(s.m, 1.0, "k = {k}");
        assert_eq!(s.shift, k, "k = {k}");
        let psi = db.matcher().shift_angle(s.shift);
        assert!((psi - f64::from(k).to_radians()).abs() < 1e-12);
    }
}

#[test]
fn a_robot_rotated_in_place_gets_its_heading_from_the_shift() {
    let world = loop_world();
    let layout = lidar_360();
    let mut rng = stream_rng(2, "sim");
    let p = route_pose(30.0, 0.0);
    let reference = world.scan(&p, &layout, 0.0, &mut rng);
    let db = ReferenceDb::new(layout.clone(), vec![(p, reference)]).unwrap();
    let turned = Pose2 {
        theta: p.theta + 7f64.to_radians(),
        ..p
    };
    let s = db.similarity(0, &world.scan(&turned, &layout, 0.02, &mut rng));
    assert_eq!(s.shift, 7);
    assert!(s.m > 0.95, "{}", s.m);
}

#[test]
fn similarity_falls_with_distance_and_unrelated_places_score_low() {
    let world = loop_world();
    let layout = lidar_360();
    let db = database(&world, &layout, 1.0, 5);
    let mut rng = stream_rng(3, "sim");
    let here = world.scan(&route_pose(20.3, 0.2), &layout, 0.03, &mut rng);
    let near = db.similarity(20, &here).m;
    let far = db.similarity(80, &here).m;
    assert!(near > 0.6, "near {near}");
    // The loop world is nearly mirror-symmetric (building and outer walls), so unrelated places
    // still agree on many beams; the trees make the difference.
    assert!(far < near - 0.2, "far {far} near {near}");
    assert!((0.05..=0.5).contains(&db.m_bad()));
    assert!(db.m_bad() < near, "m_bad {} near {near}", db.m_bad());
    // Search area: the route's bounding box grown by 5 m.
    assert_eq!(db.search_lo(), [-5.0, -5.0]);
    assert_eq!(db.search_hi(), [45.0, 29.0]);
    let (k, d) = db.nearest(20.2, 0.7);
    assert_eq!(k, 20);
    assert!((d - 0.2f64.hypot(0.7)).abs() < 1e-12);
}

#[test]
fn the_cache_evaluates_each_reference_once_per_step() {
    let world = loop_world();
    let layout = lidar_360();
    let db = database(&world, &layout, 2.0, 5);
    let mut rng = stream_rng(4, "sim");
    let scan = world.scan(&route_pose(10.0, 0.0), &layout, 0.03, &mut rng);
    let mut cache = SimilarityCache::new(db.len());
    cache.begin_step();
    let a = cache.get(&db, 5, &scan);
    let b = cache.get(&db, 5, &scan);
    cache.get(&db, 6, &scan);
    assert_eq!(a, b);
    assert_eq!(a, db.similarity(5, &scan));
    assert_eq!(cache.evaluations(), 2);
    cache.begin_step();
    assert_eq!(cache.evaluations(), 0);
    cache.get(&db, 5, &scan);
    assert_eq!(cache.evaluations(), 1);
}

#[test]
fn malformed_databases_are_errors() {
    let layout = lidar_360();
    let e = ReferenceDb::new(layout.clone(), vec![]).unwrap_err();
    assert!(matches!(e, EstimatorError::InvalidParameter { .. }));
    let e = ReferenceDb::new(layout.clone(), vec![(Pose2::default(), vec![1.0; 10])]).unwrap_err();
    assert!(e.to_string().contains("10 beams"), "{e}");
    let e = ReferenceDb::new(layout, vec![(Pose2::default(), vec![f64::NAN; 360])]).unwrap_err();
    assert!(e.to_string().contains("NaN"), "{e}");
}
