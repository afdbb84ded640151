//! The world as shapes: [`draw_world`] for what stands still, [`draw_movers`] for what moves.

use super::{DebugShape, DrawRole};
use crate::geometry::Primitive;
use crate::world::WorldLayout;
use swarmslam_core::Point2;

/// The shape of an obstacle primitive (boxes as polygons).
pub fn primitive_shape(shape: &Primitive, role: DrawRole) -> DebugShape {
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

/// The moving obstacles of `layout`, mover `i` at its track time `times[i]` (seconds,
/// [`World::mover_times`](crate::World::mover_times)), role [`DrawRole::Mover`].
pub fn mover_shapes(
    layout: &WorldLayout,
    times: impl IntoIterator<Item = f64>,
) -> impl Iterator<Item = DebugShape> {
    layout
        .movers
        .iter()
        .zip(times)
        .map(|(m, t)| primitive_shape(&m.primitive_at(t), DrawRole::Mover))
}

/// Appends the moving obstacles of `layout` at their track times to `out` ([`mover_shapes`]).
pub fn draw_movers(
    layout: &WorldLayout,
    times: impl IntoIterator<Item = f64>,
    out: &mut Vec<DebugShape>,
) {
    out.extend(mover_shapes(layout, times));
}

/// Appends the static shapes of `layout` to `out`, in drawing order: the bounds, every obstacle
/// (boxes as polygons), landmarks (key ones marked), inspection points and the leak source.
/// Movers are not included: they move ([`draw_movers`]).
pub fn draw_world(layout: &WorldLayout, out: &mut Vec<DebugShape>) {
    let (lo, hi) = layout.bounds;
    out.push(DebugShape::Polygon {
        points: vec![lo, Point2::new(hi.x, lo.y), hi, Point2::new(lo.x, hi.y)],
        role: DrawRole::Bounds,
    });
    for o in &layout.obstacles {
        out.push(primitive_shape(&o.shape, o.kind.into()));
    }
    for l in &layout.landmarks {
        let role = if layout.key_landmarks.contains(&l.id) {
            DrawRole::KeyLandmark
        } else {
            DrawRole::Landmark
        };
        out.push(DebugShape::Point {
            p: l.position,
            role,
        });
    }
    for &p in &layout.inspection_points {
        out.push(DebugShape::Point {
            p,
            role: DrawRole::Inspection,
        });
    }
    if let Some(pl) = &layout.plume {
        out.push(DebugShape::Point {
            p: pl.source,
            role: DrawRole::LeakSource,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Obstacle, ObstacleKind};
    use crate::world::{Landmark, Mover};

    #[test]
    fn the_world_is_drawn_without_its_movers_which_move() {
        let mover = Mover {
            radius: 0.5,
            half_width: None,
            from: Point2::new(0.0, 0.0),
            to: Point2::new(10.0, 0.0),
            speed: 1.0,
            offset: 0.0,
        };
        let layout = WorldLayout {
            bounds: (Point2::new(-1.0, -1.0), Point2::new(11.0, 5.0)),
            obstacles: vec![Obstacle {
                shape: Primitive::Box {
                    center: Point2::new(5.0, 3.0),
                    half_extents: [1.0, 0.5],
                    yaw: 0.0,
                },
                kind: ObstacleKind::Building,
                label: String::new(),
            }],
            landmarks: vec![Landmark {
                id: 0,
                position: Point2::new(2.0, 2.0),
                label: String::new(),
            }],
            key_landmarks: vec![0],
            inspection_points: vec![Point2::new(3.0, 1.0)],
            movers: vec![mover],
            ..WorldLayout::default()
        };
        let mut shapes = Vec::new();
        draw_world(&layout, &mut shapes);
        let roles: Vec<DrawRole> = shapes.iter().map(DebugShape::role).collect();
        assert_eq!(
            roles,
            [
                DrawRole::Bounds,
                DrawRole::Building,
                DrawRole::KeyLandmark,
                DrawRole::Inspection
            ]
        );
        let at = |t: f64| match mover_shapes(&layout, [t]).next() {
            Some(DebugShape::Circle { center, role, .. }) => {
                assert_eq!(role, DrawRole::Mover);
                center
            }
            other => panic!("{other:?}"),
        };
        assert_eq!(at(0.0), Point2::new(0.0, 0.0));
        assert_eq!(at(3.0), Point2::new(3.0, 0.0));
        assert_eq!(at(12.0), Point2::new(2.0, 0.0));
    }
}
