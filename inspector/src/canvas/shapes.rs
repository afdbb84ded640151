//! Small screen-space shape helpers shared by the layers.

use crate::view_transform::ViewTransform;
use egui::{Color32, Painter, Pos2, Shape, Stroke, Vec2, vec2};
use swarmslam_core::{Point2, Pose2};

/// Points on an ellipse outline.
const ELLIPSE_SEGMENTS: usize = 36;

/// The outline of the ellipse with `half_axes` (metres) rotated by `angle` around `center`.
pub fn ellipse(
    view: &ViewTransform,
    center: Point2,
    half_axes: [f64; 2],
    angle: f64,
    stroke: Stroke,
) -> Shape {
    let (s, c) = angle.sin_cos();
    let points = (0..ELLIPSE_SEGMENTS)
        .map(|k| {
            let u = k as f64 / ELLIPSE_SEGMENTS as f64 * std::f64::consts::TAU;
            let (a, b) = (half_axes[0] * u.cos(), half_axes[1] * u.sin());
            view.to_screen(center + Point2::new(c * a - s * b, s * a + c * b))
        })
        .collect();
    Shape::closed_line(points, stroke)
}

/// A robot marker at `pose`: a circle with a heading tick, `radius` screen points.
pub fn robot(painter: &Painter, view: &ViewTransform, pose: &Pose2, radius: f32, color: Color32) {
    let p = view.to_screen(pose.position());
    let dir = vec2(pose.theta.cos() as f32, -(pose.theta.sin() as f32));
    painter.circle_stroke(p, radius, Stroke::new(2.0, color));
    painter.line_segment([p, p + dir * radius * 1.8], Stroke::new(2.0, color));
}

/// A polyline through `points` (decimated to at most `max_points`), if there are two or more.
pub fn path(
    points: impl ExactSizeIterator<Item = Pos2>,
    max_points: usize,
    stroke: Stroke,
) -> Option<Shape> {
    let n = points.len();
    let every = n.div_ceil(max_points.max(2)).max(1);
    let mut v: Vec<Pos2> = Vec::with_capacity(n / every + 2);
    let mut last = None;
    for (i, p) in points.enumerate() {
        if i % every == 0 {
            v.push(p);
        }
        last = Some((i, p));
    }
    if let Some((i, p)) = last
        && i % every != 0
    {
        v.push(p);
    }
    (v.len() >= 2).then(|| Shape::line(v, stroke))
}

/// A small square marker (for swarm individuals), `half` screen points.
pub fn square(center: Pos2, half: f32, color: Color32) -> Shape {
    Shape::rect_filled(
        egui::Rect::from_center_size(center, Vec2::splat(2.0 * half)),
        0.0,
        color,
    )
}
