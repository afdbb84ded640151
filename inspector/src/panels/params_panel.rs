//! The scenario's parameters, editable within ranges; "Re-run" restarts with them.

use super::Panel;
use crate::inspector_state::{InspectorState, Request};
use crate::params::ParamSet;
use egui::Ui;

/// The parameter editors, grouped by the first key of their path (no state of their own).
#[derive(Debug, Default)]
pub(crate) struct ParamsPanel;

impl Panel for ParamsPanel {
    fn name(&self) -> &'static str {
        "Parameters"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        let Some(params) = state.params.as_mut() else {
            ui.label("No scenario open.");
            return;
        };
        let mut rerun = false;
        ui.horizontal(|ui| {
            rerun = ui
                .button("Re-run")
                .on_hover_text("restart the trial with these values")
                .clicked();
            if ui
                .add_enabled(params.is_changed(), egui::Button::new("Reset values"))
                .clicked()
            {
                for q in &mut params.params {
                    q.value = q.original;
                }
            }
        });
        editors(ui, params);
        if rerun {
            state.request(Request::Rerun);
        }
    }
}

/// One collapsible grid of drag values per group.
fn editors(ui: &mut Ui, params: &mut ParamSet) {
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
