//! The side, top and bottom panels, one concern each. Each is a [`Panel`] over the narrow
//! [`InspectorState`] (the egui demo's `View` shape): a panel never sees the app, and asks it for
//! what only the app can do with a [`Request`](crate::inspector_state::Request).

mod export_panel;
mod layers_panel;
mod numbers;
mod params_panel;
mod plots;
mod scenario_picker;
mod selection;
mod toolbar;

pub(crate) use export_panel::ExportPanel;
pub(crate) use layers_panel::LayersPanel;
pub(crate) use numbers::Numbers;
pub(crate) use params_panel::ParamsPanel;
pub(crate) use plots::Plots;
pub(crate) use scenario_picker::ScenarioPicker;
pub(crate) use selection::SelectionPanel;
pub(crate) use toolbar::Toolbar;

use crate::inspector_state::InspectorState;
use egui::Ui;

/// One panel of the inspector.
pub(crate) trait Panel {
    /// The panel's title (its heading in a side column, its id at an edge of the window).
    fn name(&self) -> &'static str;

    /// Draws the panel into `ui`, reading and editing `state`.
    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState);
}

/// Draws `panels` one under the other, each under its heading, separated by lines.
pub(crate) fn column(ui: &mut Ui, state: &mut InspectorState, panels: &mut [&mut dyn Panel]) {
    for (k, panel) in panels.iter_mut().enumerate() {
        if k > 0 {
            ui.separator();
        }
        ui.heading(panel.name());
        panel.ui(ui, state);
    }
}
