//! A backend-free description of what to draw, for the inspector and plots.
//!
//! [`draw_world`] turns a [`WorldLayout`] into [`DebugShape`]s in world coordinates (metres); a
//! renderer maps each [`ColorRole`] to its own colour.

use crate::geometry::{ObstacleKind, Primitive};
use crate::world::WorldLayout;
use swarmslam_core::Point2;

/// What a shape shows, so a renderer can pick its colour and style.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorRole {
    /// Outer walls, fences, room walls.
    Wall,
    /// Building footprints.
    Building,
    /// Inner fences and kerbs.
    Fence,
    /// Transformer windings.
    Winding,
    /// Core clamps, tap-changer.
    Equipment,
    /// Street furniture, trees, posts, parked cars.
    Object,
    /// A point landmark.
    Landmark,
    /// A key landmark (reported separately).
    KeyLandmark,
    /// An inspection target.
    Inspection,
    /// The gas-leak source.
    LeakSource,
    /// A moving obstacle.
    Mover,
    /// The world bounds.
    Bounds,
}

impl From<ObstacleKind> for ColorRole {
    fn from(k: ObstacleKind) -> Self {
        match k {
            ObstacleKind::Wall => ColorRole::Wall,
            ObstacleKind::Building => ColorRole::Building,
            ObstacleKind::Fence => ColorRole::Fence,
            ObstacleKind::Winding => ColorRole::Winding,
            ObstacleKind::Equipment => ColorRole::Equipment,
            ObstacleKind::Object => ColorRole::Object,
        }
    }
}

/// One thing to draw, world coordinates in metres.
#[derive(Clone, Debug, PartialEq)]
pub enum DebugShape {
    /// A line segment.
    Line {
        /// Start.
        a: Point2,
        /// End.
        b: Point2,
        /// Colour role.
        role: ColorRole,
    },
    /// A circle outline.
    Circle {
        /// Centre.
        center: Point2,
        /// Radius, metres.
        radius: f64,
        /// Colour role.
        role: ColorRole,
    },
    /// A marker at a point.
    Point {
        /// Position.
        p: Point2,
        /// Colour role.
        role: ColorRole,
    },
    /// An ellipse, e.g. a covariance contour.
    Ellipse {
        /// Centre.
        center: Point2,
        /// Semi-axes, metres.
        half_axes: [f64; 2],
        /// Angle of the first axis from +x, radians.
        angle: f64,
        /// Colour role.
        role: ColorRole,
    },
    /// A closed polygon outline (corners in order).
    Polygon {
        /// Corners.
        points: Vec<Point2>,
        /// Colour role.
        role: ColorRole,
    },
}

impl DebugShape {
    /// The `k`-σ contour of a 2-D Gaussian with covariance `[[sxx, sxy], [sxy, syy]]` (m²).
    pub fn covariance_ellipse(center: Point2, cov: [[f64; 2]; 2], k: f64, role: ColorRole) -> Self {
        let (a, b, c) = (cov[0][0], cov[0][1], cov[1][1]);
        let mean = 0.5 * (a + c);
        let r = (0.25 * (a - c).powi(2) + b * b).sqrt();
        let (l1, l2) = ((mean + r).max(0.0), (mean - r).max(0.0));
        DebugShape::Ellipse {
            center,
            half_axes: [k * l1.sqrt(), k * l2.sqrt()],
            angle: 0.5 * (2.0 * b).atan2(a - c),
            role,
        }
    }
}

/// The shape of an obstacle primitive (boxes as polygons).
pub fn primitive_shape(shape: &Primitive, role: ColorRole) -> DebugShape {
    match *shape {
        Primitive::Segment { a, b } => DebugShape::Line { a, b, role },
        Primitive::Circle { center, radius } => DebugShape::Circle {
            center,
            radius,
            role,
        },
        Primitive::Box { .. } => DebugShape::Polygon {
            points: shape.box_corners().expect("a box has corners").to_vec(),
            role,
        },
    }
}

/// Appends the moving obstacles of `layout` at time `t` (seconds), role [`ColorRole::Mover`].
pub fn draw_movers(layout: &WorldLayout, t: f64, out: &mut Vec<DebugShape>) {
    out.extend(
        layout
            .movers
            .iter()
            .map(|m| primitive_shape(&m.primitive_at(t), ColorRole::Mover)),
    );
}

/// Appends the shapes of `layout` to `out`: the bounds, every obstacle (boxes as polygons),
/// movers at t = 0, landmarks (key ones marked), inspection points and the leak source.
pub fn draw_world(layout: &WorldLayout, out: &mut Vec<DebugShape>) {
    let (lo, hi) = layout.bounds;
    out.push(DebugShape::Polygon {
        points: vec![lo, Point2::new(hi.x, lo.y), hi, Point2::new(lo.x, hi.y)],
        role: ColorRole::Bounds,
    });
    let shapes = layout
        .obstacles
        .iter()
        .map(|o| (o.shape.clone(), o.kind.into()))
        .chain(
            layout
                .movers
                .iter()
                .map(|m| (m.primitive_at(0.0), ColorRole::Mover)),
        );
    for (shape, role) in shapes {
        out.push(primitive_shape(&shape, role));
    }
    for l in &layout.landmarks {
        let key = layout.key_landmarks.contains(&l.id);
        let role = if key {
            ColorRole::KeyLandmark
        } else {
            ColorRole::Landmark
        };
        out.push(DebugShape::Point {
            p: l.position,
            role,
        });
    }
    for &p in &layout.inspection_points {
        out.push(DebugShape::Point {
            p,
            role: ColorRole::Inspection,
        });
    }
    if let Some(pl) = &layout.plume {
        out.push(DebugShape::Point {
            p: pl.source,
            role: ColorRole::LeakSource,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covariance_ellipse_axes() {
        let DebugShape::Ellipse {
            half_axes, angle, ..
        } = DebugShape::covariance_ellipse(
            Point2::zeros(),
            [[4.0, 0.0], [0.0, 1.0]],
            2.0,
            ColorRole::Landmark,
        )
        else {
            unreachable!()
        };
        assert!((half_axes[0] - 4.0).abs() < 1e-12 && (half_axes[1] - 2.0).abs() < 1e-12);
        assert!(angle.abs() < 1e-12);
        let DebugShape::Ellipse {
            half_axes, angle, ..
        } = DebugShape::covariance_ellipse(
            Point2::zeros(),
            [[2.0, 1.0], [1.0, 2.0]],
            1.0,
            ColorRole::Landmark,
        )
        else {
            unreachable!()
        };
        assert!((half_axes[0] - 3f64.sqrt()).abs() < 1e-12 && (half_axes[1] - 1.0).abs() < 1e-12);
        assert!((angle - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }
}
