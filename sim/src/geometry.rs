//! Analytic static geometry: the shapes a world is made of, in f64 world coordinates.
//!
//! Every static obstacle exists twice: as one of these primitives (what the lidar sweep, the
//! occlusion test and the debug drawing read) and as a Rapier collider built from it (what the
//! physics and the reference ray casts see). [`crate::World::new`] builds the colliders from the
//! primitives, so the two never disagree.

use swarmslam_core::Point2;

/// A static shape.
#[derive(Clone, Debug, PartialEq)]
pub enum Primitive {
    /// A line segment (a wall), zero thickness.
    Segment {
        /// Start point.
        a: Point2,
        /// End point.
        b: Point2,
    },
    /// A solid circle (post, tree, winding column).
    Circle {
        /// Centre.
        center: Point2,
        /// Radius, metres.
        radius: f64,
    },
    /// A solid rectangle, stored as its centre, half extents and yaw.
    Box {
        /// Centre.
        center: Point2,
        /// Half length and half width, metres.
        half_extents: [f64; 2],
        /// Yaw, radians.
        yaw: f64,
    },
}

impl Primitive {
    /// The four corners of a box, counter-clockwise; `None` for other shapes.
    pub fn box_corners(&self) -> Option<[Point2; 4]> {
        let Primitive::Box {
            center,
            half_extents: [hx, hy],
            yaw,
        } = *self
        else {
            return None;
        };
        let (s, c) = yaw.sin_cos();
        let corner =
            |x: f64, y: f64| Point2::new(center.x + c * x - s * y, center.y + s * x + c * y);
        Some([
            corner(-hx, -hy),
            corner(hx, -hy),
            corner(hx, hy),
            corner(-hx, hy),
        ])
    }
}

/// What an obstacle is, for drawing and for the world's description.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ObstacleKind {
    /// An outer wall: tank wall, perimeter fence, room wall.
    Wall,
    /// A building footprint.
    Building,
    /// A fence or kerb inside the world.
    Fence,
    /// A transformer winding column.
    Winding,
    /// A core clamp or the tap-changer.
    Equipment,
    /// Street furniture, trees, posts, parked cars, boxes.
    Object,
}

/// One static obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    /// Its shape.
    pub shape: Primitive,
    /// What it is.
    pub kind: ObstacleKind,
    /// Free-text label ("regulator box #1", "tree").
    pub label: String,
}
