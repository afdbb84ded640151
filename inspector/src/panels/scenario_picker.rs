//! The scenario picker: the scenarios folder's files, a path field to open any file, and the
//! open scenario's name and description.

use super::Panel;
use crate::inspector_state::{InspectorState, Request};
use crate::scenario_list::list_scenarios;
use egui::Ui;
use std::path::{Path, PathBuf};

/// The picker and what it lists.
#[derive(Debug)]
pub(crate) struct ScenarioPicker {
    /// The scenario files offered, sorted.
    scenarios: Vec<PathBuf>,
    /// The "open file" text field.
    open_text: String,
}

impl ScenarioPicker {
    /// A picker listing the scenario files in `dir`.
    pub fn new(dir: &Path) -> Self {
        Self {
            scenarios: list_scenarios(dir),
            open_text: String::new(),
        }
    }

    /// Shows `path` in the file field.
    pub fn show_path(&mut self, path: &Path) {
        self.open_text = path.display().to_string();
    }

    /// Lists the scenario files in `dir` instead.
    pub fn list(&mut self, dir: &Path) {
        self.scenarios = list_scenarios(dir);
    }
}

impl Panel for ScenarioPicker {
    fn name(&self) -> &'static str {
        "Scenario"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        let current = state.session.as_ref().map(|s| s.scenario().path());
        if let Some(s) = &state.session {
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
        let mut chosen: Option<PathBuf> = None;
        egui::ComboBox::from_label("scenarios")
            .selected_text(current.and_then(Path::file_name).map_or_else(
                || "pick one".to_owned(),
                |n| n.to_string_lossy().into_owned(),
            ))
            .show_ui(ui, |ui| {
                for p in &self.scenarios {
                    let name = p
                        .file_name()
                        .map(|n| n.to_string_lossy().into_owned())
                        .unwrap_or_default();
                    if ui
                        .selectable_label(current == Some(p.as_path()), name)
                        .clicked()
                    {
                        chosen = Some(p.clone());
                    }
                }
            });
        ui.horizontal(|ui| {
            let label = ui.label("file");
            ui.add(
                egui::TextEdit::singleline(&mut self.open_text)
                    .hint_text("path/to/scenario.toml")
                    .desired_width(170.0),
            )
            .labelled_by(label.id);
            if ui.button("Open").clicked() && !self.open_text.trim().is_empty() {
                chosen = Some(PathBuf::from(self.open_text.trim()));
            }
        });
        ui.small("…or drop a scenario file on the window.");
        if let Some(p) = chosen {
            state.request(Request::Open(p));
        }
    }
}
