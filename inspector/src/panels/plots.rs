//! The plots (egui_plot): position error over time for each estimator, and the particle set's
//! health (Neff, distinct poses, surviving lineages of the initial set;
//! docs/estimators.md#particle-set-health), up to the newest recorded step, with the cursor's
//! time marked.

use super::Panel;
use crate::inspector_state::InspectorState;
use crate::palette;
use crate::session::Snapshot;
use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

/// Most points per plotted series (longer histories are decimated).
const MAX_PLOT_POINTS: usize = 3000;

/// The four plots side by side (no state of their own).
#[derive(Debug, Default)]
pub(crate) struct Plots;

impl Panel for Plots {
    fn name(&self) -> &'static str {
        "plots"
    }

    fn ui(&mut self, ui: &mut Ui, state: &mut InspectorState) {
        show(ui, state);
    }
}

fn show(ui: &mut Ui, state: &InspectorState) {
    let Some(session) = &state.session else {
        return;
    };
    let history = session.history();
    let every = history.len().div_ceil(MAX_PLOT_POINTS).max(1);
    let t_now = session.current().t;
    let ids = session.estimator_ids();
    let height = ui.available_height().max(80.0);
    let width = ui.available_width() / 4.0 - 8.0;
    let shown: Vec<bool> = (0..ids.len())
        .map(|i| state.layers.shows_estimator(i))
        .collect();
    let frame = TimePlot {
        ids,
        shown: &shown,
        history,
        every,
        t_now,
        width,
        height,
    };
    ui.horizontal(|ui| {
        frame.show(ui, "position_error", "position error, m", |s, i| {
            Some(s.estimators[i].position_error(&s.truth))
        });
        frame.show(ui, "neff", "effective sample size Neff", |s, i| {
            s.estimators[i].diagnostics.neff
        });
        frame.show(ui, "distinct_poses", "distinct particle poses", |s, i| {
            s.estimators[i].diagnostics.distinct_poses.map(|n| n as f64)
        });
        frame.show(ui, "lineages", "surviving lineages", |s, i| {
            s.estimators[i].diagnostics.lineages.map(|n| n as f64)
        });
    });
}

/// What the time plots share: the series to draw, the decimation and the cursor.
struct TimePlot<'a> {
    ids: &'a [String],
    shown: &'a [bool],
    history: &'a [Snapshot],
    every: usize,
    t_now: f64,
    width: f32,
    height: f32,
}

impl TimePlot<'_> {
    /// One plot over time of `value(step, estimator)` for each shown estimator (steps where it is
    /// `None` are skipped; an estimator with no value at all gets no line), with the cursor's time.
    fn show(
        &self,
        ui: &mut Ui,
        id: &str,
        label: &str,
        value: impl Fn(&Snapshot, usize) -> Option<f64>,
    ) {
        ui.vertical(|ui| {
            ui.set_width(self.width);
            ui.label(label);
            Plot::new(id)
                .height(self.height - 20.0)
                .legend(Legend::default())
                .x_axis_label("t, s")
                .show(ui, |p| {
                    for (i, name) in self.ids.iter().enumerate() {
                        if !self.shown[i] {
                            continue;
                        }
                        let pts: Vec<[f64; 2]> = self
                            .history
                            .iter()
                            .step_by(self.every)
                            .filter_map(|s| value(s, i).map(|v| [s.t, v]))
                            .collect();
                        if !pts.is_empty() {
                            p.line(
                                Line::new(name.clone(), PlotPoints::from(pts))
                                    .color(palette::estimator(i)),
                            );
                        }
                    }
                    p.vline(VLine::new("now", self.t_now));
                });
        });
    }
}
