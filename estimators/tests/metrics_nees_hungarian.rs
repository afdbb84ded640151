//! NEES with its χ² band, the Hungarian assignment and the gated landmark association (docs/estimators.md#metrics).

use nalgebra::{Matrix2, Matrix3};
mod proptest_seed;

use proptest::prelude::*;
use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate};
use swarmslam_estimators::metrics::{
    AssociateById, NeesBand, SeenLandmark, chi_square_quantile, hungarian, pose_nees,
    position_nees, score_map, score_map_unknown_ids,
};

#[test]
fn nees_band_reproduces_the_table_of_section_1_10() {
    // (dof, M, lower, upper) as printed in the table, except one entry: the table prints 4.17 for
    // the 3-dof, M = 20 upper bound, but χ²_0.975(60)/20 = 83.2977/20 = 4.16488, which rounds to
    // 4.16 (the table rounds it up); we check the exact value to 3 decimals instead.
    let table = [
        (3, 1, 0.216, 9.35),
        (3, 20, 2.02, 4.165),
        (3, 50, 2.36, 3.72),
        (2, 1, 0.051, 7.38),
        (2, 20, 1.22, 2.97),
        (2, 50, 1.48, 2.59),
    ];
    for (dof, m, lo, hi) in table {
        let b = NeesBand::new(dof, m, 0.95);
        // Half a unit of the last printed digit.
        let tol = |v: f64| if v < 1.0 || v == 4.165 { 5e-4 } else { 5e-3 };
        assert!(
            (b.lower - lo).abs() <= tol(lo),
            "dof {dof} M {m}: lower {}",
            b.lower
        );
        assert!(
            (b.upper - hi).abs() <= tol(hi),
            "dof {dof} M {m}: upper {}",
            b.upper
        );
    }
    // Closed form for 2 dof: χ²_p(2) = −2 ln(1 − p).
    assert!((chi_square_quantile(0.975, 2.0) - (-2.0 * 0.025f64.ln())).abs() < 1e-12);
    // 3 decimals against exact reference values (R: qchisq).
    assert!((chi_square_quantile(0.025, 3.0) - 0.215_795).abs() < 1e-5);
    assert!((chi_square_quantile(0.975, 150.0) - 185.800_3).abs() < 1e-3);
    let f = b_classify();
    assert_eq!((f.above, f.inside, f.below, f.nan), (0.25, 0.5, 0.25, 1));
}

fn b_classify() -> swarmslam_estimators::metrics::BandFractions {
    NeesBand::new(3, 1, 0.95).classify(&[0.1, 1.0, 3.0, 20.0, f64::NAN])
}

#[test]
fn nees_is_the_mahalanobis_error_and_regularises_a_collapsed_covariance() {
    let truth = Pose2::new(1.0, 2.0, 3.1);
    let est = PoseEstimate {
        pose: Pose2::new(0.0, 2.0, -3.1),
        cov: Matrix3::from_diagonal(&[4.0, 1.0, 0.01].into()),
    };
    let n = pose_nees(&truth, &est);
    // e = (1, 0, wrap(6.2)) = (1, 0, 6.2 − 2π).
    let dth = 6.2 - std::f64::consts::TAU;
    assert!((n.value - (0.25 + dth * dth / 0.01)).abs() < 1e-9);
    assert!(!n.regularised);
    assert!((position_nees(&truth, &est).value - 0.25).abs() < 1e-12);
    let collapsed = PoseEstimate::certain(Pose2::new(0.0, 2.0, 3.1));
    let n = pose_nees(&truth, &collapsed);
    assert!(n.regularised);
    assert!((n.value - 1.0 / 1e-6).abs() < 1e-3);
}

fn brute_force(cost: &[f64], rows: usize, cols: usize) -> f64 {
    // Every injective map of the smaller side into the larger one.
    fn rec(cost: &[f64], rows: usize, cols: usize, i: usize, used: &mut Vec<bool>, t: bool) -> f64 {
        let (n, m) = if t { (cols, rows) } else { (rows, cols) };
        if i == n {
            return 0.0;
        }
        let mut best = f64::INFINITY;
        for j in 0..m {
            if !used[j] {
                used[j] = true;
                let c = if t {
                    cost[j * cols + i]
                } else {
                    cost[i * cols + j]
                };
                best = best.min(c + rec(cost, rows, cols, i + 1, used, t));
                used[j] = false;
            }
        }
        best
    }
    let t = rows > cols;
    rec(cost, rows, cols, 0, &mut vec![false; rows.max(cols)], t)
}

proptest! {
    #![proptest_config(proptest_seed::config(200))]

    #[test]
    fn hungarian_matches_brute_force(rows in 1usize..7, cols in 1usize..7, seed in proptest::collection::vec(0.0f64..10.0, 36)) {
        let cost: Vec<f64> = (0..rows * cols).map(|k| (seed[k % 36] * (k as f64 + 1.0)).rem_euclid(10.0).floor()).collect();
        let (assign, total) = hungarian(&cost, rows, cols);
        let best = brute_force(&cost, rows, cols);
        prop_assert!((total - best).abs() < 1e-9, "{total} vs {best}");
        let cols_used: Vec<usize> = assign.iter().flatten().copied().collect();
        prop_assert_eq!(cols_used.len(), rows.min(cols));
        let mut dedup = cols_used.clone();
        dedup.sort_unstable();
        dedup.dedup();
        prop_assert_eq!(dedup.len(), cols_used.len());
        let sum: f64 = assign.iter().enumerate().filter_map(|(i, a)| a.map(|j| cost[i * cols + j])).sum();
        prop_assert!((sum - total).abs() < 1e-9);
    }
}

fn est(x: f64, y: f64) -> LandmarkEstimate {
    LandmarkEstimate {
        id: None,
        mean: Point2::new(x, y),
        cov: Matrix2::identity(),
    }
}

#[test]
fn gated_hungarian_counts_matched_missed_and_spurious() {
    let truth: Vec<SeenLandmark> = [(0.0, 0.0), (10.0, 0.0), (20.0, 0.0), (30.0, 0.0)]
        .iter()
        .enumerate()
        .map(|(i, &(x, y))| SeenLandmark {
            id: i as u32,
            position: Point2::new(x, y),
        })
        .collect();
    // Order scrambled; one far-off estimate; truth 3 (30, 0) has no estimate nearby.
    let estimates = [
        est(20.5, 0.0),
        est(0.0, 0.6),
        est(10.0, -0.8),
        est(55.0, 0.0),
    ];
    let s = score_map_unknown_ids(&truth, &estimates, 1.0);
    assert_eq!((s.matched(), s.missed, s.spurious), (3, 1, 1));
    let rmse = ((0.25 + 0.36 + 0.64) / 3.0f64).sqrt();
    assert!((s.rmse().unwrap() - rmse).abs() < 1e-12);
    // A far estimate must not displace a good match: with raw distances the optimum could pair
    // (30,0) with (20.5,0) and drop the in-gate pair; the gated costs keep it.
    let s = score_map_unknown_ids(&truth[2..], &[est(20.5, 0.0)], 3.0);
    assert_eq!((s.matched(), s.missed, s.spurious), (1, 1, 0));
    // By id, the same estimates with ids pair regardless of distance.
    let with_ids: Vec<LandmarkEstimate> = estimates
        .iter()
        .enumerate()
        .map(|(i, e)| LandmarkEstimate {
            id: Some(i as u32),
            ..*e
        })
        .collect();
    assert_eq!(score_map(&truth, &with_ids, &AssociateById).matched(), 4);
}
