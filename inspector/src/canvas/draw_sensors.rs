//! The sensor layer: lidar rays and hits from the true pose, and lines to detected landmarks.

use crate::palette;
use crate::session::Session;
use crate::view_transform::ViewTransform;
use egui::{Painter, Stroke};
use swarmslam_core::Point2;

/// Draws the newest lidar scan at or before the cursor and this step's landmark detections.
pub fn draw(painter: &Painter, view: &ViewTransform, session: &Session) {
    if let (Some((snap, ranges)), Some(layout)) = (session.recent_scan(), session.lidar_layout()) {
        let o = snap.truth.position();
        let so = view.to_screen(o);
        for (j, &r) in ranges.iter().enumerate() {
            if !r.is_finite() {
                continue;
            }
            let a = snap.truth.theta + layout.angle(j);
            let hit = view.to_screen(o + Point2::new(r * a.cos(), r * a.sin()));
            painter.line_segment([so, hit], Stroke::new(0.7, palette::LIDAR_RAY));
            painter.circle_filled(hit, 1.5, palette::LIDAR_HIT);
        }
    }
    let now = session.current();
    let robot = view.to_screen(now.truth.position());
    let landmarks = &session.layout().landmarks;
    for &id in &now.observed {
        if let Some(l) = landmarks.get(id as usize) {
            painter.line_segment(
                [robot, view.to_screen(l.position)],
                Stroke::new(
                    1.0,
                    palette::role(swarmslam_sim::debug_draw::ColorRole::Landmark)
                        .gamma_multiply(0.6),
                ),
            );
        }
    }
}
