//! [`show`]: the canvas widget — layout, input (pan, zoom, fit, drag-to-kidnap, click) and the
//! layers in drawing order.

use super::pick::{PICK_RADIUS, Selection};
use super::rasters::Rasters;
use super::{draw_estimates, draw_sensors, draw_world};
use crate::layers::Layers;
use crate::palette;
use crate::session::Session;
use crate::view_transform::ViewTransform;
use egui::{Rect, Sense, Stroke, Ui};
use swarmslam_core::Point2;
use swarmslam_sim::debug_draw::DrawRole;

/// What a drag on the canvas is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Drag {
    /// Moving the view.
    Pan,
    /// Moving the robot (kidnap on release).
    Robot,
}

/// The canvas's own state: the view, an ongoing drag, the raster textures.
#[derive(Default)]
pub struct CanvasState {
    /// World ↔ screen.
    pub view: ViewTransform,
    /// Whether the view has been fitted to the world since the session started.
    pub fitted: bool,
    drag: Option<Drag>,
    /// Texture cache.
    rasters: Rasters,
}

impl CanvasState {
    /// Resets the view and the textures for a new session (the next frame fits the world).
    pub fn reset(&mut self) {
        self.fitted = false;
        self.drag = None;
        self.rasters.clear();
    }

    /// Fits the view to the session's world bounds.
    pub fn fit(&mut self, session: &Session) {
        let (lo, hi) = session.layout().bounds;
        self.view.fit(lo, hi);
        self.fitted = true;
    }
}

/// What happened on the canvas this frame that the app must act on.
#[derive(Debug, Default)]
pub struct CanvasEvents {
    /// A kidnap was attempted and failed (the message).
    pub error: Option<String>,
}

/// Draws the canvas filling `ui`'s remaining space and handles its input; returns its rect.
pub fn show(
    ui: &mut Ui,
    state: &mut CanvasState,
    session: &mut Session,
    layers: &Layers,
    selection: &mut Option<Selection>,
) -> (Rect, CanvasEvents) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    state.view.rect = rect;
    if !state.fitted {
        state.fit(session);
    }
    let mut events = CanvasEvents::default();

    if response.hovered() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = zoom * (scroll * 0.002).exp();
        if factor != 1.0
            && let Some(p) = response.hover_pos()
        {
            state.view.zoom_at(p, factor);
        }
    }
    if response.double_clicked() {
        state.fit(session);
    }
    if response.drag_started() {
        let origin = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        let near_robot = origin.is_some_and(|p| {
            state
                .view
                .to_screen(session.current().truth.position())
                .distance(p)
                <= PICK_RADIUS
        });
        state.drag = Some(if near_robot { Drag::Robot } else { Drag::Pan });
    }
    if response.dragged() && state.drag == Some(Drag::Pan) {
        state.view.pan(response.drag_delta());
    }
    let pointer = response.interact_pointer_pos().or(response.hover_pos());
    if response.drag_stopped() {
        if state.drag == Some(Drag::Robot)
            && let Some(p) = pointer
        {
            let w = state.view.to_world(p);
            if let Err(e) = session.kidnap_to([w.x, w.y]) {
                events.error = Some(e.to_string());
            }
        }
        state.drag = None;
    }
    if response.clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        *selection = Selection::pick(session, &state.view, p, |i| layers.shows_estimator(i));
    }

    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, palette::color(DrawRole::Outside));
    let view = state.view;
    let (lo, hi) = session.layout().bounds;
    let floor = Rect::from_two_pos(
        view.to_screen(Point2::new(lo.x, hi.y)),
        view.to_screen(Point2::new(hi.x, lo.y)),
    );
    painter.rect_filled(floor, 0.0, palette::color(DrawRole::Floor));
    let ctx = ui.ctx().clone();
    if layers.methane {
        state.rasters.draw_methane(&ctx, &painter, &view, session);
    }
    if layers.likelihood {
        state
            .rasters
            .draw_likelihood(&ctx, &painter, &view, session, |i| {
                layers.shows_estimator(i)
            });
    }
    if layers.occupancy {
        state
            .rasters
            .draw_grids(&ctx, &painter, &view, session, |i| {
                layers.shows_estimator(i)
            });
    }
    draw_world::draw(
        &painter,
        &view,
        session.world_shapes(),
        session.layout(),
        &session.current().mover_times,
        layers,
    );
    if layers.lidar {
        draw_sensors::draw(&painter, &view, session);
    }
    draw_estimates::draw_estimators(&painter, &view, session, layers);
    if layers.truth {
        draw_estimates::draw_truth(&painter, &view, session);
    }
    if state.drag == Some(Drag::Robot)
        && let Some(p) = pointer
    {
        painter.circle_stroke(
            p,
            8.0,
            Stroke::new(2.0, palette::color(DrawRole::Selection)),
        );
    }
    if let Some(sel) = selection {
        highlight(&painter, &view, session, sel);
    }
    (rect, events)
}

/// A ring around the selected thing.
fn highlight(painter: &egui::Painter, view: &ViewTransform, session: &Session, sel: &Selection) {
    let now = session.current();
    let at = match *sel {
        Selection::Robot => Some(now.truth.position()),
        Selection::Landmark(id) => session
            .layout()
            .landmarks
            .iter()
            .find(|l| l.id == id)
            .map(|l| l.position),
        Selection::EstimatedLandmark { estimator, index } => now
            .estimators
            .get(estimator)
            .and_then(|e| e.landmarks.get(index))
            .map(|l| l.mean),
        Selection::Particle { estimator, index } => now
            .estimators
            .get(estimator)
            .and_then(|e| e.particles.get(index))
            .map(|p| p.0.position()),
    };
    if let Some(p) = at {
        let selection = palette::color(DrawRole::Selection);
        painter.circle_stroke(view.to_screen(p), 9.0, Stroke::new(2.0, selection));
    }
}
