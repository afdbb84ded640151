//! The description of a world before it is put into Rapier: obstacles, landmarks, plume, oil.

use crate::geometry::Obstacle;
use swarmslam_core::Point2;

/// A point feature usable as a landmark.
#[derive(Clone, Debug, PartialEq)]
pub struct Landmark {
    /// Its true id: its index in [`WorldLayout::landmarks`].
    pub id: u32,
    /// Position, metres.
    pub position: Point2,
    /// Free-text label ("bolt", "valve well #3").
    pub label: String,
}

/// Transformer oil, for the sphere's drag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oil {
    /// Density ρ, kg/m³.
    pub density: f64,
    /// Dynamic viscosity μ, Pa·s.
    pub viscosity: f64,
    /// Drag coefficient C_d.
    pub drag_coefficient: f64,
    /// Oil-current σ_c, m/s.
    pub current_sigma: f64,
    /// Oil-current correlation time τ_c, s.
    pub current_tau: f64,
}

/// A moving obstacle (pedestrian, car) on a straight track, wrapping around.
///
/// In a [`crate::World`] each mover is a kinematic rigid body whose pose [`crate::World::step`]
/// sets from [`Mover::pose_at`] of its own track clock; it passes through static obstacles,
/// pushes nothing, and waits (its clock stopped) while its next pose would overlap a robot.
#[derive(Clone, Debug, PartialEq)]
pub struct Mover {
    /// Circle radius, or half-length for a car (drawn as a box).
    pub radius: f64,
    /// `None` for a circle; `Some(w)` for a box of half-length `radius` and half-width `w`,
    /// metres, its long axis along the track.
    pub half_width: Option<f64>,
    /// Track start.
    pub from: Point2,
    /// Track end; the mover restarts at `from` after reaching it.
    pub to: Point2,
    /// Speed along the track, m/s.
    pub speed: f64,
    /// Position along the track at t = 0, metres.
    pub offset: f64,
}

impl Mover {
    /// Position and heading (along the track, radians) at time `t` seconds: the mover is
    /// `offset + speed·t` metres along the track, taken modulo the track length.
    pub fn pose_at(&self, t: f64) -> (Point2, f64) {
        let d = self.to - self.from;
        let len = d.norm();
        if len <= 0.0 || !len.is_finite() {
            return (self.from, 0.0);
        }
        let s = (self.offset + self.speed * t).rem_euclid(len);
        (self.from + d * (s / len), d.y.atan2(d.x))
    }

    /// The obstacle the mover is at time `t`.
    pub fn primitive_at(&self, t: f64) -> crate::geometry::Primitive {
        use crate::geometry::Primitive;
        let (center, yaw) = self.pose_at(t);
        match self.half_width {
            None => Primitive::Circle {
                center,
                radius: self.radius,
            },
            Some(w) => Primitive::Box {
                center,
                half_extents: [self.radius, w],
                yaw,
            },
        }
    }
}

/// Everything a world is made of, in world coordinates.
#[derive(Clone, Debug, Default)]
pub struct WorldLayout {
    /// World kind name, e.g. `pipeline_district`.
    pub kind: &'static str,
    /// Axis-aligned bounds `(min, max)`, metres: waypoints and the start must lie inside.
    pub bounds: (Point2, Point2),
    /// Static obstacles.
    pub obstacles: Vec<Obstacle>,
    /// Point landmarks, ids equal to their index.
    pub landmarks: Vec<Landmark>,
    /// Ids of the key landmarks reported separately (e.g. regulator boxes #1, #2, valve well #3).
    pub key_landmarks: Vec<u32>,
    /// The gas-leak plume, if any.
    pub plume: Option<crate::sensor::Plume>,
    /// Oil, in the transformer tank.
    pub oil: Option<Oil>,
    /// Inspection targets (used by the tank task).
    pub inspection_points: Vec<Point2>,
    /// Moving obstacles (P3 condition B).
    pub movers: Vec<Mover>,
}
