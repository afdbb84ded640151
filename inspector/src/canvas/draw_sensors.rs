//! The sensor layer: lidar rays and hits from the true pose, and lines to detected landmarks.

use crate::palette;
use crate::session::Session;
use crate::view_transform::ViewTransform;
use egui::{Painter, Stroke};
use swarmslam_core::Point2;
use swarmslam_sim::debug_draw::DrawRole;

/// Opacity of a lidar ray (its hit is opaque).
const RAY_OPACITY: f32 = 0.25;

/// Draws the newest lidar scan at or before the cursor and this step's landmark detections.
pub fn draw(painter: &Painter, view: &ViewTransform, session: &Session) {
    if let (Some((snap, ranges)), Some(layout)) = (session.recent_scan(), session.lidar_layout()) {
        let hit_color = palette::color(DrawRole::LidarHit);
        let ray = Stroke::new(0.7, hit_color.gamma_multiply(RAY_OPACITY));
        let o = snap.truth.position();
        let so = view.to_screen(o);
        for (j, &r) in ranges.iter().enumerate() {
            if !r.is_finite() {
                continue;
            }
            let a = snap.truth.theta + layout.angle(j);
            let hit = view.to_screen(o + Point2::new(r * a.cos(), r * a.sin()));
            painter.line_segment([so, hit], ray);
            painter.circle_filled(hit, 1.5, hit_color);
        }
    }
    let now = session.current();
    let robot = view.to_screen(now.truth.position());
    let landmarks = &session.layout().landmarks;
    for &id in &now.observed {
        if let Some(l) = landmarks.get(id as usize) {
            painter.line_segment(
                [robot, view.to_screen(l.position)],
                Stroke::new(1.0, palette::color(DrawRole::Landmark).gamma_multiply(0.6)),
            );
        }
    }
}
