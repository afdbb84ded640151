//! Point-landmark extraction from synthetic lidar scans (docs/models.md#point-landmark-extraction).

use std::f64::consts::{PI, TAU};
use std::sync::Arc;
use swarmslam_core::{LidarScan, RangeBearing, ScanLayout};
use swarmslam_estimators::features::{ScanLandmarkConfig, ScanLandmarkExtractor};

/// Obstacles of the synthetic world, in the sensor frame.
enum Shape {
    Circle { c: [f64; 2], r: f64 },
    Segment { a: [f64; 2], b: [f64; 2] },
}

fn ray(shape: &Shape, phi: f64) -> Option<f64> {
    let d = [phi.cos(), phi.sin()];
    match *shape {
        Shape::Circle { c, r } => {
            let b = d[0] * c[0] + d[1] * c[1];
            let disc = b * b - (c[0] * c[0] + c[1] * c[1] - r * r);
            if disc < 0.0 {
                return None;
            }
            // The near root, or the far one from inside the circle.
            [b - disc.sqrt(), b + disc.sqrt()]
                .into_iter()
                .find(|&t| t > 0.0)
        }
        Shape::Segment { a, b } => {
            let e = [b[0] - a[0], b[1] - a[1]];
            let den = d[0] * e[1] - d[1] * e[0];
            if den.abs() < 1e-12 {
                return None;
            }
            let t = (a[0] * e[1] - a[1] * e[0]) / den;
            let s = (a[0] * d[1] - a[1] * d[0]) / den;
            (t > 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
        }
    }
}

fn scan(layout: ScanLayout, shapes: &[Shape]) -> LidarScan {
    let ranges = (0..layout.beams)
        .map(|j| {
            let r = shapes
                .iter()
                .filter_map(|s| ray(s, layout.angle(j)))
                .fold(f64::INFINITY, f64::min);
            if r < layout.range_max {
                r
            } else {
                f64::INFINITY
            }
        })
        .collect();
    LidarScan {
        layout: Arc::new(layout),
        ranges,
    }
}

fn full_circle(beams: usize, angle_min: f64) -> ScanLayout {
    ScanLayout {
        angle_min,
        angle_increment: TAU / beams as f64,
        beams,
        range_min: 0.05,
        range_max: 12.0,
    }
}

fn point(z: &RangeBearing) -> [f64; 2] {
    [z.range * z.bearing.cos(), z.range * z.bearing.sin()]
}

fn extract(s: &LidarScan, cfg: ScanLandmarkConfig) -> Vec<RangeBearing> {
    let mut out = vec![RangeBearing {
        range: 99.0,
        bearing: 0.0,
    }];
    ScanLandmarkExtractor::new(cfg).extract(s, &mut out);
    out
}

/// Centres are recovered within the derived bound `0.15 ρ + D Δφ` (module docs) and walls are
/// rejected.
#[test]
fn circle_centres_are_recovered_and_walls_rejected() {
    let layout = full_circle(720, -PI);
    let dphi = layout.angle_increment;
    let circles = [
        ([3.0, 1.0], 0.15),
        ([-2.0, 4.0], 0.3),
        ([0.5, -6.0], 0.1),
        ([-5.0, -2.5], 0.25),
    ];
    let mut shapes: Vec<Shape> = circles
        .iter()
        .map(|&(c, r)| Shape::Circle { c, r })
        .collect();
    // Two walls, 8 m long.
    shapes.push(Shape::Segment {
        a: [7.0, -4.0],
        b: [7.0, 4.0],
    });
    shapes.push(Shape::Segment {
        a: [-4.0, 8.0],
        b: [4.0, 8.0],
    });
    let s = scan(layout, &shapes);
    let z = extract(&s, ScanLandmarkConfig::default());
    assert_eq!(z.len(), circles.len(), "{z:?}");
    for (c, rho) in circles {
        let d = c[0].hypot(c[1]);
        let tol = 0.15 * rho + d * dphi + 1e-9;
        let best = z
            .iter()
            .map(|z| {
                let p = point(z);
                (p[0] - c[0]).hypot(p[1] - c[1])
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            best <= tol,
            "circle at {c:?}, ρ {rho}: error {best} > {tol}"
        );
    }
    // Without the correction the centroid sits about π ρ/4 in front of the centre: the
    // correction must help for the largest circle.
    let raw = extract(
        &s,
        ScanLandmarkConfig {
            radius_correction: false,
            ..Default::default()
        },
    );
    let err = |zs: &[RangeBearing]| {
        zs.iter()
            .map(|z| {
                let p = point(z);
                (p[0] + 2.0).hypot(p[1] - 4.0)
            })
            .fold(f64::INFINITY, f64::min)
    };
    assert!(
        err(&raw) > 0.2 && err(&z) < 0.5 * err(&raw),
        "{} {}",
        err(&raw),
        err(&z)
    );
}

#[test]
fn an_object_straddling_beam_zero_of_a_full_scan_is_one_landmark() {
    // Beam 0 points along +x, so the circle straddles the start of the scan.
    let s = scan(
        full_circle(360, 0.0),
        &[Shape::Circle {
            c: [4.0, 0.0],
            r: 0.2,
        }],
    );
    let z = extract(&s, ScanLandmarkConfig::default());
    assert_eq!(z.len(), 1, "{z:?}");
    assert!(z[0].bearing.abs() < 1e-6 && (z[0].range - 4.0).abs() < 0.15 * 0.2 + 4.0 * TAU / 360.0);
}

#[test]
fn invalid_beams_small_clusters_and_empty_scans() {
    let layout = ScanLayout {
        angle_min: -0.5,
        angle_increment: 0.005,
        beams: 201,
        range_min: 0.1,
        range_max: 10.0,
    };
    let mut s = scan(
        layout.clone(),
        &[Shape::Circle {
            c: [3.0, 0.0],
            r: 0.3,
        }],
    );
    let hits: Vec<usize> = (0..s.ranges.len())
        .filter(|&j| s.ranges[j].is_finite())
        .collect();
    assert!(hits.len() > 20);
    // An invalid beam in the middle splits the object into two landmarks.
    s.ranges[hits[hits.len() / 2]] = f64::INFINITY;
    assert_eq!(extract(&s, ScanLandmarkConfig::default()).len(), 2);
    // n_min larger than either half: none survives.
    let cfg = ScanLandmarkConfig {
        n_min: hits.len(),
        ..Default::default()
    };
    assert!(extract(&s, cfg).is_empty());
    // A scan with no valid beam clears the output buffer.
    let empty = LidarScan {
        layout: Arc::new(layout),
        ranges: vec![f64::INFINITY; 201],
    };
    assert!(extract(&empty, ScanLandmarkConfig::default()).is_empty());
    // A closed ring around the sensor is a wall.
    let ring = scan(
        full_circle(360, 0.0),
        &[Shape::Circle {
            c: [0.0, 0.0],
            r: 2.0,
        }],
    );
    assert!(ring.ranges.iter().all(|r| r.is_finite()));
    assert!(extract(&ring, ScanLandmarkConfig::default()).is_empty());
}

#[test]
fn bad_parameters_are_errors_naming_the_key() {
    for (cfg, key) in [
        (
            ScanLandmarkConfig {
                d_break: 0.0,
                ..Default::default()
            },
            "scan.d_break",
        ),
        (
            ScanLandmarkConfig {
                w_max: f64::NAN,
                ..Default::default()
            },
            "scan.w_max",
        ),
        (
            ScanLandmarkConfig {
                n_min: 0,
                ..Default::default()
            },
            "scan.n_min",
        ),
    ] {
        let e = cfg.validate("scan.").unwrap_err().to_string();
        assert!(e.contains(key), "{e}");
    }
    assert!(ScanLandmarkConfig::default().validate("").is_ok());
}
