//! The layer toggles and the legend (one colour per estimator, each with its own toggle).

use super::Panel;
use crate::inspector_state::InspectorState;
use crate::palette;
use egui::{RichText, Ui};
use swarmslam_sim::debug_draw::DrawRole;

/// The layer toggles (no state of their own).
#[derive(Debug, Default)]
pub(crate) struct LayersPanel;

impl Panel for LayersPanel {
    fn name(&self) -> &'static str {
        "Layers"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        for (label, on) in state.layers.toggles() {
            ui.checkbox(on, label);
        }
        let Some(session) = &state.session else {
            return;
        };
        ui.label("Legend");
        ui.label(RichText::new("— truth").color(palette::color(DrawRole::Truth)));
        let ids = session.estimator_ids();
        state.layers.estimator_visible.resize(ids.len(), true);
        for (i, id) in ids.iter().enumerate() {
            ui.checkbox(
                &mut state.layers.estimator_visible[i],
                RichText::new(format!("— {id}")).color(palette::estimator(i)),
            );
        }
    }
}
