//! Details of the clicked landmark, particle or robot.

use crate::app::InspectorApp;
use egui::Ui;

/// Draws the selection's details.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    ui.heading("Selection");
    let (Some(session), Some(sel)) = (&app.session, app.selection) else {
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
        app.selection = None;
    }
}
