//! [`DebugShape`]: one thing to draw, in world coordinates.

use super::DrawRole;
use swarmslam_core::Point2;

/// One thing to draw, world coordinates in metres.
#[derive(Clone, Debug, PartialEq)]
pub enum DebugShape {
    /// A line segment.
    Line {
        /// Start.
        a: Point2,
        /// End.
        b: Point2,
        /// What it shows.
        role: DrawRole,
    },
    /// A circle (an obstacle's may be filled).
    Circle {
        /// Centre.
        center: Point2,
        /// Radius, metres.
        radius: f64,
        /// What it shows.
        role: DrawRole,
    },
    /// A marker at a point.
    Point {
        /// Position.
        p: Point2,
        /// What it shows.
        role: DrawRole,
    },
    /// An ellipse, e.g. a covariance contour.
    Ellipse {
        /// Centre.
        center: Point2,
        /// Semi-axes, metres.
        half_axes: [f64; 2],
        /// Angle of the first axis from +x, radians.
        angle: f64,
        /// What it shows.
        role: DrawRole,
    },
    /// A closed polygon (corners in order; an obstacle's may be filled).
    Polygon {
        /// Corners.
        points: Vec<Point2>,
        /// What it shows.
        role: DrawRole,
    },
}

impl DebugShape {
    /// What the shape shows.
    pub fn role(&self) -> DrawRole {
        match self {
            DebugShape::Line { role, .. }
            | DebugShape::Circle { role, .. }
            | DebugShape::Point { role, .. }
            | DebugShape::Ellipse { role, .. }
            | DebugShape::Polygon { role, .. } => *role,
        }
    }

    /// The `k`-σ contour of a 2-D Gaussian with covariance `[[sxx, sxy], [sxy, syy]]` (m²).
    pub fn covariance_ellipse(center: Point2, cov: [[f64; 2]; 2], k: f64, role: DrawRole) -> Self {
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
            DrawRole::Landmark,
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
            DrawRole::Landmark,
        )
        else {
            unreachable!()
        };
        assert!((half_axes[0] - 3f64.sqrt()).abs() < 1e-12 && (half_axes[1] - 1.0).abs() < 1e-12);
        assert!((angle - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }
}
