//! The world layer: the sim's debug-draw shapes (obstacles, landmarks, targets, leak source) and
//! the movers at the time on display, in the shared [`DrawRole`] colours.

use super::shapes::ellipse;
use crate::layers::Layers;
use crate::palette;
use crate::view_transform::ViewTransform;
use egui::{Painter, Shape, Stroke, vec2};
use swarmslam_sim::WorldLayout;
use swarmslam_sim::debug_draw::{DebugShape, DrawRole, mover_shapes};

/// Opacity of an obstacle's fill (its outline is opaque).
const OBSTACLE_FILL: f32 = 0.35;

/// Draws `shapes` (from [`swarmslam_sim::debug_draw::draw_world`]) and the movers at their track
/// times `mover_times` (the snapshot's).
pub fn draw(
    painter: &Painter,
    view: &ViewTransform,
    shapes: &[DebugShape],
    layout: &WorldLayout,
    mover_times: &[f64],
    layers: &Layers,
) {
    for shape in shapes {
        let shown = match shape.role() {
            DrawRole::Inspection => layers.inspection,
            _ => layers.world,
        };
        if shown {
            draw_shape(painter, view, shape);
        }
    }
    if layers.world {
        for s in mover_shapes(layout, mover_times.iter().copied()) {
            draw_shape(painter, view, &s);
        }
    }
}

/// Draws one debug shape in its role's colour: obstacles outlined over a light fill, landmarks
/// as dots, inspection points as rings, the leak source as a cross.
pub fn draw_shape(painter: &Painter, view: &ViewTransform, shape: &DebugShape) {
    let role = shape.role();
    let color = palette::color(role);
    let stroke = Stroke::new(1.5, color);
    let fill = if role.is_obstacle() {
        color.gamma_multiply(OBSTACLE_FILL)
    } else {
        egui::Color32::TRANSPARENT
    };
    match shape {
        DebugShape::Line { a, b, .. } => {
            painter.line_segment([view.to_screen(*a), view.to_screen(*b)], stroke);
        }
        DebugShape::Circle { center, radius, .. } => {
            let (c, r) = (view.to_screen(*center), view.len(*radius).max(1.0));
            painter.circle(c, r, fill, stroke);
        }
        DebugShape::Point { p, .. } => {
            let c = view.to_screen(*p);
            match role {
                DrawRole::Inspection => {
                    painter.circle_stroke(c, 6.0, Stroke::new(2.0, color));
                    painter.circle_filled(c, 1.5, color);
                }
                DrawRole::LeakSource => {
                    let s = Stroke::new(2.5, color);
                    painter.line_segment([c - vec2(6.0, 6.0), c + vec2(6.0, 6.0)], s);
                    painter.line_segment([c - vec2(6.0, -6.0), c + vec2(6.0, -6.0)], s);
                }
                DrawRole::KeyLandmark => {
                    painter.circle_filled(c, 5.0, color);
                }
                _ => {
                    painter.circle_filled(c, 3.5, color);
                }
            }
        }
        DebugShape::Ellipse {
            center,
            half_axes,
            angle,
            ..
        } => {
            painter.add(ellipse(view, *center, *half_axes, *angle, stroke));
        }
        DebugShape::Polygon { points, .. } => {
            let pts: Vec<_> = points.iter().map(|p| view.to_screen(*p)).collect();
            if role.is_obstacle() {
                painter.add(Shape::convex_polygon(pts, fill, stroke));
            } else {
                painter.add(Shape::closed_line(pts, stroke));
            }
        }
    }
}
