//! [`InspectorApp`]: the whole inspector as one egui UI function, independent of eframe so that
//! tests drive it with egui_kittest.

use crate::InspectorError;
use crate::canvas::{self, CanvasState};
use crate::export::ExportJob;
use crate::inspector_state::{Busy, InspectorState, Request};
use crate::layers::Layers;
use crate::panels::{
    self, ExportPanel, LayersPanel, Numbers, Panel, ParamsPanel, Plots, ScenarioPicker,
    SelectionPanel, Toolbar,
};
use crate::params::ParamSet;
use crate::scenario_list::default_scenarios_dir;
use crate::screenshot::{crop, write_png};
use crate::session::{Playback, Session};
use egui::{ColorImage, Rect};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use swarmslam_envs::scenario::Scenario;

/// A PNG of the canvas being captured: the window screenshot arrives in `slot` a frame or two
/// after the request.
struct PendingPng {
    path: PathBuf,
    rect: Rect,
    pixels_per_point: f32,
    slot: Arc<Mutex<Option<Arc<ColorImage>>>>,
}

/// The panels, each with its own state (text fields, the scenario list).
struct Panels {
    toolbar: Toolbar,
    plots: Plots,
    picker: ScenarioPicker,
    layers: LayersPanel,
    params: ParamsPanel,
    numbers: Numbers,
    selection: SelectionPanel,
    export: ExportPanel,
}

/// The inspector's state and UI: the panels' shared `InspectorState`, the panels, the canvas, and
/// the window plumbing (PNG captures, the export job, the frame clock).
pub struct InspectorApp {
    state: InspectorState,
    panels: Panels,
    canvas: CanvasState,
    export: Option<ExportJob>,
    pending_png: Option<PendingPng>,
    canvas_rect: Option<Rect>,
    /// Wall-clock seconds per frame used for playback instead of the measured one (screenshots
    /// and tests: deterministic progress per frame).
    fixed_frame_dt: Option<f64>,
    /// Results of finished PNG captures (for the screenshot mode).
    png_results: Vec<Result<PathBuf, String>>,
}

impl Default for InspectorApp {
    fn default() -> Self {
        Self::new()
    }
}

impl InspectorApp {
    /// An inspector with no scenario open, listing `./scenarios` (or the source tree's).
    pub fn new() -> Self {
        Self {
            state: InspectorState::default(),
            panels: Panels {
                toolbar: Toolbar,
                plots: Plots,
                picker: ScenarioPicker::new(&default_scenarios_dir()),
                layers: LayersPanel,
                params: ParamsPanel,
                numbers: Numbers,
                selection: SelectionPanel,
                export: ExportPanel::default(),
            },
            canvas: CanvasState::default(),
            export: None,
            pending_png: None,
            canvas_rect: None,
            fixed_frame_dt: None,
            png_results: Vec::new(),
        }
    }

    /// Opens the scenario file at `path`. A file that does not load leaves the current session
    /// as it was and shows the located error message.
    pub fn open_path(&mut self, path: &Path) {
        self.panels.picker.show_path(path);
        match Scenario::load(path) {
            Ok(s) => {
                if let Some(dir) = path.parent().filter(|d| d.is_dir()) {
                    self.panels.picker.list(dir);
                }
                self.open_scenario(s);
            }
            Err(e) => self.state.error = Some(e.to_string()),
        }
    }

    /// Starts a session of `scenario` (paused at t = 0), replacing the current one; errors are
    /// shown in the UI.
    pub fn open_scenario(&mut self, scenario: Scenario) {
        match ParamSet::of(&scenario) {
            Ok(p) => self.state.params = Some(p),
            Err(e) => {
                self.state.error = Some(e.to_string());
                return;
            }
        }
        self.start_session(scenario);
    }

    /// Builds a session of `scenario`, keeping the edited parameters.
    fn start_session(&mut self, scenario: Scenario) {
        let name = scenario.name().to_owned();
        match Session::new(scenario) {
            Ok(s) => {
                let state = &mut self.state;
                state.layers.estimator_visible = vec![true; s.estimator_ids().len()];
                state.session = Some(s);
                state.error = None;
                state.selection = None;
                state.playback.playing = false;
                self.canvas.reset();
                self.panels.export.started(&name);
            }
            Err(e) => self.state.error = Some(e.to_string()),
        }
    }

