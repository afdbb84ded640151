//! World bounds: the box around what a world contains.

use crate::world::WorldLayout;
use swarmslam_core::Point2;

/// The smallest axis-aligned box holding every landmark and every obstacle, or `None` if the
/// layout has neither.
pub fn content_box(layout: &WorldLayout) -> Option<(Point2, Point2)> {
    let boxes = layout
        .landmarks
        .iter()
        .map(|l| (l.position, l.position))
        .chain(layout.obstacles.iter().map(|o| o.shape.aabb()));
    boxes.reduce(|(lo, hi), (a, b)| (lo.inf(&a), hi.sup(&b)))
}

/// Grows `layout.bounds` so that it holds every point of `points` with `margin` metres to spare
/// (the bounds never shrink). The route builder calls it with the waypoints of a
/// `landmark_field` whose bounds were not given, so that the route fits inside.
pub fn grow_bounds(layout: &mut WorldLayout, points: &[Point2], margin: f64) {
    let m = Point2::new(margin, margin);
    for p in points.iter().filter(|p| p.x.is_finite() && p.y.is_finite()) {
        layout.bounds.0 = layout.bounds.0.inf(&(p - m));
        layout.bounds.1 = layout.bounds.1.sup(&(p + m));
    }
}
