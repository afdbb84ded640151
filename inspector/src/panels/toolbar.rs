//! The top bar: play/pause/step, speed, the timeline slider, fit, and the error/status banners.

use crate::app::InspectorApp;
use crate::session::{MAX_SPEED, MIN_SPEED};
use egui::{Color32, RichText, Ui};

/// Draws the toolbar.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    if let Some(e) = app.error.clone() {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(format!("error: {e}")).color(Color32::from_rgb(190, 20, 20)));
            if ui.small_button("dismiss").clicked() {
                app.error = None;
            }
        });
    }
    if let Some(s) = app.status.clone() {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(s).color(Color32::from_rgb(20, 120, 40)));
            if ui.small_button("ok").clicked() {
                app.status = None;
            }
        });
    }
    let Some(session) = app.session.as_mut() else {
        ui.label("No scenario open.");
        return;
    };
    ui.horizontal(|ui| {
        let play_label = if app.playback.playing {
            "Pause"
        } else {
            "Play"
        };
        if ui.button(play_label).clicked() {
            let at_end = session.is_live() && session.is_finished();
            app.playback.playing = !(app.playback.playing || at_end);
        }
        if ui.button("Step back").clicked() {
            app.playback.playing = false;
            session.step_back();
        }
        if ui.button("Step").clicked() {
            app.playback.playing = false;
            session.step();
        }
        ui.add(
            egui::Slider::new(&mut app.playback.speed, MIN_SPEED..=MAX_SPEED)
                .logarithmic(true)
                .text("speed ×"),
        );
        if ui.button("Fit").clicked() {
            app.canvas.fit(session);
        }
        let now = session.current();
        let last = session.history().len() - 1;
        let end = if session.is_finished() {
            " (trial ended)"
        } else {
            ""
        };
        ui.label(format!(
            "t = {:.2} s · step {} of {} recorded{end}",
            now.t, now.step, last
        ));
    });
    let last = session.history().len() - 1;
    let mut cursor = session.cursor();
    let width = ui.available_width();
    ui.spacing_mut().slider_width = (width - 120.0).max(100.0);
    if ui
        .add(egui::Slider::new(&mut cursor, 0..=last.max(1)).text("timeline"))
        .changed()
    {
        app.playback.playing = false;
        session.set_cursor(cursor);
    }
}
