//! Ground contact seen from above: the world has no gravity (it is a plan view), so every robot
//! models its own contact with the floor. A contact point carrying normal load `N` can transmit a
//! horizontal force of at most `μ·N` (Coulomb friction, isotropic: the friction circle).

use swarmslam_core::Point2;

/// Standard gravity, m/s², used for the normal loads `N = m·g / (number of contact points)`.
pub(crate) const GRAVITY: f64 = 9.81;

/// Clamps a planar contact force to the friction circle `|F| ≤ limit` (limit = μN, newtons).
///
/// Returns the transmitted force and whether the contact slips (the demand exceeded the limit).
#[inline]
pub(crate) fn friction_circle(force: Point2, limit: f64) -> (Point2, bool) {
    let norm = force.norm();
    if norm > limit && norm > 0.0 {
        (force * (limit / norm), true)
    } else {
        (force, false)
    }
}

/// The vector rotated by +90°: `(−y, x)`.
#[inline]
pub(crate) fn perp(v: Point2) -> Point2 {
    Point2::new(-v.y, v.x)
}

/// The planar cross product `a × b = a_x b_y − a_y b_x` (torque of force `b` at arm `a`).
#[inline]
pub(crate) fn cross(a: Point2, b: Point2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The unit vector at angle `a`.
#[inline]
pub(crate) fn unit(a: f64) -> Point2 {
    let (s, c) = a.sin_cos();
    Point2::new(c, s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_circle_keeps_small_forces_and_scales_large_ones_to_the_limit() {
        let (f, slip) = friction_circle(Point2::new(3.0, 4.0), 10.0);
        assert_eq!((f, slip), (Point2::new(3.0, 4.0), false));
        let (f, slip) = friction_circle(Point2::new(30.0, 40.0), 10.0);
        assert!(slip);
        assert!((f - Point2::new(6.0, 8.0)).norm() < 1e-12);
        assert_eq!(
            cross(Point2::new(1.0, 0.0), perp(Point2::new(1.0, 0.0))),
            1.0
        );
    }
}
