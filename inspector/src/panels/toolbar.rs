//! The top bar: play/pause/step, speed, the timeline slider, fit, and the error/status banners.

use super::Panel;
use crate::inspector_state::{InspectorState, Request};
use crate::session::{MAX_SPEED, MIN_SPEED};
use egui::{Color32, RichText, Ui};

/// Colour of the error banner.
const ERROR_TEXT: Color32 = Color32::from_rgb(190, 20, 20);
/// Colour of the status banner.
const STATUS_TEXT: Color32 = Color32::from_rgb(20, 120, 40);

/// The toolbar (no state of its own).
#[derive(Debug, Default)]
pub(crate) struct Toolbar;

impl Panel for Toolbar {
    fn name(&self) -> &'static str {
        "toolbar"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        if let Some(e) = &state.error {
            let mut dismiss = false;
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(format!("error: {e}")).color(ERROR_TEXT));
                dismiss = ui.small_button("dismiss").clicked();
            });
            if dismiss {
                state.error = None;
            }
        }
        if let Some(s) = &state.status {
            let mut ok = false;
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(s).color(STATUS_TEXT));
                ok = ui.small_button("ok").clicked();
            });
            if ok {
                state.status = None;
            }
        }
        let Some(session) = state.session.as_mut() else {
            ui.label("No scenario open.");
            return;
        };
        let playback = &mut state.playback;
        let mut fit = false;
        let mut step_error = None;
        ui.horizontal(|ui| {
            let play_label = if playback.playing { "Pause" } else { "Play" };
            if ui.button(play_label).clicked() {
                let at_end = session.is_live() && session.is_finished();
                playback.playing = !(playback.playing || at_end);
            }
            if ui.button("Step back").clicked() {
                playback.playing = false;
                session.step_back();
            }
            if ui.button("Step").clicked() {
                playback.playing = false;
                if let Err(e) = session.step() {
                    step_error = Some(e.to_string());
                }
            }
            ui.add(
                egui::Slider::new(&mut playback.speed, MIN_SPEED..=MAX_SPEED)
                    .logarithmic(true)
                    .text("speed ×"),
            );
            fit = ui.button("Fit").clicked();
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
            playback.playing = false;
            session.set_cursor(cursor);
        }
        if fit {
            state.request(Request::FitView);
        }
        if step_error.is_some() {
            state.error = step_error;
        }
    }
}
