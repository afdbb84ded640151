//! The plots (egui_plot): position error over time for each estimator, and Neff, up to the
//! newest recorded step, with the cursor's time marked.

use crate::app::InspectorApp;
use crate::palette;
use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

/// Most points per plotted series (longer histories are decimated).
const MAX_PLOT_POINTS: usize = 3000;

/// Draws the two plots side by side.
pub fn show(ui: &mut Ui, app: &mut InspectorApp) {
    let Some(session) = &app.session else {
        return;
    };
    let history = session.history();
    let every = history.len().div_ceil(MAX_PLOT_POINTS).max(1);
    let t_now = session.current().t;
    let ids = session.estimator_ids();
    let height = ui.available_height().max(80.0);
    let width = ui.available_width() / 2.0 - 8.0;
    ui.horizontal(|ui| {
        ui.vertical(|ui| {
            ui.set_width(width);
            ui.label("position error, m");
            Plot::new("position_error")
                .height(height - 20.0)
                .legend(Legend::default())
                .x_axis_label("t, s")
                .show(ui, |p| {
                    for (i, id) in ids.iter().enumerate() {
                        if !app.layers.shows_estimator(i) {
                            continue;
                        }
                        let pts: Vec<[f64; 2]> = history
                            .iter()
                            .step_by(every)
                            .map(|s| [s.t, s.estimators[i].position_error(&s.truth)])
                            .collect();
                        p.line(
                            Line::new(id.clone(), PlotPoints::from(pts))
                                .color(palette::estimator(i)),
                        );
                    }
                    p.vline(VLine::new("now", t_now));
                });
        });
        ui.vertical(|ui| {
            ui.set_width(width);
            ui.label("effective sample size Neff");
            Plot::new("neff")
                .height(height - 20.0)
                .legend(Legend::default())
                .x_axis_label("t, s")
                .show(ui, |p| {
                    for (i, id) in ids.iter().enumerate() {
                        if !app.layers.shows_estimator(i) {
                            continue;
                        }
                        let pts: Vec<[f64; 2]> = history
                            .iter()
                            .step_by(every)
                            .filter_map(|s| s.estimators[i].diagnostics.neff.map(|n| [s.t, n]))
                            .collect();
                        if !pts.is_empty() {
                            p.line(
                                Line::new(id.clone(), PlotPoints::from(pts))
                                    .color(palette::estimator(i)),
                            );
                        }
                    }
                    p.vline(VLine::new("now", t_now));
                });
        });
    });
}
