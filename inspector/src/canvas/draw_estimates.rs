//! The estimate layers: true path, estimated paths and poses, particle clouds, landmark means
//! with 2σ ellipses, and the optimiser swarm.

use super::shapes::{ellipse, path, robot, square};
use crate::layers::Layers;
use crate::palette;
use crate::session::Session;
use crate::view_transform::ViewTransform;
use egui::{Color32, Painter, Stroke};
use swarmslam_sim::debug_draw::{DebugShape, DrawRole};

/// Most points drawn per path (longer paths are decimated).
const MAX_PATH_POINTS: usize = 4000;

/// Draws the true path and robot.
pub fn draw_truth(painter: &Painter, view: &ViewTransform, session: &Session) {
    let shown = &session.history()[..=session.cursor()];
    if let Some(s) = path(
        shown.iter().map(|s| view.to_screen(s.truth.position())),
        MAX_PATH_POINTS,
        Stroke::new(2.0, palette::color(DrawRole::Truth)),
    ) {
        painter.add(s);
    }
    let body = palette::color(DrawRole::Robot);
    robot(painter, view, &session.current().truth, 7.0, body);
}

/// Draws every visible estimator's layers, in scenario order.
pub fn draw_estimators(
    painter: &Painter,
    view: &ViewTransform,
    session: &Session,
    layers: &Layers,
) {
    let shown = &session.history()[..=session.cursor()];
    let now = session.current();
    for (i, est) in now.estimators.iter().enumerate() {
        if !layers.shows_estimator(i) {
            continue;
        }
        let color = palette::estimator(i);
        if layers.particles {
            draw_particles(painter, view, est, color);
        }
        if layers.swarm {
            draw_swarm(painter, view, est, color);
        }
        if layers.landmark_estimates {
            for l in &est.landmarks {
                let cov = [
                    [l.cov[(0, 0)], l.cov[(0, 1)]],
                    [l.cov[(1, 0)], l.cov[(1, 1)]],
                ];
                if let DebugShape::Ellipse {
                    center,
                    half_axes,
                    angle,
                    ..
                } = DebugShape::covariance_ellipse(l.mean, cov, 2.0, DrawRole::Estimate(i))
                {
                    painter.add(ellipse(
                        view,
                        center,
                        half_axes,
                        angle,
                        Stroke::new(1.0, color),
                    ));
                }
                let c = view.to_screen(l.mean);
                painter.line_segment(
                    [c - egui::vec2(3.0, 3.0), c + egui::vec2(3.0, 3.0)],
                    Stroke::new(1.5, color),
                );
                painter.line_segment(
                    [c - egui::vec2(3.0, -3.0), c + egui::vec2(3.0, -3.0)],
                    Stroke::new(1.5, color),
                );
            }
        }
        if let Some(s) = path(
            shown
                .iter()
                .map(|s| view.to_screen(s.estimators[i].pose.pose.position())),
            MAX_PATH_POINTS,
            Stroke::new(1.5, color),
        ) {
            painter.add(s);
        }
        robot(painter, view, &est.pose.pose, 5.0, color);
    }
}

/// Particles as dots, more opaque the heavier; the best one with its heading.
fn draw_particles(
    painter: &Painter,
    view: &ViewTransform,
    est: &crate::session::EstimatorFrame,
    color: Color32,
) {
    let w_max = est
        .particles
        .iter()
        .map(|p| p.1)
        .fold(0.0_f64, f64::max)
        .max(f64::MIN_POSITIVE);
    for (pose, w) in &est.particles {
        let a = (0.25 + 0.75 * (w / w_max)).clamp(0.25, 1.0);
        painter.circle_filled(
            view.to_screen(pose.position()),
            1.8,
            color.gamma_multiply(a as f32),
        );
    }
    if let Some(b) = est.best_particle() {
        robot(painter, view, &est.particles[b].0, 3.0, color);
    }
}

/// The swarm: each iteration's individuals, fainter the earlier; lines from start to end.
fn draw_swarm(
    painter: &Painter,
    view: &ViewTransform,
    est: &crate::session::EstimatorFrame,
    color: Color32,
) {
    let n = est.swarm_agents;
    if n == 0 || est.swarm.len() < n {
        return;
    }
    let iterations = est.swarm.len() / n;
    for (k, block) in est.swarm.chunks_exact(n).enumerate() {
        let a = 0.2 + 0.8 * (k + 1) as f32 / iterations as f32;
        for p in block {
            painter.add(square(
                view.to_screen(p.position()),
                1.6,
                color.gamma_multiply(a),
            ));
        }
    }
    let (first, last) = (
        &est.swarm[..n],
        &est.swarm[(iterations - 1) * n..iterations * n],
    );
    for (a, b) in first.iter().zip(last) {
        painter.line_segment(
            [view.to_screen(a.position()), view.to_screen(b.position())],
            Stroke::new(0.5, color.gamma_multiply(0.4)),
        );
    }
}
