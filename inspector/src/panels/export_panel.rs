//! Export: a PNG of the canvas, and the run's outputs (the files `swarmslam run` writes).

use super::Panel;
use crate::inspector_state::{InspectorState, Request};
use egui::Ui;
use std::path::PathBuf;

/// The export controls and their path fields.
#[derive(Debug, Default)]
pub(crate) struct ExportPanel {
    /// The "save PNG" path field.
    png_text: String,
    /// The "write run outputs" folder field.
    outputs_text: String,
}

impl ExportPanel {
    /// Proposes `runs/<name>/` for the files of a newly opened scenario called `name`.
    pub fn started(&mut self, name: &str) {
        self.png_text = format!("runs/{name}/inspector.png");
        self.outputs_text = format!("runs/{name}");
    }
}

impl Panel for ExportPanel {
    fn name(&self) -> &'static str {
        "Export"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        if state.session.is_none() {
            return;
        }
        ui.horizontal(|ui| {
            let label = ui.label("PNG file");
            ui.add(egui::TextEdit::singleline(&mut self.png_text).desired_width(180.0))
                .labelled_by(label.id);
            if ui
                .add_enabled(!state.busy.png, egui::Button::new("Save PNG"))
                .clicked()
            {
                state.request(Request::SavePng(PathBuf::from(self.png_text.trim())));
            }
        });
        ui.horizontal(|ui| {
            let label = ui.label("outputs folder");
            ui.add(egui::TextEdit::singleline(&mut self.outputs_text).desired_width(150.0))
                .labelled_by(label.id);
            let running = state.busy.export;
            if ui
                .add_enabled(!running, egui::Button::new("Write run outputs"))
                .on_hover_text("run every trial of the scenario (with the edited parameters) and write summary.json, errors.csv, report.svg and the TUM files")
                .clicked()
            {
                state.request(Request::WriteOutputs(PathBuf::from(self.outputs_text.trim())));
            }
            if running {
                ui.spinner();
            }
        });
    }
}
