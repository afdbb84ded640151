//! Per-estimator live numbers at the step on display: position and heading error, Neff,
//! landmarks in the map, time per step.

use super::Panel;
use crate::inspector_state::InspectorState;
use crate::palette;
use egui::{RichText, Ui};

/// The numbers table (no state of its own).
#[derive(Debug, Default)]
pub(crate) struct Numbers;

impl Panel for Numbers {
    fn name(&self) -> &'static str {
        "Estimators"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        show(ui, state);
    }
}

fn show(ui: &mut Ui, state: &InspectorState) {
    let Some(session) = &state.session else {
        return;
    };
    let now = session.current();
    egui::Grid::new("numbers")
        .striped(true)
        .num_columns(6)
        .show(ui, |ui| {
            for h in [
                "",
                "pos err m",
                "head err °",
                "Neff",
                "landmarks",
                "µs/step",
            ] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for (i, (id, e)) in session
                .estimator_ids()
                .iter()
                .zip(&now.estimators)
                .enumerate()
            {
                ui.label(RichText::new(id).color(palette::estimator(i)));
                ui.label(format!("{:.3}", e.position_error(&now.truth)));
                ui.label(format!("{:.2}", e.heading_error_deg(&now.truth)));
                ui.label(
                    e.diagnostics
                        .neff
                        .map_or_else(|| "–".to_owned(), |n| format!("{n:.1}")),
                );
                ui.label(format!("{}", e.landmarks.len()));
                ui.label(format!("{:.0}", e.step_time_us));
                ui.end_row();
            }
        });
    if now.kidnapped {
        ui.label(RichText::new("the robot was kidnapped at this step").italics());
    }
}
