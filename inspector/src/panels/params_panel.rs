//! The scenario's parameters, editable within ranges; "Re-run" restarts with them.

use crate::app::InspectorApp;
use egui::Ui;

/// Draws the parameter editors, grouped by the first key of their path.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    ui.heading("Parameters");
    let Some(params) = app.params.as_mut() else {
        ui.label("No scenario open.");
        return;
    };
    let changed = params.is_changed();
    ui.horizontal(|ui| {
        if ui
            .button("Re-run")
            .on_hover_text("restart the trial with these values")
            .clicked()
        {
            app.rerun();
        }
        if ui
            .add_enabled(changed, egui::Button::new("Reset values"))
            .clicked()
            && let Some(p) = app.params.as_mut()
        {
            for q in &mut p.params {
                q.value = q.original;
            }
        }
    });
    // Re-run may have replaced the parameter set.
    let Some(params) = app.params.as_mut() else {
        return;
    };
    let mut group_start = 0;
    while group_start < params.params.len() {
        let group = group_of(&params.params[group_start].path).to_owned();
        let end = params.params[group_start..]
            .iter()
            .position(|p| group_of(&p.path) != group)
            .map_or(params.params.len(), |n| group_start + n);
        egui::CollapsingHeader::new(&group)
            .default_open(group == "sensors")
            .show(ui, |ui| {
                egui::Grid::new(format!("params-{group}"))
                    .num_columns(2)
                    .show(ui, |ui| {
                        for p in &mut params.params[group_start..end] {
                            let label = p
                                .path
                                .strip_prefix(&group)
                                .unwrap_or(&p.path)
                                .trim_start_matches('.');
                            ui.label(if label.is_empty() {
                                p.path.as_str()
                            } else {
                                label
                            });
                            let speed = if p.integer {
                                1.0
                            } else {
                                (p.range.end() - p.range.start()) / 500.0
                            };
                            ui.add(
                                egui::DragValue::new(&mut p.value)
                                    .range(p.range.clone())
                                    .speed(speed)
                                    .max_decimals(if p.integer { 0 } else { 4 }),
                            )
                            .on_hover_text(&p.path);
                            ui.end_row();
                        }
                    });
            });
        group_start = end;
    }
}

/// The group a parameter is listed under: `estimators[i]` entries each get their own.
fn group_of(path: &str) -> &str {
    if path.starts_with("estimators[") {
        return path.find(']').map_or(path, |i| &path[..=i]);
    }
    path.split(['.', '[']).next().unwrap_or(path)
}
