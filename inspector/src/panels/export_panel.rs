//! Export: a PNG of the canvas, and the run's outputs (the files `swarmslam run` writes).

use crate::app::InspectorApp;
use egui::Ui;
use std::path::PathBuf;

/// Draws the export controls.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    ui.heading("Export");
    if app.session.is_none() {
        return;
    }
    ui.horizontal(|ui| {
        let label = ui.label("PNG file");
        ui.add(egui::TextEdit::singleline(&mut app.png_text).desired_width(180.0))
            .labelled_by(label.id);
        if ui
            .add_enabled(!app.png_pending(), egui::Button::new("Save PNG"))
            .clicked()
        {
            let path = PathBuf::from(app.png_text.trim());
            app.request_png(ui.ctx(), path);
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label("outputs folder");
        ui.add(egui::TextEdit::singleline(&mut app.outputs_text).desired_width(150.0))
            .labelled_by(label.id);
        let running = app.export.is_some();
        if ui
            .add_enabled(!running, egui::Button::new("Write run outputs"))
            .on_hover_text("run every trial of the scenario (with the edited parameters) and write summary.json, errors.csv, report.svg and the TUM files")
            .clicked()
        {
            let dir = PathBuf::from(app.outputs_text.trim());
            app.start_export(dir);
        }
        if running {
            ui.spinner();
        }
    });
}
