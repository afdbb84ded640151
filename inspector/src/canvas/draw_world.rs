//! The world layer: the sim's debug-draw shapes (obstacles, landmarks, targets), movers at the
//! time on display.

use super::shapes::ellipse;
use crate::layers::Layers;
use crate::palette;
use crate::view_transform::ViewTransform;
use egui::{Painter, Shape, Stroke};
use swarmslam_sim::WorldLayout;
use swarmslam_sim::debug_draw::{ColorRole, DebugShape, draw_movers};

/// Draws `shapes` (from [`swarmslam_sim::debug_draw::draw_world`]) and the movers at time `t`.
pub fn draw(
    painter: &Painter,
    view: &ViewTransform,
    shapes: &[DebugShape],
    layout: &WorldLayout,
    t: f64,
    layers: &Layers,
) {
    for shape in shapes {
        let r = role_of(shape);
        let shown = match r {
            ColorRole::Inspection => layers.inspection,
            ColorRole::Mover => false,
            _ => layers.world,
        };
        if shown {
            draw_shape(painter, view, shape);
        }
    }
    if layers.world {
        let mut movers = Vec::new();
        draw_movers(layout, t, &mut movers);
        for s in &movers {
            draw_shape(painter, view, s);
        }
    }
}

fn role_of(s: &DebugShape) -> ColorRole {
    match s {
        DebugShape::Line { role, .. }
        | DebugShape::Circle { role, .. }
        | DebugShape::Point { role, .. }
        | DebugShape::Ellipse { role, .. }
        | DebugShape::Polygon { role, .. } => *role,
    }
}

/// Draws one debug shape in its role's colour.
pub fn draw_shape(painter: &Painter, view: &ViewTransform, shape: &DebugShape) {
    let color = palette::role(role_of(shape));
    let stroke = Stroke::new(1.5, color);
    match shape {
        DebugShape::Line { a, b, .. } => {
            painter.line_segment([view.to_screen(*a), view.to_screen(*b)], stroke);
        }
        DebugShape::Circle { center, radius, .. } => {
            painter.circle_stroke(view.to_screen(*center), view.len(*radius).max(1.0), stroke);
        }
        DebugShape::Point { p, role } => {
            let r = match role {
                ColorRole::KeyLandmark | ColorRole::LeakSource => 5.0,
                ColorRole::Inspection => 6.0,
                _ => 3.5,
            };
            let c = view.to_screen(*p);
            if *role == ColorRole::Inspection {
                painter.circle_stroke(c, r, Stroke::new(2.0, color));
                painter.circle_filled(c, 1.5, color);
            } else {
                painter.circle_filled(c, r, color);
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
            let pts = points.iter().map(|p| view.to_screen(*p)).collect();
            painter.add(Shape::closed_line(pts, stroke));
        }
    }
}
