//! [`InspectorState`]: what the panels read and edit — the open session and the view state
//! around it — and the [`Request`]s they leave for the app.

use crate::canvas::Selection;
use crate::layers::Layers;
use crate::params::ParamSet;
use crate::session::{Playback, Session};
use std::path::PathBuf;

/// Something a panel asks for that only the app can do (it replaces the session, captures the
/// window or starts a background job); done once the frame's panels are drawn.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Request {
    /// Open the scenario file at this path.
    Open(PathBuf),
    /// Restart the session with the edited parameters.
    Rerun,
    /// Save the canvas as a PNG at this path.
    SavePng(PathBuf),
    /// Run every trial and write the run's outputs into this folder.
    WriteOutputs(PathBuf),
    /// Fit the canvas's view to the world.
    FitView,
}

/// Background work in progress (buttons that would start it again are disabled).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Busy {
    /// A PNG capture is waiting for its screenshot.
    pub png: bool,
    /// A run is writing its outputs.
    pub export: bool,
}

/// The state every panel works on: a narrow view of the app without its window plumbing.
#[derive(Default)]
pub(crate) struct InspectorState {
    /// The inspected trial, if a scenario is open.
    pub session: Option<Session>,
    /// The open scenario's editable parameters.
    pub params: Option<ParamSet>,
    /// Play/pause and speed.
    pub playback: Playback,
    /// Which canvas layers are drawn.
    pub layers: Layers,
    /// The clicked thing on the canvas.
    pub selection: Option<Selection>,
    /// The last error (scenario, parameters, kidnap, export), shown until dismissed.
    pub error: Option<String>,
    /// The last success message (screenshot saved, outputs written).
    pub status: Option<String>,
    /// Background work in progress.
    pub busy: Busy,
    /// This frame's requests to the app, oldest first.
    pub requests: Vec<Request>,
}

impl InspectorState {
    /// Asks the app for `r` (done after this frame's panels are drawn).
    pub fn request(&mut self, r: Request) {
        self.requests.push(r);
    }
}
