//! The eframe window around [`InspectorApp`] (glow renderer), and the `--screenshot` mode.

use crate::InspectorError;
use crate::app::InspectorApp;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use swarmslam_envs::scenario::Scenario;

/// Frame time of the screenshot mode: every frame advances playback as if 1/60 s had passed,
/// so a screenshot after N frames shows the same step on any machine.
const SCREENSHOT_FRAME_DT: f64 = 1.0 / 60.0;

/// What to open and how.
#[derive(Debug, Default)]
pub struct ViewOptions {
    /// The scenario to open (its load error is shown in the window).
    pub scenario: Option<PathBuf>,
    /// Screenshot mode: play for `frames` frames, save the canvas to the path, close.
    pub screenshot: Option<(PathBuf, u32)>,
    /// Playback speed to start with (default ×1; clamped to ×0.1–×100).
    pub speed: Option<f64>,
    /// Window size in points (default 1400 × 900).
    pub size: Option<[f32; 2]>,
    /// Layers to turn on (names of [`crate::layers::Layers::NAMES`]) besides the defaults.
    pub layers: Vec<String>,
}

/// The eframe app: the inspector plus the screenshot-mode frame counter.
struct NativeApp {
    app: InspectorApp,
    screenshot: Option<(PathBuf, u32)>,
    frames: u32,
    result: Arc<Mutex<Option<Result<PathBuf, String>>>>,
}

impl eframe::App for NativeApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.app.ui(ui);
        let Some((path, frames)) = &self.screenshot else {
            return;
        };
        if self.result.lock().is_ok_and(|r| r.is_some()) {
            // Done; the window is closing.
            return;
        }
        let ctx = ui.ctx().clone();
        self.frames += 1;
        if self.frames == *frames {
            self.app.request_png(&ctx, path.clone());
        }
        if let Some(r) = self.app.take_png_result() {
            if let Ok(mut slot) = self.result.lock() {
                *slot = Some(r);
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        } else if self.frames > *frames && !self.app.png_pending() {
            // The capture could not start (no scenario open): give up rather than hang.
            if let Ok(mut slot) = self.result.lock() {
                *slot = Some(Err(self
                    .app
                    .error()
                    .unwrap_or("no canvas to capture")
                    .to_owned()));
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        ctx.request_repaint();
    }
}

/// Opens the inspector window and runs it until it is closed.
///
/// In screenshot mode the scenario must load (its error is returned, not shown), playback runs
/// from the start with a fixed frame time, and the canvas is saved after `frames` frames.
///
/// # Errors
/// [`InspectorError::Scenario`] (screenshot mode), [`InspectorError::Window`] if no window
/// could be opened, [`InspectorError::Screenshot`] if the PNG could not be captured or written.
pub fn run(options: ViewOptions) -> Result<(), InspectorError> {
    let mut app = InspectorApp::new();
    if let Some(speed) = options.speed {
        app.playback_mut().speed =
            speed.clamp(crate::session::MIN_SPEED, crate::session::MAX_SPEED);
    }
    for name in &options.layers {
        if !app.layers_mut().set(name, true) {
            return Err(InspectorError::Window(format!(
                "unknown layer `{name}` (expected one of {})",
                crate::layers::Layers::NAMES.join(", ")
            )));
        }
    }
    if let Some(path) = &options.scenario {
        if options.screenshot.is_some() {
            let s = Scenario::load(path)?;
            app.open_scenario(s);
            if let Some(e) = app.error() {
                return Err(InspectorError::Parameters(e.to_owned()));
            }
        } else {
            app.open_path(path);
        }
    }
    if let Some((_, frames)) = &options.screenshot {
        app.playback_mut().playing = true;
        app.set_fixed_frame_dt(Some(SCREENSHOT_FRAME_DT));
        if *frames == 0 {
            return Err(InspectorError::Window(
                "--frames must be at least 1".to_owned(),
            ));
        }
    }
    let result = Arc::new(Mutex::new(None));
    let native = NativeApp {
        app,
        screenshot: options.screenshot.clone(),
        frames: 0,
        result: Arc::clone(&result),
    };
    let size = options.size.unwrap_or([1400.0, 900.0]);
    let native_options = eframe::NativeOptions {
        renderer: eframe::Renderer::Glow,
        viewport: egui::ViewportBuilder::default()
            .with_title("swarmslam inspector")
            .with_inner_size(size)
            .with_drag_and_drop(true),
        ..eframe::NativeOptions::default()
    };
    eframe::run_native(
        "swarmslam inspector",
        native_options,
        Box::new(move |_cc| Ok(Box::new(native))),
    )
    .map_err(|e| InspectorError::Window(e.to_string()))?;
    let Some((path, _)) = options.screenshot else {
        return Ok(());
    };
    let outcome = result.lock().ok().and_then(|mut r| r.take());
    match outcome {
        Some(Ok(_)) => Ok(()),
        Some(Err(message)) => Err(InspectorError::Screenshot { path, message }),
        None => Err(InspectorError::Screenshot {
            path,
            message: "the window closed before the screenshot was taken".to_owned(),
        }),
    }
}
