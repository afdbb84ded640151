//! Scalars, points, SE(2) poses and angle arithmetic.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The scalar type used everywhere (docs/estimators.md#numerics-truth-separation-and-timing: f64 throughout).
pub type Real = f64;

/// A 2-D point or vector in the world frame, metres.
pub type Point2 = nalgebra::Vector2<Real>;

/// Wraps an angle to [−π, π): `a − 2π·floor((a + π)/(2π))` (docs/models.md#frames-poses-and-angles).
///
/// Non-finite input is returned unchanged (NaN stays NaN), so callers can detect it.
#[inline]
pub fn wrap_angle(a: Real) -> Real {
    if (-PI..PI).contains(&a) {
        return a;
    }
    let w = a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor();
    // Rounding can land exactly on +π; map it to −π to keep the half-open interval.
    if w >= PI { w - 2.0 * PI } else { w }
}

/// Weighted circular mean `atan2(Σ w sin θ, Σ w cos θ)` of angles (docs/models.md#frames-poses-and-angles).
pub fn circular_mean(angles: impl IntoIterator<Item = (Real, Real)>) -> Real {
    let (s, c) = angles.into_iter().fold((0.0, 0.0), |(s, c), (w, a)| {
        (s + w * a.sin(), c + w * a.cos())
    });
    s.atan2(c)
}

/// A pose in SE(2): position (m) and heading (rad, counter-clockwise from +x).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Pose2 {
    /// x position, metres.
    pub x: Real,
    /// y position, metres.
    pub y: Real,
    /// Heading, radians, wrapped to [−π, π) by the constructors.
    pub theta: Real,
}

impl Pose2 {
    /// A pose with its heading wrapped.
    #[inline]
    pub fn new(x: Real, y: Real, theta: Real) -> Self {
        Self {
            x,
            y,
            theta: wrap_angle(theta),
        }
    }

    /// The position as a point.
    #[inline]
    pub fn position(&self) -> Point2 {
        Point2::new(self.x, self.y)
    }

    /// SE(2) composition `self ⊕ other`: `other` expressed in `self`'s frame, returned in the world frame.
    #[inline]
    pub fn compose(&self, other: &Pose2) -> Pose2 {
        let (s, c) = self.theta.sin_cos();
        Pose2::new(
            self.x + c * other.x - s * other.y,
            self.y + s * other.x + c * other.y,
            self.theta + other.theta,
        )
    }

    /// SE(2) inverse, so that `p.compose(&p.inverse())` is the identity.
    #[inline]
    pub fn inverse(&self) -> Pose2 {
        let (s, c) = self.theta.sin_cos();
        Pose2::new(
            -c * self.x - s * self.y,
            s * self.x - c * self.y,
            -self.theta,
        )
    }

    /// Maps a point from this pose's body frame to the world frame.
    #[inline]
    pub fn transform_point(&self, p: &Point2) -> Point2 {
        let (s, c) = self.theta.sin_cos();
        Point2::new(self.x + c * p.x - s * p.y, self.y + s * p.x + c * p.y)
    }

    /// Maps a world point into this pose's body frame.
    #[inline]
    pub fn inverse_transform_point(&self, p: &Point2) -> Point2 {
        let (s, c) = self.theta.sin_cos();
        let (dx, dy) = (p.x - self.x, p.y - self.y);
        Point2::new(c * dx + s * dy, -s * dx + c * dy)
    }

    /// The world-frame offset difference `self ⊟ other` = (Δx, Δy, wrap(Δθ)) (docs/models.md#frames-poses-and-angles).
    #[inline]
    pub fn diff(&self, other: &Pose2) -> [Real; 3] {
        [
            self.x - other.x,
            self.y - other.y,
            wrap_angle(self.theta - other.theta),
        ]
    }

    /// Euclidean distance between the positions of two poses.
    #[inline]
    pub fn distance(&self, other: &Pose2) -> Real {
        (self.x - other.x).hypot(self.y - other.y)
    }

    /// True if every component is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn wrap_angle_is_half_open() {
        assert_eq!(wrap_angle(PI), -PI);
        assert_eq!(wrap_angle(-PI), -PI);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!(wrap_angle(Real::NAN).is_nan());
    }

    #[test]
    fn circular_mean_across_the_cut() {
        let m = circular_mean([(1.0, PI - 0.1), (1.0, -PI + 0.1)]);
        assert!((wrap_angle(m - PI)).abs() < 1e-12);
    }

    proptest! {
        #[test]
        fn wrap_in_range(a in -1e4f64..1e4) {
            let w = wrap_angle(a);
            prop_assert!((-PI..PI).contains(&w));
            prop_assert!(((a - w) / (2.0 * PI) - ((a - w) / (2.0 * PI)).round()).abs() < 1e-9);
        }

        #[test]
        fn compose_inverse_is_identity(x in -100.0f64..100.0, y in -100.0f64..100.0, t in -4.0f64..4.0) {
            let p = Pose2::new(x, y, t);
            let i = p.compose(&p.inverse());
            prop_assert!(i.x.abs() < 1e-9 && i.y.abs() < 1e-9 && i.theta.abs() < 1e-9);
            let q = Point2::new(1.5, -2.0);
            let back = p.inverse_transform_point(&p.transform_point(&q));
            prop_assert!((back - q).norm() < 1e-9);
        }
    }
}