    /// Applies the edited parameters and restarts the session with them ("re-run").
    pub fn rerun(&mut self) {
        let (Some(session), Some(params)) = (&self.state.session, &self.state.params) else {
            return;
        };
        match params.apply(session.scenario()) {
            Ok(s) => self.start_session(s),
            Err(e) => self.state.error = Some(e.to_string()),
        }
    }

    /// The session on display, if a scenario is open.
    pub fn session(&self) -> Option<&Session> {
        self.state.session.as_ref()
    }

    /// The session on display, mutably.
    pub fn session_mut(&mut self) -> Option<&mut Session> {
        self.state.session.as_mut()
    }

    /// The editable parameters of the open scenario.
    pub fn params_mut(&mut self) -> Option<&mut ParamSet> {
        self.state.params.as_mut()
    }

    /// The error banner's text, if any.
    pub fn error(&self) -> Option<&str> {
        self.state.error.as_deref()
    }

    /// The canvas's world ↔ screen transform (as of the last frame).
    pub fn view(&self) -> &crate::view_transform::ViewTransform {
        &self.canvas.view
    }

    /// The layer toggles.
    pub fn layers(&self) -> &Layers {
        &self.state.layers
    }

    /// The layer toggles, to change.
    pub fn layers_mut(&mut self) -> &mut Layers {
        &mut self.state.layers
    }

    /// The playback clock (play/pause, speed).
    pub fn playback_mut(&mut self) -> &mut Playback {
        &mut self.state.playback
    }

    /// Uses `dt` wall-clock seconds per frame for playback instead of the measured frame time.
    pub fn set_fixed_frame_dt(&mut self, dt: Option<f64>) {
        self.fixed_frame_dt = dt;
    }

