//! Details of the clicked landmark, particle or robot.

use super::Panel;
use crate::inspector_state::InspectorState;
use egui::Ui;

/// The selection's details (no state of their own: the selection is the canvas's).
#[derive(Debug, Default)]
pub(crate) struct SelectionPanel;

impl Panel for SelectionPanel {
    fn name(&self) -> &'static str {
        "Selection"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        let (Some(session), Some(sel)) = (&state.session, state.selection) else {
            ui.label("Click a landmark, particle or the robot on the canvas.");
            return;
        };
        let lines = sel.describe(session);
        if lines.is_empty() {
            ui.label("(not present at this step)");
        }
        for l in lines {
            ui.label(l);
        }
        if ui.small_button("clear").clicked() {
            state.selection = None;
        }
    }
}
