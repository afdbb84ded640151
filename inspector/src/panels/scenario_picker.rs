//! The scenario picker: the scenarios folder's files, a path field to open any file, and the
//! open scenario's name and description.

use crate::app::InspectorApp;
use egui::Ui;
use std::path::PathBuf;

/// Draws the picker.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    ui.heading("Scenario");
    if let Some(s) = &app.session {
        ui.label(format!(
            "{} — {}",
            s.scenario().name(),
            s.scenario().path().display()
        ));
        let d = &s.scenario().file().description;
        if !d.is_empty() {
            ui.small(d);
        }
    }
    let current = app.session.as_ref().map(|s| s.scenario().path().to_owned());
    let mut chosen: Option<PathBuf> = None;
    egui::ComboBox::from_label("scenarios")
        .selected_text(current.as_ref().and_then(|p| p.file_name()).map_or_else(
            || "pick one".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        ))
        .show_ui(ui, |ui| {
            for p in &app.scenarios {
                let name = p
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                if ui
                    .selectable_label(current.as_ref() == Some(p), name)
                    .clicked()
                {
                    chosen = Some(p.clone());
                }
            }
        });
    ui.horizontal(|ui| {
        let label = ui.label("file");
        ui.add(
            egui::TextEdit::singleline(&mut app.open_text)
                .hint_text("path/to/scenario.toml")
                .desired_width(170.0),
        )
        .labelled_by(label.id);
        if ui.button("Open").clicked() && !app.open_text.trim().is_empty() {
            chosen = Some(PathBuf::from(app.open_text.trim()));
        }
    });
    ui.small("…or drop a scenario file on the window.");
    if let Some(p) = chosen {
        app.open_path(&p);
    }
}