    /// Asks for a PNG of the canvas at `path` (written once the window's screenshot arrives;
    /// needs a renderer, so not under egui_kittest).
    pub fn request_png(&mut self, ctx: &egui::Context, path: PathBuf) {
        let Some(rect) = self.canvas_rect else {
            self.state.error = Some("nothing to save: no scenario is open".to_owned());
            return;
        };
        let slot = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&slot);
        ctx.request_screenshot(move |img| {
            if let Ok(mut s) = sink.lock() {
                *s = Some(img);
            }
        });
        self.pending_png = Some(PendingPng {
            path,
            rect,
            pixels_per_point: ctx.pixels_per_point(),
            slot,
        });
    }

    /// True while a PNG capture is waiting for its screenshot.
    pub fn png_pending(&self) -> bool {
        self.pending_png.is_some()
    }

    /// The result of the oldest finished PNG capture not yet taken: the path written, or why not.
    pub fn take_png_result(&mut self) -> Option<Result<PathBuf, String>> {
        (!self.png_results.is_empty()).then(|| self.png_results.remove(0))
    }

    /// Starts writing the run's outputs (all trials, as `swarmslam run`) in the background.
    pub fn start_export(&mut self, dir: PathBuf) {
        let scenario = match (&self.state.session, &self.state.params) {
            (Some(s), Some(p)) => p.apply(s.scenario()),
            _ => return,
        };
        match scenario {
            Ok(s) => {
                self.state.status = Some(format!("running {} for its outputs…", s.name()));
                self.export = Some(ExportJob::start(s, dir));
            }
            Err(e) => self.state.error = Some(e.to_string()),
        }
    }

    /// The whole UI for one frame.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.take_dropped_files(&ctx);
        self.advance(&ctx);
        self.poll_background(&ctx);

        self.state.busy = Busy {
            png: self.pending_png.is_some(),
            export: self.export.is_some(),
        };

        let (state, p) = (&mut self.state, &mut self.panels);
        egui::Panel::top(p.toolbar.name()).show(ui, |ui| p.toolbar.ui(ui, state));
        egui::Panel::bottom(p.plots.name())
            .resizable(true)
            .default_size(190.0)
            .show(ui, |ui| p.plots.ui(ui, state));
        egui::Panel::left("scenario")
            .resizable(true)
            .default_size(290.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    panels::column(
                        ui,
                        state,
                        &mut [&mut p.picker, &mut p.layers, &mut p.params],
                    );
                });
            });
        egui::Panel::right("numbers")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    panels::column(
                        ui,
                        state,
                        &mut [&mut p.numbers, &mut p.selection, &mut p.export],
                    );
                });
            });
        egui::CentralPanel::default().show(ui, |ui| self.canvas_ui(ui));
        self.serve_requests(&ctx);
    }

    /// Does what the panels asked for this frame, in order, and draws the result next frame.
    fn serve_requests(&mut self, ctx: &egui::Context) {
        let requests = std::mem::take(&mut self.state.requests);
        if requests.is_empty() {
            return;
        }
        for r in requests {
            match r {
                Request::Open(path) => self.open_path(&path),
                Request::Rerun => self.rerun(),
                Request::SavePng(path) => self.request_png(ctx, path),
                Request::WriteOutputs(dir) => self.start_export(dir),
                Request::FitView => {
                    if let Some(s) = &self.state.session {
                        self.canvas.fit(s);
                    }
                }
            }
        }
        ctx.request_repaint();
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui) {
        let state = &mut self.state;
        let Some(session) = state.session.as_mut() else {
            self.canvas_rect = None;
            ui.centered_and_justified(|ui| {
                ui.label("Pick a scenario on the left, or drop a .toml file here.");
            });
            return;
        };
        let (rect, events) = canvas::show(
            ui,
            &mut self.canvas,
            session,
            &state.layers,
            &mut state.selection,
        );
        self.canvas_rect = Some(rect);
        if let Some(e) = events.error {
            state.error = Some(e);
        }
    }

    /// Opens the first dropped file.
    fn take_dropped_files(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().to_owned())
                .next()
        });
        if let Some(p) = dropped {
            self.open_path(&p);
        }
    }

    /// Plays: simulates or replays the steps due this frame.
    fn advance(&mut self, ctx: &egui::Context) {
        let Some(session) = self.state.session.as_mut() else {
            return;
        };
        let playback = &mut self.state.playback;
        let frame_dt = self
            .fixed_frame_dt
            .unwrap_or_else(|| f64::from(ctx.input(|i| i.stable_dt)));
        let due = playback.steps_due(frame_dt, session.dt());
        for _ in 0..due {
            match session.step() {
                Ok(true) => {}
                Ok(false) => {
                    playback.playing = false;
                    break;
                }
                Err(e) => {
                    playback.playing = false;
                    self.state.error = Some(report(&e));
                    break;
                }
            }
        }
        if playback.playing {
            ctx.request_repaint();
        }
    }

    /// Finishes a PNG capture or an export when its result has arrived.
    fn poll_background(&mut self, ctx: &egui::Context) {
        if let Some(p) = &self.pending_png {
            let img = p.slot.lock().ok().and_then(|mut s| s.take());
            match img {
                Some(img) => {
                    let shot = crop(&img, p.rect, p.pixels_per_point);
                    let r = write_png(&shot, &p.path);
                    match &r {
                        Ok(()) => self.state.status = Some(format!("saved {}", p.path.display())),
                        Err(e) => self.state.error = Some(e.to_string()),
                    }
                    self.png_results
                        .push(r.map(|()| p.path.clone()).map_err(|e| e.to_string()));
                    self.pending_png = None;
                }
                None => ctx.request_repaint(),
            }
        }
        if let Some(job) = &self.export {
            match job.poll() {
                Some(r) => {
                    match r {
                        Ok(m) => self.state.status = Some(m),
                        Err(e) => self.state.error = Some(report(&e)),
                    }
                    self.export = None;
                }
                None => ctx.request_repaint_after(std::time::Duration::from_millis(200)),
            }
        }
    }
}

/// One line for the banner.
fn report(e: &InspectorError) -> String {
    e.to_string().replace(['\n', '\r'], " ")
}
