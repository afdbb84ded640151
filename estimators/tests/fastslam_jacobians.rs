//! The Jacobians the SLAM filters use, against central finite differences, including the bearing
//! wrap near ±π (docs/models.md#landmark-detector, docs/estimators.md#baselines, docs/estimators.md#numerics-truth-separation-and-timing).

use nalgebra::{Matrix2, Matrix2x3};
use swarmslam_core::{Point2, Pose2, RangeBearing, range_bearing, wrap_angle};
use swarmslam_estimators::slam::inverse_jacobian_pose;

const H: f64 = 1e-6;

fn pose_from(a: [f64; 3]) -> Pose2 {
    Pose2 {
        x: a[0],
        y: a[1],
        theta: a[2],
    }
}

/// Cases where `θ + b` or the bearing itself sits right at the ±π cut.
fn cases() -> Vec<(Pose2, RangeBearing)> {
    let pi = std::f64::consts::PI;
    vec![
        (
            Pose2::new(1.0, 2.0, 0.3),
            RangeBearing {
                range: 12.0,
                bearing: 0.7,
            },
        ),
        (
            Pose2::new(-3.0, 0.5, pi - 1e-7),
            RangeBearing {
                range: 5.0,
                bearing: 1e-7,
            },
        ),
        (
            Pose2::new(0.0, 0.0, -pi + 1e-8),
            RangeBearing {
                range: 30.0,
                bearing: -1e-8,
            },
        ),
        (
            Pose2::new(4.0, -1.0, 0.0),
            RangeBearing {
                range: 8.0,
                bearing: pi - 1e-9,
            },
        ),
        (
            Pose2::new(4.0, -1.0, 2.0),
            RangeBearing {
                range: 0.5,
                bearing: -2.5,
            },
        ),
    ]
}

#[test]
fn inverse_model_jacobians_match_finite_differences() {
    for (pose, z) in cases() {
        let gx = inverse_jacobian_pose(&pose, &z);
        let (_, gz) = range_bearing::inverse(&pose, &z);
        let mut fd_x = Matrix2x3::zeros();
        for k in 0..3 {
            let mut a = [pose.x, pose.y, pose.theta];
            let mut b = a;
            a[k] += H;
            b[k] -= H;
            let d = range_bearing::inverse(&pose_from(a), &z).0
                - range_bearing::inverse(&pose_from(b), &z).0;
            fd_x.set_column(k, &(d / (2.0 * H)));
        }
        let mut fd_z = Matrix2::zeros();
        for k in 0..2 {
            let (mut a, mut b) = (z, z);
            if k == 0 {
                a.range += H;
                b.range -= H;
            } else {
                a.bearing = wrap_angle(a.bearing + H);
                b.bearing = wrap_angle(b.bearing - H);
            }
            let d = range_bearing::inverse(&pose, &a).0 - range_bearing::inverse(&pose, &b).0;
            fd_z.set_column(k, &(d / (2.0 * H)));
        }
        assert!(
            (gx - fd_x).norm() < 1e-6,
            "G_x {pose:?} {z:?}\n{gx}\n{fd_x}"
        );
        assert!(
            (gz - fd_z).norm() < 1e-6,
            "G_z {pose:?} {z:?}\n{gz}\n{fd_z}"
        );
    }
}

#[test]
fn observation_jacobians_match_finite_differences_across_the_cut() {
    // h(x, g(x, z)) = z, so observe the landmark each case initialises (bearings near ±π).
    for (pose, z) in cases() {
        let (m, _) = range_bearing::inverse(&pose, &z);
        let (hx, hm) = range_bearing::jacobians(&pose, &m);
        for k in 0..3 {
            let mut a = [pose.x, pose.y, pose.theta];
            let mut b = a;
            a[k] += H;
            b[k] -= H;
            let d = range_bearing::innovation(
                &range_bearing::observe(&pose_from(a), &m),
                &range_bearing::observe(&pose_from(b), &m),
            ) / (2.0 * H);
            assert!(
                (d - hx.column(k)).norm() < 1e-5,
                "H_x col {k}: {d} vs {}",
                hx.column(k)
            );
        }
        for k in 0..2 {
            let (mut a, mut b): (Point2, Point2) = (m, m);
            a[k] += H;
            b[k] -= H;
            let d = range_bearing::innovation(
                &range_bearing::observe(&pose, &a),
                &range_bearing::observe(&pose, &b),
            ) / (2.0 * H);
            assert!((d - hm.column(k)).norm() < 1e-5, "H_m col {k}");
        }
    }
}
