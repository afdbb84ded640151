//! The layer toggles and the legend (one colour per estimator, each with its own toggle).

use crate::app::InspectorApp;
use crate::palette;
use egui::{RichText, Ui};

/// Draws the toggles and the legend.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    ui.heading("Layers");
    for (label, on) in app.layers.toggles() {
        ui.checkbox(on, label);
    }
    let Some(session) = &app.session else {
        return;
    };
    ui.label("Legend");
    ui.label(RichText::new("— truth").color(palette::TRUTH));
    let ids = session.estimator_ids();
    app.layers.estimator_visible.resize(ids.len(), true);
    for (i, id) in ids.iter().enumerate() {
        ui.checkbox(
            &mut app.layers.estimator_visible[i],
            RichText::new(format!("— {id}")).color(palette::estimator(i)),
        );
    }
}
