//! Small building blocks shared by the world builders: obstacles, wall rectangles, landmark
//! lists and value checks with scenario field paths.

use crate::geometry::{Obstacle, ObstacleKind, Primitive};
use crate::world::Landmark;
use swarmslam_core::Point2;

/// An obstacle with a label.
pub(super) fn obstacle(shape: Primitive, kind: ObstacleKind, label: &str) -> Obstacle {
    Obstacle {
        shape,
        kind,
        label: label.to_owned(),
    }
}

/// An axis-aligned box obstacle from its centre and half extents.
pub(super) fn aligned_box(
    center: [f64; 2],
    half: [f64; 2],
    kind: ObstacleKind,
    label: &str,
) -> Obstacle {
    obstacle(
        Primitive::Box {
            center: Point2::new(center[0], center[1]),
            half_extents: half,
            yaw: 0.0,
        },
        kind,
        label,
    )
}

/// A circle obstacle.
pub(super) fn circle(center: [f64; 2], radius: f64, kind: ObstacleKind, label: &str) -> Obstacle {
    obstacle(
        Primitive::Circle {
            center: Point2::new(center[0], center[1]),
            radius,
        },
        kind,
        label,
    )
}

/// A wall segment.
pub(super) fn segment(a: [f64; 2], b: [f64; 2], kind: ObstacleKind, label: &str) -> Obstacle {
    obstacle(
        Primitive::Segment {
            a: Point2::new(a[0], a[1]),
            b: Point2::new(b[0], b[1]),
        },
        kind,
        label,
    )
}

/// The four walls of the rectangle `[min, max]`, counter-clockwise from the lower-left corner.
pub(super) fn rect_walls(
    min: Point2,
    max: Point2,
    kind: ObstacleKind,
    label: &str,
) -> Vec<Obstacle> {
    let c = [
        [min.x, min.y],
        [max.x, min.y],
        [max.x, max.y],
        [min.x, max.y],
    ];
    (0..4)
        .map(|i| segment(c[i], c[(i + 1) % 4], kind, label))
        .collect()
}

/// Landmarks with ids equal to their index.
pub(super) fn landmarks(points: impl IntoIterator<Item = (Point2, String)>) -> Vec<Landmark> {
    points
        .into_iter()
        .enumerate()
        .map(|(i, (position, label))| Landmark {
            id: i as u32,
            position,
            label,
        })
        .collect()
}

/// A validated list of `[x, y]` pairs as points.
pub(super) fn points(pts: &[[f64; 2]]) -> Vec<Point2> {
    pts.iter().map(|&[x, y]| Point2::new(x, y)).collect()
}
