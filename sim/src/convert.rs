//! Conversions between swarmslam_core's f64 math and Rapier's f32 glam math: the only place that does it.

use rapier2d::prelude::{Pose, Vector};
use swarmslam_core::{Point2, Pose2};

/// f64 → f32 for Rapier.
#[inline]
pub fn f32_of(x: f64) -> f32 {
    x as f32
}

/// A core point as a Rapier vector.
#[inline]
pub fn vec_to_rapier(p: &Point2) -> Vector {
    Vector::new(p.x as f32, p.y as f32)
}

/// A Rapier vector as a core point.
#[inline]
pub fn vec_from_rapier(v: Vector) -> Point2 {
    Point2::new(f64::from(v.x), f64::from(v.y))
}

/// A core pose as a Rapier pose.
#[inline]
pub fn pose_to_rapier(p: &Pose2) -> Pose {
    Pose::new(Vector::new(p.x as f32, p.y as f32), p.theta as f32)
}

/// A Rapier pose as a core pose (heading wrapped).
#[inline]
pub fn pose_from_rapier(p: &Pose) -> Pose2 {
    Pose2::new(
        f64::from(p.translation.x),
        f64::from(p.translation.y),
        f64::from(p.rotation.angle()),
    )
}
